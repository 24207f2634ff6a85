"""Warnings ``kille domain check`` gives about a domain that loads: a variable a rule reads that
nothing in the domain writes, when a written variable has a name close to it (a typo, as
``search_referent`` for ``search_referents``). Variables only a module writes (the agent's facts)
have no near written name and so draw no warning."""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterator
from dataclasses import dataclass

from kille.engine.domain import (
    SETTINGS_DEFAULTS,
    BasicCondition,
    ComplexCondition,
    Condition,
    Domain,
    Location,
)


@dataclass(frozen=True)
class LintWarning:
    """One warning: the message, where it points, the rule."""

    message: str
    location: Location
    rule: str

    def __str__(self) -> str:
        place = (self.location.path, self.location.line, self.location.column)
        where = ":".join(str(part) for part in place if part is not None)
        return f"{where + ': ' if where else ''}warning: rule '{self.rule}': {self.message}"


def unwritten_reads(domain: Domain) -> list[LintWarning]:
    """Reads of variables nothing writes that are a near miss of one that is written."""
    written = _written(domain)
    patterns = [_pattern(name) for name in written if "{" in name]
    warnings = []
    for rule, condition in _conditions(domain):
        for variable in (condition.variable, condition.other_variable):
            name = _base(variable) if variable else None
            if not name or "{" in name or name in written:
                continue
            if any(p.fullmatch(name) for p in patterns):
                continue
            near = difflib.get_close_matches(name, sorted(written), n=1, cutoff=0.8)
            if near:
                warnings.append(
                    LintWarning(
                        f"reads '{name}', which nothing writes; did you mean '{near[0]}'?",
                        condition.location,
                        rule,
                    )
                )
    return warnings


def _written(domain: Domain) -> set[str]:
    names = {spec.name for spec in (*domain.initial_state, *domain.parameters)}
    for key in ("user", "system"):
        names.add(str(domain.settings.get(key, SETTINGS_DEFAULTS[key])))
    for model in domain.models:
        for rule in model.rules:
            for case in rule.cases:
                for outcome in case.outcomes:
                    names.update(_base(effect.variable) for effect in outcome.effects)
    return names


def _conditions(domain: Domain) -> Iterator[tuple[str, BasicCondition]]:
    for model in domain.models:
        for rule in model.rules:
            for case in rule.cases:
                for condition in _basic(case.condition):
                    yield rule.id, condition


def _basic(condition: Condition) -> Iterator[BasicCondition]:
    stack = [condition]
    while stack:
        current = stack.pop()
        if isinstance(current, BasicCondition):
            yield current
        elif isinstance(current, ComplexCondition):
            stack.extend(reversed(current.conditions))
        else:
            stack.append(current.condition)


def _base(name: str) -> str:
    """The variable a name refers to (a primed ``a_u'`` is ``a_u``)."""
    return name.strip().rstrip("'")


def _pattern(template: str) -> re.Pattern[str]:
    parts = re.split(r"\{[^{}]*\}", template)
    return re.compile(".+".join(re.escape(part) for part in parts))
