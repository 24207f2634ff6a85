"""Rules anchored in a dialogue state: which variables they read, and what they output.

An :class:`AnchoredRule` is a rule together with the bindings of its variable-name slots (one
anchored rule per match of a template such as ``pred({Y})``) and the state variables it reads.
Given values for those variables it returns the rule's output: the first case whose condition
holds, its outcomes filled with the slot bindings.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from itertools import product
from typing import NamedTuple

from kille.engine.conditions import Bindings, Matcher, compile_condition
from kille.engine.domain import (
    CLEAR,
    PROBABILITY,
    UTILITY,
    BasicCondition,
    BasicEffect,
    Case,
    ComplexCondition,
    Condition,
    EffectMode,
    NegatedCondition,
    Relation,
    Rule,
)
from kille.engine.expressions import evaluate, evaluate_filled, parameters_of
from kille.engine.templates import Template, template
from kille.engine.values import Value, split_top_level
from kille.errors import EngineError, KilleError, TemplateError

Functions = Mapping[str, Callable[..., object]]
CACHE_SIZE = 4096
"""Outputs kept per anchored rule (one per distinct input assignment) before the cache restarts."""
_CALL = re.compile(r"^\s*([A-Za-z_][\w.]*)\((.*)\)\s*$", re.DOTALL)
_MISSING = object()


class GroundEffect(NamedTuple):
    """One filled effect: ``variable`` gets (``SET``), gains (``ADD``), must not get (``DISCARD``)
    ``value``, or becomes None (``CLEAR``); ``priority`` is the rule's. (A named tuple: built and
    hashed in the inner loops of inference.)"""

    variable: str
    mode: EffectMode
    value: Value
    priority: int


Effects = tuple[GroundEffect, ...]


@dataclass(frozen=True)
class AnchoredRule:
    """A rule anchored in the state."""

    rule: Rule
    model_id: str
    bindings: tuple[tuple[str, str], ...]
    inputs: tuple[str, ...]
    parameters: tuple[str, ...]
    every_case: bool = False
    _cache: dict[tuple[Value, ...], list[tuple[Effects, float]] | None] = field(
        default_factory=dict, compare=False, repr=False
    )

    @property
    def name(self) -> str:
        """The rule id, with its anchoring when it has one."""
        if not self.bindings:
            return self.rule.id
        return self.rule.id + "[" + ",".join(f"{k}={v}" for k, v in self.bindings) + "]"

    @property
    def weight_names(self) -> frozenset[str]:
        """The names the weights of the rule's outcomes read (parameters, mostly)."""
        return _reads(self.rule).parameters

    def output(
        self, values: tuple[Value, ...], parameters: Callable[[str], Value], functions: Functions
    ) -> list[tuple[Effects, float]] | None:
        """The rule's outcomes for the input ``values`` (in the order of :attr:`inputs`).

        For a probability rule the weights are probabilities summing to 1, the empty outcome
        included; for a utility rule they are utilities. None when no case holds.
        """
        cacheable = not self.parameters
        if cacheable:
            found = self._cache.get(values, _MISSING)
            if found is not _MISSING:
                return found  # type: ignore[return-value]
        assignment: Bindings = dict(zip(self.inputs, values, strict=True))
        start = {**assignment, **self._slots} if self.bindings else assignment
        try:
            result = self._per_grounding(start, assignment.__getitem__, parameters, functions)
        except KilleError as error:
            raise EngineError(
                error.message,
                path=self.rule.location.path,
                line=self.rule.location.line,
                rule=self.rule.id,
            ) from None
        if cacheable:
            if len(self._cache) >= CACHE_SIZE:
                self._cache.clear()
            self._cache[values] = result
        return result

    @cached_property
    def _slots(self) -> dict[str, str]:
        """The bindings as a mapping (never changed)."""
        return dict(self.bindings)

    @cached_property
    def _reads(self) -> _Reads:
        """What the rule reads (worked out when the domain's rules were compiled)."""
        return _reads(self.rule)

    def _per_grounding(
        self,
        start: Bindings,
        lookup: Callable[[str], Value],
        parameters: Callable[[str], Value],
        functions: Functions,
    ) -> list[tuple[Effects, float]] | None:
        """The rule's outcomes: those of the first case that holds, for each of its groundings;
        with :attr:`every_case`, as OpenDial's ``Rule.getOutput``: the groundings of every case,
        each taking the first case that holds with it (every slot filled). A probability
        rule combines the groundings' outcomes as independent draws (an outcome table repeated
        by another grounding counts once); a utility rule gathers them (the last utility of an
        outcome counts). None when no case holds at all."""
        alternatives: list[tuple[Bindings, int]] = []  # a grounding and the case it holds in
        held: list[bool] = []
        reads = self._reads
        binds, matchers = reads.case_binds, reads.matchers
        for index, case in enumerate(self.rule.cases):
            if alternatives and not binds[index]:  # it could only add ``start``, which an
                held.append(True)  # alternative extends (so check it with each grounding)
                continue
            found = matchers[index](lookup, start)
            if found and not self.every_case:  # the first case that holds decides
                return self._case_outcomes(case, found, parameters, functions)
            held.append(bool(found))
            for grounding in found:
                if not any(grounding.items() <= known.items() for known, _ in alternatives):
                    alternatives.append((grounding, index))
        if not alternatives:
            return None
        if self.every_case and len(alternatives) > 1:  # OpenDial drops the empty grounding
            alternatives = [a for a in alternatives if a[0] != start] or alternatives
        return self._combine(
            [
                self._first_case(full, holds_in, lookup, parameters, functions, held, start)
                for full, holds_in in alternatives
            ]
        )

    def _case_outcomes(
        self,
        case: Case,
        found: list[Bindings],
        parameters: Callable[[str], Value],
        functions: Functions,
    ) -> list[tuple[Effects, float]]:
        """The outcomes of one case, for each of its groundings, combined."""
        return self._combine([self._outcomes(case, g, parameters, functions) for g in found])

    def _combine(self, tables: list[list[tuple[Effects, float]]]) -> list[tuple[Effects, float]]:
        """The outcomes of several groundings together: a probability rule's as independent
        draws (a table repeated by another grounding counts once), a utility rule's gathered
        (the last utility of an outcome counts)."""
        if self.rule.kind is UTILITY:
            gathered: dict[Effects, float] = {}
            for outcomes in tables:
                gathered.update(outcomes)
            return list(gathered.items())
        combined: list[tuple[Effects, float]] = [((), 1.0)]
        seen: list[set[tuple[Effects, float]]] = []
        for outcomes in tables:
            table = set(outcomes)
            if outcomes == [((), 1.0)] or table in seen:
                continue
            seen.append(table)
            merged: dict[Effects, float] = {}
            for left, p in combined:
                for right, q in outcomes:
                    merged[left + right] = merged.get(left + right, 0.0) + p * q
            combined = list(merged.items())
        return combined

    def _first_case(
        self,
        full: Bindings,
        holds_in: int,
        lookup: Callable[[str], Value],
        parameters: Callable[[str], Value],
        functions: Functions,
        held: list[bool],
        start: Bindings,
    ) -> list[tuple[Effects, float]]:
        """The outcomes of the first case that holds with every slot filled by ``full``, a
        grounding of case ``holds_in`` (so only the cases before it need checking; normalised
        for a probability rule). A case that did not hold with the ``start`` bindings and reads
        none of the slots ``full`` adds cannot hold with ``full`` either."""
        if not holds_in:
            return self._outcomes(self.rule.cases[0], full, parameters, functions)
        added = full.keys() - start.keys()
        reads = self._reads
        for index, case in enumerate(self.rule.cases[:holds_in]):
            read = reads.case_names[index]
            if not held[index] and read is not None and read.isdisjoint(added):
                continue
            found = reads.matchers[index](lookup, full)
            if any(g.keys() == full.keys() for g in found):
                return self._outcomes(case, full, parameters, functions)
        return self._outcomes(self.rule.cases[holds_in], full, parameters, functions)

    def _outcomes(
        self,
        case: Case,
        full: Bindings,
        parameters: Callable[[str], Value],
        functions: Functions,
    ) -> list[tuple[Effects, float]]:
        """A case's outcomes with the slots ``full`` (normalised for a probability rule)."""
        outcomes: list[tuple[Effects, float]] = []
        fixed, grounders = self._reads.fixed_effects, self._reads.grounders
        for outcome in case.outcomes:
            filled = fixed.get(id(outcome))
            if filled is None:
                filled = grounders[id(outcome)](full, functions)
            weight = evaluate(outcome.weight, parameters, full, functions)
            outcomes.append((filled, weight))
        return _normalise(outcomes) if self.rule.kind is PROBABILITY else outcomes


def _ground(
    rule: Rule, effects: tuple[BasicEffect, ...], slots: Bindings, functions: Functions
) -> Effects:
    """An outcome's effects filled with the slots."""
    filled = _fill(effects, slots, rule.priority, functions)
    if rule.kind is PROBABILITY:
        filled = [
            _specified(ground, functions)
            for effect, ground in zip(effects, filled, strict=True)
            if not _reads_missing(effect, slots)
        ]
    return tuple(filled)


Grounder = Callable[[Bindings, Functions], Effects]
"""An outcome's effects compiled: filled with given slots (as :func:`_ground` fills them)."""


def _grounders(rule: Rule) -> dict[int, Grounder]:
    """Each outcome's effects compiled (by the outcome's identity)."""
    compiled: dict[int, Grounder] = {}
    for case in rule.cases:
        for outcome in case.outcomes:
            try:
                parts = tuple(_effect_grounder(rule, effect) for effect in outcome.effects)
            except KilleError:  # a bad template fails when the rule is evaluated
                compiled[id(outcome)] = _generic_grounder(rule, outcome.effects)
                continue
            compiled[id(outcome)] = _outcome_grounder(parts)
    return compiled


EffectGrounder = Callable[[Bindings, Functions], GroundEffect | None]


def _generic_grounder(rule: Rule, effects: tuple[BasicEffect, ...]) -> Grounder:
    def generic(slots: Bindings, functions: Functions) -> Effects:
        return _ground(rule, effects, slots, functions)

    return generic


def _outcome_grounder(parts: tuple[EffectGrounder, ...]) -> Grounder:
    if len(parts) == 1:
        single = parts[0]

        def one(slots: Bindings, functions: Functions, single: EffectGrounder = single) -> Effects:
            filled = single(slots, functions)
            return () if filled is None else (filled,)

        return one

    def every(slots: Bindings, functions: Functions) -> Effects:
        filled = [part(slots, functions) for part in parts]  # every value first, as _ground
        return tuple(effect for effect in filled if effect is not None)

    return every


def _effect_grounder(rule: Rule, effect: BasicEffect) -> EffectGrounder:
    """One effect compiled: its templates parsed once; None when a probability rule's effect
    reads a slot that nothing fills (see :func:`_reads_missing`)."""
    name = template(effect.variable)
    mode, raw, priority = effect.mode, effect.value, rule.priority
    valued = mode is not CLEAR and raw is not None
    value_template = template(raw) if valued and raw is not None else None
    value_slots = value_template.slots if value_template is not None else ()
    needed = frozenset(value_slots)
    probability = rule.kind is PROBABILITY

    def ground(  # what it reads as defaults: no closure cells to keep per effect
        slots: Bindings,
        functions: Functions,
        name: Template = name,
        mode: EffectMode = mode,
        priority: int = priority,
        value_template: Template | None = value_template,
        value_slots: tuple[str, ...] = value_slots,
        needed: frozenset[str] = needed,
        probability: bool = probability,
    ) -> GroundEffect | None:
        value: Value = None
        if value_template is not None:
            for slot in value_slots:
                if slots.get(slot, _MISSING) is None:
                    break  # it reads a variable that is None: it sets None
            else:
                text = value_template.fill(slots)
                value = _call(text, functions) if functions else evaluate_filled(text)
        filled = GroundEffect(name.fill(slots), mode, value, priority)
        if not probability:
            return filled
        if needed and not needed <= slots.keys():
            return None
        if isinstance(value, str) and _may_be_template(value):
            return _specified(filled, functions)
        return filled

    return ground


def _may_be_template(text: str) -> bool:
    """Whether a text may be an underspecified template (else :func:`_specified` keeps it)."""
    return "{" in text or "*" in text or "(" in text


def _fixed_effects(rule: Rule) -> dict[int, Effects]:
    """The filled effects of each outcome (by identity) that reads no slot and calls no
    function: the same whatever the bindings."""
    fixed: dict[int, Effects] = {}
    for case in rule.cases:
        for outcome in case.outcomes:
            texts = [t for e in outcome.effects for t in (e.variable, e.value) if t is not None]
            if any("{" in text or _CALL.match(text) for text in texts):
                continue
            try:
                fixed[id(outcome)] = _ground(rule, outcome.effects, {}, {})
            except KilleError:  # a bad template fails when the rule is evaluated
                continue
    return fixed


def _fill(
    effects: Iterable[BasicEffect], slots: Bindings, priority: int, functions: Functions
) -> list[GroundEffect]:
    filled: list[GroundEffect] = []
    for effect in effects:
        variable = template(effect.variable).fill(slots)
        mode, raw = effect.mode, effect.value
        value: Value = None
        if mode is not CLEAR and raw is not None and not _reads_none(raw, slots):
            value = _call(template(raw).fill(slots), functions)
        filled.append(GroundEffect(variable, mode, value, priority))
    return filled


def _specified(effect: GroundEffect, functions: Functions) -> GroundEffect:
    """A probability rule's effect whose value is still a template (an unfilled slot, ``*``,
    alternatives) sets None, as in OpenDial."""
    value = effect.value
    if not isinstance(value, str) or _is_call(value, functions):
        return effect
    try:
        underspecified = template(value).underspecified
    except TemplateError:
        return effect
    if not underspecified:
        return effect
    return GroundEffect(effect.variable, effect.mode, None, effect.priority)


def _is_call(text: str, functions: Functions) -> bool:
    found = _CALL.match(text)
    return found is not None and found.group(1) in functions


def _reads_missing(effect: BasicEffect, slots: Bindings) -> bool:
    """Whether a probability rule's effect reads a slot that nothing fills (a variable not in
    the state): OpenDial's rule then writes nothing (``a_m-prev = {a_m}`` keeps its value while
    ``a_m`` is out of the state), where a variable that is None in some rows sets None there."""
    if effect.mode is CLEAR or effect.value is None:
        return False
    return any(slot not in slots for slot in template(effect.value).slots)


def _reads_none(raw: str, slots: Bindings) -> bool:
    """Whether the value reads a variable that is None (the effect then sets None)."""
    return any(slot in slots and slots[slot] is None for slot in template(raw).slots)


def _call(text: str, functions: Functions) -> Value:
    found = _CALL.match(text)
    if found and found.group(1) in functions:
        arguments = [_call(a, functions) for a in split_top_level(found.group(2), ",") if a]
        try:
            result = functions[found.group(1)](*arguments)
        except Exception as error:  # a user function failed: say which one
            message = f"function {found.group(1)}({found.group(2)}) failed: {error}"
            raise EngineError(message) from error
        return evaluate_filled(str(result)) if not isinstance(result, frozenset) else result
    return evaluate_filled(text)


def _normalise(outcomes: list[tuple[Effects, float]]) -> list[tuple[Effects, float]]:
    total = sum(weight for _, weight in outcomes)
    result: list[tuple[Effects, float]] = []
    if total < 0.99:
        result.append(((), 1.0 - total))
        total = 1.0
    for effects, weight in outcomes:
        if weight > 0:
            result.append((effects, weight / total))
    return result


def condition_variables(condition: Condition) -> list[str]:
    """Variable names (as templates) a condition reads, in order, ``var2`` ones included."""
    if isinstance(condition, BasicCondition):
        names = [condition.variable]
        if condition.other_variable is not None:
            names.append(condition.other_variable)
        return names
    if isinstance(condition, ComplexCondition):
        return [name for part in condition.conditions for name in condition_variables(part)]
    assert isinstance(condition, NegatedCondition)
    return condition_variables(condition.condition)


def condition_slots(condition: Condition) -> list[str]:
    """The slots of a condition's variable and value templates, in order (OpenDial reads a slot
    that names a state variable as an input: ``{i_u}`` in a value is the value of ``i_u``)."""
    if isinstance(condition, BasicCondition):
        texts = [condition.variable] + ([condition.value] if condition.value is not None else [])
        return [slot for text in texts for slot in template(text).slots]
    if isinstance(condition, ComplexCondition):
        return [slot for part in condition.conditions for slot in condition_slots(part)]
    assert isinstance(condition, NegatedCondition)
    return condition_slots(condition.condition)


@dataclass(frozen=True)
class _Reads:
    """What a rule reads, worked out once per rule."""

    variables: tuple[str, ...]
    patterns: tuple[str, ...]
    slots: tuple[str, ...]
    value_slots: frozenset[str]
    parameters: frozenset[str]
    case_binds: tuple[bool, ...]
    """Per case, whether its condition may bind a slot (a slot in a template, ``in``)."""
    case_names: tuple[frozenset[str] | None, ...]
    """Per case, every name its condition reads (variables and slots); None when a variable
    name has a slot (such a condition may read any binding)."""
    matchers: tuple[Matcher, ...]
    """Per case, its condition compiled."""
    fixed_effects: Mapping[int, Effects]
    """The filled effects of the outcomes that read no slot, by the outcome's identity."""
    grounders: Mapping[int, Grounder]
    """Every outcome's effects compiled, by the outcome's identity."""

    @cached_property
    def candidates(self) -> frozenset[str]:
        """Every plain name the rule may read (variables, slots naming variables, parameters)."""
        return frozenset(self.variables + self.slots) | self.parameters


_READS: dict[int, tuple[Rule, _Reads]] = {}
"""What each rule reads, by the rule's identity (the rule is kept, so its id is not reused)."""


def names_read(rules: Iterable[Rule]) -> frozenset[str] | None:
    """Every plain name the rules may read (see :func:`anchoring_key`), or None when a rule's
    variable names have slots (it may read any name)."""
    names: set[str] = set()
    for rule in rules:
        reads = _reads(rule)
        if reads.patterns:
            return None
        names |= reads.candidates
    return frozenset(names)


def compile_rules(rules: Iterable[Rule]) -> None:
    """Work out once, at load, what each rule reads, with its conditions compiled."""
    for rule in rules:
        _reads(rule)


def _reads(rule: Rule) -> _Reads:
    found = _READS.get(id(rule))
    if found is not None and found[0] is rule:
        return found[1]
    if len(_READS) >= CACHE_SIZE:
        _READS.clear()
    reads = _read_by(rule)
    _READS[id(rule)] = (rule, reads)
    return reads


def _read_by(rule: Rule) -> _Reads:
    read = [name for case in rule.cases for name in condition_variables(case.condition)]
    patterns = tuple(name for name in dict.fromkeys(read) if template(name).slots)
    effect_slots, parameters = _effect_references(rule)
    slots = [slot for case in rule.cases for slot in condition_slots(case.condition)]
    values = frozenset(slot for case in rule.cases for slot in value_slots(case.condition))
    return _Reads(
        tuple(read),
        patterns,
        tuple(dict.fromkeys(slots + effect_slots)),
        values,
        frozenset(parameters),
        tuple(_may_bind(case.condition) for case in rule.cases),
        tuple(_case_names(case.condition) for case in rule.cases),
        tuple(compile_condition(case.condition) for case in rule.cases),
        _fixed_effects(rule),
        _grounders(rule),
    )


def _may_bind(condition: Condition) -> bool:
    if isinstance(condition, ComplexCondition):
        return any(_may_bind(part) for part in condition.conditions)
    if isinstance(condition, NegatedCondition):
        return False  # a negation holds with the bindings it is given, or not at all
    texts = [condition.variable, condition.value or "", condition.other_variable or ""]
    return condition.relation is Relation.IN or any(template(t).slots for t in texts)


def _case_names(condition: Condition) -> frozenset[str] | None:
    variables = condition_variables(condition)
    if any(template(name).slots for name in variables):
        return None
    return frozenset(variables) | frozenset(condition_slots(condition))


def value_slots(condition: Condition) -> list[str]:
    """The slots of a condition's value templates (bound by matching values)."""
    if isinstance(condition, BasicCondition):
        return list(template(condition.value).slots) if condition.value is not None else []
    if isinstance(condition, ComplexCondition):
        return [slot for part in condition.conditions for slot in value_slots(part)]
    assert isinstance(condition, NegatedCondition)
    return value_slots(condition.condition)


def anchoring_key(rule: Rule, state: StateNames) -> frozenset[str]:
    """What the anchoring of ``rule`` depends on in a state with these variables: for a rule
    whose variable names have no slots, the names it may read that the state has; otherwise
    every name of the state."""
    reads = _reads(rule)
    if reads.patterns:
        return state.known
    return reads.candidates & state.known


class StateNames:
    """The variable names of a state, sorted and as a set (computed once per round)."""

    def __init__(self, names: Iterable[str]) -> None:
        self.sorted = sorted(set(names))
        self.known = frozenset(self.sorted)


def anchor(
    rule: Rule,
    model_id: str,
    state: StateNames,
    is_parameter: Callable[[str], bool],
    every_case: bool = False,
) -> list[AnchoredRule]:
    """Anchor ``rule`` in a state with the given variables: one anchored rule per consistent
    match of its variable-name templates.

    A slot that a condition also binds from a value (``W`` in ``measure = {W}`` beside
    ``comparative({W})``) is not anchored: the rule reads every variable the name matches and
    picks one when the condition is evaluated, so a later case cannot fire once per other
    match (OpenDial anchors such slots too, and its catch-all cases then win)."""
    names, known = state.sorted, state.known
    reads = _reads(rule)
    read, slots, weight_parameters = reads.variables, reads.slots, reads.parameters
    free = reads.value_slots
    anchorings = _anchorings(list(reads.patterns), names, free) if reads.patterns else [{}]
    anchored = []
    for bindings in anchorings:
        inputs: dict[str, None] = {}
        for name in read:
            filled = template(name).fill(bindings)
            pattern = template(filled)
            if pattern.slots:
                matching = (n for n in names if pattern.match(n) is not None)
                inputs.update(dict.fromkeys(n for n in matching if not is_parameter(n)))
            elif filled in known and not is_parameter(filled):
                inputs[filled] = None
        for slot in slots:
            if slot not in bindings and slot in known and not is_parameter(slot):
                inputs[slot] = None
        params = tuple(sorted(p for p in weight_parameters if p in known and is_parameter(p)))
        anchored.append(
            AnchoredRule(
                rule, model_id, tuple(sorted(bindings.items())), tuple(inputs), params, every_case
            )
        )
    return anchored


def _anchorings(
    patterns: list[str], names: list[str], free: frozenset[str]
) -> list[dict[str, str]]:
    options: list[list[dict[str, str]]] = []
    for pattern in patterns:
        matches = [m for m in (template(pattern).match(name) for name in names) if m is not None]
        options.append([{k: v for k, v in m.items() if k not in free} for m in matches])
    if not options or any(not matches for matches in options):
        return [{}]
    result = []
    for combination in product(*options):
        merged: dict[str, str] = {}
        if all(merged.setdefault(k, v) == v for m in combination for k, v in m.items()):
            if merged not in result:
                result.append(merged)
    return result or [{}]


def _effect_references(rule: Rule) -> tuple[list[str], set[str]]:
    slots: dict[str, None] = {}
    parameters: set[str] = set()
    for case in rule.cases:
        for outcome in case.outcomes:
            parameters |= parameters_of(outcome.weight)
            for effect in outcome.effects:
                for text in (effect.variable, effect.value):
                    if text is not None:
                        slots.update(dict.fromkeys(template(text).slots))
    return list(slots), parameters
