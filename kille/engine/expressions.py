"""A small, safe arithmetic language for probabilities, utilities and filled template values.

Grammar::

    expr   := term (('+' | '-') term)*
    term   := factor (('*' | '/') factor)*
    factor := '-' factor | NUMBER | NAME ('[' INTEGER ']')? | '{' SLOT '}' | '(' expr ')'

A ``NAME`` is a parameter (``theta``), ``NAME[i]`` one component of a vector parameter, ``{X}`` a
slot bound by a rule's condition. Nothing is ever passed to Python's ``eval``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from kille.engine.values import Value, as_number, parse_value
from kille.errors import ExpressionError

_TOKEN = re.compile(
    r"\s*(?:(?P<number>\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)"
    r"|(?P<slot>\{[^{}]+\})|(?P<name>[A-Za-z_][\w^']*)|(?P<op>[-+*/()\[\]]))"
)


@dataclass(frozen=True)
class Number:
    """A literal number."""

    value: float


@dataclass(frozen=True)
class Parameter:
    """A parameter, or one component of a vector parameter (``index`` counts from 0)."""

    name: str
    index: int | None = None


@dataclass(frozen=True)
class Slot:
    """A slot bound by a condition, ``{X}``."""

    name: str


@dataclass(frozen=True)
class Negation:
    """``-operand``."""

    operand: Expression


@dataclass(frozen=True)
class Binary:
    """``left op right`` with op one of ``+ - * /``."""

    op: str
    left: Expression
    right: Expression


Expression = Number | Parameter | Slot | Negation | Binary


MAX_TOKENS = 400
"""Tokens an expression may have (OpenDial's longest have about 20)."""
MAX_NESTING = 100
"""Parentheses and signs an expression may nest."""


def parse_expression(text: str | float) -> Expression:
    """Parse an arithmetic expression.

    Raises:
        ExpressionError: on a syntax error, naming the expression, or past the bounds
            (:data:`MAX_TOKENS`, :data:`MAX_NESTING`).
    """
    if isinstance(text, int | float):
        return Number(float(text))
    tokens = _tokenize(text)
    parser = _Parser(tokens, text)
    expression = parser.expr()
    if parser.position != len(tokens):
        raise ExpressionError(f"unexpected '{tokens[parser.position][1]}' in expression '{text}'")
    return expression


def _tokenize(text: str) -> list[tuple[str, str]]:
    tokens: list[tuple[str, str]] = []
    position = 0
    stripped = text.rstrip()
    while position < len(stripped):
        found = _TOKEN.match(stripped, position)
        if not found or found.end() == position:
            raise ExpressionError(f"cannot read '{stripped[position:]}' in expression '{text}'")
        kind = found.lastgroup or "op"
        tokens.append((kind, found.group(kind)))
        position = found.end()
        if len(tokens) > MAX_TOKENS:
            raise ExpressionError(f"more than {MAX_TOKENS} tokens")
    if not tokens:
        raise ExpressionError("empty expression")
    return tokens


class _Parser:
    def __init__(self, tokens: list[tuple[str, str]], text: str) -> None:
        self.tokens = tokens
        self.text = text
        self.position = 0
        self.depth = 0

    def peek(self) -> str | None:
        return self.tokens[self.position][1] if self.position < len(self.tokens) else None

    def take(self) -> tuple[str, str]:
        if self.position >= len(self.tokens):
            raise ExpressionError(f"expression '{self.text}' ends too early")
        token = self.tokens[self.position]
        self.position += 1
        return token

    def expr(self) -> Expression:
        node = self.term()
        while self.peek() in ("+", "-"):
            op = self.take()[1]
            node = Binary(op, node, self.term())
        return node

    def term(self) -> Expression:
        node = self.factor()
        while self.peek() in ("*", "/"):
            op = self.take()[1]
            node = Binary(op, node, self.factor())
        return node

    def factor(self) -> Expression:
        kind, text = self.take()
        if (text == "-" and kind == "op") or text == "(":
            return self.nested(text)
        if kind == "number":
            return Number(float(text))
        if kind == "slot":
            return Slot(text[1:-1])
        if kind == "name":
            if self.peek() == "[":
                self.take()
                index_kind, index = self.take()
                if index_kind != "number" or not float(index).is_integer():
                    raise ExpressionError(f"index '{index}' is not an integer in '{self.text}'")
                self.expect("]")
                return Parameter(text, int(float(index)))
            return Parameter(text)
        raise ExpressionError(f"unexpected '{text}' in expression '{self.text}'")

    def nested(self, opening: str) -> Expression:
        """A negated factor or a parenthesised expression, within :data:`MAX_NESTING`."""
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise ExpressionError(f"nested more than {MAX_NESTING} levels deep")
        if opening == "-":
            node: Expression = Negation(self.factor())
        else:
            node = self.expr()
            self.expect(")")
        self.depth -= 1
        return node

    def expect(self, symbol: str) -> None:
        kind, text = self.take()
        if text != symbol:
            raise ExpressionError(f"expected '{symbol}' but found '{text}' in '{self.text}'")


def parameters_of(expression: Expression) -> set[str]:
    """Names of the parameters an expression reads."""
    if isinstance(expression, Parameter):
        return {expression.name}
    if isinstance(expression, Negation):
        return parameters_of(expression.operand)
    if isinstance(expression, Binary):
        return parameters_of(expression.left) | parameters_of(expression.right)
    return set()


def evaluate(
    expression: Expression,
    parameters: Callable[[str], Value] | Mapping[str, Value],
    slots: Mapping[str, Value] | None = None,
) -> float:
    """The value of ``expression`` given parameter values and slot bindings.

    Raises:
        ExpressionError: when a parameter or slot is missing or not a number.
    """
    if isinstance(expression, Number):
        return expression.value
    if isinstance(expression, Negation):
        return -evaluate(expression.operand, parameters, slots)
    if isinstance(expression, Binary):
        left = evaluate(expression.left, parameters, slots)
        right = evaluate(expression.right, parameters, slots)
        return _apply(expression.op, left, right)
    if isinstance(expression, Slot):
        bound = (slots or {}).get(expression.name)
        number = as_number(bound)
        if number is None:
            raise ExpressionError(f"slot {{{expression.name}}} is not a number ({bound!r})")
        return number
    value = parameters(expression.name) if callable(parameters) else parameters.get(expression.name)
    return _component(expression, value)


def _component(parameter: Parameter, value: Value) -> float:
    if parameter.index is None:
        number = as_number(value)
        if number is None:
            raise ExpressionError(f"parameter '{parameter.name}' has no numeric value ({value!r})")
        return number
    if not isinstance(value, tuple) or not 0 <= parameter.index < len(value):
        raise ExpressionError(f"parameter '{parameter.name}' has no component {parameter.index}")
    return float(value[parameter.index])


def _apply(op: str, left: float, right: float) -> float:
    if op == "+":
        return left + right
    if op == "-":
        return left - right
    if op == "*":
        return left * right
    if right == 0:
        raise ExpressionError("division by zero")
    return left / right


_NUMERIC_ARITHMETIC = re.compile(r"[-+]?[\d.]+(?:\s*[-+*/]\s*\(*\s*[-+]?[\d.]+\s*\)*)+")


def evaluate_filled(text: str) -> Value:
    """Evaluate a filled template value when it is arithmetic (``3+1`` → 4, ``[a,b]+[c]`` → a
    union, ``[a,b]-[a]`` → a difference); any other text is read as a plain value."""
    stripped = text.strip()
    if _NUMERIC_ARITHMETIC.fullmatch(stripped):
        try:
            return evaluate(parse_expression(stripped), {})
        except ExpressionError:
            return parse_value(stripped)
    if stripped.startswith("[") and stripped.endswith("]"):
        return _set_arithmetic(stripped)
    return parse_value(stripped)


def _set_arithmetic(text: str) -> Value:
    terms: list[tuple[str, str]] = []
    depth, start, op = 0, 0, "+"
    for index, char in enumerate(text):
        if char == "[":
            depth += 1
        elif char == "]":
            depth -= 1
        elif char in "+-" and depth == 0:
            terms.append((op, text[start:index].strip()))
            op, start = char, index + 1
    terms.append((op, text[start:].strip()))
    values = [parse_value(part) for _, part in terms]
    if len(terms) == 1 or not all(isinstance(value, frozenset) for value in values):
        return parse_value(text)
    result: frozenset[Value] = frozenset()
    for (op, _), value in zip(terms, values, strict=True):
        assert isinstance(value, frozenset)
        result = result - value if op == "-" else result | value
    return result
