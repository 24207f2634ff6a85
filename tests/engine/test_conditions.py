"""Conditions: every relation, var2, and/or/not, groundings and enumeration."""

import pytest

from kille.engine.conditions import groundings
from kille.engine.domain import BasicCondition, ComplexCondition, NegatedCondition, Relation
from kille.engine.values import Value, parse_value


def lookup_in(values: dict[str, str]):  # type: ignore[no-untyped-def]
    def lookup(name: str) -> Value:
        if name not in values:
            raise KeyError(name)
        return parse_value(values[name])

    return lookup


STATE = {"u": "take the red ball", "n": "5", "s": "[a1, a2]", "w": "Want(A)", "x": "Want(A)"}


@pytest.mark.parametrize(
    ("relation", "variable", "value", "holds"),
    [
        (Relation.EQUAL, "w", "Want(A)", True),
        (Relation.EQUAL, "w", "want(a)", True),
        (Relation.EQUAL, "w", "Want(B)", False),
        (Relation.UNEQUAL, "w", "Want(B)", True),
        (Relation.CONTAINS, "u", "red ball", True),
        (Relation.CONTAINS, "u", "red bal", False),
        (Relation.NOT_CONTAINS, "u", "blue", True),
        (Relation.CONTAINS, "s", "a2", True),
        (Relation.NOT_CONTAINS, "s", "a3", True),
        (Relation.IN, "w", "[Want(A), Want(B)]", True),
        (Relation.NOT_IN, "w", "[Want(C)]", True),
        (Relation.LENGTH, "s", "2", True),
        (Relation.LENGTH, "u", "4", True),
        (Relation.GREATER, "n", "4", True),
        (Relation.LOWER, "n", "4", False),
        (Relation.GREATER, "u", "4", False),
        (Relation.EQUAL, "missing", "None", True),
    ],
)
def test_relations(relation: Relation, variable: str, value: str, holds: bool) -> None:
    condition = BasicCondition(variable, relation, value)
    assert bool(groundings(condition, lookup_in(STATE), {})) is holds


def test_slots_are_bound_by_matching() -> None:
    condition = BasicCondition("u", Relation.CONTAINS, "the {colour} {thing}")
    assert groundings(condition, lookup_in(STATE), {}) == [{"colour": "red", "thing": "ball"}]


def test_var2_compares_with_another_variable() -> None:
    same = BasicCondition("w", Relation.EQUAL, other_variable="x")
    assert groundings(same, lookup_in(STATE), {}) == [{}]
    assert (
        groundings(BasicCondition("w", Relation.UNEQUAL, other_variable="x"), lookup_in(STATE), {})
        == []
    )


def test_and_or_not_nesting() -> None:
    is_a = BasicCondition("w", Relation.EQUAL, "Want({X})")
    big = BasicCondition("n", Relation.GREATER, "10")
    both = ComplexCondition("and", (is_a, NegatedCondition(big)))
    assert groundings(both, lookup_in(STATE), {}) == [{"X": "A"}]
    either = ComplexCondition("or", (big, is_a))
    assert groundings(either, lookup_in(STATE), {}) == [{"X": "A"}]
    assert groundings(ComplexCondition("and", (big, is_a)), lookup_in(STATE), {}) == []


def test_or_prefers_the_more_specific_grounding() -> None:
    always = BasicCondition("w", Relation.UNEQUAL, "nothing")
    binding = BasicCondition("u", Relation.CONTAINS, "the {c} ball")
    found = groundings(ComplexCondition("or", (always, binding)), lookup_in(STATE), {})
    assert found == [{"c": "red"}]


def test_in_enumerates_a_variable_not_in_the_state() -> None:
    condition = BasicCondition("Y", Relation.IN, "[b, a]")
    assert groundings(condition, lookup_in(STATE), {}) == [{"Y": "a"}, {"Y": "b"}]


def test_earlier_bindings_fill_later_conditions() -> None:
    first = BasicCondition("w", Relation.EQUAL, "Want({X})")
    second = BasicCondition("x", Relation.EQUAL, "Want({X})")
    assert groundings(ComplexCondition("and", (first, second)), lookup_in(STATE), {}) == [
        {"X": "A"}
    ]
