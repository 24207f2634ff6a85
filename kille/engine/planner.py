"""Decisions and the forward planner, as OpenDial's ``ForwardPlanner`` module of the system.

The utility rules fired in an update leave a pending decision: candidate values of action
variables and the rules that give joint assignments of them an expected utility. The planner picks
the assignment of highest expected utility, looking ``horizon`` steps ahead over the predicted
observations (``var^p``) with a ``discount``; below :data:`ACTION_THRESHOLD` it takes no action.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from itertools import product
from typing import TYPE_CHECKING

from kille.engine.conditions import values_equal
from kille.engine.domain import ADD, CLEAR, DISCARD, SET
from kille.engine.rules import AnchoredRule, GroundEffect
from kille.engine.state import InformationState
from kille.engine.templates import template
from kille.engine.values import Value, format_value, sort_key

if TYPE_CHECKING:
    from kille.engine.system import DialogueSystem

Joint = tuple[tuple[str, ...], dict[tuple[Value, ...], float]]
"""Variables and the joint table of their values."""

ACTION_THRESHOLD = 0.001
"""The planner takes no action when the best expected utility is below this."""


class Decisions:
    """The pending decision: the fired utility rules and the candidate values of their actions."""

    def __init__(self) -> None:
        self.utilities: dict[str, AnchoredRule] = {}
        self.actions: dict[str, dict[str, Value]] = {}
        self.inputs: dict[str, Joint] = {}
        """The input table a utility rule keeps from the state it fired in (see
        :meth:`keep_inputs`); the others read the current state."""

    def clear(self) -> None:
        """Drop the pending action variables and utility rules."""
        self.utilities.clear()
        self.actions.clear()
        self.inputs.clear()

    def copy(self) -> Decisions:
        """An independent copy (for simulations)."""
        copy = Decisions()
        copy.utilities = dict(self.utilities)
        copy.actions = {k: dict(v) for k, v in self.actions.items()}
        copy.inputs = dict(self.inputs)
        return copy

    def keep_inputs(self, names: Iterable[str], state: InformationState, written: set[str]) -> None:
        """Before the round's new values are committed: the named utility rules that read a
        variable about to be ``written`` keep their input table as it is. As in OpenDial, whose
        utility nodes hang on the values the round began with, the planner then values the
        actions on those."""
        for name in names:
            rule = self.utilities[name]
            if not written.isdisjoint(rule.inputs):
                self.inputs[name] = state.joint_apart(rule.inputs)

    def add(
        self,
        anchored: AnchoredRule,
        state: InformationState,
        functions: Mapping[str, Callable[..., object]],
    ) -> None:
        """Add a fired utility rule and the concrete action values it may set."""
        self.utilities[anchored.name] = anchored
        self.inputs.pop(anchored.name, None)
        for values in product(*(state.support(v) for v in anchored.inputs)):
            result = anchored.output(values, state.parameter_value, functions) or []
            for effects, _ in result:
                for effect in effects:
                    candidates = self.actions.setdefault(effect.variable, {})
                    if effect.mode in (SET, ADD) and _concrete(effect.value):
                        candidates.setdefault(format_value(effect.value), effect.value)

    def expected_utility(
        self,
        state: InformationState,
        functions: Mapping[str, Callable[..., object]],
        assignment: Mapping[str, Value],
        parameters: Mapping[str, Value] | None = None,
        tables: dict[str, tuple[tuple[str, ...], dict[tuple[Value, ...], float]]] | None = None,
    ) -> float:
        """Expected utility of joint actions; parameters at their expected value unless given.
        ``tables`` keeps the rules' input tables between calls on the same state."""
        fixed = parameters or {}
        tables = {} if tables is None else tables

        def parameter(name: str) -> Value:
            return fixed[name] if name in fixed else state.parameter_value(name)

        total = 0.0
        met = _Met(assignment).check
        for rule_name, rule in self.utilities.items():
            if rule_name not in tables:
                kept = self.inputs.get(rule_name)
                tables[rule_name] = kept if kept is not None else state.joint(rule.inputs)
            names, table = tables[rule_name]
            same = names == rule.inputs
            for key, p in table.items():
                inputs = key if same else _inputs(rule, dict(zip(names, key, strict=True)))
                total += p * _rule_utility(rule, inputs, parameter, functions, met)
        return total

    def utility_of(
        self,
        values: Mapping[str, Value],
        parameters: Callable[[str], Value],
        functions: Mapping[str, Callable[..., object]],
        assignment: Mapping[str, Value],
    ) -> float:
        """Utility of joint actions given values of the state variables the rules read (one
        sample of the state, say) and the parameters' values."""
        met = _Met(assignment).check
        return sum(
            _rule_utility(rule, _inputs(rule, values), parameters, functions, met)
            for rule in self.utilities.values()
        )

    def joint_actions(self) -> list[dict[str, Value]]:
        """Every joint assignment of the pending action variables (None included)."""
        variables = sorted(self.actions)
        options = [[*sorted(self.actions[v].values(), key=sort_key), None] for v in variables]
        return [dict(zip(variables, combo, strict=True)) for combo in product(*options)]


class ForwardPlanner:
    """Chooses the joint action of highest expected utility over the system's horizon."""

    def choose(self, system: DialogueSystem) -> dict[str, Value] | None:
        """The best joint assignment, or None when none reaches :data:`ACTION_THRESHOLD`."""
        horizon = system.settings.horizon
        best: dict[str, Value] | None = None
        best_value = float("-inf")
        tables: dict[str, tuple[tuple[str, ...], dict[tuple[Value, ...], float]]] = {}
        for assignment in system.decisions.joint_actions():
            utility = self.q_value(system, assignment, horizon, tables)
            if utility > best_value + 1e-12:
                best, best_value = assignment, utility
        if best is None or best_value < ACTION_THRESHOLD:
            return None
        return best

    def q_value(
        self,
        system: DialogueSystem,
        assignment: Mapping[str, Value],
        horizon: int,
        tables: dict[str, tuple[tuple[str, ...], dict[tuple[Value, ...], float]]] | None = None,
    ) -> float:
        """Expected utility of ``assignment`` now plus the discounted best value afterwards
        (``tables``: the utility rules' input tables in this state, kept between calls)."""
        value = system.decisions.expected_utility(
            system.state, system.functions, assignment, tables=tables
        )
        if horizon <= 1:
            return value
        future = 0.0
        simulation = system.simulation()
        simulation.decisions.clear()
        for variable, action in assignment.items():
            if action is not None:
                simulation.observe(variable, {action: 1.0})
        simulation.update()
        for observation, p in _predicted_observations(simulation.state):
            branch = simulation.simulation()
            branch.decisions.clear()
            for variable, observed in observation.items():
                branch.observe(variable, {observed: 1.0})
            branch.update()
            options = branch.decisions.joint_actions() or [{}]
            kept: dict[str, tuple[tuple[str, ...], dict[tuple[Value, ...], float]]] = {}
            future += p * max(self.q_value(branch, a, horizon - 1, kept) for a in options)
        return value + system.settings.discount * future


def _inputs(rule: AnchoredRule, values: Mapping[str, Value]) -> tuple[Value, ...]:
    return tuple(values.get(v) for v in rule.inputs)


class _Met:
    """Whether effects are met by one joint assignment of the actions (each effect checked
    once; the effect is kept with its answer, so its id stays its own)."""

    def __init__(self, assignment: Mapping[str, Value]) -> None:
        self.assignment = assignment
        self._known: dict[int, tuple[GroundEffect, bool]] = {}

    def check(self, effect: GroundEffect) -> bool:
        """Whether the assignment meets the effect."""
        found = self._known.get(id(effect))
        if found is None:
            found = self._known[id(effect)] = (effect, _satisfied(effect, self.assignment))
        return found[1]


def _rule_utility(
    rule: AnchoredRule,
    inputs: tuple[Value, ...],
    parameters: Callable[[str], Value],
    functions: Mapping[str, Callable[..., object]],
    met: Callable[[GroundEffect], bool],
) -> float:
    total = 0.0
    for effects, utility in rule.output(inputs, parameters, functions) or ():
        for effect in effects:
            if not met(effect):
                break
        else:
            total += utility
    return total


def _predicted_observations(
    state: InformationState, count: int = 3
) -> list[tuple[dict[str, Value], float]]:
    predictions = [v for v in state.variables() if v.endswith("^p")]
    if not predictions:
        return []
    names, table = state.joint(predictions)
    best = sorted(table.items(), key=lambda item: -item[1])[:count]
    return [
        ({name[:-2]: value for name, value in zip(names, row, strict=True)}, p) for row, p in best
    ]


def _concrete(value: Value) -> bool:
    return not (isinstance(value, str) and template(value).underspecified)


def _satisfied(effect: GroundEffect, assignment: Mapping[str, Value]) -> bool:
    actual = assignment.get(effect.variable)
    if effect.mode is CLEAR:
        return actual is None
    expected = effect.value
    pattern = template(expected) if isinstance(expected, str) else None
    if pattern is not None and pattern.underspecified:
        matched = actual is not None and pattern.match(format_value(actual)) is not None
    elif effect.mode is ADD and isinstance(actual, frozenset):
        matched = any(values_equal(item, expected) for item in actual)
    else:
        matched = actual is not None and values_equal(actual, expected)
    return not matched if effect.mode is DISCARD else matched
