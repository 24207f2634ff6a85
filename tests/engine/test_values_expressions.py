"""Values as written in domain files, and the safe arithmetic of probabilities and utilities."""

import pytest

from kille.engine.expressions import evaluate, evaluate_filled, parameters_of, parse_expression
from kille.engine.values import format_value, parse_value
from kille.errors import ExpressionError


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("None", None),
        ("true", True),
        ("False", False),
        ("0.5", 0.5),
        ("-3", -3.0),
        ("[a, b]", frozenset({"a", "b"})),
        ("[]", frozenset()),
        ("Ask(B)", "Ask(B)"),
        ("  spaced  ", "spaced"),
    ],
)
def test_parse_value(text: str, value: object) -> None:
    assert parse_value(text) == value


def test_format_value_round_trips_and_sorts_sets() -> None:
    for text in ["None", "true", "0.5", "3", "[a, b]", "Do(A)"]:
        assert format_value(parse_value(text)) == text
    assert format_value(parse_value("[b,a]")) == "[a, b]"


def test_expressions_read_parameters_components_and_slots() -> None:
    expression = parse_expression("theta[1] * 2 + 0.5 - {X}")
    assert parameters_of(expression) == {"theta"}
    assert evaluate(expression, {"theta": (0.1, 0.4)}, {"X": "1"}) == pytest.approx(0.3)
    assert evaluate(parse_expression("-(1 + 2) / 4"), {}) == pytest.approx(-0.75)


@pytest.mark.parametrize("text", ["1 +", "theta[", "2 ** 3", "__import__('os')", "a[1.5]", ""])
def test_bad_expressions_are_errors(text: str) -> None:
    with pytest.raises(ExpressionError):
        parse_expression(text)


def test_missing_parameter_and_division_by_zero() -> None:
    with pytest.raises(ExpressionError, match="theta"):
        evaluate(parse_expression("theta"), {})
    with pytest.raises(ExpressionError, match="division"):
        evaluate(parse_expression("1 / 0"), {})


def test_filled_values_do_arithmetic_on_numbers_and_sets() -> None:
    assert evaluate_filled("3+1") == 4.0
    assert evaluate_filled("2-3*2") == -4.0
    assert evaluate_filled("[a,b]+[c]") == frozenset({"a", "b", "c"})
    assert evaluate_filled("[a,b]-[a]") == frozenset({"b"})
    assert evaluate_filled("move-left") == "move-left"
    assert evaluate_filled("Do(A)") == "Do(A)"
