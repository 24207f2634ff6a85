"""Values as written in domain files, and the safe arithmetic of probabilities and utilities."""

import math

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


# Values computed by exp4j 0.4.7 itself (the library OpenDial evaluates expressions with),
# with x = 3 and y = -2.5.
EXP4J = [
    ("-x^2", -9.0),
    ("2^3^2", 512.0),
    ("-2^-2", -0.25),
    ("7 % 3", 1.0),
    ("-7 % 3", -1.0),
    ("7.5 % -2", 1.5),
    ("2(x+1)", 8.0),
    ("2x", 6.0),
    ("x y", -7.5),
    ("(x)(y)", -7.5),
    ("1/2/2", 0.25),
    ("2^-x", 0.125),
    ("exp(-1/(x+y))", 0.1353352832366127),
    ("log(x) + log10(100) + log2(8) + log1p(y+3)", 6.504077396776275),
    ("abs(y)+acos(0.5)+asin(0.5)+atan(y)", 2.880506377112365),
    ("cbrt(-27)+ceil(y)+floor(y)+cos(x)+cosh(1)", -7.4469118617852015),
    ("sin(x)+sinh(1)+sqrt(2)+tan(1)+tanh(y)+signum(y)+signum(0)", 2.301328190580236),
    ("pi + e", 5.859874482048838),
    ("pow(2, x)", 8.0),
    ("expm1(1e-5)", 1.0000050000166668e-5),
    ("3 - -x", 6.0),
    ("+x - +y", 5.5),
    ("x-1e-3*2", 2.998),
    ("2*-x", -6.0),
]


@pytest.mark.parametrize(("text", "expected"), EXP4J)
def test_expressions_evaluate_as_exp4j(text: str, expected: float) -> None:
    assert evaluate(parse_expression(text), {"x": 3.0, "y": -2.5}) == pytest.approx(expected)


@pytest.mark.parametrize("text", ["1/0", "sqrt(-1)", "log(0)", "5 % 0", "pow(1)", "nofun(1)"])
def test_undefined_arithmetic_is_an_error(text: str) -> None:
    with pytest.raises(ExpressionError):
        evaluate(parse_expression(text), {})


def test_slots_and_registered_functions_in_expressions() -> None:
    expression = parse_expression("exp((-({R}-255)^2-{G}^2)/10000) * half(2)")
    value = evaluate(expression, {}, {"R": "250", "G": 10}, {"half": lambda v: v / 2})
    assert value == pytest.approx(math.exp((-(25) - 100) / 10000))
    assert parameters_of(parse_expression("theta_1 * pi + e")) == {"theta_1", "pi", "e"}
