"""The dialogue system: the update loop over the information state, the planner, modules.

One update: while some variable is new, fire every model triggered by the new variables (each
rule reads the state as it was at the start of the round), combine the probability rules' effects
into new values of their output variables (weighed against predictions, pruned), keep the utility
rules for the planner, run the attached modules, and let the planner choose the actions.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Callable, Iterable, Mapping
from itertools import product
from typing import Protocol

import numpy as np

from kille.engine.conditions import length, values_equal
from kille.engine.domain import Domain, EffectMode, Model, Rule, RuleKind
from kille.engine.rules import CACHE_SIZE, AnchoredRule, Effects, GroundEffect, StateNames, anchor
from kille.engine.settings import EngineSettings
from kille.engine.state import Cluster, InformationState, Marginal, Row
from kille.engine.templates import template
from kille.engine.values import Value, format_value, parse_value, sort_key
from kille.errors import EngineError

ACTION_THRESHOLD = 0.001
"""The planner takes no action when the best expected utility is below this."""


class Module(Protocol):
    """Python code attached to a system, triggered by updated variables."""

    def start(self, system: DialogueSystem) -> None:
        """Called once when the system starts."""

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """Called after each round with the variables it updated; may call ``add_content``."""


class DialogueSystem:
    """An information-state dialogue system running a domain's probabilistic rules.

    Args:
        domain: The domain (see :func:`kille.engine.loader.load_domain`).
        planner: Whether the planner chooses actions after each round.
        settings: Settings overriding the domain's (see ``SETTINGS_DEFAULTS``).
        functions: Functions that effect values may call by name, e.g. ``add(1, {X})``.
    """

    def __init__(
        self,
        domain: Domain,
        planner: bool = True,
        settings: Mapping[str, object] | None = None,
        functions: Mapping[str, Callable[..., object]] | None = None,
    ) -> None:
        self.domain = domain
        self.settings = EngineSettings.from_mappings(domain.settings, settings)
        self.planner = planner
        self.functions: dict[str, Callable[..., object]] = dict(functions or {})
        self.modules: list[Module] = []
        self.state = InformationState(self.settings)
        self._utilities: dict[str, AnchoredRule] = {}
        self._actions: dict[str, dict[str, Value]] = {}
        self._new: dict[str, None] = {}
        self._depth = 0
        self._anchored: dict[tuple[int, str, frozenset[str]], list[AnchoredRule]] = {}
        self._distinct: dict[tuple[object, ...], AnchoredRule] = {}

    # ----------------------------------------------------------------- public API

    def start(self) -> None:
        """Reset the state to the domain's initial state and run the first update."""
        self.state = InformationState(self.settings)
        self._utilities, self._actions, self._new = {}, {}, {}
        for spec in self.domain.parameters:
            self.state.parameters.add(spec.name)
            self.state.set_distribution(spec.name, spec.distribution)
        for spec in self.domain.initial_state:
            self.state.set_distribution(spec.name, spec.distribution)
            self._tidy(spec.name)
            self._new[spec.name] = None
        for module in self.modules:
            module.start(self)
        self.update()

    def attach(self, module: Module) -> None:
        """Attach a module; it is triggered after every round from now on."""
        self.modules.append(module)

    def register_function(self, name: str, function: Callable[..., object]) -> None:
        """Make ``function`` callable from effect values as ``name(arguments)``."""
        self.functions[name] = function

    def add_content(self, variable: str, distribution: object) -> None:
        """New evidence: ``variable`` takes ``distribution`` (a value, or a mapping from values
        written as in domain files to probabilities; the remainder goes to None). Then update."""
        self._observe(variable, _table(distribution))
        self.update()

    def add_user_input(self, nbest: Mapping[str, float] | str) -> None:
        """An n-best list of user utterances, on the user variable (``u_u`` by default)."""
        self.add_content(self.settings.user, nbest)

    def clear_decisions(self) -> None:
        """Drop the pending action variables and utility rules."""
        self._utilities.clear()
        self._actions.clear()

    def query(self, variable: str) -> Marginal:
        """The distribution of ``variable``; a variable not in the state is None."""
        return self.state.query(variable)

    def variables(self) -> list[str]:
        """The variables of the state, sorted."""
        return self.state.variables()

    def pending_actions(self) -> dict[str, list[Value]]:
        """The action variables waiting for a decision, with their candidate values."""
        return {var: list(values.values()) for var, values in self._actions.items()}

    def utility(self, actions: Mapping[str, object]) -> float:
        """Expected utility of a joint assignment of the pending action variables (values written
        as in domain files; a pending action variable left out is None)."""
        assignment: dict[str, Value] = {var: None for var in self._actions}
        for var, value in actions.items():
            assignment[var] = parse_value(value)
        return self._expected_utility(assignment)

    def learn_from_decision(self, actions: Mapping[str, object], sharpness: float = 5.0) -> None:
        """Learn from a demonstrated decision (a tutor or wizard chose ``actions``).

        The parameters read by the pending utility rules get the posterior given that choice,
        under a softmax decision model of the given ``sharpness``; then the chosen actions enter
        the state as evidence, as if the planner had chosen them.
        """
        chosen: dict[str, Value] = {var: None for var in self._actions}
        chosen.update({var: parse_value(value) for var, value in actions.items()})
        names = sorted({p for rule in self._utilities.values() for p in rule.parameters})
        if names:
            options = self._joint_actions()
            samples = self.state.sample_parameters(names, self.settings.sample_count)
            likelihoods = []
            for sample in samples:
                utilities = np.asarray([self._expected_utility(a, sample) for a in options])
                picked = self._expected_utility(chosen, sample)
                top = max(float(utilities.max()), picked)
                normaliser = np.exp(sharpness * (utilities - top)).sum()
                likelihoods.append(float(np.exp(sharpness * (picked - top)) / normaliser))
            weights = np.asarray(likelihoods)
            if weights.sum() > 0:
                for name in names:
                    self.state.set_posterior(name, [d[name] for d in samples], weights)
        self.clear_decisions()
        for variable, value in chosen.items():
            if value is not None:
                self._observe(variable, {value: 1.0})
        self.update()

    # ----------------------------------------------------------------- the update loop

    def update(self) -> None:
        """Fire rules until no variable is new."""
        counts: Counter[str] = Counter()
        writers: dict[str, set[str]] = defaultdict(set)
        limit = self.settings.max_updates
        while self._new:
            updated = set(self._new)
            self._new = {}
            for variable in updated:
                counts[variable] += 1
                if counts[variable] > limit:
                    rules = ", ".join(sorted(writers[variable])) or "evidence"
                    raise EngineError(
                        f"variable '{variable}' was updated more than {limit} times in one "
                        f"update (a rule cycle?); rules involved: {rules}"
                    )
            self._round(updated, writers)
            if self.planner and self._actions and self._depth == 0:
                self._plan()  # before the modules: OpenDial's planner is its first module
            for module in self.modules:
                module.trigger(self, updated)

    def _round(self, updated: set[str], writers: dict[str, set[str]]) -> None:
        probability: list[tuple[AnchoredRule, tuple[str, ...]]] = []
        names = StateNames(self.state.variables())
        for model in self.domain.models:
            if not _triggered(model, updated):
                continue
            changed = False
            for rule in model.rules:
                for anchored in self._anchor(rule, model.id, names):
                    outputs = self._output_variables(anchored)
                    if outputs is None:
                        continue
                    changed = True
                    if rule.kind is RuleKind.PROBABILITY:
                        probability.append((anchored, outputs))
                        for variable in outputs:
                            writers[variable].add(anchored.name)
                    else:
                        self._add_utility_rule(anchored)
            if changed and model.blocking:
                break
        if probability:
            self._apply(probability)

    def _anchor(self, rule: Rule, model_id: str, names: StateNames) -> list[AnchoredRule]:
        """The rule anchored in a state with these variables, kept (with the anchored rules'
        caches of outputs) while the domain lives: rules are keyed by identity, not by value."""
        key = (id(rule), model_id, names.known)
        found = self._anchored.get(key)
        if found is None:
            if len(self._anchored) >= CACHE_SIZE:
                self._anchored.clear()
                self._distinct.clear()
            fresh = anchor(rule, model_id, names, self.state.parameters.__contains__)
            found = [self._distinct.setdefault(_identity(a), a) for a in fresh]
            self._anchored[key] = found
        return found

    def _supports(self, variables: Iterable[str]) -> list[tuple[Value, ...]]:
        return list(product(*(self.state.support(v) for v in variables)))

    def _output_variables(self, anchored: AnchoredRule) -> tuple[str, ...] | None:
        """The variables the rule may write, or None when it is not relevant in this state."""
        outputs: dict[str, None] = {}
        relevant = False
        for values in self._supports(anchored.inputs):
            result = anchored.output(values, self.state.parameter_value, self.functions)
            if result is None:
                continue
            for effects, _ in result:
                if effects:
                    relevant = True
                outputs.update(dict.fromkeys(e.variable for e in effects))
        return tuple(outputs) if relevant else None

    def _apply(self, rules: list[tuple[AnchoredRule, tuple[str, ...]]]) -> None:
        """Commit the new values of every output variable, one independent part at a time."""
        parts = [self._table(part) for part in self._independent_parts(rules)]
        for cluster, outputs, table in parts:
            self.state.commit(cluster, outputs, table)
        for _, outputs, _ in parts:
            self.state.observe_predictions(outputs, self.settings.none_prob)
            self._new.update(dict.fromkeys(outputs))
        self._tidy(*(v for _, outputs, _ in parts for v in outputs))

    def _tidy(self, *variables: str) -> None:
        done: set[int] = set()
        for variable in variables:
            cluster = self.state.cluster(variable)
            if cluster is not None and id(cluster) not in done:
                done.add(id(cluster))
                self.state.tidy(cluster, self.settings.prune_threshold)

    def _independent_parts(
        self, rules: list[tuple[AnchoredRule, tuple[str, ...]]]
    ) -> list[list[tuple[AnchoredRule, tuple[str, ...]]]]:
        """Rules connected through a shared cluster or variable must be combined in one table."""
        keys = [
            {self.state.key(v) for v in rule.inputs + rule.parameters + outputs}
            | {f"var:{v}" for v in outputs}
            for rule, outputs in rules
        ]
        return [[rules[i] for i in members] for members in connected(keys)]

    def _table(
        self, rules: list[tuple[AnchoredRule, tuple[str, ...]]]
    ) -> tuple[Cluster | None, tuple[str, ...], dict[Row, float]]:
        """The joint table of the rules' inputs and new output values: exact, or sampled when
        it would have more than ``max_table_size`` rows."""
        inputs = tuple(dict.fromkeys(v for rule, _ in rules for v in rule.inputs + rule.parameters))
        cluster = self.state.merge(inputs) if inputs else None
        columns = cluster.variables if cluster is not None else ()
        outputs = tuple(dict.fromkeys(v for _, outs in rules for v in outs))
        groups = _components(rules)
        rows = list(cluster.rows.items()) if cluster is not None else [((), 1.0)]
        order = [v for group in groups for v in dict.fromkeys(v for _, outs in group for v in outs)]
        positions = [order.index(v) for v in outputs]
        per_row = []
        size = 0
        for row, weight in rows:
            values = dict(zip(columns, row, strict=True))
            distributions = [self._group_output(group, values)[0] for group in groups]
            per_row.append((row, weight, distributions))
            size += int(np.prod([len(d) for d in distributions]))
        if size > self.settings.max_table_size:
            return cluster, outputs, self._sampled_table(per_row, positions)
        table: dict[Row, float] = {}
        for row, weight, distributions in per_row:
            joint: dict[tuple[Value, ...], float] = {(): 1.0}
            for distribution in distributions:
                joint = {
                    left + right: lp * rp
                    for left, lp in joint.items()
                    for right, rp in distribution.items()
                }
            for output_values, p in joint.items():
                key = row + tuple(output_values[i] for i in positions)
                table[key] = table.get(key, 0.0) + weight * p
        return cluster, outputs, table

    def _sampled_table(
        self,
        per_row: list[tuple[Row, float, list[dict[tuple[Value, ...], float]]]],
        positions: list[int],
    ) -> dict[Row, float]:
        """``sample_count`` draws of an input row and each group's output values."""
        count = self.settings.sample_count
        rng = self.state.rng
        weights = np.asarray([weight for _, weight, _ in per_row])
        picks = rng.choice(len(per_row), size=count, p=weights / weights.sum())
        table: dict[Row, float] = {}
        for index in picks:
            row, _, distributions = per_row[index]
            drawn: tuple[Value, ...] = ()
            for distribution in distributions:
                options = list(distribution)
                chances = np.asarray([distribution[o] for o in options])
                drawn += options[int(rng.choice(len(options), p=chances / chances.sum()))]
            key = row + tuple(drawn[i] for i in positions)
            table[key] = table.get(key, 0.0) + 1.0 / count
        return table

    def _group_output(
        self, group: list[tuple[AnchoredRule, tuple[str, ...]]], values: Mapping[str, Value]
    ) -> tuple[dict[tuple[Value, ...], float], list[str]]:
        variables = list(dict.fromkeys(v for _, outs in group for v in outs))
        combined: dict[Effects, float] = {(): 1.0}
        for rule, _ in group:
            key = tuple(values[v] for v in rule.inputs)

            def parameter(name: str, values: Mapping[str, Value] = values) -> Value:
                return values[name] if name in values else self.state.parameter_value(name)

            result = rule.output(key, parameter, self.functions) or [((), 1.0)]
            combined = {
                left + right: lp * rp for left, lp in combined.items() for right, rp in result
            }
        distribution: dict[tuple[Value, ...], float] = {}
        for effects, p in combined.items():
            partial: dict[tuple[Value, ...], float] = {(): p}
            for variable in variables:
                choices = output_values([e for e in effects if e.variable == variable])
                partial = {
                    left + (value,): lp * vp
                    for left, lp in partial.items()
                    for value, vp in choices
                }
            for key, q in partial.items():
                distribution[key] = distribution.get(key, 0.0) + q
        return distribution, variables

    def _observe(self, variable: str, table: dict[Value, float]) -> None:
        self.state.commit(None, (variable,), {(v,): p for v, p in table.items()})
        self.state.observe_predictions((variable,), self.settings.none_prob)
        self._tidy(variable)
        self._new[variable] = None

    # ----------------------------------------------------------------- utilities and planning

    def _add_utility_rule(self, anchored: AnchoredRule) -> None:
        self._utilities[anchored.name] = anchored
        for values in self._supports(anchored.inputs):
            result = anchored.output(values, self.state.parameter_value, self.functions) or []
            for effects, _ in result:
                for effect in effects:
                    candidates = self._actions.setdefault(effect.variable, {})
                    if effect.mode in (EffectMode.SET, EffectMode.ADD) and _concrete(effect.value):
                        candidates.setdefault(format_value(effect.value), effect.value)

    def _expected_utility(
        self, assignment: Mapping[str, Value], parameters: Mapping[str, Value] | None = None
    ) -> float:
        """Expected utility of joint actions; parameters at their expected value unless given."""
        fixed = parameters or {}

        def parameter(name: str) -> Value:
            return fixed[name] if name in fixed else self.state.parameter_value(name)

        total = 0.0
        for rule in self._utilities.values():
            names, table = self.state.joint(rule.inputs)
            for key, p in table.items():
                values = dict(zip(names, key, strict=True))
                inputs = tuple(values.get(v) for v in rule.inputs)
                for effects, utility in rule.output(inputs, parameter, self.functions) or []:
                    if all(_satisfied(effect, assignment) for effect in effects):
                        total += p * utility
        return total

    def _joint_actions(self) -> list[dict[str, Value]]:
        variables = sorted(self._actions)
        options = [[*sorted(self._actions[v].values(), key=sort_key), None] for v in variables]
        return [dict(zip(variables, combo, strict=True)) for combo in product(*options)]

    def _plan(self) -> None:
        horizon = self.settings.horizon
        best: dict[str, Value] | None = None
        best_value = float("-inf")
        for assignment in self._joint_actions():
            utility = self._q_value(assignment, horizon)
            if utility > best_value + 1e-12:
                best, best_value = assignment, utility
        variables = sorted(self._actions)
        self.clear_decisions()
        if best is None or best_value < ACTION_THRESHOLD:
            best = dict.fromkeys(variables)  # no action: each action variable becomes None
        for variable, action in best.items():
            self._observe(variable, {action: 1.0})

    def _q_value(self, assignment: Mapping[str, Value], horizon: int) -> float:
        value = self._expected_utility(assignment)
        if horizon <= 1:
            return value
        discount = self.settings.discount
        future = 0.0
        simulation = self._simulation()
        simulation.clear_decisions()
        for variable, action in assignment.items():
            if action is not None:
                simulation._observe(variable, {action: 1.0})
        simulation.update()
        for observation, p in simulation._predicted_observations():
            branch = simulation._simulation()
            branch.clear_decisions()
            for variable, observed in observation.items():
                branch._observe(variable, {observed: 1.0})
            branch.update()
            options = branch._joint_actions() or [{}]
            future += p * max(branch._q_value(a, horizon - 1) for a in options)
        return value + discount * future

    def _predicted_observations(self, count: int = 3) -> list[tuple[dict[str, Value], float]]:
        predictions = [v for v in self.state.variables() if v.endswith("^p")]
        if not predictions:
            return []
        names, table = self.state.joint(predictions)
        best = sorted(table.items(), key=lambda item: -item[1])[:count]
        return [
            ({name[:-2]: value for name, value in zip(names, row, strict=True)}, p)
            for row, p in best
        ]

    def _simulation(self) -> DialogueSystem:
        copy = DialogueSystem(self.domain, planner=False)
        copy.settings = self.settings
        copy.functions = self.functions
        copy.state = self.state.copy()
        copy._utilities = dict(self._utilities)
        copy._actions = {k: dict(v) for k, v in self._actions.items()}
        copy._depth = self._depth + 1
        return copy


def output_values(effects: list[GroundEffect]) -> list[tuple[Value, float]]:
    """The distribution of a variable given the effects on it drawn from the rules' outcomes,
    as OpenDial 1.4 combines them.

    Only the best (lowest) priority counts. None (a clear, an unfilled value) and discarded
    values are no values at all. Adds (with no plain set of a value beside them) build a set;
    otherwise each value gets a share in proportion to the effects that set it; no value is None.
    """
    if not effects:
        return [(None, 1.0)]
    best = min(e.priority for e in effects)
    removed = {"None"} | {format_value(e.value) for e in effects if e.mode is EffectMode.DISCARD}
    kept = [
        e
        for e in effects
        if e.priority == best
        and e.mode in (EffectMode.SET, EffectMode.ADD)
        and format_value(e.value) not in removed
    ]
    adding = any(e.mode is EffectMode.ADD for e in effects) and not any(
        e.mode is EffectMode.SET and e.value is not None and length(e.value) > 0 for e in effects
    )
    if adding:
        items: dict[str, Value] = {}
        for effect in kept:
            members = effect.value if isinstance(effect.value, frozenset) else [effect.value]
            for item in members:
                if item is not None and format_value(item) not in removed:
                    items.setdefault(format_value(item), item)
        return [(frozenset(items.values()), 1.0)]
    values: dict[str, Value] = {}
    counts: Counter[str] = Counter()
    for effect in kept:
        value = effect.value
        if isinstance(value, frozenset) and len(removed) > 1:
            value = frozenset(v for v in value if format_value(v) not in removed)
        values.setdefault(format_value(value), value)
        counts[format_value(value)] += 1
    if not values:
        return [(None, 1.0)]
    return [(value, counts[key] / len(kept)) for key, value in values.items()]


def _components(
    rules: list[tuple[AnchoredRule, tuple[str, ...]]],
) -> list[list[tuple[AnchoredRule, tuple[str, ...]]]]:
    """Group rules that write a common variable (their outcomes must be combined jointly)."""
    return [[rules[i] for i in members] for members in connected([set(o) for _, o in rules])]


def connected(keys: list[set[str]]) -> list[list[int]]:
    """Indices of items grouped by shared keys (union-find), groups and members in order."""
    parent = list(range(len(keys)))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    owner: dict[str, int] = {}
    for index, item_keys in enumerate(keys):
        for key in item_keys:
            if key in owner:
                a, b = root(owner[key]), root(index)
                if a != b:
                    parent[max(a, b)] = min(a, b)
            else:
                owner[key] = index
    groups: dict[int, list[int]] = {}
    for index in range(len(keys)):
        groups.setdefault(root(index), []).append(index)
    return list(groups.values())


def _identity(anchored: AnchoredRule) -> tuple[object, ...]:
    """What makes two anchored rules the same, with the rule by identity (cheap to hash)."""
    return (
        id(anchored.rule),
        anchored.model_id,
        anchored.bindings,
        anchored.inputs,
        anchored.parameters,
    )


def _triggered(model: Model, updated: set[str]) -> bool:
    return any(
        template(trigger).match(variable) is not None
        for trigger in model.triggers
        for variable in updated
    )


def _concrete(value: Value) -> bool:
    return not (isinstance(value, str) and template(value).underspecified)


def _satisfied(effect: GroundEffect, assignment: Mapping[str, Value]) -> bool:
    actual = assignment.get(effect.variable)
    if effect.mode is EffectMode.CLEAR:
        return actual is None
    expected = effect.value
    if isinstance(expected, str) and template(expected).underspecified:
        matched = actual is not None and template(expected).match(format_value(actual)) is not None
    elif effect.mode is EffectMode.ADD and isinstance(actual, frozenset):
        matched = any(values_equal(item, expected) for item in actual)
    else:
        matched = actual is not None and values_equal(actual, expected)
    return not matched if effect.mode is EffectMode.DISCARD else matched


def _table(distribution: object) -> dict[Value, float]:
    if isinstance(distribution, Mapping):
        table: dict[Value, float] = {}
        for text, p in distribution.items():
            value = parse_value(text)
            table[value] = table.get(value, 0.0) + float(p)
        total = sum(table.values())
        if total > 1.0 + 1e-6:
            raise EngineError(f"probabilities sum to {total:g}, more than 1")
        if total < 1.0 - 1e-9:
            table[None] = table.get(None, 0.0) + 1.0 - total
        return {v: p for v, p in table.items() if p > 0}
    return {parse_value(distribution): 1.0}
