"""Loading YAML domains: every key, imports, dispatch on the suffix, and one test per error kind."""

import math
from pathlib import Path

import pytest
from domain_helpers import OPENDIAL, load_error, load_text, where, write

from kille.engine.distributions import Categorical, Dirichlet, Gaussian, Uniform
from kille.engine.domain import (
    TRUE,
    BasicCondition,
    BasicEffect,
    ComplexCondition,
    Domain,
    EffectMode,
    Location,
    NegatedCondition,
    Relation,
    RuleKind,
)
from kille.engine.expressions import Binary, Number, Parameter, evaluate
from kille.engine.readers.loader import RELATION_KEYS, load_domain
from kille.errors import DomainError

FULL = """
version: 1
name: step-by-step
settings:
  horizon: 2
  none_prob: 0.05
  user: u_in
  extra: {monitor: "a_u,a_m"}
initial_state:
  u_in: {hello: 0.8}
  start: true
  count: 3
  objects: [cup, box]
  gaze: {gaussian: {mean: 85, variance: 40}}
  pos: {gaussian: {mean: [1, 2], variance: [3, 4]}}
  noise: {uniform: {min: -1, max: 1}}
parameters:
  theta: {dirichlet: [5, 2]}
  w: {gaussian: {mean: 0.5, variance: 0.1}}
models:
  - id: nlu
    trigger: [u_in, "pred({Y})"]
    blocking: true
    rules:
      - id: movement
        priority: 2
        cases:
          - if: {var: u_in, contains: "move * left"}
            then: {set: {a_u: Request(Left)}}
          - if: {any: [{var: i_u, equals: "Want({X})"}, {not: {var: x, in: [a, b]}}]}
            then:
              - {prob: 0.7, set: {i_u: Inform, "obj(i_u)": Greet}}
              - {prob: "theta[1]", clear: [a_u^p, b]}
          - then: []
      - if: [{var: a, greater: 1}, {var: b, less: 2}, {var: c, length: 3}]
        then: {}
  - trigger: "a_u, b_u"
    rules:
      - id: negative
        then: {util: -0.5, set: {a_m: "Move(*)"}}
      - id: both
        if:
          all: [{var: a, not_equals: {var: b}}, {var: s, not_contains: x}, {var: s, not_in: [q]}]
        then: {util: "w * 2", add: {s: [one, two], t: three}, discard: {a_m: Do}, clear: z}
"""


@pytest.fixture()
def full(tmp_path: Path) -> Domain:
    return load_text(tmp_path, "full.yaml", FULL)


def test_name_and_settings(full: Domain) -> None:
    assert full.name == "step-by-step"
    assert dict(full.settings) == {
        "horizon": 2,
        "none_prob": 0.05,
        "user": "u_in",
        "monitor": "a_u,a_m",
    }


def test_name_defaults_to_the_file_stem(tmp_path: Path) -> None:
    assert load_text(tmp_path, "greeting.yml", "models: []").name == "greeting"


def test_initial_state_forms(full: Domain) -> None:
    state = {spec.name: spec.distribution for spec in full.initial_state}
    assert state == {
        "u_in": Categorical((("hello", 0.8),)),
        "start": Categorical(((True, 1.0),)),
        "count": Categorical(((3.0, 1.0),)),
        "objects": Categorical(((frozenset({"cup", "box"}), 1.0),)),
        "gaze": Gaussian(85.0, 40.0),
        "pos": Gaussian((1.0, 2.0), (3.0, 4.0)),
        "noise": Uniform(-1.0, 1.0),
    }


def test_parameters(full: Domain) -> None:
    parameters = {spec.name: spec.distribution for spec in full.parameters}
    assert parameters == {"theta": Dirichlet((5.0, 2.0)), "w": Gaussian(0.5, 0.1)}


def test_model_keys_and_default_ids(full: Domain) -> None:
    nlu, second = full.models
    assert (nlu.id, nlu.triggers, nlu.blocking) == ("nlu", ("u_in", "pred({Y})"), True)
    assert (second.id, second.triggers, second.blocking) == ("model1", ("a_u", "b_u"), False)
    assert [rule.id for rule in nlu.rules] == ["movement", "rule1"]


def test_rule_cases_conditions_and_outcomes(full: Domain) -> None:
    movement = full.models[0].rules[0]
    assert (movement.kind, movement.priority, len(movement.cases)) == (
        RuleKind.PROBABILITY,
        2,
        3,
    )
    first, second, third = movement.cases
    assert first.condition == BasicCondition(
        "u_in",
        Relation.CONTAINS,
        "move * left",
        location=first.condition.location,  # type: ignore[union-attr]
    )
    assert first.outcomes[0].effects == (BasicEffect("a_u", EffectMode.SET, "Request(Left)"),)
    assert first.outcomes[0].weight == Number(1.0)
    disjunction = second.condition
    assert isinstance(disjunction, ComplexCondition) and disjunction.operator == "or"
    negation = disjunction.conditions[1]
    assert isinstance(negation, NegatedCondition)
    assert negation.condition.value == "[a, b]"  # type: ignore[union-attr]
    likely, parametric = second.outcomes
    assert likely.effects == (
        BasicEffect("i_u", EffectMode.SET, "Inform"),
        BasicEffect("obj(i_u)", EffectMode.SET, "Greet"),
    )
    assert (parametric.weight, parametric.weight_text) == (Parameter("theta", 1), "theta[1]")
    assert parametric.effects == (
        BasicEffect("a_u^p", EffectMode.CLEAR),
        BasicEffect("b", EffectMode.CLEAR),
    )
    assert third.condition == TRUE and third.outcomes == ()


def test_a_list_of_conditions_is_a_conjunction_and_empty_then_mapping_is_empty_outcome(
    full: Domain,
) -> None:
    rule = full.models[0].rules[1]
    condition = rule.cases[0].condition
    assert isinstance(condition, ComplexCondition) and condition.operator == "and"
    assert [c.relation for c in condition.conditions] == [  # type: ignore[union-attr]
        Relation.GREATER,
        Relation.LOWER,
        Relation.LENGTH,
    ]
    (outcome,) = rule.cases[0].outcomes
    assert outcome.effects == () and outcome.weight == Number(1.0)


def test_utility_rules_effects_and_variable_comparison(full: Domain) -> None:
    negative, both = full.models[1].rules
    assert negative.kind is RuleKind.UTILITY
    assert negative.cases[0].outcomes[0].weight == Number(-0.5)
    condition = both.cases[0].condition
    assert isinstance(condition, ComplexCondition)
    unequal, not_contains, not_in = condition.conditions
    assert isinstance(unequal, BasicCondition)
    assert (unequal.relation, unequal.value, unequal.other_variable) == (
        Relation.UNEQUAL,
        None,
        "b",
    )
    assert not_contains.relation is Relation.NOT_CONTAINS  # type: ignore[union-attr]
    assert not_in.relation is Relation.NOT_IN  # type: ignore[union-attr]
    (outcome,) = both.cases[0].outcomes
    assert outcome.weight == Binary("*", Parameter("w"), Number(2.0))
    assert outcome.effects == (
        BasicEffect("s", EffectMode.ADD, "one"),
        BasicEffect("s", EffectMode.ADD, "two"),
        BasicEffect("t", EffectMode.ADD, "three"),
        BasicEffect("a_m", EffectMode.DISCARD, "Do"),
        BasicEffect("z", EffectMode.CLEAR),
    )


def test_every_relation_key(tmp_path: Path) -> None:
    rules = "\n".join(
        f"      - {{id: r{i}, if: {{var: x, {key}: v}}, then: {{set: {{y: z}}}}}}"
        for i, key in enumerate(RELATION_KEYS)
    )
    domain = load_text(tmp_path, "d.yaml", f"models:\n  - trigger: x\n    rules:\n{rules}\n")
    relations = [rule.cases[0].condition.relation for rule in domain.models[0].rules]  # type: ignore[union-attr]
    assert relations == list(RELATION_KEYS.values())


def test_yaml_scalars_become_domain_text(tmp_path: Path) -> None:
    domain = load_text(
        tmp_path,
        "d.yaml",
        """
        models:
          - trigger: x
            rules:
              - if: {var: x, equals: true}
                then: {set: {a: 1.0, b: null, c: [p, q], d: 2.50}}
        """,
    )
    case = domain.models[0].rules[0].cases[0]
    assert case.condition.value == "true"  # type: ignore[union-attr]
    assert case.outcomes[0].effects == (
        BasicEffect("a", EffectMode.SET, "1"),
        BasicEffect("b", EffectMode.SET, "None"),
        BasicEffect("c", EffectMode.SET, "[p, q]"),
        BasicEffect("d", EffectMode.SET, "2.5"),
    )


def test_locations_name_file_line_and_column(full: Domain) -> None:
    rule = full.models[0].rules[0]
    assert rule.location == Location(full.path, 24, 9)
    assert rule.cases[1].location == Location(full.path, 29, 13)
    assert full.initial_state[0].location == Location(full.path, 9, 3)


def test_dispatch_on_suffix_reads_xml_too() -> None:
    assert load_domain(OPENDIAL / "domain3.xml").models[0].rules[1].id == "negrule"


def test_imports_relative_in_order_with_own_settings_winning(tmp_path: Path) -> None:
    (tmp_path / "parts").mkdir()
    write(
        tmp_path / "parts",
        "nlu.yaml",
        """
        settings: {horizon: 3, discount: 0.5}
        initial_state: {v: old, w: kept}
        models:
          - {id: imported, trigger: u_u, rules: [{then: {set: {a: b}}}]}
        """,
    )
    domain = load_text(
        tmp_path,
        "main.yaml",
        """
        imports: [parts/nlu.yaml, ../opendial_copy/domain4.xml]
        settings: {horizon: 2}
        initial_state: {v: new}
        models:
          - {id: own, trigger: a, rules: [{then: {set: {c: d}}}]}
        """.replace("../opendial_copy/domain4.xml", str(OPENDIAL / "domain4.xml")),
    )
    assert [m.id for m in domain.models] == ["imported", "model1", "own"]
    # the OpenDial file brings OpenDial's rule outputs along (grounding_cases: all)
    assert dict(domain.settings) == {"horizon": 2, "discount": 0.5, "grounding_cases": "all"}
    state = {spec.name: spec.distribution for spec in domain.initial_state}
    assert state["v"] == Categorical((("new", 1.0),))
    assert state["w"] == Categorical((("kept", 1.0),))
    assert "test" in state
    assert [Path(p).name for p in domain.imports] == ["nlu.yaml", "domain4.xml"]


def test_a_single_import_may_be_a_string(tmp_path: Path) -> None:
    write(tmp_path, "part.yaml", "models: [{id: m, trigger: a, rules: [{then: {}}]}]")
    assert load_text(tmp_path, "main.yaml", "imports: part.yaml").models[0].id == "m"


MODEL = """
models:
  - id: m
    trigger: x
    rules:
      - id: r
{}
"""


def _rule_error(tmp_path: Path, body: str) -> DomainError:
    indented = "\n".join("        " + line for line in body.strip("\n").splitlines())
    return load_error(tmp_path, "bad.yaml", MODEL.format(indented))


def test_error_not_yaml(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.yaml", "models: [\n  {id: m\n")
    assert "not valid YAML" in error.message
    assert error.path is not None and error.line is not None and error.column is not None


def test_error_empty_file(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.yaml", "# nothing\n")
    assert "holds no YAML document" in error.message


def test_error_unknown_key(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "then: {set: {a: b}}\npriorty: 2")
    assert "unknown key 'priorty' in a rule" in error.message
    assert where(error) == ("bad.yaml", 7, 9, "r")


def test_error_unknown_top_level_key(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.yaml", "name: x\nmodel: []\n")
    assert "unknown key 'model' in the domain" in error.message
    assert where(error) == ("bad.yaml", 2, 1, None)


def test_error_unknown_setting(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.yaml", "settings:\n  none_porb: 0.1\n")
    assert "unknown key 'none_porb' in settings" in error.message
    assert where(error) == ("bad.yaml", 2, 3, None)


def test_error_wrong_type(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "priority: high\nthen: {}")
    assert "priority must be an integer" in error.message
    assert where(error) == ("bad.yaml", 6, 19, "r")


def test_error_wrong_type_of_setting(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.yaml", "settings: {horizon: 1.5}\n")
    assert "setting 'horizon' must be an integer" in error.message
    assert where(error) == ("bad.yaml", 1, 21, None)


def test_error_probabilities_over_one(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "then: [{prob: 0.7, set: {a: b}}, {prob: 0.4, set: {a: c}}]")
    assert "sum to 1.1, more than 1" in error.message
    assert where(error) == ("bad.yaml", 5, 9, "r")


def test_error_negative_probability(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "then: {prob: -0.2, set: {a: b}}")
    assert "probability -0.2 of this case's outcomes is not in [0, 1]" in error.message
    assert error.rule == "r"


def test_error_initial_state_over_one(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.yaml", "initial_state:\n  v: {a: 0.7, b: 0.5}\n")
    assert "the probabilities of variable 'v' sum to 1.2" in error.message
    assert where(error) == ("bad.yaml", 2, 6, None)


def test_error_unknown_relation(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "if: {var: x, resembles: y}\nthen: {}")
    assert "unknown relation 'resembles'" in error.message
    assert where(error) == ("bad.yaml", 6, 22, "r")


def test_error_unparseable_template(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, 'then: {set: {a: "Ask({X)"}}')
    assert "bad effect value" in error.message and "Ask({X)" in error.message
    assert where(error) == ("bad.yaml", 6, 25, "r")


def test_error_bad_expression(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, 'then: {prob: "0.5 * * theta", set: {a: b}}')
    assert "bad prob '0.5 * * theta'" in error.message
    assert where(error) == ("bad.yaml", 6, 22, "r")


def test_error_missing_import(tmp_path: Path) -> None:
    error = load_error(tmp_path, "main.yaml", "name: x\nimports: [gone.yaml]\n")
    assert "imported file 'gone.yaml' not found" in error.message
    assert where(error) == ("main.yaml", 2, 11, None)


def test_error_import_cycle(tmp_path: Path) -> None:
    write(tmp_path, "b.yaml", "imports:\n  - a.yaml\n")
    error = load_error(tmp_path, "a.yaml", "imports: [b.yaml]\n")
    assert "import cycle: a.yaml -> b.yaml -> a.yaml" in error.message
    assert where(error) == ("b.yaml", 2, 5, None)


def test_error_duplicate_rule_id(tmp_path: Path) -> None:
    error = load_error(
        tmp_path, "bad.yaml", MODEL.format("        then: {}\n      - {id: r, then: {}}")
    )
    assert "rule id 'r' is used twice in model 'm'" in error.message
    assert where(error) == ("bad.yaml", 7, 9, "r")


def test_empty_model_and_rule_load_as_in_opendial(tmp_path: Path) -> None:
    text = (
        "models:\n  - {id: m, trigger: x, rules: []}\n"
        "  - {id: n, trigger: [], rules: [{id: r, cases: []}]}\n"
    )
    domain = load_domain(write(tmp_path, "empty.yaml", text))
    assert [(m.id, m.triggers, len(m.rules)) for m in domain.models] == [
        ("m", ("x",), 0),
        ("n", (), 1),
    ]
    assert domain.models[1].rules[0].cases == ()


def test_error_mixing_prob_and_util(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "then: [{util: 1, set: {a: b}}, {prob: 0.5, set: {a: c}}]")
    assert "mixes prob and util" in error.message
    assert where(error) == ("bad.yaml", 6, 40, "r")


def test_error_missing_trigger(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.yaml", "models:\n  - {id: m, rules: [{then: {}}]}\n")
    assert "a model needs the key 'trigger'" in error.message
    assert where(error) == ("bad.yaml", 2, 5, None)


def test_error_rule_without_then(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "if: {var: x, equals: y}")
    assert "a rule needs 'cases' or 'then'" in error.message
    assert error.rule == "r"


def test_error_repeated_key(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "then: {set: {a: b}, set: {a: c}}")
    assert "key 'set' appears twice" in error.message
    assert where(error) == ("bad.yaml", 6, 29, "r")


def test_error_python_tag_is_refused(tmp_path: Path) -> None:
    error = _rule_error(tmp_path, "then: {set: {a: !!python/name:os.system x}}")
    assert "unsupported YAML tag" in error.message
    assert error.rule == "r"


def test_error_unknown_format_version(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.yaml", "version: 2\n")
    assert "unknown format version" in error.message
    assert where(error) == ("bad.yaml", 1, 10, None)


def test_error_unknown_file_type(tmp_path: Path) -> None:
    with pytest.raises(DomainError, match="unknown domain file type '.json'"):
        load_domain(write(tmp_path, "d.json", "{}"))


def test_error_missing_file(tmp_path: Path) -> None:
    with pytest.raises(DomainError, match="no such domain file"):
        load_domain(tmp_path / "absent.yaml")


def test_default_rule_ids_skip_ids_given_explicitly(tmp_path: Path) -> None:
    domain = load_text(
        tmp_path,
        "d.yaml",
        """
        models:
          - trigger: x
            rules: [{then: {}}, {id: rule1, then: {}}, {then: {}}]
          - {id: model1, trigger: y, rules: [{then: {}}]}
        """,
    )
    assert [m.id for m in domain.models] == ["model2", "model1"]
    assert [r.id for m in domain.models for r in m.rules] == ["rule2", "rule1", "rule3", "rule4"]


def test_expression_functions_and_constants_load(tmp_path: Path) -> None:
    body = 'then: {prob: "exp(-1/(2+pi))^2 % 1 + abs(-0.1)", set: {a: b}}'
    text = MODEL.format("        " + body)
    domain = load_domain(write(tmp_path, "arith.yaml", text))
    weight = domain.models[0].rules[0].cases[0].outcomes[0].weight
    assert evaluate(weight, {}) == pytest.approx((math.exp(-1 / (2 + math.pi)) ** 2) % 1 + 0.1)


def test_undeclared_parameter_loads(tmp_path: Path) -> None:
    domain = load_domain(write(tmp_path, "p.yaml", MODEL.format("        then: {prob: alpha}")))
    assert domain.models[0].rules[0].cases[0].outcomes[0].weight == Parameter("alpha")
