"""The incremental events, word by word, for the papers' sentences."""

from __future__ import annotations

import pytest
from parser_helpers import word_events

from kille.parser.events import EntityOpened, HeadNoun, ModifierAttached, RelationAttached
from kille.parser.incremental import IncrementalParser
from kille.parser.logical_form import Constraint

EXPECTED = {
    "This is a cup.": [
        ("this", ["open e1 'this' demonstrative singular: object"]),
        ("is", []),
        ("a", ["open e2 'a' existential singular: object"]),
        ("cup", ["head e2: cup"]),
        ("", ["complete: Teach(cup)"]),
    ],
    "The book is to the right of the mug.": [
        ("the", ["open e1 'the' referential: object"]),
        ("book", ["head e1: book"]),
        ("is", []),
        ("to", []),
        ("the", []),
        ("right", []),
        ("of", []),
        ("the", []),
        ("mug", ["open e2 'the' referential: object", "relate e1 right_of e2", "head e2: mug"]),
        ("", ["complete: TeachRelation(book,right_of,mug)"]),
    ],
    "What is this?": [
        ("what", []),
        ("is", []),
        ("this", ["open e1 'this' demonstrative singular: object"]),
        ("", ["complete: AskWhat"]),
    ],
    "Where are the objects?": [
        ("where", []),
        ("are", []),
        ("the", ["open e1 'the' referential: object"]),
        ("objects", ["head e1: object"]),
        ("", ["complete: AskWhere"]),
    ],
    "Do you see the red object?": [
        ("do", []),
        ("you", []),
        ("see", []),
        ("the", ["open e1 'the' referential: object"]),
        ("red", ["modify e1: colour=red"]),
        ("object", ["head e1: object"]),
        ("", ["complete: AskSee(def,[red],object)"]),
    ],
    "Do you see a tall green object on the right?": [
        ("do", []),
        ("you", []),
        ("see", []),
        ("a", ["open e1 'a' existential singular: object"]),
        ("tall", ["modify e1: height=tall"]),
        ("green", ["modify e1: colour=green"]),
        ("object", ["head e1: object"]),
        ("on", []),
        ("the", []),
        ("right", []),  # "right of ..." might follow
        ("", ["modify e1: location=right", "complete: AskSee(indef,[tall,green,right],object)"]),
    ],
    "Is there a blue box?": [
        ("is", []),
        ("there", []),
        ("a", ["open e1 'a' existential singular: object"]),
        ("blue", ["modify e1: colour=blue"]),
        ("box", ["head e1: box"]),
        ("", ["complete: AskExists(indef,[blue],box)"]),
    ],
    "Pick up the blue object.": [
        ("pick", []),
        ("up", []),
        ("the", ["open e1 'the' referential: object"]),
        ("blue", ["modify e1: colour=blue"]),
        ("object", ["head e1: object"]),
        ("", ["complete: Instruct(pickup,def,[blue],object)"]),
    ],
    "Put the red shoe on the box.": [
        ("put", []),
        ("the", ["open e1 'the' referential: object"]),
        ("red", ["modify e1: colour=red"]),
        ("shoe", ["head e1: shoe"]),
        ("on", []),
        ("the", []),
        ("box", ["open e2 'the' referential: object", "relate e1 on e2", "head e2: box"]),
        ("", ["complete: Instruct(put,def,[red],shoe,on(def,[],box))"]),
    ],
    "Take the shoe on your left.": [
        ("take", []),
        ("the", ["open e1 'the' referential: object"]),
        ("shoe", ["head e1: shoe"]),
        ("on", []),
        ("your", []),
        ("left", []),  # "left of ..." might follow
        ("", ["modify e1: location=left", "complete: Instruct(take,def,[left],shoe)"]),
    ],
    "That is correct.": [
        ("that", ["open e1 'that' demonstrative singular: object"]),
        ("is", []),
        ("correct", []),
        ("", ["complete: Confirm"]),
    ],
    "That is not what I said.": [
        ("that", ["open e1 'that' demonstrative singular: object"]),
        ("is", []),
        ("not", []),
        ("what", []),
        ("i", []),
        ("said", []),
        ("", ["complete: Reject"]),
    ],
    "I said a book.": [
        ("i", []),
        ("said", []),
        ("a", ["open e1 'a' existential singular: object"]),
        ("book", ["head e1: book"]),
        ("", ["complete: Correct(book)"]),
    ],
    "Forget a book.": [
        ("forget", []),
        ("a", ["open e1 'a' existential singular: object"]),
        ("book", ["head e1: book"]),
        ("", ["complete: Forget(book)"]),
    ],
    "There is a blue object.": [
        ("there", []),
        ("is", []),
        ("a", ["open e1 'a' existential singular: object"]),
        ("blue", ["modify e1: colour=blue"]),
        ("object", ["head e1: object"]),
        ("", ["complete: AssertExists(indef,[blue],object)"]),
    ],
}


@pytest.mark.parametrize("text", list(EXPECTED))
def test_paper_sentence_events(parser: IncrementalParser, text: str) -> None:
    assert word_events(parser, text) == EXPECTED[text]


def test_modifier_arrives_before_the_noun(parser: IncrementalParser) -> None:
    """The paper's point: "red" constrains the search before the noun is heard."""
    assert parser.add("Do") == ()
    parser.add("you")
    parser.add("see")
    (opened,) = parser.add("the")
    assert isinstance(opened, EntityOpened) and opened.placeholder == "object"
    (red,) = parser.add("red")
    assert red == ModifierAttached(4, "e1", Constraint("colour", "red"))
    (head,) = parser.add("shoe")
    assert head == HeadNoun(5, "e1", "shoe", new_word=False)


def test_multi_word_noun_replaces_its_first_word(parser: IncrementalParser) -> None:
    events = word_events(parser, "Do you see the zorp thing?")
    assert events[4] == ("zorp", ["head e1: zorp (new word)"])
    assert events[5] == ("thing", ["head e1: zorp thing"])


def test_every_pp_relates_the_nearest_entity(parser: IncrementalParser) -> None:
    events = [e for _, es in parser.parse("put the book on the table on the shelf") for e in es]
    relations = [e for e in events if isinstance(e, RelationAttached)]
    assert [(r.entity, r.relation, r.landmark) for r in relations] == [
        ("e1", "on", "e2"),
        ("e2", "on", "e3"),
    ]


def test_all_the_opens_one_universal_entity(parser: IncrementalParser) -> None:
    events = word_events(parser, "Do you see all the red objects?")
    assert events[3] == ("all", ["open e1 'all' universal plural: object"])
    assert events[4] == ("the", [])


def test_property_after_copula_constrains_the_subject(parser: IncrementalParser) -> None:
    events = word_events(parser, "The cup is red.")
    assert events[3] == ("red", ["modify e1: colour=red"])


def test_held_landmark_determiner_is_flushed_at_commit(parser: IncrementalParser) -> None:
    for word in "do you see the cup on the".split():
        parser.add(word)
    describes = [e.describe() for e in parser.commit()]
    assert describes[:2] == ["open e2 'the' referential: object", "relate e1 on e2"]
    assert describes[-1] == "complete: NotUnderstood"


def test_events_and_act_use_the_same_entity_ids(parser: IncrementalParser) -> None:
    trace = parser.parse("Is there a mug close to the big vase on the left?")
    opened = [e.entity for _, es in trace for e in es if isinstance(e, EntityOpened)]
    complete = trace[-1][1][-1]
    act = complete.act  # type: ignore[union-attr]
    mug = act.referents[0]
    assert opened == ["e1", "e2"]
    assert mug.entity == "e1" and mug.relations[0].landmark.entity == "e2"


def test_or_joins_the_next_adjective_to_the_last(parser: IncrementalParser) -> None:
    events = word_events(parser, "Do you see the red or blue object?")
    assert events[5] == ("or", [])
    assert events[6] == (
        "blue",
        ["revoke [modify e1: colour=red]", "modify e1: colour=red or blue"],
    )
    assert events[-1] == ("", ["complete: AskSee(def,[or(red,blue)],object)"])


def test_standing_events_hold_only_the_joined_modifier(parser: IncrementalParser) -> None:
    for word in "do you see a tall red or green".split():
        parser.add(word)
    modifiers = [e.constraint for e in parser.events if isinstance(e, ModifierAttached)]
    assert [c.words for c in modifiers] == [("tall",), ("red", "green")]
