"""Inference for one round of probability rules: the joint tables of their new output values.

Rules connected through a shared cluster or variable are combined in one table, exact or, when it
would have more than ``max_table_size`` rows, sampled with the state's seeded generator.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Hashable, Mapping, Sequence
from collections.abc import Set as AbstractSet
from operator import itemgetter

import numpy as np

from kille.engine.conditions import length
from kille.engine.domain import ADD, DISCARD, SET
from kille.engine.rules import AnchoredRule, Effects, GroundEffect
from kille.engine.settings import EngineSettings
from kille.engine.state import Cluster, InformationState, Row
from kille.engine.values import Value, format_value

Fired = list[tuple[AnchoredRule, tuple[str, ...]]]
"""Probability rules with the output variables each may write."""

Functions = Mapping[str, Callable[..., object]]


def independent_parts(state: InformationState, rules: Fired) -> list[Fired]:
    """Rules connected through a shared cluster or variable must be combined in one table."""
    keys = [
        {state.key(v) for v in rule.inputs + rule.parameters + outputs} | set(outputs)
        for rule, outputs in rules
    ]
    return [[rules[i] for i in members] for members in connected(keys)]


def joint_table(
    state: InformationState, settings: EngineSettings, functions: Functions, rules: Fired
) -> tuple[Cluster | None, tuple[str, ...], dict[Row, float]]:
    """The joint table of the rules' inputs and new output values: exact, or sampled when
    it would have more than ``max_table_size`` rows."""
    inputs = tuple(dict.fromkeys(v for rule, _ in rules for v in rule.inputs + rule.parameters))
    cluster = state.merge(inputs) if inputs else None
    columns = cluster.variables if cluster is not None else ()
    outputs = tuple(dict.fromkeys(v for _, outs in rules for v in outs))
    groups = _components(rules)
    rows = list(cluster.rows.items()) if cluster is not None else [((), 1.0)]
    order = [v for group in groups for v in dict.fromkeys(v for _, outs in group for v in outs)]
    positions = [order.index(v) for v in outputs]
    per_row = []
    size = 0
    picks = [_picker(_group_reads(group), columns) for group in groups]
    written_by = [tuple(dict.fromkeys(v for _, outs in group for v in outs)) for group in groups]
    seen: list[dict[Row, dict[tuple[Value, ...], float]]] = [{} for _ in groups]
    parts = list(zip(groups, written_by, picks, seen, strict=True))
    for row, weight in rows:
        values: dict[str, Value] | None = None
        distributions = []
        for group, variables, pick, known in parts:
            key = pick(row)  # a group's output depends on the columns its rules read alone
            found = known.get(key)
            if found is None:
                values = values or dict(zip(columns, row, strict=True))
                found = known[key] = _group_output(state, functions, group, variables, values)
            distributions.append(found)
        per_row.append((row, weight, distributions))
        size += math.prod(len(d) for d in distributions)
    if size > settings.max_table_size:
        return cluster, outputs, _sampled_table(state, settings.sample_count, per_row, positions)
    return cluster, outputs, _exact_table(per_row, positions)


def _exact_table(
    per_row: list[tuple[Row, float, list[dict[tuple[Value, ...], float]]]], positions: list[int]
) -> dict[Row, float]:
    """Each input row followed by every joint assignment of the groups' output values."""
    table: dict[Row, float] = {}
    in_order = positions == list(range(len(positions)))
    for row, weight, distributions in per_row:
        joint = distributions[0]  # the product with {(): 1.0}, exactly
        for distribution in distributions[1:]:
            joint = {
                left + right: lp * rp
                for left, lp in joint.items()
                for right, rp in distribution.items()
            }
        for written, p in joint.items():
            key = row + (written if in_order else tuple(written[i] for i in positions))
            table[key] = table.get(key, 0.0) + weight * p
    return table


def _group_reads(group: Fired) -> set[str]:
    """Every name the group's rules read: inputs, parameters, names in weights."""
    return {v for rule, _ in group for v in rule.inputs + rule.parameters} | {
        name for rule, _ in group for name in rule.weight_names
    }


def _picker(names: set[str], columns: tuple[str, ...]) -> Callable[[Row], Row]:
    """The values of the columns with these names, from a row."""
    indexes = [i for i, column in enumerate(columns) if column in names]
    if len(indexes) == 1:
        index = indexes[0]
        return lambda row: (row[index],)
    return itemgetter(*indexes) if indexes else lambda row: ()


def _sampled_table(
    state: InformationState,
    count: int,
    per_row: list[tuple[Row, float, list[dict[tuple[Value, ...], float]]]],
    positions: list[int],
) -> dict[Row, float]:
    """``count`` draws of an input row and each group's output values."""
    rng = state.rng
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
    state: InformationState,
    functions: Functions,
    group: Fired,
    variables: tuple[str, ...],
    values: Mapping[str, Value],
) -> dict[tuple[Value, ...], float]:
    """The distribution of the values a group of rules writing common ``variables`` gives
    them."""

    def parameter(name: str) -> Value:
        return values[name] if name in values else state.parameter_value(name)

    combined: dict[Effects, float] | None = None
    for rule, _ in group:
        key = tuple(values[v] for v in rule.inputs)
        result = rule.output(key, parameter, functions) or [((), 1.0)]
        if combined is None:  # the product with {(): 1.0}, exactly
            combined = dict(result)
        else:
            combined = {
                left + right: lp * rp for left, lp in combined.items() for right, rp in result
            }
    assert combined is not None
    distribution: dict[tuple[Value, ...], float] = {}
    single = variables[0] if len(variables) == 1 else None
    for effects, p in combined.items():
        if single is not None:  # one variable: its values with their shares of ``p``
            choices = output_values([e for e in effects if e.variable == single])
            for key, q in {(value,): p * vp for value, vp in choices}.items():
                distribution[key] = distribution.get(key, 0.0) + q
            continue
        partial: dict[tuple[Value, ...], float] = {(): p}
        on: dict[str, list[GroundEffect]] = {}
        for effect in effects:
            on.setdefault(effect.variable, []).append(effect)
        for variable in variables:
            choices = output_values(on.get(variable, []))
            partial = {
                left + (value,): lp * vp for left, lp in partial.items() for value, vp in choices
            }
        for key, q in partial.items():
            distribution[key] = distribution.get(key, 0.0) + q
    return distribution


def output_values(effects: list[GroundEffect]) -> list[tuple[Value, float]]:
    """The distribution of a variable given the effects on it drawn from the rules' outcomes,
    as OpenDial 1.4 combines them.

    Only the best (lowest) priority counts. None (a clear, an unfilled value) and discarded
    values are no values at all. Adds (with no plain set of a value beside them) build a set;
    otherwise each value gets a share in proportion to the effects that set it; no value is None.
    """
    if not effects:
        return [(None, 1.0)]
    if len(effects) == 1 and effects[0].mode is SET:  # the common case, quickly
        value = effects[0].value
        return [(None, 1.0)] if value is None or value == "None" else [(value, 1.0)]
    best = min(e.priority for e in effects)
    removed = {"None"} | {format_value(e.value) for e in effects if e.mode is DISCARD}
    kept = [
        e
        for e in effects
        if e.priority == best and e.mode in (SET, ADD) and format_value(e.value) not in removed
    ]
    adding = any(e.mode is ADD for e in effects) and not any(
        e.mode is SET and e.value is not None and length(e.value) > 0 for e in effects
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
    counts: dict[str, int] = {}
    for effect in kept:
        value = effect.value
        if isinstance(value, frozenset) and len(removed) > 1:
            value = frozenset(v for v in value if format_value(v) not in removed)
        key = format_value(value)
        values.setdefault(key, value)
        counts[key] = counts.get(key, 0) + 1
    if not values:
        return [(None, 1.0)]
    return [(value, counts[key] / len(kept)) for key, value in values.items()]


def _components(
    rules: list[tuple[AnchoredRule, tuple[str, ...]]],
) -> list[list[tuple[AnchoredRule, tuple[str, ...]]]]:
    """Group rules that write a common variable (their outcomes must be combined jointly)."""
    return [[rules[i] for i in members] for members in connected([set(o) for _, o in rules])]


def connected(keys: Sequence[AbstractSet[Hashable]]) -> list[list[int]]:
    """Indices of items grouped by shared keys (union-find), groups and members in order."""
    parent = list(range(len(keys)))

    def root(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    owner: dict[Hashable, int] = {}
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
