"""A safe arithmetic language for probabilities, utilities and filled template values.

The operators, functions and constants are those of exp4j 0.4.7, the library OpenDial 1.4
evaluates expressions with; the grammar is kille's own and nothing is ever passed to ``eval``::

    expr    := term (('+' | '-') term)*
    term    := unary (('*' | '/' | '%') unary | unary)*       # juxtaposition multiplies: 2(x+1)
    unary   := ('-' | '+') unary | power
    power   := primary ('^' unary)?                         # right-associative, above unary minus
    primary := NUMBER | NAME '(' expr (',' expr)* ')' | NAME ('[' INTEGER ']')? | '{' SLOT '}'
             | '(' expr ')'

So ``-x^2`` is ``-(x^2)`` and ``2^3^2`` is ``2^(3^2)``, as in exp4j. A ``NAME`` is a parameter
(``theta``), ``NAME[i]`` one component of a vector parameter, ``pi``/``π``, ``e`` and ``φ`` the
constants (unless a parameter has that name), ``{X}`` a slot bound by a rule's condition.
``NAME(...)`` calls one of exp4j's functions (:data:`FUNCTIONS`) or, by that name, a Python
function registered with the dialogue system.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from functools import lru_cache

from kille.engine.values import Value, as_number, format_number, parse_value
from kille.errors import ExpressionError

_TOKEN = re.compile(
    r"\s*(?:(?P<number>\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)"
    r"|(?P<slot>\{[^{}]+\})|(?P<name>[A-Za-z_\u03c0\u03c6][\w'.]*)|(?P<op>[-+*/%^(),\[\]]))"
)


def _sign(x: float) -> float:
    return float((x > 0) - (x < 0))


FUNCTIONS: dict[str, tuple[int, Callable[..., float]]] = {
    "abs": (1, abs),
    "acos": (1, math.acos),
    "asin": (1, math.asin),
    "atan": (1, math.atan),
    "cbrt": (1, lambda x: math.copysign(abs(x) ** (1 / 3), x)),
    "ceil": (1, math.ceil),
    "cos": (1, math.cos),
    "cosh": (1, math.cosh),
    "exp": (1, math.exp),
    "expm1": (1, math.expm1),
    "floor": (1, math.floor),
    "log": (1, math.log),
    "log10": (1, math.log10),
    "log1p": (1, math.log1p),
    "log2": (1, math.log2),
    "pow": (2, math.pow),
    "signum": (1, _sign),
    "sin": (1, math.sin),
    "sinh": (1, math.sinh),
    "sqrt": (1, math.sqrt),
    "tan": (1, math.tan),
    "tanh": (1, math.tanh),
}
"""exp4j 0.4.7's built-in functions: name -> (number of arguments, implementation)."""

CONSTANTS = {"pi": math.pi, "\u03c0": math.pi, "e": math.e, "\u03c6": 1.61803398874}
"""exp4j 0.4.7's constants (``φ`` with exp4j's precision)."""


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
    """``left op right`` with op one of ``+ - * / % ^``."""

    op: str
    left: Expression
    right: Expression


@dataclass(frozen=True)
class Call:
    """``name(arguments)``: an exp4j function or a registered Python function."""

    name: str
    arguments: tuple[Expression, ...]


Expression = Number | Parameter | Slot | Negation | Binary | Call
Functions = Mapping[str, Callable[..., object]]


MAX_TOKENS = 400
"""Tokens an expression may have (OpenDial's longest have about 20)."""
MAX_NESTING = 100
"""Parentheses and signs an expression may nest."""


def parse_expression(text: str | float) -> Expression:
    """Parse an arithmetic expression.

    Raises:
        ExpressionError: on a syntax error or a built-in function given the wrong number of
            arguments, naming the expression.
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

    def peek(self) -> tuple[str, str] | None:
        return self.tokens[self.position] if self.position < len(self.tokens) else None

    def at(self, *symbols: str) -> bool:
        token = self.peek()
        return token is not None and token[0] == "op" and token[1] in symbols

    def take(self) -> tuple[str, str]:
        if self.position >= len(self.tokens):
            raise ExpressionError(f"expression '{self.text}' ends too early")
        token = self.tokens[self.position]
        self.position += 1
        return token

    def expr(self) -> Expression:
        node = self.term()
        while self.at("+", "-"):
            op = self.take()[1]
            node = Binary(op, node, self.term())
        return node

    def term(self) -> Expression:
        node = self.unary()
        while True:
            if self.at("*", "/", "%"):
                op = self.take()[1]
                node = Binary(op, node, self.unary())
            elif self._starts_operand():
                node = Binary("*", node, self.unary())
            else:
                return node

    def _starts_operand(self) -> bool:
        token = self.peek()
        return token is not None and (token[0] != "op" or token[1] == "(")

    def unary(self) -> Expression:
        if self.at("-"):
            self.take()
            return Negation(self.unary())
        if self.at("+"):
            self.take()
            return self.unary()
        return self.power()

    def power(self) -> Expression:
        node = self.primary()
        if self.at("^"):
            self.take()
            return Binary("^", node, self.unary())
        return node

    def primary(self) -> Expression:
        kind, text = self.take()
        if kind == "op" and text == "(":
            return self.nested(text)
        if kind == "number":
            return Number(float(text))
        if kind == "slot":
            return Slot(text[1:-1])
        if kind == "name":
            if self.at("("):
                return self.call(text)
            if self.at("["):
                self.take()
                index_kind, index = self.take()
                if index_kind != "number" or not float(index).is_integer():
                    raise ExpressionError(f"index '{index}' is not an integer in '{self.text}'")
                self.expect("]")
                return Parameter(text, int(float(index)))
            return Parameter(text)
        raise ExpressionError(f"unexpected '{text}' in expression '{self.text}'")

    def nested(self, opening: str) -> Expression:
        """A parenthesised expression, within :data:`MAX_NESTING` (``opening`` is "(")."""
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise ExpressionError(f"nested more than {MAX_NESTING} levels deep")
        node = self.expr()
        self.expect(")")
        self.depth -= 1
        return node

    def call(self, name: str) -> Call:
        self.take()
        arguments = [self.expr()]
        while self.at(","):
            self.take()
            arguments.append(self.expr())
        self.expect(")")
        if name in FUNCTIONS and FUNCTIONS[name][0] != len(arguments):
            wanted = FUNCTIONS[name][0]
            raise ExpressionError(
                f"{name}() takes {wanted} argument{'s' if wanted > 1 else ''}, "
                f"not {len(arguments)}, in '{self.text}'"
            )
        return Call(name, tuple(arguments))

    def expect(self, symbol: str) -> None:
        kind, text = self.take()
        if kind != "op" or text != symbol:
            raise ExpressionError(f"expected '{symbol}' but found '{text}' in '{self.text}'")


def subexpressions(expression: Expression) -> Iterator[Expression]:
    """The expression and every expression inside it, depth first."""
    yield expression
    if isinstance(expression, Negation):
        yield from subexpressions(expression.operand)
    elif isinstance(expression, Binary):
        yield from subexpressions(expression.left)
        yield from subexpressions(expression.right)
    elif isinstance(expression, Call):
        for argument in expression.arguments:
            yield from subexpressions(argument)


def parameter_references(expression: Expression) -> list[Parameter]:
    """The parameters an expression reads (constants such as ``pi`` included), in order."""
    return [node for node in subexpressions(expression) if isinstance(node, Parameter)]


def parameters_of(expression: Expression) -> set[str]:
    """Names of the parameters an expression reads."""
    return {node.name for node in parameter_references(expression)}


def is_constant(expression: Expression) -> bool:
    """Whether the expression reads no parameter, slot or registered function."""
    return all(
        isinstance(node, Number | Negation | Binary)
        or (isinstance(node, Call) and node.name in FUNCTIONS)
        for node in subexpressions(expression)
    )


def evaluate(
    expression: Expression,
    parameters: Callable[[str], Value] | Mapping[str, Value],
    slots: Mapping[str, Value] | None = None,
    functions: Functions | None = None,
) -> float:
    """The value of ``expression`` given parameter values, slot bindings and Python functions.

    Raises:
        ExpressionError: when a parameter, slot or function is missing or not a number, or the
            arithmetic is undefined (division by zero, ``log`` of a negative number, ...).
    """
    if isinstance(expression, Number):
        return expression.value
    if isinstance(expression, Negation):
        return -evaluate(expression.operand, parameters, slots, functions)
    if isinstance(expression, Binary):
        left = evaluate(expression.left, parameters, slots, functions)
        right = evaluate(expression.right, parameters, slots, functions)
        return _apply(expression.op, left, right)
    if isinstance(expression, Call):
        values = [evaluate(a, parameters, slots, functions) for a in expression.arguments]
        return _call(expression.name, values, functions or {})
    if isinstance(expression, Slot):
        bound = (slots or {}).get(expression.name)
        number = as_number(bound)
        if number is None:
            raise ExpressionError(f"slot {{{expression.name}}} is not a number ({bound!r})")
        return number
    value = parameters(expression.name) if callable(parameters) else parameters.get(expression.name)
    if value is None and expression.index is None and expression.name in CONSTANTS:
        return CONSTANTS[expression.name]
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


def _call(name: str, values: list[float], functions: Functions) -> float:
    if name in FUNCTIONS:
        implementation: Callable[..., object] = FUNCTIONS[name][1]
    elif name in functions:
        implementation = functions[name]
    else:
        raise ExpressionError(f"unknown function '{name}' (register it with the dialogue system)")
    shown = f"{name}({', '.join(format_number(v) for v in values)})"
    try:
        result = implementation(*values)
    except Exception as error:  # a math domain error, or a registered function that failed
        raise ExpressionError(f"{shown} failed: {error}") from None
    number = float(result) if isinstance(result, int | float) else as_number(str(result))
    if number is None or not math.isfinite(number):
        raise ExpressionError(f"{shown} gives {result!r}, not a number")
    return number


def _apply(op: str, left: float, right: float) -> float:
    if op == "+":
        return left + right
    if op == "-":
        return left - right
    if op == "*":
        return left * right
    if op == "^":
        try:
            result = math.pow(left, right)
        except (ValueError, OverflowError, ZeroDivisionError) as error:
            raise ExpressionError(f"{left:g}^{right:g} is undefined: {error}") from None
        return result
    if right == 0:
        raise ExpressionError("division by zero")
    return left / right if op == "/" else math.fmod(left, right)


_NUMERIC_ARITHMETIC = re.compile(r"[-+]?[\d.]+(?:\s*[-+*/]\s*\(*\s*[-+]?[\d.]+\s*\)*)+")


@lru_cache(maxsize=65536)
def evaluate_filled(text: str) -> Value:
    """Evaluate a filled template value when it is arithmetic (``3+1`` → 4, ``[a,b]+[c]`` → a
    union, ``[a,b]-[a]`` → a difference); any other text is read as a plain value."""
    stripped = text.strip()
    if _NUMERIC_ARITHMETIC.fullmatch(stripped):
        try:
            return evaluate(parse_expression(stripped), {})
        except ExpressionError:
            return parse_value(stripped)
    if stripped.startswith("["):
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
    values = [_as_set(parse_value(part)) for _, part in terms]
    if len(terms) == 1 or not isinstance(values[0], frozenset) or None in values:
        return parse_value(text)
    result: frozenset[Value] = frozenset()
    for (op, _), value in zip(terms, values, strict=True):
        assert value is not None
        result = result - value if op == "-" else result | value
    return result


def _as_set(value: Value) -> frozenset[Value] | None:
    """A term of set arithmetic as a set: a set, a vector's numbers, or one number (OpenDial:
    ``[1,2]+4`` is ``[1, 2, 4]``); None for anything else."""
    if isinstance(value, frozenset):
        return value
    if isinstance(value, tuple):
        return frozenset(value)
    if isinstance(value, float) and not isinstance(value, bool):
        return frozenset({value})
    return None
