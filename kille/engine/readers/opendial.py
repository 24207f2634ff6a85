"""Reading OpenDial 1.4 XML domains into the domain model.

Every element and attribute OpenDial's own readers accept is read here, with the same meaning;
anything else is an error that names the file, line, column and rule. Where kille reads a domain
differently from OpenDial 1.4, ``docs/domain-format.md`` says so.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

from kille.engine.distributions import Categorical, Dirichlet, Distribution, Gaussian, Uniform
from kille.engine.domain import (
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
from kille.engine.readers.validation import (
    IdAllocator,
    Where,
    canonical_effects,
    check_outcome_probabilities,
    check_probabilities,
    check_template,
    check_unique_rule_ids,
    coerce_setting,
    read_weight,
)
from kille.engine.readers.xml_nodes import XmlElement, parse_xml_file
from kille.engine.values import Value, parse_value, split_top_level

SETTING_NAMES = {
    "horizon": "horizon",
    "discount": "discount",
    "user": "user",
    "system": "system",
    "samples": "sample_count",
}
"""OpenDial setting names and the kille settings they set; other names are kept as text."""

RELATIONS = {
    "=": Relation.EQUAL,
    "equal": Relation.EQUAL,
    "!=": Relation.UNEQUAL,
    "unequal": Relation.UNEQUAL,
    "contains": Relation.CONTAINS,
    "!contains": Relation.NOT_CONTAINS,
    "in": Relation.IN,
    "!in": Relation.NOT_IN,
    "length": Relation.LENGTH,
    ">": Relation.GREATER,
    "<": Relation.LOWER,
}
"""The relations of ``<if relation=...>`` as OpenDial 1.4 spells them (case-insensitive)."""

_TOP_LEVEL = ("settings", "initialstate", "parameters", "model", "import", "function")
_CONDITION_TAGS = ("if", "or", "and", "not", "neg")
_EFFECT_TAGS = ("set", "add", "remove", "clear")
_NAMESPACE_ATTRIBUTE = re.compile(r"^(xmlns(:.*)?|xsi:.*)$")


def read_opendial(path: str | Path, *, chain: tuple[Path, ...] = ()) -> Domain:
    """Read an OpenDial XML domain, its imports merged in.

    Args:
        path: The XML file.
        chain: The files whose imports led here (for cycle detection); leave empty.

    Raises:
        DomainError: naming file, line, column (and rule) of the first problem found.
    """
    file = Path(path)
    root = parse_xml_file(file)
    return _FileReader(file, (*chain, file.resolve()), root).read()


class _FileReader:
    """Reads one XML file; imported files get their own reader."""

    def __init__(self, file: Path, chain: tuple[Path, ...], root: XmlElement) -> None:
        self.file = file
        self.chain = chain
        self.root = root
        self.model_ids = IdAllocator("model", _explicit_ids(root, "model"))
        self.rule_ids = IdAllocator("rule", _explicit_ids(root, "rule"))

    def read(self) -> Domain:
        parts = DomainParts()
        if self.root.tag == "domain":
            _check_attributes(self.root, set())
            for child in _children(self.root, _TOP_LEVEL):
                self.part(child, parts)
        elif self.root.tag in _TOP_LEVEL:
            self.part(self.root, parts)
        else:
            raise self.root.where.error(f"<{self.root.tag}> is not an OpenDial domain element")
        parts.own_settings.setdefault("grounding_cases", "all")  # OpenDial's rule outputs
        return parts.build(self.file.stem, self.file)

    def part(self, element: XmlElement, parts: DomainParts) -> None:
        if element.tag == "settings":
            parts.own_settings.update(_settings(element))
        elif element.tag == "initialstate":
            for spec in _state(element):
                parts.add_variable(spec)
        elif element.tag == "parameters":
            for spec in _state(element):
                parts.add_parameter(spec)
        elif element.tag == "model":
            parts.models.append(self.model(element))
        elif element.tag == "import":
            self.import_file(element, parts)
        else:
            _check_attributes(element, {"name"})
            _required(element, "name")  # a Java class: register a Python function of that name

    def import_file(self, element: XmlElement, parts: DomainParts) -> None:
        _check_attributes(element, {"href"})
        href = _required(element, "href")
        target = resolve_import(self.file, href, self.chain, element.where)
        parts.add_import(target, read_opendial(target, chain=self.chain))

    def model(self, element: XmlElement) -> Model:
        _check_attributes(element, {"trigger", "id", "blocking", "type", "name"})
        model_id = element.attribute("id") or self.model_ids.next()
        where = element.where
        triggers = tuple(
            check_template(t, where, "trigger")
            for t in split_top_level(_trigger(element), ",")
            if t
        )
        rules = tuple(self.rule(child) for child in _children(element, ("rule",)))
        check_unique_rule_ids(rules, model_id)
        blocking = _boolean(element, "blocking", False)
        return Model(model_id, triggers, rules, blocking, where.location())

    def rule(self, element: XmlElement) -> Rule:
        rule_id = element.attribute("id") or self.rule_ids.next()
        where = element.where.in_rule(rule_id)
        _check_attributes(element, {"id", "priority"}, where)
        priority = _integer(element, "priority", 1, where)
        kind = _rule_kind(element, where)
        children = _children(element, ("case", "condition", "effect"), where)
        if all(child.tag == "case" for child in children):
            cases = tuple(_case(child, kind, where) for child in children)
        elif any(child.tag == "case" for child in children):
            raise where.error("a rule holds <case> elements or one case's children, not both")
        else:
            cases = (_case(element, kind, where),)
        return Rule(rule_id, kind, cases, priority, where.location())


def _explicit_ids(root: XmlElement, tag: str) -> set[str]:
    return {e.attributes["id"] for e in _descendants(root) if e.tag == tag and "id" in e.attributes}


def _descendants(element: XmlElement) -> Iterator[XmlElement]:
    yield element
    for child in element.children:
        yield from _descendants(child)


def _children(
    element: XmlElement, allowed: tuple[str, ...], where: Where | None = None
) -> tuple[XmlElement, ...]:
    place = where or element.where
    if element.text.strip():
        raise place.error(f"free text '{element.text.strip()[:30]}' inside <{element.tag}>")
    for child in element.children:
        if child.tag not in allowed:
            known = ", ".join(f"<{t}>" for t in allowed)
            raise _at(child, place).error(
                f"<{child.tag}> is not allowed in <{element.tag}> ({known})"
            )
    return element.children


def _at(element: XmlElement, enclosing: Where) -> Where:
    if enclosing.rule is None:
        return element.where
    return element.where.in_rule(enclosing.rule)


def _check_attributes(element: XmlElement, allowed: set[str], where: Where | None = None) -> None:
    for name in element.attributes:
        if name not in allowed and not _NAMESPACE_ATTRIBUTE.match(name):
            known = ", ".join(sorted(allowed)) or "none"
            place = _at(element, where) if where else element.where
            raise place.error(f"unknown attribute '{name}' on <{element.tag}> (known: {known})")


def _required(element: XmlElement, name: str, where: Where | None = None) -> str:
    value = element.attribute(name)
    if value is None or not value.strip():
        place = _at(element, where) if where else element.where
        raise place.error(f"<{element.tag}> needs a '{name}' attribute")
    return value.strip()


def _trigger(element: XmlElement) -> str:
    """The trigger attribute: required, but it may be empty (a model that never fires)."""
    value = element.attribute("trigger")
    if value is None:
        raise element.where.error("<model> needs a 'trigger' attribute")
    return value.strip()


def _boolean(element: XmlElement, name: str, default: bool, where: Where | None = None) -> bool:
    raw = element.attribute(name)
    if raw is None:
        return default
    if raw.strip().lower() not in ("true", "false"):
        place = where or element.where
        raise place.error(f"attribute '{name}' must be true or false, not '{raw}'")
    return raw.strip().lower() == "true"


def _integer(element: XmlElement, name: str, default: int, where: Where) -> int:
    raw = element.attribute(name)
    if raw is None:
        return default
    try:
        return int(raw.strip())
    except ValueError:
        raise where.error(f"attribute '{name}' must be an integer, not '{raw}'") from None


def _settings(element: XmlElement) -> dict[str, object]:
    settings: dict[str, object] = {}
    for child in element.children:
        if child.children:
            raise child.where.error(f"setting <{child.tag}> must hold text only")
        name = SETTING_NAMES.get(child.tag.lower(), child.tag)
        settings[name] = coerce_setting(name, child.text, child.where)
    return settings


def _state(element: XmlElement) -> list[VariableSpec]:
    return [_variable(child) for child in _children(element, ("variable",))]


def _variable(element: XmlElement) -> VariableSpec:
    _check_attributes(element, {"id"})
    name = _required(element, "id")
    allowed = ("value", "distrib", "feature")  # OpenDial 1.4 ignores the old <feature>
    children = tuple(c for c in _children(element, allowed) if c.tag != "feature")
    tags = {child.tag for child in children}
    if not children:
        raise element.where.error(f"variable '{name}' has neither <value> nor <distrib>")
    if len(tags) > 1 or (tags == {"distrib"} and len(children) > 1):
        raise element.where.error(f"variable '{name}' mixes several <distrib> or <value> kinds")
    if tags == {"distrib"}:
        distribution: Distribution = _density(children[0])
    else:
        distribution = _table(children, name, element.where)
    return VariableSpec(name, distribution, element.where.location())


def _table(values: tuple[XmlElement, ...], name: str, where: Where) -> Categorical:
    table: dict[Value, float] = {}
    for child in values:
        _check_attributes(child, {"prob"})
        if child.children or not child.text.strip():
            raise child.where.error(f"a <value> of variable '{name}' must hold a value as text")
        value = parse_value(child.text.strip())
        if value in table:
            raise child.where.error(f"value '{child.text.strip()}' is listed twice for '{name}'")
        table[value] = _probability(child)
    check_probabilities(table.values(), where, f"variable '{name}'")
    return Categorical(tuple(table.items()))


def _probability(element: XmlElement) -> float:
    raw = element.attribute("prob")
    if raw is None:
        return 1.0
    try:
        return float(raw)
    except ValueError:
        raise element.where.error(f"probability '{raw}' is not a number") from None


def _density(element: XmlElement) -> Distribution:
    _check_attributes(element, {"type"})
    kind = _required(element, "type").lower()
    if kind == "gaussian":
        fields = _density_fields(element, ("mean", "variance"))
        mean, variance = _numbers(fields["mean"]), _numbers(fields["variance"])
        if len(mean) != len(variance):
            raise element.where.error("gaussian mean and variance differ in length")
        if len(mean) == 1:
            return Gaussian(mean[0], variance[0])
        return Gaussian(mean, variance)
    if kind == "uniform":
        fields = _density_fields(element, ("min", "max"))
        return Uniform(_number(fields["min"]), _number(fields["max"]))
    if kind == "dirichlet":
        alphas = [child for child in _children(element, ("alpha",))]
        if not alphas:
            raise element.where.error("a dirichlet needs at least one <alpha>")
        return Dirichlet(tuple(_number(alpha) for alpha in alphas))
    raise element.where.error(f"unknown distribution type '{kind}' (gaussian, uniform, dirichlet)")


def _density_fields(element: XmlElement, names: tuple[str, str]) -> dict[str, XmlElement]:
    fields = {child.tag: child for child in _children(element, names)}
    for name in names:
        if name not in fields:
            raise element.where.error(f"a {element.attributes['type']} needs <{name}>")
    return fields


def _number(element: XmlElement) -> float:
    try:
        return float(element.text.strip())
    except ValueError:
        raise element.where.error(f"<{element.tag}> must hold a number") from None


def _numbers(element: XmlElement) -> tuple[float, ...]:
    text = element.text.strip()
    if not (text.startswith("[") and text.endswith("]")):
        return (_number(element),)
    try:
        return tuple(float(part) for part in text[1:-1].split(","))
    except ValueError:
        raise element.where.error(f"<{element.tag}> must hold a number or [numbers]") from None


def _rule_kind(element: XmlElement, where: Where) -> RuleKind:
    effects = [e for e in _descendants(element) if e.tag == "effect"]
    utility = [e for e in effects if "util" in e.attributes]
    if not utility:
        return RuleKind.PROBABILITY
    for effect in effects:
        if "prob" in effect.attributes or "util" not in effect.attributes:
            raise _at(effect, where).error(
                "a rule mixes prob and util: every <effect> of a utility rule needs util="
            )
    return RuleKind.UTILITY


def _case(element: XmlElement, kind: RuleKind, rule_where: Where) -> Case:
    where = _at(element, rule_where)
    if element.tag == "case":
        _check_attributes(element, set(), where)
    children = _children(element, ("condition", "effect"), where)
    conditions = [child for child in children if child.tag == "condition"]
    if len(conditions) > 1:
        raise _at(conditions[1], where).error("a case has at most one <condition>")
    condition = _condition(conditions[0], where) if conditions else TRUE
    outcomes = tuple(_outcome(child, kind, where) for child in children if child.tag == "effect")
    if kind is RuleKind.PROBABILITY:
        check_outcome_probabilities(outcomes, where)
    return Case(condition, outcomes, where.location())


def _condition(element: XmlElement, rule_where: Where) -> Condition:
    where = _at(element, rule_where)
    _check_attributes(element, {"operator"}, where)
    parts = [_subcondition(child, where) for child in _children(element, _CONDITION_TAGS, where)]
    operator = (element.attribute("operator") or "and").strip().lower()
    if operator not in ("and", "or", "not", "neg"):
        raise where.error(f"unknown operator '{operator}' (and, or, not)")
    if not parts:
        return TRUE
    if operator in ("not", "neg"):
        return NegatedCondition(_conjunction(parts))
    if len(parts) == 1:
        return parts[0]
    return ComplexCondition("or" if operator == "or" else "and", tuple(parts))


def _conjunction(parts: list[Condition]) -> Condition:
    return parts[0] if len(parts) == 1 else ComplexCondition("and", tuple(parts))


def _subcondition(element: XmlElement, rule_where: Where) -> Condition:
    where = _at(element, rule_where)
    if element.tag == "if":
        return _basic_condition(element, where)
    _check_attributes(element, set(), where)
    parts = [_subcondition(child, where) for child in _children(element, _CONDITION_TAGS, where)]
    if element.tag in ("or", "and"):
        return ComplexCondition("or" if element.tag == "or" else "and", tuple(parts))
    if not parts:
        raise where.error(f"<{element.tag}> negates nothing")
    return NegatedCondition(_conjunction(parts))


def _basic_condition(element: XmlElement, where: Where) -> BasicCondition:
    _check_attributes(element, {"var", "value", "var2", "relation"}, where)
    variable = check_template(_required(element, "var", where), where, "condition variable")
    relation = _relation(element, where)
    value, other = element.attribute("value"), element.attribute("var2")
    if (value is None) == (other is None):
        raise where.error("an <if> needs exactly one of 'value' and 'var2'")
    if other is not None:
        other = check_template(other.strip(), where, "condition var2")
    else:
        assert value is not None
        check_template(value, where, "condition value")
    return BasicCondition(variable, relation, value, other, where.location())


def _relation(element: XmlElement, where: Where) -> Relation:
    raw = element.attribute("relation")
    if raw is None:
        return Relation.EQUAL
    relation = RELATIONS.get(raw.strip().lower())
    if relation is None:
        known = ", ".join(RELATIONS)
        raise where.error(f"unknown relation '{raw}' (known: {known})")
    return relation


def _outcome(element: XmlElement, kind: RuleKind, rule_where: Where) -> Outcome:
    where = _at(element, rule_where)
    weight_name = "util" if kind is RuleKind.UTILITY else "prob"
    _check_attributes(element, {weight_name}, where)
    weight, text = read_weight(element.attribute(weight_name) or "1", where, weight_name)
    effects = (_effect(child, where) for child in _children(element, _EFFECT_TAGS, where))
    return Outcome(canonical_effects(effects), weight, text)


def _effect(element: XmlElement, rule_where: Where) -> BasicEffect:
    where = _at(element, rule_where)
    _check_attributes(element, {"var", "value", "var2", "relation", "exclusive"}, where)
    variable = check_template(_required(element, "var", where), where, "effect variable")
    value = _effect_value(element, where)
    mode = _effect_mode(element, where)
    if mode is EffectMode.SET and value is None:
        mode = EffectMode.CLEAR
    if mode is EffectMode.CLEAR:
        return BasicEffect(variable, EffectMode.CLEAR)
    return BasicEffect(variable, mode, check_template(value or "None", where, "effect value"))


def _effect_value(element: XmlElement, where: Where) -> str | None:
    value, other = element.attribute("value"), element.attribute("var2")
    if value is not None and other is not None:
        raise where.error(f"<{element.tag}> takes one of 'value' and 'var2', not both")
    if value is not None:
        return re.sub(r"\s+", " ", value)
    if other is not None:
        return "{" + other.strip() + "}"
    return None


def _effect_mode(element: XmlElement, where: Where) -> EffectMode:
    if element.tag == "clear":
        return EffectMode.CLEAR
    if element.attribute("relation") is not None and _relation(element, where) is Relation.UNEQUAL:
        return EffectMode.DISCARD
    if element.tag == "add" or not _boolean(element, "exclusive", True, where):
        return EffectMode.ADD
    return EffectMode.SET
