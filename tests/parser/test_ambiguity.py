"""PP-attachment readings, resolved by a referent-existence oracle."""

from __future__ import annotations

import pytest
from parser_helpers import completion

from kille.parser.ambiguity import resolve_attachment
from kille.parser.incremental import IncrementalParser
from kille.parser.logical_form import Description

BOOK_ON_TABLE = "Instruct(put,def,[on(def,[],table)],book,on(def,[],shelf))"
TABLE_ON_SHELF = "Instruct(put,def,[],book,on(def,[on(def,[],shelf)],table))"


def readings(parser: IncrementalParser, text: str) -> list[str]:
    return [str(r) for r in completion(parser.parse(text)[-1][1]).readings]


def test_put_book_on_table_on_shelf_has_both_readings(parser: IncrementalParser) -> None:
    assert readings(parser, "Put the book on the table on the shelf.") == [
        TABLE_ON_SHELF,
        BOOK_ON_TABLE,
    ]


def world(*facts: tuple[str, str, str]) -> set[tuple[str, str, str]]:
    return set(facts)


def oracle(seen: set[tuple[str, str, str]], objects: set[str]):  # type: ignore[no-untyped-def]
    """Exists when its noun is seen and each relation holds towards an existing landmark."""

    def exists(description: Description) -> bool:
        if description.type not in objects:
            return False
        return all(
            (description.type, r.relation, r.landmark.type) in seen and exists(r.landmark)
            for r in description.relations
        )

    return exists


@pytest.mark.parametrize(
    ("facts", "expected"),
    [
        ({("book", "on", "table")}, BOOK_ON_TABLE),
        ({("table", "on", "shelf")}, TABLE_ON_SHELF),
    ],
)
def test_the_reading_whose_referents_exist_wins(
    parser: IncrementalParser, facts: set[tuple[str, str, str]], expected: str
) -> None:
    complete = completion(parser.parse("Put the book on the table on the shelf.")[-1][1])
    chosen = resolve_attachment(complete.readings, oracle(facts, {"book", "table", "shelf"}))
    assert str(chosen) == expected


def test_without_any_fitting_reading_the_first_is_kept(parser: IncrementalParser) -> None:
    complete = completion(parser.parse("Put the book on the table on the shelf.")[-1][1])
    assert resolve_attachment(complete.readings, lambda _d: False) == complete.readings[0]


def test_empty_readings_are_an_error() -> None:
    with pytest.raises(ValueError):
        resolve_attachment([], lambda _d: True)


def test_noun_phrase_attachments_of_a_question(parser: IncrementalParser) -> None:
    assert readings(parser, "Do you see the cup next to the book on the left?") == [
        "AskSee(def,[next_to(def,[left],book)],cup)",
        "AskSee(def,[left,next_to(def,[],book)],cup)",
    ]


def test_three_pps_give_projective_readings_only(parser: IncrementalParser) -> None:
    found = readings(parser, "Is there a cup on the box near the vase behind the mug?")
    assert len(found) == 5  # Catalan(3): the non-crossing attachments
    assert len(set(found)) == 5
