"""Loading dialogue domains: YAML (the native format, version 1) and OpenDial XML.

:func:`load_domain` dispatches on the file suffix. A YAML domain is read from composed nodes, so
every error names the file, line, column and rule; imports are read first and merged in order.
The format is documented in ``docs/domain-format.md``.
"""

from __future__ import annotations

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
    NegatedCondition,
    Outcome,
    Relation,
    Rule,
    RuleKind,
    VariableSpec,
)
from kille.engine.readers.imports import DomainParts, resolve_import
from kille.engine.readers.opendial import read_opendial
from kille.engine.readers.validation import (
    IdAllocator,
    canonical_effects,
    check_outcome_probabilities,
    check_parameter_references,
    check_probabilities,
    check_template,
    check_unique_rule_ids,
    coerce_setting,
    read_weight,
)
from kille.engine.readers.yaml_nodes import YamlNode, compose_file
from kille.engine.values import Value, parse_value, split_top_level
from kille.errors import DomainError

FORMAT_VERSION = 1
"""The version of the YAML domain format this module reads and :mod:`~kille.engine.writers.writer`
writes."""

RELATION_KEYS = {
    "equals": Relation.EQUAL,
    "not_equals": Relation.UNEQUAL,
    "contains": Relation.CONTAINS,
    "not_contains": Relation.NOT_CONTAINS,
    "in": Relation.IN,
    "not_in": Relation.NOT_IN,
    "length": Relation.LENGTH,
    "greater": Relation.GREATER,
    "less": Relation.LOWER,
}
"""The keys of a YAML condition, one per relation."""

EFFECT_KEYS = {
    "set": EffectMode.SET,
    "add": EffectMode.ADD,
    "discard": EffectMode.DISCARD,
    "clear": EffectMode.CLEAR,
}
"""The keys of a YAML outcome, one per effect mode."""

DENSITIES = ("gaussian", "uniform", "dirichlet")
_TOP_KEYS = ("version", "name", "settings", "imports", "initial_state", "parameters", "models")
_SETTING_KEYS = (*SETTINGS_DEFAULTS, "extra")
_CONDITION_KEYS = ("all", "any", "not")


def load_domain(path: str | Path) -> Domain:
    """Load a domain file: ``.yaml``/``.yml`` (native) or ``.xml`` (OpenDial), imports included.

    Raises:
        DomainError: naming file, line, column (and rule) of the first problem; nothing is
            half-loaded.
    """
    domain = load_domain_file(Path(path), ())
    check_parameter_references(domain)
    return domain


def load_domain_file(path: Path, chain: tuple[Path, ...]) -> Domain:
    """Load one domain file reached through the imports in ``chain`` (outermost first).

    Raises:
        DomainError: as :func:`load_domain`.
    """
    suffix = path.suffix.lower()
    if not path.is_file():
        raise DomainError("no such domain file", path=path)
    if suffix == ".xml":
        return read_opendial(path, chain=chain)
    if suffix in (".yaml", ".yml"):
        return _YamlReader(path, (*chain, path.resolve()), compose_file(path)).read()
    raise DomainError(f"unknown domain file type '{suffix}' (.yaml, .yml or .xml)", path=path)


class _YamlReader:
    """Reads one YAML domain file; imported files get their own reader."""

    def __init__(self, file: Path, chain: tuple[Path, ...], root: YamlNode) -> None:
        self.file = file
        self.chain = chain
        self.root = root
        self.model_ids = IdAllocator("model", _explicit_ids(root, ("models",)))
        self.rule_ids = IdAllocator("rule", _explicit_ids(root, ("models", "rules")))

    def read(self) -> Domain:
        top = self.root.mapping("the domain", _TOP_KEYS)
        if "version" in top and top["version"].integer("version") != FORMAT_VERSION:
            raise top["version"].error(
                f"unknown format version (this kille reads {FORMAT_VERSION})"
            )
        parts = DomainParts()
        for item in top["imports"].one_or_many() if "imports" in top else []:
            target = resolve_import(self.file, item.string("an import"), self.chain, item.where)
            parts.add_import(target, load_domain_file(target, self.chain))
        if "settings" in top:
            parts.own_settings.update(_settings(top["settings"]))
        for spec in _variables(top.get("initial_state"), "initial_state"):
            parts.add_variable(spec)
        for spec in _variables(top.get("parameters"), "parameters"):
            parts.add_parameter(spec)
        for item in top["models"].sequence("models") if "models" in top else []:
            parts.models.append(self.model(item))
        name = top["name"].string("name") if "name" in top else self.file.stem
        return parts.build(name, self.file)

    def model(self, node: YamlNode) -> Model:
        fields = node.mapping("a model", ("id", "trigger", "blocking", "rules"), ("trigger",))
        model_id = fields["id"].string("a model id") if "id" in fields else self.model_ids.next()
        triggers = _triggers(fields["trigger"])
        items = fields["rules"].sequence("rules") if "rules" in fields else []
        rules = tuple(self.rule(item) for item in items)
        check_unique_rule_ids(rules, model_id)
        blocking = fields["blocking"].boolean("blocking") if "blocking" in fields else False
        return Model(model_id, triggers, rules, blocking, node.where.location())

    def rule(self, node: YamlNode) -> Rule:
        given = {name: value for name, _, value in node.entries("a rule")}.get("id")
        rule_id = given.string("a rule id") if given is not None else self.rule_ids.next()
        node = node.in_rule(rule_id)
        fields = node.mapping("a rule", ("id", "priority", "cases", "if", "then"))
        priority = fields["priority"].integer("priority") if "priority" in fields else 1
        if "cases" in fields and ("if" in fields or "then" in fields):
            raise node.error("a rule has either 'cases' or 'if'/'then', not both")
        if "cases" in fields:
            case_nodes = fields["cases"].sequence("cases")
            kind = _rule_kind(case_nodes)
            cases = tuple(_case(item, kind) for item in case_nodes)
        elif "then" in fields:
            kind = _rule_kind([node])
            cases = (_case(node, kind, ("id", "priority")),)
        else:
            raise node.error("a rule needs 'cases' or 'then'")
        return Rule(rule_id, kind, cases, priority, node.where.location())


def _explicit_ids(root: YamlNode, keys: tuple[str, ...]) -> set[str]:
    """Ids written in the file under ``models`` (or ``models[*].rules``), read leniently: the
    strict reading comes later, element by element."""
    nodes = [root.node]
    for key in keys:
        nodes = [item for node in nodes for item in _items(_value_at(node, key))]
    ids = (_value_at(node, "id") for node in nodes)
    return {node.value for node in ids if isinstance(node, yaml.ScalarNode)}


def _value_at(node: yaml.Node | None, key: str) -> yaml.Node | None:
    if not isinstance(node, yaml.MappingNode):
        return None
    for key_node, value in node.value:
        if isinstance(key_node, yaml.ScalarNode) and key_node.value == key:
            result: yaml.Node | None = value
            return result
    return None


def _items(node: yaml.Node | None) -> list[yaml.Node]:
    return list(node.value) if isinstance(node, yaml.SequenceNode) else []


def _settings(node: YamlNode) -> dict[str, object]:
    settings: dict[str, object] = {}
    for name, value in node.mapping("settings", _SETTING_KEYS).items():
        if name == "extra":
            for key, _, extra in value.entries("settings.extra"):
                settings[key] = extra.string(f"setting '{key}'")
        else:
            settings[name] = coerce_setting(name, value.string(f"setting '{name}'"), value.where)
    return settings


def _variables(node: YamlNode | None, what: str) -> list[VariableSpec]:
    if node is None:
        return []
    return [
        VariableSpec(
            check_template(name, key.where, "variable name"),
            _distribution(value, name),
            key.where.location(),
        )
        for name, key, value in node.entries(what)
    ]


def _distribution(node: YamlNode, name: str) -> Distribution:
    if node.is_sequence:
        return Categorical(((_value_of(node), 1.0),))
    if not node.is_mapping:
        return Categorical(((parse_value(node.text(f"variable '{name}'")), 1.0),))
    entries = node.entries(f"variable '{name}'")
    if not entries:
        raise node.error(f"variable '{name}' has no values")
    first_key, _, first_value = entries[0]
    if (
        len(entries) == 1
        and first_key in DENSITIES
        and (first_value.is_mapping or first_value.is_sequence)
    ):
        return _density(first_key, first_value)
    table: dict[Value, float] = {}
    for key, key_node, value in entries:
        parsed = parse_value(key)
        if parsed in table:
            raise key_node.error(f"value '{key}' is listed twice for '{name}'")
        table[parsed] = value.number(f"the probability of '{key}'")
    check_probabilities(table.values(), node.where, f"variable '{name}'")
    return Categorical(tuple(table.items()))


def _value_of(node: YamlNode) -> Value:
    texts = [item.text("a set element") for item in node.sequence("a set")]
    return frozenset(parse_value(text) for text in texts)


def _density(kind: str, node: YamlNode) -> Distribution:
    if kind == "dirichlet":
        alphas = tuple(item.number("an alpha") for item in node.sequence("dirichlet alphas"))
        if not alphas:
            raise node.error("a dirichlet needs at least one alpha")
        return Dirichlet(alphas)
    if kind == "uniform":
        fields = node.mapping("uniform", ("min", "max"), ("min", "max"))
        return Uniform(fields["min"].number("min"), fields["max"].number("max"))
    fields = node.mapping("gaussian", ("mean", "variance"), ("mean", "variance"))
    mean, variance = _numbers(fields["mean"], "mean"), _numbers(fields["variance"], "variance")
    if isinstance(mean, tuple) != isinstance(variance, tuple) or (
        isinstance(mean, tuple) and isinstance(variance, tuple) and len(mean) != len(variance)
    ):
        raise node.error("gaussian mean and variance differ in length")
    return Gaussian(mean, variance)


def _numbers(node: YamlNode, what: str) -> float | tuple[float, ...]:
    if node.is_sequence:
        return tuple(item.number(what) for item in node.sequence(what))
    return node.number(what)


def _triggers(node: YamlNode) -> tuple[str, ...]:
    triggers: list[str] = []
    for item in node.one_or_many():
        text = item.string("a trigger")
        triggers.extend(
            check_template(t, item.where, "trigger") for t in split_top_level(text, ",") if t
        )
    return tuple(triggers)


def _rule_kind(case_nodes: list[YamlNode]) -> RuleKind:
    outcomes = [
        outcome
        for case in case_nodes
        if case.is_mapping
        for name, _, then in case.entries("a case")
        if name == "then"
        for outcome in then.one_or_many()
        if outcome.is_mapping
    ]
    weights = [
        {name for name, _, _ in o.entries("an outcome")} & {"prob", "util"} for o in outcomes
    ]
    if not any("util" in w for w in weights):
        return RuleKind.PROBABILITY
    for outcome, weight in zip(outcomes, weights, strict=True):
        if weight != {"util"}:
            raise outcome.error(
                "a rule mixes prob and util: every outcome of a utility rule needs util"
            )
    return RuleKind.UTILITY


def _case(node: YamlNode, kind: RuleKind, rule_keys: tuple[str, ...] = ()) -> Case:
    fields = node.mapping("a case", ("if", "then", *rule_keys))
    if "then" not in fields:
        raise node.error("a case needs 'then' (use [] for no outcome)")
    condition = _condition(fields["if"]) if "if" in fields else TRUE
    then = fields["then"]
    items = then.sequence("then") if then.is_sequence else [then]
    outcomes = tuple(_outcome(item, kind) for item in items)
    if kind is RuleKind.PROBABILITY:
        check_outcome_probabilities(outcomes, node.where)
    return Case(condition, outcomes, node.where.location())


def _condition(node: YamlNode) -> Condition:
    if node.is_sequence:
        return ComplexCondition("and", tuple(_condition(item) for item in node.sequence("if")))
    entries = node.entries("a condition")
    names = [name for name, _, _ in entries]
    if any(name in _CONDITION_KEYS for name in names):
        if len(entries) != 1:
            raise node.error("all / any / not stand alone in their condition")
        name, _, inner = entries[0]
        if name == "not":
            return NegatedCondition(_condition(inner))
        parts = tuple(_condition(item) for item in inner.sequence(name))
        return ComplexCondition("and" if name == "all" else "or", parts)
    return _basic_condition(node, entries)


def _basic_condition(
    node: YamlNode, entries: list[tuple[str, YamlNode, YamlNode]]
) -> BasicCondition:
    variable: str | None = None
    relations: list[tuple[Relation, YamlNode]] = []
    for name, key, value in entries:
        if name == "var":
            variable = check_template(value.string("var"), value.where, "condition variable")
        elif name in RELATION_KEYS:
            relations.append((RELATION_KEYS[name], value))
        else:
            known = ", ".join(RELATION_KEYS)
            raise key.error(f"unknown relation '{name}' (known: {known}; or all, any, not)")
    if variable is None:
        raise node.error("a condition needs 'var' (or all, any, not)")
    if len(relations) != 1:
        raise node.error("a condition compares with exactly one relation")
    relation, value = relations[0]
    if value.is_mapping:
        other = value.mapping("a comparison with another variable", ("var",), ("var",))["var"]
        name = check_template(other.string("var"), other.where, "condition variable")
        return BasicCondition(variable, relation, None, name, node.where.location())
    text = check_template(_template_text(value), value.where, "condition value")
    return BasicCondition(variable, relation, text, None, node.where.location())


def _template_text(node: YamlNode) -> str:
    if node.is_sequence:
        texts = [_template_text(item) for item in node.sequence("a set")]
        return "[" + ", ".join(texts) + "]"
    text = node.text("a value")
    return "None" if text is None else text


def _outcome(node: YamlNode, kind: RuleKind) -> Outcome:
    weight_name = "util" if kind is RuleKind.UTILITY else "prob"
    fields = node.mapping("an outcome", (weight_name, *EFFECT_KEYS))
    weight_node = fields.get(weight_name)
    weight_text = weight_node.string(weight_name) if weight_node is not None else "1"
    where = weight_node.where if weight_node is not None else node.where
    weight, text = read_weight(weight_text, where, weight_name)
    effects: list[BasicEffect] = []
    for name, mode in EFFECT_KEYS.items():
        if name in fields:
            effects.extend(_effects(fields[name], mode))
    return Outcome(canonical_effects(effects), weight, text)


def _effects(node: YamlNode, mode: EffectMode) -> list[BasicEffect]:
    if mode is EffectMode.CLEAR:
        return [
            BasicEffect(check_template(item.string("clear"), item.where, "effect variable"), mode)
            for item in node.one_or_many()
        ]
    effects: list[BasicEffect] = []
    for name, key, value in node.entries(mode.value):
        variable = check_template(name, key.where, "effect variable")
        values = (
            value.sequence(mode.value)
            if value.is_sequence and mode is not EffectMode.SET
            else [value]
        )
        for item in values:
            text = check_template(_template_text(item), item.where, "effect value")
            effects.append(BasicEffect(variable, mode, text))
    return effects
