"""Evaluating rule conditions on an assignment of values.

A condition is evaluated against the values of the rule's input variables and the slot bindings
found so far; it yields its *groundings*: the alternative ways it holds, each a set of slot
bindings (an empty list means it does not hold).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence
from functools import lru_cache

from kille.engine.domain import BasicCondition, ComplexCondition, Condition, Relation
from kille.engine.templates import Template, template
from kille.engine.values import Value, as_number, format_value, parse_value, sort_key
from kille.errors import KilleError

Bindings = dict[str, Value]
Lookup = Callable[[str], Value]


Matcher = Callable[[Lookup, Bindings], list[Bindings]]
"""A compiled condition: its groundings given a lookup and the bindings found so far."""


def groundings(condition: Condition, lookup: Lookup, bindings: Bindings) -> list[Bindings]:
    """Every extension of ``bindings`` under which ``condition`` holds.

    Args:
        condition: The condition.
        lookup: The value of a state variable by name (None when it is not in the state); it
            raises :class:`KeyError` for a variable that is not in the state at all, which
            ``in`` conditions turn into an enumeration of their values.
        bindings: Slot bindings found so far.
    """
    return compile_condition(condition)(lookup, bindings)


def compile_condition(condition: Condition) -> Matcher:
    """The condition as a function computing :func:`groundings`, with what does not depend on
    the values (parsed expected values, templates) worked out once."""
    if isinstance(condition, BasicCondition):
        return _compile_basic(condition)
    if isinstance(condition, ComplexCondition):
        parts = tuple(compile_condition(part) for part in condition.conditions)
        return _conjunction(parts) if condition.operator == "and" else _disjunction(parts)
    inner = compile_condition(condition.condition)

    def negation(lookup: Lookup, bindings: Bindings) -> list[Bindings]:
        return [] if inner(lookup, bindings) else [bindings]

    return negation


def _conjunction(parts: tuple[Matcher, ...]) -> Matcher:
    if len(parts) == 1:
        return parts[0]

    def conjunction(lookup: Lookup, bindings: Bindings) -> list[Bindings]:
        current = [bindings]
        for part in parts:
            if len(current) == 1:
                current = part(lookup, current[0])
            else:
                current = [g for b in current for g in part(lookup, b)]
            if not current:
                return []
        return current

    return conjunction


def _disjunction(parts: tuple[Matcher, ...]) -> Matcher:
    def disjunction(lookup: Lookup, bindings: Bindings) -> list[Bindings]:
        found: list[Bindings] = []
        for part in parts:
            for grounding in part(lookup, bindings):
                if grounding not in found:
                    found.append(grounding)
        return _most_specific(found)

    return disjunction


def _most_specific(found: list[Bindings]) -> list[Bindings]:
    """Drop groundings that another grounding extends (``{}`` beside ``{X: a}``)."""
    return [
        g for g in found if not any(other is not g and g.items() < other.items() for other in found)
    ]


def _compile_basic(condition: BasicCondition) -> Matcher:
    """A basic condition; with a plain variable name compared with a value, the relation test
    of the value as written is built once (used while no slot of the value is bound)."""
    variable, relation = condition.variable, condition.relation
    try:
        if "{" in variable or condition.other_variable is not None:
            raise _Generic
        pattern = template(condition.value or "None")
        unbound = relation_test(relation, pattern.raw)
    except (_Generic, KilleError):  # a bad template fails when the condition is evaluated

        def generic(lookup: Lookup, bindings: Bindings) -> list[Bindings]:
            return _basic(condition, lookup, bindings)

        return generic
    enumerates = relation is Relation.IN and condition.value is not None
    slots, tests = pattern.slots, _TESTS[relation]
    required = pattern.required_slots if relation is Relation.CONTAINS else frozenset()
    none_fails = relation in (Relation.CONTAINS, Relation.GREATER, Relation.LOWER)

    def basic(  # what it reads as defaults: no closure cells to keep per condition
        lookup: Lookup,
        bindings: Bindings,
        variable: str = variable,
        relation: Relation = relation,
        pattern: Template = pattern,
        unbound: Test = unbound,
        enumerates: bool = enumerates,
        slots: tuple[str, ...] = slots,
        tests: dict[str, Test] = tests,
        required: frozenset[str] = required,
        none_fails: bool = none_fails,
    ) -> list[Bindings]:
        try:
            actual = lookup(variable)
        except KeyError:
            if variable in bindings:
                actual = _bound(bindings[variable])
            elif enumerates:
                return _enumerate(variable, pattern.raw, bindings)
            else:
                actual = None
        test = unbound
        if slots and not bindings.keys().isdisjoint(slots):
            if actual is None and none_fails:  # whatever the expected value
                return []
            if required and isinstance(actual, str) and _lacks(actual, required, bindings):
                return []
            text = pattern.fill(bindings)
            test = tests.get(text) or _new_test(tests, relation, text)
        found = test(actual)
        if found is _HOLDS:
            return [bindings]
        if not found:
            return []
        return [{**bindings, **extra} if extra else bindings for extra in found]

    return basic


def _lacks(text: str, required: frozenset[str], bindings: Bindings) -> bool:
    """Whether ``text`` lacks the plain text bound to a slot the template must match (then it
    cannot contain the filled template); only for ASCII, where matching ignores case as
    :meth:`str.lower` does."""
    if not text.isascii():
        return False
    lowered = text.lower()
    for slot in required:
        if slot in bindings:
            value = format_value(bindings[slot]).strip()
            if _PLAIN.fullmatch(value) and value.lower() not in lowered:
                return True
    return False


_PLAIN = re.compile(r"[A-Za-z0-9 _.,'-]+")
"""Text that a filled template matches as it is (no template syntax, ASCII)."""


class _Generic(Exception):
    """A condition whose variable name has slots, or that compares two variables."""


def _basic(condition: BasicCondition, lookup: Lookup, bindings: Bindings) -> list[Bindings]:
    variable = condition.variable
    if "{" in variable:
        variable = template(variable).fill(bindings)
        name = template(variable)
        if name.slots:  # a name still to match: against the variables read (OpenDial's case 1)
            named: list[Bindings] = []
            for known in list(bindings):
                match = name.match(known)
                if match is not None and _readable(lookup, known):
                    named += _basic(condition, lookup, {**bindings, **match})
            return named
    try:
        actual = lookup(variable)
    except KeyError:
        if variable in bindings:  # a slot another condition bound: ``Day > 0`` after ``{Day}``
            actual = _bound(bindings[variable])
        elif condition.relation is Relation.IN and condition.value is not None:
            return _enumerate(variable, condition.value, bindings)
        else:
            actual = None
    if condition.other_variable is not None:
        try:
            expected_text = format_value(lookup(template(condition.other_variable).fill(bindings)))
        except KeyError:
            expected_text = "None"
    else:
        expected_text = condition.value or "None"
        if "{" in expected_text:
            expected_text = template(expected_text).fill(bindings)
    found = relation_test(condition.relation, expected_text)(actual)
    return [
        {**bindings, **extra} if extra else bindings for extra in found
    ]  # shared: never changed


def _bound(bound: Value) -> Value:
    """The value of a slot another condition bound (``Day > 0`` after ``{Day}``; "[]": a set)."""
    return parse_value(bound) if isinstance(bound, str) else bound


def _readable(lookup: Lookup, variable: str) -> bool:
    try:
        lookup(variable)
    except KeyError:
        return False
    return True


def _enumerate(variable: str, values_text: str, bindings: Bindings) -> list[Bindings]:
    return [{**bindings, variable: value} for value in _options(values_text)]


@lru_cache(maxsize=4096)
def _options(values_text: str) -> tuple[Value, ...]:
    """The values an ``in`` condition enumerates: a vector's in its order, a set's sorted."""
    values = parse_value(values_text)
    if isinstance(values, tuple):
        return values
    if not isinstance(values, frozenset):
        return ()
    return tuple(sorted(values, key=sort_key))


Test = Callable[[Value], Sequence[Mapping[str, Value]]]
"""A relation with its expected value: the slot bindings under which an actual value meets it."""
_HOLDS: Sequence[Mapping[str, Value]] = ({},)
_FAILS: Sequence[Mapping[str, Value]] = ()


_TESTS: dict[Relation, dict[str, Test]] = {relation: {} for relation in Relation}
"""The relation tests built so far, per relation and expected text."""


def relation_test(relation: Relation, expected_text: str) -> Test:
    """The test of ``relation`` against the expected value written ``expected_text`` (its
    template and parsed value worked out once: the test depends on the text alone)."""
    tests = _TESTS[relation]
    return tests.get(expected_text) or _new_test(tests, relation, expected_text)


def _new_test(tests: dict[str, Test], relation: Relation, expected_text: str) -> Test:
    if len(tests) >= 8192:
        tests.clear()
    test = tests[expected_text] = _build_test(relation, expected_text)
    return test


def _build_test(relation: Relation, expected_text: str) -> Test:
    if relation in (Relation.EQUAL, Relation.UNEQUAL):
        test = _equality(expected_text)
    elif relation in (Relation.CONTAINS, Relation.NOT_CONTAINS):
        test = _containment(expected_text)
    elif relation in (Relation.IN, Relation.NOT_IN):
        test = _membership(expected_text)
    elif relation is Relation.LENGTH:
        return _length(as_number(expected_text))
    else:
        return _comparison(relation is Relation.GREATER, as_number(expected_text))
    if relation in (Relation.UNEQUAL, Relation.NOT_CONTAINS, Relation.NOT_IN):
        return _negation(test)
    return test


def _negation(test: Test) -> Test:
    def negated(actual: Value) -> Sequence[Mapping[str, Value]]:
        return _FAILS if test(actual) else _HOLDS

    return negated


def _length(expected: float | None) -> Test:
    def has_length(actual: Value) -> Sequence[Mapping[str, Value]]:
        return _HOLDS if expected is not None and length(actual) == expected else _FAILS

    return has_length


def _comparison(greater: bool, right: float | None) -> Test:
    def compares(actual: Value) -> Sequence[Mapping[str, Value]]:
        left = as_number(actual)
        if left is None or right is None:
            return _FAILS
        return _HOLDS if (left > right if greater else left < right) else _FAILS

    return compares


def length(value: Value) -> int:
    """The length of a value: a set's size, a string's number of words, 0 for None, else 1."""
    if value is None:
        return 0
    if isinstance(value, frozenset | tuple):
        return len(value)
    if isinstance(value, str):
        return len(value.split())
    return 1


def values_equal(actual: Value, expected: Value) -> bool:
    """Equality of values: numbers numerically, strings ignoring case."""
    if isinstance(actual, str) and isinstance(expected, str):
        return actual.lower() == expected.lower()
    left, right = as_number(actual), as_number(expected)
    if left is not None and right is not None:
        return left == right
    return actual == expected


def prediction_match(predicted: Value, actual: Value, none_prob: float) -> float:
    """How well an observed value meets its prediction, as OpenDial's equivalence node says.

    ``none_prob`` when either is None; 1 for equal values or texts where one, as a template,
    matches the other (``Request(Margherita,*)`` and ``Request(Margherita,one)``); for two sets
    the share of the predicted elements that were observed; else 0.
    """
    if predicted is None or actual is None:
        return none_prob
    if format_value(predicted) == format_value(actual):
        return 1.0
    if isinstance(predicted, str) and isinstance(actual, str):
        matched = template(predicted).match(actual) is not None
        return 1.0 if matched or template(actual).match(predicted) is not None else 0.0
    if isinstance(predicted, frozenset) and isinstance(actual, frozenset) and predicted:
        observed = {format_value(item) for item in actual}
        return sum(format_value(item) in observed for item in predicted) / len(predicted)
    return 0.0


def _equality(expected_text: str) -> Test:
    pattern = template(expected_text)
    if pattern.underspecified:  # None reads "None" to a pattern without slots (``*``)
        needs_value = bool(pattern.slots)

        def matches(actual: Value) -> Sequence[Mapping[str, Value]]:
            if actual is None and needs_value:
                return _FAILS
            match = pattern.match(format_value(actual))
            return _FAILS if match is None else (match,)

        return matches
    expected = parse_value(expected_text)
    lowered = expected.lower() if isinstance(expected, str) else None

    def equals(actual: Value) -> Sequence[Mapping[str, Value]]:
        if lowered is not None and isinstance(actual, str):
            return _HOLDS if actual.lower() == lowered else _FAILS
        return _HOLDS if values_equal(actual, expected) else _FAILS

    return equals


def _containment(expected_text: str) -> Test:
    pattern = template(expected_text)
    expected = None if pattern.underspecified else parse_value(expected_text)

    def contains(actual: Value) -> Sequence[Mapping[str, Value]]:
        if isinstance(actual, frozenset | tuple):
            found: list[Mapping[str, Value]] = []
            items = actual if isinstance(actual, tuple) else sorted(actual, key=sort_key)
            for item in items:
                if pattern.underspecified:
                    match = pattern.match(format_value(item))
                    if match is not None and match not in found:
                        found.append(match)
                elif values_equal(item, expected):
                    return _HOLDS
            return found
        if actual is None:
            return _FAILS
        return pattern.find(format_value(actual))

    return contains


def _membership(expected_text: str) -> Test:
    expected = parse_value(expected_text)
    if isinstance(expected, frozenset | tuple):
        items = tuple(expected)

        def among(actual: Value) -> Sequence[Mapping[str, Value]]:
            return _HOLDS if any(values_equal(actual, item) for item in items) else _FAILS

        return among

    def within(actual: Value) -> Sequence[Mapping[str, Value]]:
        if actual is None:
            return _FAILS
        return relation_test(Relation.CONTAINS, format_value(actual))(expected)

    return within
