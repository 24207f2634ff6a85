"""Checks shared by the domain readers: every error names the file, line, column and rule.

Both readers (YAML in :mod:`kille.engine.readers.loader`, OpenDial XML in
:mod:`kille.engine.readers.opendial`) build the domain model element by element and call these
checks with the :class:`Where` of the element at hand, so a domain is either read whole or rejected
with one clear :class:`~kille.errors.DomainError`.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace

from kille.engine.distributions import Dirichlet
from kille.engine.domain import (
    SETTINGS_DEFAULTS,
    BasicEffect,
    Domain,
    EffectMode,
    Location,
    Outcome,
    Rule,
    VariableSpec,
)
from kille.engine.expressions import (
    Expression,
    Negation,
    Number,
    Parameter,
    evaluate,
    is_constant,
    parameter_references,
    parse_expression,
)
from kille.engine.settings import EngineSettings
from kille.engine.templates import template
from kille.engine.values import format_number
from kille.errors import DomainError, ExpressionError, TemplateError

PROBABILITY_TOLERANCE = 1e-6
"""How far above 1 the literal probabilities of a case or a table may sum (rounding)."""

_EFFECT_ORDER = {EffectMode.SET: 0, EffectMode.ADD: 1, EffectMode.DISCARD: 2, EffectMode.CLEAR: 3}


@dataclass(frozen=True)
class Where:
    """The place of an element being read: file, line, column and the enclosing rule."""

    path: str | None
    line: int | None = None
    column: int | None = None
    rule: str | None = None

    def error(self, message: str) -> DomainError:
        """A :class:`DomainError` at this place."""
        return DomainError(
            message, path=self.path, line=self.line, column=self.column, rule=self.rule
        )

    def location(self) -> Location:
        """The place as a domain :class:`Location`."""
        return Location(self.path, self.line, self.column)

    def in_rule(self, rule: str) -> Where:
        """The same place, inside ``rule``."""
        return replace(self, rule=rule)


def check_template(raw: str, where: Where, what: str) -> str:
    """``raw`` when it parses as a template.

    Raises:
        DomainError: naming ``what`` (``"condition value"``, ``"trigger"``...) and the error.
    """
    try:
        template(raw)
    except TemplateError as error:
        raise where.error(f"bad {what}: {error.message}") from None
    return raw


def read_weight(text: str, where: Where, what: str) -> tuple[Expression, str]:
    """The expression of a probability or utility and its text (numbers in canonical form).

    Raises:
        DomainError: when the expression cannot be parsed.
    """
    try:
        expression = parse_expression(text)
    except ExpressionError as error:
        raise where.error(f"bad {what} '{text}': {error.message}") from None
    if isinstance(expression, Negation) and isinstance(expression.operand, Number):
        expression = Number(-expression.operand.value)
    if isinstance(expression, Number):
        return expression, format_number(expression.value)
    return expression, text.strip()


def constant_value(expression: Expression) -> float | None:
    """The value of an expression that reads no parameter and no slot, else None."""
    if not is_constant(expression):
        return None
    try:
        return evaluate(expression, {})
    except ExpressionError:
        return None


def check_probabilities(probabilities: Iterable[float], where: Where, what: str) -> None:
    """Each literal probability lies in [0, 1] and together they sum to at most 1.

    Raises:
        DomainError: on a probability below 0, above 1, or a sum above 1.
    """
    total = 0.0
    for probability in probabilities:
        if probability < 0 or probability > 1 + PROBABILITY_TOLERANCE:
            shown = format_number(probability)
            raise where.error(f"probability {shown} of {what} is not in [0, 1]")
        total += probability
    if total > 1 + PROBABILITY_TOLERANCE:
        raise where.error(f"the probabilities of {what} sum to {total:g}, more than 1")


def check_outcome_probabilities(outcomes: Sequence[Outcome], where: Where) -> None:
    """The literal outcome probabilities of a case are valid (parameters are not checked here)."""
    literals = [constant_value(outcome.weight) for outcome in outcomes]
    check_probabilities((p for p in literals if p is not None), where, "this case's outcomes")


def canonical_effects(effects: Iterable[BasicEffect]) -> tuple[BasicEffect, ...]:
    """Effects in a canonical order: set, add, discard, clear, each by variable name.

    The effects of one outcome apply together, so their order carries no meaning; a canonical
    order makes domains read from different formats compare equal.
    """
    return tuple(sorted(effects, key=lambda e: (_EFFECT_ORDER[e.mode], e.variable)))


class IdAllocator:
    """Default ids (``rule1``, ``rule2``...) for unnamed elements of one file, never reusing an
    id given explicitly in that file."""

    def __init__(self, prefix: str, taken: Iterable[str]) -> None:
        self._prefix = prefix
        self._taken = set(taken)
        self._counter = 0

    def next(self) -> str:
        """The next free default id."""
        while True:
            self._counter += 1
            candidate = f"{self._prefix}{self._counter}"
            if candidate not in self._taken:
                self._taken.add(candidate)
                return candidate


def check_unique_rule_ids(rules: Sequence[Rule], model_id: str) -> None:
    """No two rules of a model share an id.

    Raises:
        DomainError: at the second rule with a repeated id.
    """
    seen: set[str] = set()
    for rule in rules:
        if rule.id in seen:
            where = _where_of(rule.location, rule.id)
            raise where.error(f"rule id '{rule.id}' is used twice in model '{model_id}'")
        seen.add(rule.id)


def coerce_setting(key: str, text: str, where: Where) -> object:
    """A setting's value in the type of its default (``horizon`` an int, ``discount`` a float).

    Settings kille does not know are kept as text.

    Raises:
        DomainError: when the value does not fit the setting.
    """
    default = SETTINGS_DEFAULTS.get(key)
    text = text.strip()
    if default is None:
        return text
    value = text if isinstance(default, str) else _setting_number(key, text, default, where)
    try:
        EngineSettings.from_mappings({key: value})
    except DomainError as error:
        raise where.error(error.message) from None
    return value


def _setting_number(key: str, text: str, default: object, where: Where) -> float:
    integer = isinstance(default, int)
    try:
        number = float(text)
        if integer and not number.is_integer():
            raise ValueError(text)
    except ValueError:
        kind = "an integer" if integer else "a number"
        raise where.error(f"setting '{key}' must be {kind}, not '{text}'") from None
    return int(number) if integer else number


def check_parameter_references(domain: Domain) -> None:
    """The vector components an outcome reads exist in the declared parameters.

    A name that is not declared is looked up in the state when the rule fires (as OpenDial does:
    its parameters may come from another file), and is an error only then.

    Raises:
        DomainError: at the case that reads a component a declared Dirichlet does not have.
    """
    declared = {spec.name: spec for spec in domain.parameters}
    for model in domain.models:
        for rule in model.rules:
            for case in rule.cases:
                where = _where_of(case.location, rule.id)
                for outcome in case.outcomes:
                    for parameter in parameter_references(outcome.weight):
                        _check_parameter(parameter, declared, where)


def _check_parameter(parameter: Parameter, declared: dict[str, VariableSpec], where: Where) -> None:
    spec = declared.get(parameter.name)
    if spec is None:
        return
    distribution = spec.distribution
    if parameter.index is not None and isinstance(distribution, Dirichlet):
        if parameter.index >= len(distribution.alphas):
            raise where.error(
                f"parameter '{parameter.name}' has {len(distribution.alphas)} components, "
                f"so index {parameter.index} does not exist"
            )


def _where_of(location: Location, rule: str | None) -> Where:
    return Where(location.path, location.line, location.column, rule)
