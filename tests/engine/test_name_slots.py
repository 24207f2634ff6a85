"""Slots inside variable names that a condition also binds from a value: ``comparative({W})``
beside ``measure = {W}`` reads the variable of the measure named, whichever condition comes
first, and a catch-all case below it fires only when no comparative is known (found by the
conversation helper: before, the catch-all fired once for each other ``comparative(...)``)."""

from pathlib import Path

import pytest
from engine_helpers import make_system

COMPARE = """
initial_state:
  comparative(big): bigger
  comparative(small): smaller
  comparative(tall): taller
models:
  - id: replies
    trigger: a_u
    rules:
      - id: compare
        cases:
          - if: [{var: a_u, equals: "AskWhich({X})"}, CONDITIONS]
            then: {util: 1, set: {u_m: "The {X} is {C}."}}
          - then: {util: 1, set: {u_m: "I cannot compare them."}}
"""
VALUE_FIRST = '{var: measure, equals: "{W}"}, {var: "comparative({W})", equals: "{C}"}'
NAME_FIRST = '{var: "comparative({W})", equals: "{C}"}, {var: measure, equals: "{W}"}'


@pytest.mark.parametrize("conditions", [VALUE_FIRST, NAME_FIRST], ids=["value-first", "name-first"])
@pytest.mark.parametrize(
    ("measure", "reply"),
    [
        ("small", "The cup is smaller."),
        ("big", "The cup is bigger."),
        ("heavy", "I cannot compare them."),
    ],
)
def test_name_slot_bound_by_a_value(
    tmp_path: Path, conditions: str, measure: str, reply: str
) -> None:
    system = make_system(COMPARE.replace("CONDITIONS", conditions), tmp_path, planner=True)
    system.add_content("measure", measure)
    system.add_content("a_u", "AskWhich(cup)")
    assert system.query("u_m").best() == reply
    assert system.query("u_m").prob(reply) == pytest.approx(1.0)


def test_probability_rule_reads_the_named_variable(tmp_path: Path) -> None:
    text = """
    initial_state:
      colour(cup): red
      colour(box): blue
    models:
      - id: words
        trigger: object
        rules:
          - id: colour
            cases:
              - if: [{var: object, equals: "{O}"}, {var: "colour({O})", equals: "{C}"}]
                then: {set: {said: "the {C} {O}"}}
              - then: {set: {said: "something"}}
    """
    system = make_system(text, tmp_path)
    system.add_content("object", "box")
    assert system.query("said").prob("the blue box") == pytest.approx(1.0)
