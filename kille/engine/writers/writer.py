"""Writing a domain as YAML (format version 1), the way a person would write it.

:func:`write_yaml` gives text that :func:`kille.engine.readers.loader.load_domain` reads back into
an equal domain (locations aside). Small parts (conditions, outcomes) are written in flow style on
one line when they fit; scalars are quoted only where plain YAML would read them differently.
"""

from __future__ import annotations

import json
import os
from functools import lru_cache
from itertools import groupby
from pathlib import Path

import yaml

from kille.engine.distributions import Categorical, Dirichlet, Distribution, Gaussian, Uniform
from kille.engine.domain import (
    SETTINGS_DEFAULTS,
    TRUE,
    BasicCondition,
    BasicEffect,
    Case,
    ComplexCondition,
    Condition,
    Domain,
    EffectMode,
    Model,
    Outcome,
    Rule,
    RuleKind,
)
from kille.engine.readers.loader import FORMAT_VERSION, RELATION_KEYS
from kille.engine.readers.yaml_nodes import scalar_text
from kille.engine.values import format_number, format_value
from kille.errors import DomainError
from kille.yaml_reader import SAFE_LOADER

WIDTH = 100
"""Longest line the writer aims for."""

_RELATION_NAMES = {relation: name for name, relation in RELATION_KEYS.items()}
_MODE_KEYS = {
    EffectMode.SET: "set",
    EffectMode.ADD: "add",
    EffectMode.DISCARD: "discard",
    EffectMode.CLEAR: "clear",
}
_UNSAFE = set(",[]{}#:\"'\t\n\r")


class Block(dict[str, object]):
    """A mapping always written in block style (one key per line)."""


class BlockList(list[object]):
    """A sequence always written in block style (one item per line)."""


def write_yaml(domain: Domain) -> str:
    """The domain as YAML text, imports merged in.

    Raises:
        DomainError: for the one construct YAML cannot say: an outcome setting one variable to
            two values.
    """
    data = Block(version=str(FORMAT_VERSION), name=domain.name)
    settings = _settings(domain)
    if settings:
        data["settings"] = settings
    if domain.initial_state:
        data["initial_state"] = Block(
            (spec.name, _distribution(spec.distribution)) for spec in domain.initial_state
        )
    if domain.parameters:
        data["parameters"] = Block(
            (spec.name, _distribution(spec.distribution)) for spec in domain.parameters
        )
    data["models"] = BlockList(_model(model) for model in domain.models)
    header = []
    if domain.imports:
        base = Path(domain.path).parent if domain.path else Path.cwd()
        names = (os.path.relpath(name, base) for name in domain.imports)
        header.append("# imports merged in: " + ", ".join(names))
    return "\n".join([*header, *_mapping_lines(data, 0)]) + "\n"


def _settings(domain: Domain) -> Block:
    known = Block()
    extra: dict[str, object] = {}
    for key, value in domain.settings.items():
        text = format_number(float(value)) if isinstance(value, float | int) else str(value)
        (known if key in SETTINGS_DEFAULTS else extra)[key] = text
    if extra:
        known["extra"] = extra
    return known


def _distribution(distribution: Distribution) -> object:
    if isinstance(distribution, Categorical):
        table = distribution.table
        if len(table) == 1 and table[0][1] == 1.0:
            return format_value(table[0][0])
        return {format_value(value): format_number(prob) for value, prob in table}
    if isinstance(distribution, Gaussian):
        return {
            "gaussian": {
                "mean": _numbers(distribution.mean),
                "variance": _numbers(distribution.variance),
            }
        }
    if isinstance(distribution, Uniform):
        low, high = format_number(distribution.low), format_number(distribution.high)
        return {"uniform": {"min": low, "max": high}}
    assert isinstance(distribution, Dirichlet)
    return {"dirichlet": [format_number(a) for a in distribution.alphas]}


def _numbers(value: float | tuple[float, ...]) -> object:
    if isinstance(value, tuple):
        return [format_number(x) for x in value]
    return format_number(value)


def _model(model: Model) -> Block:
    data = Block(id=model.id)
    data["trigger"] = model.triggers[0] if len(model.triggers) == 1 else list(model.triggers)
    if model.blocking:
        data["blocking"] = "true"
    data["rules"] = BlockList(_rule(rule) for rule in model.rules)
    return data


def _rule(rule: Rule) -> Block:
    data = Block(id=rule.id)
    if rule.priority != 1:
        data["priority"] = str(rule.priority)
    if len(rule.cases) == 1:
        data.update(_case(rule.cases[0], rule))
    else:
        data["cases"] = BlockList(_case(case, rule) for case in rule.cases)
    return data


def _case(case: Case, rule: Rule) -> Block:
    data = Block()
    if case.condition != TRUE:
        data["if"] = _condition(case.condition)
    outcomes = [_outcome(outcome, rule) for outcome in case.outcomes]
    data["then"] = outcomes[0] if len(outcomes) == 1 else outcomes
    return data


def _condition(condition: Condition) -> object:
    if isinstance(condition, BasicCondition):
        compared: object
        if condition.other_variable is not None:
            compared = {"var": condition.other_variable}
        else:
            compared = condition.value if condition.value is not None else "None"
        return {"var": condition.variable, _RELATION_NAMES[condition.relation]: compared}
    if isinstance(condition, ComplexCondition):
        key = "all" if condition.operator == "and" else "any"
        return {key: [_condition(part) for part in condition.conditions]}
    return {"not": _condition(condition.condition)}


def _outcome(outcome: Outcome, rule: Rule) -> dict[str, object]:
    data: dict[str, object] = {}
    if rule.kind is RuleKind.UTILITY:
        data["util"] = outcome.weight_text
    elif outcome.weight_text != "1":
        data["prob"] = outcome.weight_text
    for mode, effects in groupby(outcome.effects, key=lambda effect: effect.mode):
        data[_MODE_KEYS[mode]] = _effects(mode, list(effects), rule)
    return data


def _effects(mode: EffectMode, effects: list[BasicEffect], rule: Rule) -> object:
    if mode is EffectMode.CLEAR:
        names = [effect.variable for effect in effects]
        return names[0] if len(names) == 1 else names
    grouped: dict[str, object] = {}
    for variable, same in groupby(effects, key=lambda effect: effect.variable):
        values = [effect.value or "None" for effect in same]
        if mode is EffectMode.SET and len(values) > 1:
            where = rule.location
            raise DomainError(
                f"an outcome sets '{variable}' to several values; YAML cannot say that",
                path=where.path,
                line=where.line,
                column=where.column,
                rule=rule.id,
            )
        grouped[variable] = values[0] if len(values) == 1 else values
    return grouped


@lru_cache(maxsize=4096)
def _scalar(text: str) -> str:
    """``text`` as a YAML scalar: plain when YAML reads it back as the same text, else quoted."""
    if _plain_is_safe(text):
        return text
    return json.dumps(text, ensure_ascii=False)


def _plain_is_safe(text: str) -> bool:
    if not text or text != text.strip() or any(char in _UNSAFE for char in text):
        return False
    contexts = (text, f"[{text}]", f"{{{text}: x}}")  # block, flow item, flow key
    return all(_reads_back(document, text) for document in contexts)


def _reads_back(document: str, text: str) -> bool:
    try:
        node = yaml.compose(document, Loader=SAFE_LOADER)
    except yaml.YAMLError:
        return False
    while isinstance(node, yaml.SequenceNode | yaml.MappingNode):
        if len(node.value) != 1:
            return False
        first = node.value[0]
        node = first[0] if isinstance(first, tuple) else first
    try:
        return isinstance(node, yaml.ScalarNode) and not node.style and scalar_text(node) == text
    except ValueError:
        return False


def _is_block(value: object) -> bool:
    if isinstance(value, Block | BlockList):
        return bool(value)
    if isinstance(value, dict):
        return any(_is_block(v) for v in value.values())
    if isinstance(value, list):
        return any(_is_block(v) for v in value)
    return False


def _flow(value: object) -> str:
    if isinstance(value, dict):
        return "{" + ", ".join(f"{_scalar(k)}: {_flow(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ", ".join(_flow(item) for item in value) + "]"
    return _scalar(str(value))


def _fits(value: object, used: int) -> bool:
    return not _is_block(value) and used + len(_flow(value)) <= WIDTH


def _mapping_lines(mapping: dict[str, object], indent: int) -> list[str]:
    lines: list[str] = []
    for key, value in mapping.items():
        head = " " * indent + _scalar(key) + ":"
        if _fits(value, len(head) + 1):
            lines.append(f"{head} {_flow(value)}")
        else:
            lines.append(head)
            lines.extend(_block_lines(value, indent + 2))
    return lines


def _sequence_lines(items: list[object], indent: int) -> list[str]:
    lines: list[str] = []
    pad = " " * indent
    for item in items:
        if _fits(item, indent + 2):
            lines.append(f"{pad}- {_flow(item)}")
        else:
            inner = _block_lines(item, indent + 2)
            lines.append(pad + "- " + inner[0][indent + 2 :])
            lines.extend(inner[1:])
    return lines


def _block_lines(value: object, indent: int) -> list[str]:
    if isinstance(value, dict):
        return _mapping_lines(value, indent)
    assert isinstance(value, list)
    return _sequence_lines(value, indent)
