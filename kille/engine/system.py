"""The dialogue system: the update loop over the information state, with its modules.

One update: while some variable is new, fire every model triggered by the new variables (each
rule reads the state as it was at the start of the round), combine the probability rules' effects
into new values of their output variables (:mod:`~kille.engine.inference`; weighed against
predictions, pruned), keep the utility rules as the pending decision (each on the values it read),
let the :class:`~kille.engine.planner.ForwardPlanner` choose the actions, and run the attached
modules. Demonstrated decisions teach utility parameters through the
:class:`~kille.engine.learning.WizardLearner`.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Iterable, Mapping
from itertools import product
from typing import Protocol

from kille.engine.domain import PROBABILITY, UTILITY, Domain, Model, Rule
from kille.engine.inference import Fired, independent_parts, joint_table
from kille.engine.learning import WizardLearner
from kille.engine.planner import Decisions, ForwardPlanner
from kille.engine.rules import (
    CACHE_SIZE,
    AnchoredRule,
    StateNames,
    anchor,
    anchoring_key,
    compile_rules,
    names_read,
)
from kille.engine.settings import EngineSettings
from kille.engine.state import InformationState, Marginal
from kille.engine.templates import template
from kille.engine.values import Value, format_value, parse_value
from kille.errors import EngineError

_MISSING = object()
TEMPORARY = ("^t", "^o")
"""Suffixes of the variables that live for one round."""


class Module(Protocol):
    """Python code attached to a system, triggered by updated variables."""

    def start(self, system: DialogueSystem) -> None:
        """Called once when the system starts."""

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """Called after each round with the variables it updated; may call ``add_content``."""


class DialogueSystem:
    """An information-state dialogue system running a domain's probabilistic rules.

    Args:
        domain: The domain (see :func:`kille.engine.readers.loader.load_domain`).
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
        compile_rules(rule for model in domain.models for rule in model.rules)
        self._model_reads = {id(model): names_read(model.rules) for model in domain.models}
        self.settings = EngineSettings.from_mappings(domain.settings, settings)
        self.planner = ForwardPlanner() if planner else None
        self.functions: dict[str, Callable[..., object]] = dict(functions or {})
        self.modules: list[Module] = []
        self.state = InformationState(self.settings)
        self.decisions = Decisions()
        self._new: dict[str, None] = {}
        self._incremental: set[str] = set()
        self._partial = False
        self._depth = 0
        self._anchored: dict[tuple[int, str, frozenset[str]], list[AnchoredRule]] = {}
        self._model_anchored: dict[tuple[int, frozenset[str]], tuple[Model, list[AnchoredRule]]]
        self._model_anchored = {}
        self._round_supports: dict[str, tuple[Value, ...]] = {}
        self._triggers: dict[tuple[int, frozenset[str]], tuple[Model, bool]] = {}
        self._outputs: dict[tuple[int, tuple[tuple[Value, ...], ...]], tuple[str, ...] | None] = {}
        self._distinct: dict[tuple[object, ...], AnchoredRule] = {}

    # ----------------------------------------------------------------- public API

    def start(self) -> None:
        """Reset the state to the domain's initial state and run the first update."""
        self.reset()
        self._new = {spec.name: None for spec in self.domain.initial_state}
        for module in self.modules:
            module.start(self)
        self.update()

    def reset(self) -> None:
        """Reset the state to the domain's initial state and parameters, without an update
        (nothing is new)."""
        self.state = InformationState(self.settings)
        self.decisions, self._new = Decisions(), {}
        self._incremental = set()
        self.reset_parameters()
        for spec in self.domain.initial_state:
            self.state.set_distribution(spec.name, spec.distribution)
            self._tidy(spec.name)

    def reset_parameters(self) -> None:
        """Give every parameter of the domain its prior distribution again."""
        for spec in self.domain.parameters:
            self.state.parameters.add(spec.name)
            self.state.set_distribution(spec.name, spec.distribution)

    def attach(self, module: Module) -> None:
        """Attach a module; it is triggered after every round from now on."""
        self.modules.append(module)

    def register_function(self, name: str, function: Callable[..., object]) -> None:
        """Make ``function`` callable from effect values as ``name(arguments)``."""
        self.functions[name] = function

    def add_content(self, variable: str, distribution: object) -> None:
        """New evidence: ``variable`` takes ``distribution`` (a value, or a mapping from values
        written as in domain files to probabilities; the remainder goes to None). Then update."""
        self.observe(variable, _table(distribution))
        self.update()

    def add_contents(self, contents: Mapping[str, object]) -> None:
        """New evidence on several variables at once (each as in :meth:`add_content`), then
        one update: rules triggered by any of them see all of them."""
        for variable, distribution in contents.items():
            self.observe(variable, _table(distribution))
        self.update()

    def add_user_input(self, nbest: Mapping[str, float] | str) -> None:
        """An n-best list of user utterances, on the user variable (``u_u`` by default)."""
        self.add_content(self.settings.user, nbest)

    def add_incremental_content(
        self, variable: str, distribution: object, follow_previous: bool
    ) -> None:
        """A unit of incremental content (as in :meth:`add_content`): with ``follow_previous``
        and ``variable`` not yet committed, each of its values is concatenated with each new
        one (``go`` then ``forward`` gives ``go forward``, probabilities multiplied); otherwise
        the content starts anew. The variable stays incremental until :meth:`commit`. As in
        OpenDial, the values derived from concatenated content do not meet the predictions made
        for them (those wait for content that starts anew)."""
        table = _table(distribution)
        follows = follow_previous and variable in self._incremental and self.state.has(variable)
        if follows:
            table = _concatenate(self.query(variable).items(), table)
        self._incremental.add(variable)
        self._partial = follows
        try:
            self.observe(variable, table)
            self.update()
        finally:
            self._partial = False

    def commit(self, variable: str) -> None:
        """End the incremental construction of ``variable``: new content starts a new value."""
        self._incremental.discard(variable)

    def is_incremental(self, variable: str) -> bool:
        """Whether ``variable`` is being built incrementally (not committed yet)."""
        return variable in self._incremental

    def clear_decisions(self) -> None:
        """Drop the pending action variables and utility rules."""
        self.decisions.clear()

    def query(self, variable: str) -> Marginal:
        """The distribution of ``variable``; a variable not in the state is None."""
        return self.state.query(variable)

    def variables(self) -> list[str]:
        """The variables of the state, sorted."""
        return self.state.variables()

    def pending_actions(self) -> dict[str, list[Value]]:
        """The action variables waiting for a decision, with their candidate values."""
        return {var: list(values.values()) for var, values in self.decisions.actions.items()}

    def utility(self, actions: Mapping[str, object]) -> float:
        """Expected utility of a joint assignment of the pending action variables (values written
        as in domain files; a pending action variable left out is None)."""
        assignment: dict[str, Value] = {var: None for var in self.decisions.actions}
        for var, value in actions.items():
            assignment[var] = parse_value(value)
        return self.decisions.expected_utility(self.state, self.functions, assignment)

    def learn_from_decision(self, actions: Mapping[str, object], sharpness: float = 5.0) -> None:
        """Learn from a demonstrated decision (a tutor or wizard chose ``actions``).

        The parameters read by the pending utility rules get the posterior given that choice,
        under a softmax decision model of the given ``sharpness``; then the chosen actions enter
        the state as evidence, as if the planner had chosen them.
        """
        chosen: dict[str, Value] = {var: None for var in self.decisions.actions}
        chosen.update({var: parse_value(value) for var, value in actions.items()})
        learner = WizardLearner(sharpness, self.settings.sample_count)
        learner.learn(self.state, self.decisions, self.functions, chosen)
        self.clear_decisions()
        for variable, value in chosen.items():
            if value is not None:
                self.observe(variable, {value: 1.0})
        self.update()

    def observe(self, variable: str, table: dict[Value, float]) -> None:
        """Evidence without an update: ``variable`` takes the distribution ``table``."""
        self.state.commit(None, (variable,), {(v,): p for v, p in table.items()})
        if not self._partial:
            self.state.observe_predictions((variable,), self.settings.none_prob)
        self._tidy(variable)
        self._new[variable] = None

    def simulation(self) -> DialogueSystem:
        """A copy without planner to try actions on (the planner's look-ahead)."""
        copy = DialogueSystem(self.domain, planner=False)
        copy.settings = self.settings
        copy.functions = self.functions
        copy.state = self.state.copy()
        copy.decisions = self.decisions.copy()
        copy._depth = self._depth + 1
        return copy

    # ----------------------------------------------------------------- the update loop

    def update(self) -> None:
        """Fire rules until no variable is new."""
        counts: dict[str, int] = {}
        writers: dict[str, set[str]] = defaultdict(set)
        limit = self.settings.max_updates
        while self._new:
            updated = set(self._new)
            self._new = {}
            for variable in updated:
                counts[variable] = counts.get(variable, 0) + 1
                if counts[variable] > limit:
                    rules = ", ".join(sorted(writers[variable])) or "evidence"
                    raise EngineError(
                        f"variable '{variable}' was updated more than {limit} times in one "
                        f"update (a rule cycle?); rules involved: {rules}"
                    )
            self._drop_temporary(updated)
            self._round(updated, writers)
            if self.planner is not None and self.decisions.actions and self._depth == 0:
                self._plan(self.planner)  # before the modules: OpenDial's planner is its first
            for module in self.modules:
                module.trigger(self, updated)

    def _drop_temporary(self, updated: set[str]) -> None:
        """Sum out the temporary variables (``X^t``, ``X^o``) of earlier rounds: as in OpenDial,
        they live for the round after the one that wrote them."""
        old = sorted(v for v in self.state.names() if v.endswith(TEMPORARY) and v not in updated)
        if old:
            self.state.remove_many(old)

    def _round(self, updated: set[str], writers: dict[str, set[str]]) -> None:
        probability: Fired = []
        utilities: list[str] = []
        self._round_supports = {}  # the state does not change until the round's rules are in
        names = StateNames(self.state.names())
        fired = frozenset(updated)
        for model in self.domain.models:
            if not self._triggered(model, fired):
                continue
            changed = False
            for anchored in self._anchor_model(model, names):
                outputs = self._output_variables(anchored)
                if outputs is None:
                    continue
                changed = True
                if anchored.rule.kind is PROBABILITY:
                    probability.append((anchored, outputs))
                    for variable in outputs:
                        writers[variable].add(anchored.name)
                else:
                    self.decisions.add(anchored, self.state, self.functions)
                    utilities.append(anchored.name)
            if changed and model.blocking:
                break
        if probability:
            written = {v for _, outputs in probability for v in outputs}
            self.decisions.keep_inputs(utilities, self.state, written)
            self._apply(probability)

    def _triggered(self, model: Model, updated: frozenset[str]) -> bool:
        key = (id(model), updated)  # the model is kept with its answer: its id stays its own
        found = self._triggers.get(key)
        if found is None:
            if len(self._triggers) >= CACHE_SIZE:
                self._triggers.clear()
            found = self._triggers[key] = (model, _triggered(model, updated))
        return found[1]

    def _anchor_model(self, model: Model, names: StateNames) -> list[AnchoredRule]:
        """Every rule of the model anchored in a state with these variables, in order (kept
        per set of the variables its rules may read: mostly the same from round to round)."""
        exact = (id(model), names.known)  # the domain keeps its models: ids stay theirs
        found = self._model_anchored.get(exact)
        if found is not None:
            return found[1]
        reads = self._model_reads[id(model)]
        key = exact if reads is None else (id(model), names.known & reads)
        found = self._model_anchored.get(key)
        if found is None:
            if len(self._model_anchored) >= CACHE_SIZE:
                self._model_anchored.clear()
            rules = [a for rule in model.rules for a in self._anchor(rule, model.id, names)]
            found = self._model_anchored[key] = (model, rules)
        self._model_anchored[exact] = found  # the readable names alone decide: either key
        return found[1]

    def _anchor(self, rule: Rule, model_id: str, names: StateNames) -> list[AnchoredRule]:
        """The rule anchored in a state with these variables, kept (with the anchored rules'
        caches of outputs) while the domain lives: rules are keyed by identity, not by value."""
        key = (id(rule), model_id, anchoring_key(rule, names))
        found = self._anchored.get(key)
        if found is None:
            if len(self._anchored) >= CACHE_SIZE:
                self._anchored.clear()
                self._model_anchored.clear()
                self._distinct.clear()
                self._outputs.clear()  # keyed by the identity of anchored rules just dropped
            every_case = self.settings.grounding_cases == "all"
            fresh = anchor(rule, model_id, names, self.state.parameters.__contains__, every_case)
            found = [self._distinct.setdefault(_identity(a), a) for a in fresh]
            self._anchored[key] = found
        return found

    def _support(self, variable: str) -> tuple[Value, ...]:
        found = self._round_supports.get(variable)
        if found is None:
            found = self._round_supports[variable] = tuple(self.state.support(variable))
        return found

    def _output_variables(self, anchored: AnchoredRule) -> tuple[str, ...] | None:
        """The variables the rule may write, or None when it is not relevant in this state
        (the same as last time when the values its inputs may take are; parameters aside)."""
        supports = tuple(map(self._support, anchored.inputs))
        if anchored.parameters:
            return self._find_outputs(anchored, supports)
        key = (id(anchored), supports)
        found = self._outputs.get(key, _MISSING)
        if found is _MISSING:
            if len(self._outputs) >= CACHE_SIZE:
                self._outputs.clear()
            found = self._outputs[key] = self._find_outputs(anchored, supports)
        return found  # type: ignore[return-value]

    def _find_outputs(
        self, anchored: AnchoredRule, supports: tuple[tuple[Value, ...], ...]
    ) -> tuple[str, ...] | None:
        outputs: dict[str, None] = {}
        relevant = False
        utility = anchored.rule.kind is UTILITY
        for values in product(*supports):
            result = anchored.output(values, self.state.parameter_value, self.functions)
            if result is None:
                continue
            for effects, _ in result:
                if effects:
                    relevant = True
                    outputs.update(dict.fromkeys(e.variable for e in effects))
                elif utility:
                    relevant = True  # as in OpenDial, a utility without effects counts too
        return tuple(outputs) if relevant else None

    def _apply(self, rules: Fired) -> None:
        """Commit the new values of every output variable, one independent part at a time."""
        parts = [
            joint_table(self.state, self.settings, self.functions, part)
            for part in independent_parts(self.state, rules)
        ]
        for cluster, outputs, table in parts:
            self.state.commit(cluster, outputs, table)
        for _, outputs, _ in parts:
            if not self._partial:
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

    def _plan(self, planner: ForwardPlanner) -> None:
        best = planner.choose(self)
        variables = sorted(self.decisions.actions)
        self.clear_decisions()
        if best is None:
            best = dict.fromkeys(variables)  # no action: each action variable becomes None
        for variable, action in best.items():
            self.observe(variable, {action: 1.0})


def _identity(anchored: AnchoredRule) -> tuple[object, ...]:
    """What makes two anchored rules the same, with the rule by identity (cheap to hash)."""
    return (
        id(anchored.rule),
        anchored.model_id,
        anchored.bindings,
        anchored.inputs,
        anchored.parameters,
    )


def _triggered(model: Model, updated: Iterable[str]) -> bool:
    return any(
        template(trigger).match(variable) is not None
        for trigger in model.triggers
        for variable in updated
    )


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


def _concatenate(old: list[tuple[Value, float]], new: dict[Value, float]) -> dict[Value, float]:
    """Every old value followed by every new one, as OpenDial concatenates values: texts joined
    by a space, None leaving the other value as it is."""
    table: dict[Value, float] = {}
    for first, p in old:
        for second, q in new.items():
            if first is None or second is None:
                joined = second if first is None else first
            else:
                joined = parse_value(f"{format_value(first)} {format_value(second)}")
            table[joined] = table.get(joined, 0.0) + p * q
    return table
