"""Templates: slots, wildcards, alternatives, optional parts; full and partial matching."""

import pytest

from kille.engine.templates import template
from kille.errors import TemplateError


def test_full_match_is_anchored_and_binds_slots() -> None:
    assert template("Ground({X})").match("Ground(PickUp(o1))") == {"X": "PickUp(o1)"}
    assert template("PickUp({X})").match("Ground(PickUp(o1))") is None


def test_match_ignores_case() -> None:
    assert template("Request({X})").match("request(Left)") == {"X": "Left"}
    assert template("hello").match("HELLO") == {}


def test_slots_keep_brackets_balanced() -> None:
    assert template("pred({X},{Y})").match("pred(foo,bar(1,2))") == {"X": "foo", "Y": "bar(1,2)"}


def test_several_slots() -> None:
    assert template("{X} is a {Y}").match("this is a cup") == {"X": "this", "Y": "cup"}


def test_star_between_words_may_match_nothing() -> None:
    star = template("move * left")
    assert star.find("move left please") == [{}]
    assert star.find("please move a little bit left") == [{}]
    assert star.find("remove left") == []


def test_partial_match_respects_word_boundaries() -> None:
    assert template("hello").find("zello here how are you") == []
    assert template("hello").find("hello there how are you?") == [{}]
    assert template("how are you").find("hello there how are you?") == [{}]


def test_partial_match_binds_slots() -> None:
    assert template("take the {OBJ}").find("take the ball") == [{"OBJ": "ball"}]
    assert template("{v}, finally").find("value3, finally") == [{"v": "value3"}]


def test_alternatives_and_optional_parts() -> None:
    greeting = template("(hi|hello) there")
    assert greeting.match("Hello there") == {}
    assert greeting.match("hey there") is None
    optional = template("move (a little)? left")
    assert optional.match("move left") == {}
    assert optional.match("move a little left") == {}
    assert optional.match("move a lot left") is None


def test_literal_parentheses_are_not_alternatives() -> None:
    literal = template("Ask(A)")
    assert not literal.underspecified
    assert literal.match("ask(a)") == {}
    assert template("Move(*)").match("Move(Left)") == {}


def test_fill_replaces_bound_slots_only() -> None:
    assert template("Do({X}) with {Y}").fill({"X": "A"}) == "Do(A) with {Y}"
    assert template("Do({X}) with {Y}").fill({"X": "A", "Y": None}) == "Do(A) with None"
    assert template("{n}").fill({"n": 3.0}) == "3"


@pytest.mark.parametrize("raw", ["{X", "X}", "{{X}}"])
def test_unbalanced_braces_are_errors(raw: str) -> None:
    with pytest.raises(TemplateError, match="template"):
        template(raw)
