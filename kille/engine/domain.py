"""The domain model: what a dialogue domain declares, independent of the file format.

Readers (``loader`` for YAML, ``opendial`` for OpenDial XML) build these objects; writers turn them
back into text. Every element keeps the :class:`Location` it was read from, so errors found later
still name the file, line and rule.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import Enum
from types import MappingProxyType
from typing import Literal

from kille.engine.distributions import Distribution
from kille.engine.expressions import Expression


@dataclass(frozen=True)
class Location:
    """Where an element was declared."""

    path: str | None = None
    line: int | None = None
    column: int | None = None


NOWHERE = Location()


class Relation(Enum):
    """How a condition compares a variable's value with the expected one."""

    EQUAL = "="
    UNEQUAL = "!="
    CONTAINS = "contains"
    NOT_CONTAINS = "!contains"
    IN = "in"
    NOT_IN = "!in"
    LENGTH = "length"
    GREATER = ">"
    LOWER = "<"

    __hash__ = object.__hash__  # members are singletons; Enum's hash is Python code, and slow


@dataclass(frozen=True)
class BasicCondition:
    """``variable relation value``; with ``other_variable``, compares with that variable's value.

    ``variable`` and ``value`` are template texts: they may hold slots such as ``{X}``.
    """

    variable: str
    relation: Relation
    value: str | None = None
    other_variable: str | None = None
    location: Location = NOWHERE


@dataclass(frozen=True)
class ComplexCondition:
    """A conjunction or disjunction; ``and`` over nothing is always true."""

    operator: Literal["and", "or"]
    conditions: tuple[Condition, ...] = ()


@dataclass(frozen=True)
class NegatedCondition:
    """The negation of a condition."""

    condition: Condition


Condition = BasicCondition | ComplexCondition | NegatedCondition
TRUE = ComplexCondition("and", ())


class EffectMode(Enum):
    """What an effect does to its variable."""

    SET = "set"  # the variable takes the value
    ADD = "add"  # the value is added to the variable's set
    DISCARD = "discard"  # the variable must not take the value (negated effect)
    CLEAR = "clear"  # the variable becomes None

    __hash__ = object.__hash__  # members are singletons; Enum's hash is Python code, and slow


@dataclass(frozen=True)
class BasicEffect:
    """One assignment of an outcome; ``variable`` and ``value`` are template texts."""

    variable: str
    mode: EffectMode
    value: str | None = None


@dataclass(frozen=True)
class Outcome:
    """One possible outcome of a case: its effects, weighted by a probability or a utility.

    ``weight_text`` keeps the expression as written (``0.7``, ``theta[1]``) for writers.
    """

    effects: tuple[BasicEffect, ...]
    weight: Expression
    weight_text: str


class RuleKind(Enum):
    """Probability rules update the state; utility rules value the actions."""

    PROBABILITY = "probability"
    UTILITY = "utility"


SET, ADD, DISCARD, CLEAR = EffectMode.SET, EffectMode.ADD, EffectMode.DISCARD, EffectMode.CLEAR
PROBABILITY, UTILITY = RuleKind.PROBABILITY, RuleKind.UTILITY
"""The members as module constants, for the engine's inner loops: reading an attribute of an
Enum class costs about 80 ns on Python 3.11, a module constant about 9."""


@dataclass(frozen=True)
class Case:
    """``if condition then outcomes``; a rule's cases form an if / else-if chain."""

    condition: Condition
    outcomes: tuple[Outcome, ...]
    location: Location = NOWHERE


@dataclass(frozen=True)
class Rule:
    """A probabilistic rule. A lower ``priority`` number wins over a higher one."""

    id: str
    kind: RuleKind
    cases: tuple[Case, ...]
    priority: int = 1
    location: Location = NOWHERE


@dataclass(frozen=True)
class Model:
    """Rules fired together when one of the trigger variables (templates allowed) is updated.

    A ``blocking`` model that changes the state stops the models after it in that round.
    """

    id: str
    triggers: tuple[str, ...]
    rules: tuple[Rule, ...]
    blocking: bool = False
    location: Location = NOWHERE


@dataclass(frozen=True)
class VariableSpec:
    """A variable of the initial state, or a parameter, with its distribution."""

    name: str
    distribution: Distribution
    location: Location = NOWHERE


@dataclass(frozen=True)
class Domain:
    """A whole dialogue domain, imports merged in."""

    name: str = "domain"
    path: str | None = None
    settings: Mapping[str, object] = field(default_factory=lambda: MappingProxyType({}))
    initial_state: tuple[VariableSpec, ...] = ()
    parameters: tuple[VariableSpec, ...] = ()
    models: tuple[Model, ...] = ()
    imports: tuple[str, ...] = ()


SETTINGS_DEFAULTS: Mapping[str, object] = MappingProxyType(
    {
        "user": "u_u",
        "system": "u_m",
        "none_prob": 0.02,
        "prune_threshold": 0.01,
        "horizon": 1,
        "discount": 0.8,
        "sample_count": 1000,
        "max_table_size": 20000,
        "seed": 0,
        "max_updates": 10,
        "grounding_cases": "first",
    }
)
"""Engine settings a domain (or the caller) may change, with their defaults."""
