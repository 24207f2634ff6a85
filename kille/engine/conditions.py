"""Evaluating rule conditions on an assignment of values.

A condition is evaluated against the values of the rule's input variables and the slot bindings
found so far; it yields its *groundings*: the alternative ways it holds, each a set of slot
bindings (an empty list means it does not hold).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from kille.engine.domain import BasicCondition, ComplexCondition, Condition, Relation
from kille.engine.templates import template
from kille.engine.values import Value, as_number, format_value, parse_value, sort_key

Bindings = dict[str, Value]
Lookup = Callable[[str], Value]


def groundings(condition: Condition, lookup: Lookup, bindings: Bindings) -> list[Bindings]:
    """Every extension of ``bindings`` under which ``condition`` holds.

    Args:
        condition: The condition.
        lookup: The value of a state variable by name (None when it is not in the state); it
            raises :class:`KeyError` for a variable that is not in the state at all, which
            ``in`` conditions turn into an enumeration of their values.
        bindings: Slot bindings found so far.
    """
    if isinstance(condition, BasicCondition):
        return _basic(condition, lookup, bindings)
    if isinstance(condition, ComplexCondition):
        if condition.operator == "and":
            current = [bindings]
            for part in condition.conditions:
                current = [g for b in current for g in groundings(part, lookup, b)]
                if not current:
                    return []
            return current
        found: list[Bindings] = []
        for part in condition.conditions:
            for grounding in groundings(part, lookup, bindings):
                if grounding not in found:
                    found.append(grounding)
        return _most_specific(found)
    return [] if groundings(condition.condition, lookup, bindings) else [bindings]


def _most_specific(found: list[Bindings]) -> list[Bindings]:
    """Drop groundings that another grounding extends (``{}`` beside ``{X: a}``)."""
    return [
        g for g in found if not any(other is not g and g.items() < other.items() for other in found)
    ]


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
            bound = bindings[variable]
            actual = parse_value(bound) if isinstance(bound, str) else bound  # "[]": a set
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
    found = _relation(condition.relation, actual, expected_text)
    return [
        {**bindings, **extra} if extra else bindings for extra in found
    ]  # shared: never changed


def _readable(lookup: Lookup, variable: str) -> bool:
    try:
        lookup(variable)
    except KeyError:
        return False
    return True


def _enumerate(variable: str, values_text: str, bindings: Bindings) -> list[Bindings]:
    values = parse_value(values_text)
    if isinstance(values, tuple):  # a vector of numbers, in its order
        return [{**bindings, variable: value} for value in values]
    if not isinstance(values, frozenset):
        return []
    return [{**bindings, variable: value} for value in sorted(values, key=sort_key)]


def _relation(relation: Relation, actual: Value, expected_text: str) -> list[Mapping[str, Value]]:
    if relation is Relation.EQUAL:
        return _equal(actual, expected_text)
    if relation is Relation.UNEQUAL:
        return [] if _equal(actual, expected_text) else [{}]
    if relation is Relation.CONTAINS:
        return _contains(actual, expected_text)
    if relation is Relation.NOT_CONTAINS:
        return [] if _contains(actual, expected_text) else [{}]
    if relation is Relation.IN:
        return _in(actual, expected_text)
    if relation is Relation.NOT_IN:
        return [] if _in(actual, expected_text) else [{}]
    if relation is Relation.LENGTH:
        expected = as_number(expected_text)
        return [{}] if expected is not None and length(actual) == expected else []
    left, right = as_number(actual), as_number(expected_text)
    if left is None or right is None:
        return []
    holds = left > right if relation is Relation.GREATER else left < right
    return [{}] if holds else []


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


def _equal(actual: Value, expected_text: str) -> list[Mapping[str, Value]]:
    pattern = template(expected_text)
    if pattern.underspecified:  # None reads "None" to a pattern without slots (``*``)
        if actual is None and pattern.slots:
            return []
        match = pattern.match(format_value(actual))
        return [] if match is None else [dict(match)]
    return [{}] if values_equal(actual, parse_value(expected_text)) else []


def _contains(actual: Value, expected_text: str) -> list[Mapping[str, Value]]:
    pattern = template(expected_text)
    if isinstance(actual, frozenset | tuple):
        found: list[Mapping[str, Value]] = []
        items = actual if isinstance(actual, tuple) else sorted(actual, key=sort_key)
        for item in items:
            if pattern.underspecified:
                match = pattern.match(format_value(item))
                if match is not None and match not in found:
                    found.append(dict(match))
            elif values_equal(item, parse_value(expected_text)):
                return [{}]
        return found
    if actual is None:
        return []
    return [dict(match) for match in pattern.find(format_value(actual))]


def _in(actual: Value, expected_text: str) -> list[Mapping[str, Value]]:
    expected = parse_value(expected_text)
    if isinstance(expected, frozenset | tuple):
        return [{}] if any(values_equal(actual, item) for item in expected) else []
    if actual is None:
        return []
    return _contains(expected, format_value(actual))
