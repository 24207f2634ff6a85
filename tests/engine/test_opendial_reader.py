"""Reading OpenDial XML: every element and attribute, OpenDial's own domains, and bad domains."""

from pathlib import Path

import pytest
from domain_helpers import OPENDIAL, load_error, load_text, where, write

from kille.engine.distributions import Categorical, Dirichlet, Gaussian, Uniform
from kille.engine.domain import (
    TRUE,
    BasicCondition,
    BasicEffect,
    ComplexCondition,
    EffectMode,
    Location,
    NegatedCondition,
    Relation,
    RuleKind,
)
from kille.engine.expressions import Number, Parameter
from kille.engine.readers.opendial import read_opendial
from kille.engine.system import DialogueSystem
from kille.errors import EngineError


def test_reads_domain1_initial_state_and_models() -> None:
    domain = read_opendial(OPENDIAL / "domain1.xml")
    assert domain.name == "domain1"
    state = {spec.name: spec.distribution for spec in domain.initial_state}
    assert state["u_u"] == Categorical((("hello", 0.8),))
    assert state["var2"] == Categorical(
        (("here is value1", 0.5), ("and value2 is over there", 0.1), ("value3, finally", 0.4))
    )
    assert state["gaze"] == Gaussian(85.0, 40.0)
    assert [m.id for m in domain.models] == ["firstmodel", "model1", "model2", "model3", "model4"]
    assert domain.models[0].triggers == ("u_u",)


def test_default_rule_ids_count_unnamed_rules_per_file() -> None:
    domain = read_opendial(OPENDIAL / "domain1.xml")
    ids = [rule.id for model in domain.models for rule in model.rules]
    assert ids == ["rule1", "informgreet", "rule2", "localtest", "rule3", "addtest"] + [
        f"rule{n}" for n in range(4, 8)
    ]


def test_default_ids_skip_ids_given_explicitly(tmp_path: Path) -> None:
    domain = load_text(
        tmp_path,
        "d.xml",
        """
        <domain>
          <model trigger="a"><rule id="rule1"><case><effect><set var="b" value="c"/></effect>
          </case></rule><rule><case><effect><set var="b" value="d"/></effect></case></rule></model>
        </domain>
        """,
    )
    assert [rule.id for rule in domain.models[0].rules] == ["rule1", "rule2"]


def test_conditions_and_or_with_relations() -> None:
    domain = read_opendial(OPENDIAL / "domain1.xml")
    gaze_rule = domain.models[2].rules[0]
    first = gaze_rule.cases[0].condition
    assert isinstance(first, ComplexCondition) and first.operator == "and"
    assert [(c.relation, c.value) for c in first.conditions] == [  # type: ignore[union-attr]
        (Relation.GREATER, "80"),
        (Relation.LOWER, "100"),
    ]
    local = domain.models[3].rules[0]
    third = local.cases[2].condition
    assert isinstance(third, ComplexCondition) and third.operator == "or"
    assert third.conditions[0] == BasicCondition(
        "var1",
        Relation.UNEQUAL,
        "value1",
        location=third.conditions[0].location,  # type: ignore[union-attr]
    )


def test_effects_set_add_discard_clear_and_weights() -> None:
    domain1 = read_opendial(OPENDIAL / "domain1.xml")
    add_rule = domain1.models[4].rules[2]
    assert add_rule.cases[0].outcomes[0].effects == (
        BasicEffect("a_u3^1", EffectMode.SET, "Greet"),
        BasicEffect("a_u3", EffectMode.ADD, "a_u3^1"),
    )
    domain2 = read_opendial(OPENDIAL / "domain2.xml")
    predict = domain2.models[0].rules[0].cases[0]
    assert [o.weight for o in predict.outcomes] == [Number(0.9), Number(0.1)]
    assert predict.outcomes[1].effects == (BasicEffect("a_u^p", EffectMode.CLEAR),)
    negative = domain2.models[3].rules[1]
    assert negative.kind is RuleKind.UTILITY
    assert negative.cases[0].outcomes[0].effects == (
        BasicEffect("a_m", EffectMode.DISCARD, "Do({X})"),
    )
    assert negative.cases[0].outcomes[0].weight_text == "-5"


def test_effect_without_prob_has_probability_one_and_rule_kind_follows_util() -> None:
    domain = read_opendial(OPENDIAL / "domain1.xml")
    rule = domain.models[0].rules[0]
    assert rule.kind is RuleKind.PROBABILITY
    assert rule.cases[0].outcomes[0].weight == Number(1.0)
    assert rule.cases[0].outcomes[0].weight_text == "1"


def test_case_without_condition_always_holds_and_triggers_split_on_commas() -> None:
    domain = read_opendial(OPENDIAL / "domain2.xml")
    assert domain.models[1].triggers == ("start", "a_u2")
    step = read_opendial(OPENDIAL / "example-step-by-step_fixed.xml")
    assert step.models[1].rules[1].cases[0].condition == TRUE


def test_priorities_and_not_contains() -> None:
    priorities = read_opendial(OPENDIAL / "rulepriorities.xml")
    assert [rule.priority for rule in priorities.models[0].rules] == [1, 2]
    thesis = read_opendial(OPENDIAL / "thesistest2.xml")
    condition = thesis.models[0].rules[1].cases[0].condition
    assert isinstance(condition, BasicCondition)
    assert condition.relation is Relation.NOT_CONTAINS
    assert thesis.initial_state[0].distribution == Categorical(
        ((frozenset({"a1"}), 0.6), (frozenset({"a1", "a2"}), 0.4))
    )


@pytest.mark.parametrize("name", sorted(p.name for p in OPENDIAL.glob("*.xml")))
def test_every_opendial_domain_reads(name: str) -> None:
    domain = read_opendial(OPENDIAL / name)
    assert domain.models
    assert all(model.rules for model in domain.models)


FULL = """
<?xml version="1.0" encoding="UTF-8"?>
<domain xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <settings>
    <horizon>2</horizon>
    <discount>0.5</discount>
    <user>u_in</user>
    <system>u_out</system>
    <samples>500</samples>
    <none_prob>0.1</none_prob>
    <monitor>a_u,a_m</monitor>
  </settings>
  <initialstate>
    <variable id="start"><value>true</value></variable>
    <variable id="pos">
      <distrib type="gaussian"><mean>[1,2]</mean><variance>[3,4]</variance></distrib>
    </variable>
    <variable id="noise"><distrib type="uniform"><min>-1</min><max>1</max></distrib></variable>
  </initialstate>
  <parameters>
    <variable id="theta">
      <distrib type="dirichlet"><alpha>5</alpha><alpha>2</alpha></distrib>
    </variable>
    <variable id="w">
      <distrib type="gaussian"><mean>0.5</mean><variance>0.1</variance></distrib>
    </variable>
  </parameters>
  <model trigger="u_in" id="nlu" blocking="true" type="update">
    <rule id="direct" priority="3">
      <condition operator="not"><if var="u_in" value="stop" relation="contains"/></condition>
      <effect prob="theta[1]"><set var="a_u" value="Go"/></effect>
      <effect prob="0.2"/>
    </rule>
    <rule id="nested">
      <case>
        <condition>
          <or>
            <and>
              <if var="x" var2="y" relation="equal"/><if var="s" value="[a, b]" relation="!in"/>
            </and>
            <not><if var="n" value="3" relation="length"/></not>
            <neg>
              <if var="z" value="q" relation="unequal"/><if var="z" value="r" relation="in"/>
            </neg>
          </or>
        </condition>
        <effect>
          <add var="set_var" value="one"/>
          <remove var="old" value="v"/>
          <set var="copy" var2="x"/>
          <set var="gone"/>
          <set var="spaced" value="a   b"/>
        </effect>
      </case>
    </rule>
  </model>
  <model trigger="a_u">
    <rule id="choose">
      <case><effect util="w * 2"><set var="a_m" value="Do"/></effect></case>
    </rule>
  </model>
</domain>
"""


def test_settings_map_opendial_names_and_keep_unknown_ones(tmp_path: Path) -> None:
    domain = load_text(
        tmp_path, "full.xml", FULL.replace('<?xml version="1.0" encoding="UTF-8"?>\n', "")
    )
    assert dict(domain.settings) == {
        "grounding_cases": "all",
        "horizon": 2,
        "discount": 0.5,
        "user": "u_in",
        "system": "u_out",
        "sample_count": 500,
        "none_prob": 0.1,
        "monitor": "a_u,a_m",
    }


def test_distributions_and_parameters(tmp_path: Path) -> None:
    domain = load_text(tmp_path, "full.xml", FULL.lstrip())
    state = {spec.name: spec.distribution for spec in domain.initial_state}
    assert state == {
        "start": Categorical(((True, 1.0),)),
        "pos": Gaussian((1.0, 2.0), (3.0, 4.0)),
        "noise": Uniform(-1.0, 1.0),
    }
    parameters = {spec.name: spec.distribution for spec in domain.parameters}
    assert parameters == {"theta": Dirichlet((5.0, 2.0)), "w": Gaussian(0.5, 0.1)}


def test_model_attributes_and_rule_children_directly_under_rule(tmp_path: Path) -> None:
    domain = load_text(tmp_path, "full.xml", FULL.lstrip())
    nlu = domain.models[0]
    assert (nlu.id, nlu.triggers, nlu.blocking) == ("nlu", ("u_in",), True)
    direct = nlu.rules[0]
    assert direct.priority == 3
    (case,) = direct.cases
    assert case.condition == NegatedCondition(
        BasicCondition(
            "u_in", Relation.CONTAINS, "stop", location=Location(str(tmp_path / "full.xml"), 29, 33)
        )
    )
    assert case.outcomes[0].weight == Parameter("theta", 1)
    assert case.outcomes[0].weight_text == "theta[1]"
    assert case.outcomes[1].effects == ()  # the empty outcome
    assert domain.models[1].id == "model1"


def test_nested_conditions_word_relations_and_var2(tmp_path: Path) -> None:
    domain = load_text(tmp_path, "full.xml", FULL.lstrip())
    condition = domain.models[0].rules[1].cases[0].condition
    assert isinstance(condition, ComplexCondition) and condition.operator == "or"
    conjunction, negation, negated_and = condition.conditions
    assert isinstance(conjunction, ComplexCondition) and conjunction.operator == "and"
    equal, not_in = conjunction.conditions
    assert isinstance(equal, BasicCondition) and isinstance(not_in, BasicCondition)
    assert (equal.relation, equal.value, equal.other_variable) == (Relation.EQUAL, None, "y")
    assert (not_in.relation, not_in.value) == (Relation.NOT_IN, "[a, b]")
    assert isinstance(negation, NegatedCondition)
    assert negation.condition.relation is Relation.LENGTH  # type: ignore[union-attr]
    assert isinstance(negated_and, NegatedCondition)
    inner = negated_and.condition
    assert isinstance(inner, ComplexCondition)
    assert [c.relation for c in inner.conditions] == [Relation.UNEQUAL, Relation.IN]  # type: ignore[union-attr]


def test_add_remove_var2_and_valueless_set(tmp_path: Path) -> None:
    domain = load_text(tmp_path, "full.xml", FULL.lstrip())
    effects = domain.models[0].rules[1].cases[0].outcomes[0].effects
    assert effects == (
        BasicEffect("copy", EffectMode.SET, "{x}"),
        BasicEffect("old", EffectMode.SET, "v"),  # <remove> reads like <set>, as in OpenDial 1.4
        BasicEffect("spaced", EffectMode.SET, "a b"),  # whitespace collapsed, as in OpenDial
        BasicEffect("set_var", EffectMode.ADD, "one"),
        BasicEffect("gone", EffectMode.CLEAR),
    )


def test_utility_expression(tmp_path: Path) -> None:
    domain = load_text(tmp_path, "full.xml", FULL.lstrip())
    choose = domain.models[1].rules[0]
    assert choose.kind is RuleKind.UTILITY
    assert choose.cases[0].outcomes[0].weight_text == "w * 2"


def test_locations_name_file_line_and_column(tmp_path: Path) -> None:
    domain = load_text(tmp_path, "full.xml", FULL.lstrip())
    rule = domain.models[0].rules[1]
    assert rule.location == Location(str(tmp_path / "full.xml"), 33, 5)
    assert rule.cases[0].location.line == 34
    assert domain.parameters[0].location.line == 20


def test_imports_are_relative_merged_in_order_and_own_settings_win(tmp_path: Path) -> None:
    sub = tmp_path / "sub"
    sub.mkdir()
    write(
        sub,
        "nlu.xml",
        """
        <domain>
          <settings><horizon>3</horizon><discount>0.9</discount></settings>
          <initialstate><variable id="v"><value>old</value></variable></initialstate>
          <model trigger="u_u" id="imported">
            <rule><case><effect><set var="a" value="b"/></effect></case></rule>
          </model>
        </domain>
        """,
    )
    write(
        sub,
        "only_model.xml",
        """<model trigger="x" id="bare">
        <rule><case><effect><set var="y" value="z"/></effect></case></rule></model>""",
    )
    domain = load_text(
        tmp_path,
        "main.xml",
        """
        <domain>
          <settings><horizon>2</horizon></settings>
          <model trigger="a" id="first">
            <rule><case><effect><set var="c" value="d"/></effect></case></rule>
          </model>
          <import href="sub/nlu.xml"/>
          <import href="sub/only_model.xml"/>
          <initialstate><variable id="v"><value>new</value></variable></initialstate>
        </domain>
        """,
    )
    assert [m.id for m in domain.models] == ["first", "imported", "bare"]
    assert domain.settings["horizon"] == 2 and domain.settings["discount"] == 0.9
    assert domain.initial_state[0].distribution == Categorical((("new", 1.0),))
    assert [Path(p).name for p in domain.imports] == ["nlu.xml", "only_model.xml"]


RULE = '<domain><model trigger="a"><rule id="r">{}</rule></model></domain>'


def _rule_error(tmp_path: Path, body: str) -> tuple[str, tuple[object, ...]]:
    error = load_error(tmp_path, "bad.xml", RULE.format(body))
    return error.message, where(error)


def test_error_not_well_formed(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.xml", "<domain>\n  <model trigger='a'>\n</domain>")
    assert "not well-formed" in error.message
    assert where(error) == ("bad.xml", 3, 3, None)


def test_error_unknown_element(tmp_path: Path) -> None:
    message, place = _rule_error(tmp_path, '<case><effect><put var="x" value="y"/></effect></case>')
    assert "<put> is not allowed in <effect>" in message
    assert place == ("bad.xml", 1, 55, "r")


def test_error_unknown_attribute(tmp_path: Path) -> None:
    message, place = _rule_error(tmp_path, '<case><effect><set var="x" valeu="y"/></effect></case>')
    assert "unknown attribute 'valeu'" in message
    assert place == ("bad.xml", 1, 55, "r")


def test_error_unknown_relation(tmp_path: Path) -> None:
    body = '<case><condition><if var="x" value="y" relation="like"/></condition></case>'
    message, place = _rule_error(tmp_path, body)
    assert "unknown relation 'like'" in message
    assert place == ("bad.xml", 1, 58, "r")


def test_error_bad_template(tmp_path: Path) -> None:
    body = '<case><condition><if var="x" value="Want({X)"/></condition></case>'
    message, place = _rule_error(tmp_path, body)
    assert "bad condition value" in message and "Want({X)" in message
    assert place == ("bad.xml", 1, 58, "r")


def test_error_bad_expression(tmp_path: Path) -> None:
    message, place = _rule_error(
        tmp_path, '<case><effect prob="0.5 +"><set var="x" value="y"/></effect></case>'
    )
    assert "bad prob '0.5 +'" in message
    assert place == ("bad.xml", 1, 47, "r")


def test_error_probabilities_over_one(tmp_path: Path) -> None:
    body = (
        '<case><effect prob="0.7"><set var="x" value="y"/></effect>'
        '<effect prob="0.6"><set var="x" value="z"/></effect></case>'
    )
    message, place = _rule_error(tmp_path, body)
    assert "sum to 1.3" in message
    assert place == ("bad.xml", 1, 41, "r")


def test_error_single_probability_above_one(tmp_path: Path) -> None:
    message, place = _rule_error(
        tmp_path, '<case><effect prob="1.5"><set var="x" value="y"/></effect></case>'
    )
    assert "probability 1.5" in message and "not in [0, 1]" in message
    assert place == ("bad.xml", 1, 41, "r")


def test_error_mixing_prob_and_util(tmp_path: Path) -> None:
    body = (
        '<case><effect util="1"><set var="x" value="y"/></effect>'
        '<effect prob="0.5"><set var="x" value="z"/></effect></case>'
    )
    message, place = _rule_error(tmp_path, body)
    assert "mixes prob and util" in message
    assert place == ("bad.xml", 1, 97, "r")


def test_error_missing_import(tmp_path: Path) -> None:
    error = load_error(tmp_path, "main.xml", '<domain>\n  <import href="nowhere.xml"/>\n</domain>')
    assert "imported file 'nowhere.xml' not found" in error.message
    assert where(error) == ("main.xml", 2, 3, None)


def test_error_import_cycle(tmp_path: Path) -> None:
    write(tmp_path, "b.xml", '<domain>\n<import href="a.xml"/>\n</domain>')
    error = load_error(tmp_path, "a.xml", '<domain><import href="b.xml"/></domain>')
    assert "import cycle: a.xml -> b.xml -> a.xml" in error.message
    assert where(error) == ("b.xml", 2, 1, None)


def test_error_duplicate_rule_id(tmp_path: Path) -> None:
    text = (
        '<domain><model trigger="a" id="m">\n'
        '<rule id="r"><case><effect><set var="x" value="y"/></effect></case></rule>\n'
        '<rule id="r"><case><effect><set var="x" value="z"/></effect></case></rule>\n'
        "</model></domain>"
    )
    error = load_error(tmp_path, "bad.xml", text)
    assert "rule id 'r' is used twice in model 'm'" in error.message
    assert where(error) == ("bad.xml", 3, 1, "r")


def test_empty_model_rule_and_trigger_load_as_in_opendial(tmp_path: Path) -> None:
    text = (
        '<domain><model trigger="a" id="m"/>'
        '<model trigger="" id="n"><rule id="r"/></model></domain>'
    )
    domain = read_opendial(write(tmp_path, "empty.xml", text))
    assert [(m.id, m.triggers, len(m.rules)) for m in domain.models] == [
        ("m", ("a",), 0),
        ("n", (), 1),
    ]
    assert domain.models[1].rules[0].cases == ()


def test_error_model_without_trigger(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.xml", "<domain><model><rule/></model></domain>")
    assert "<model> needs a 'trigger' attribute" in error.message
    assert where(error) == ("bad.xml", 1, 9, None)


def test_error_condition_with_value_and_var2(tmp_path: Path) -> None:
    body = '<case><condition><if var="x" value="y" var2="z"/></condition></case>'
    message, place = _rule_error(tmp_path, body)
    assert "exactly one of 'value' and 'var2'" in message
    assert place == ("bad.xml", 1, 58, "r")


def test_error_initial_state_over_one(tmp_path: Path) -> None:
    text = (
        '<domain><initialstate>\n<variable id="v">'
        '<value prob="0.6">a</value><value prob="0.6">b</value>'
        "</variable>\n</initialstate></domain>"
    )
    error = load_error(tmp_path, "bad.xml", text)
    assert "variable 'v'" in error.message and "sum to 1.2" in error.message
    assert where(error) == ("bad.xml", 2, 1, None)


def test_error_unknown_distribution(tmp_path: Path) -> None:
    text = (
        '<domain><initialstate><variable id="v">'
        '<distrib type="poisson"/></variable></initialstate></domain>'
    )
    error = load_error(tmp_path, "bad.xml", text)
    assert "unknown distribution type 'poisson'" in error.message
    assert where(error) == ("bad.xml", 1, 40, None)


def test_error_bad_setting(tmp_path: Path) -> None:
    error = load_error(
        tmp_path, "bad.xml", "<domain><settings>\n<horizon>two</horizon></settings></domain>"
    )
    assert "setting 'horizon' must be an integer" in error.message
    assert where(error) == ("bad.xml", 2, 1, None)


def test_error_free_text(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.xml", "<domain>\n  hello\n</domain>")
    assert "free text 'hello' inside <domain>" in error.message
    assert where(error) == ("bad.xml", 1, 1, None)


def test_undeclared_parameter_loads_and_fails_when_read(tmp_path: Path) -> None:
    text = RULE.format('<case><effect prob="theta"><set var="x" value="y"/></effect></case>')
    system = DialogueSystem(read_opendial(write(tmp_path, "params.xml", text)))
    system.start()
    with pytest.raises(EngineError, match="parameter 'theta' has no numeric value") as caught:
        system.add_content("a", "go")
    assert caught.value.rule == "r"


def test_error_parameter_component_out_of_range(tmp_path: Path) -> None:
    text = (
        '<domain><parameters><variable id="theta"><distrib type="dirichlet"><alpha>1</alpha>'
        "<alpha>1</alpha></distrib></variable></parameters>"
        + RULE.format('<case><effect prob="theta[2]"><set var="x" value="y"/></effect></case>')[8:]
    )
    error = load_error(tmp_path, "bad.xml", text)
    assert "has 2 components, so index 2 does not exist" in error.message
    assert error.rule == "r"


def test_java_function_is_read_as_a_name_to_register(tmp_path: Path) -> None:
    text = (
        '<domain><function name="half">my.Half</function><model trigger="a"><rule id="r"><case>'
        '<effect prob="half(1)"><set var="x" value="y"/></effect></case></rule></model></domain>'
    )
    domain = read_opendial(write(tmp_path, "f.xml", text))
    system = DialogueSystem(domain, functions={"half": lambda v: v / 2})
    system.start()
    system.add_content("a", "go")
    assert system.query("x").prob("y") == pytest.approx(0.5)
    unregistered = DialogueSystem(domain)
    unregistered.start()
    with pytest.raises(EngineError, match="unknown function 'half'"):
        unregistered.add_content("a", "go")


def test_error_not_a_domain(tmp_path: Path) -> None:
    error = load_error(tmp_path, "bad.xml", "<dialogue/>")
    assert "<dialogue> is not an OpenDial domain element" in error.message
