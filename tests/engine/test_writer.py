"""Writing domains as YAML: every OpenDial domain converts and reads back as the same domain."""

import tempfile
from pathlib import Path

import pytest
import yaml
from domain_helpers import OPENDIAL, load_text, write
from hypothesis import given, settings
from hypothesis import strategies as st
from test_loader import FULL as FULL_YAML
from test_opendial_reader import FULL as FULL_XML

from kille.engine.domain import (
    TRUE,
    BasicCondition,
    BasicEffect,
    Case,
    Domain,
    EffectMode,
    Model,
    Outcome,
    Relation,
    Rule,
    RuleKind,
)
from kille.engine.expressions import Number
from kille.engine.readers.loader import load_domain
from kille.engine.writers.domain_compare import comparable, same_domain
from kille.engine.writers.writer import write_yaml


def _round_trip(domain: Domain, directory: Path) -> Domain:
    return load_domain(write(directory, "converted.yaml", write_yaml(domain)))


@pytest.mark.parametrize("name", sorted(p.name for p in OPENDIAL.glob("*.xml")))
def test_every_opendial_domain_converts_to_an_equal_yaml_domain(name: str, tmp_path: Path) -> None:
    original = load_domain(OPENDIAL / name)
    converted = _round_trip(original, tmp_path)
    assert comparable(converted) == comparable(original)


def test_full_xml_domain_round_trips(tmp_path: Path) -> None:
    original = load_text(tmp_path, "full.xml", FULL_XML.lstrip())
    assert same_domain(_round_trip(original, tmp_path), original)


def test_full_yaml_domain_round_trips_and_writing_is_stable(tmp_path: Path) -> None:
    original = load_text(tmp_path, "full.yaml", FULL_YAML)
    text = write_yaml(original)
    again = load_domain(write(tmp_path, "again.yaml", text))
    assert same_domain(again, original)
    assert write_yaml(again) == text


def test_written_yaml_reads_like_a_hand_written_domain() -> None:
    text = write_yaml(load_domain(OPENDIAL / "example-step-by-step_fixed.xml"))
    assert text.startswith(
        "version: 1\nname: example-step-by-step_fixed\nsettings:\n  grounding_cases: all\nmodels:\n"
    )
    assert "      - id: movement\n" in text
    assert '        if: {var: a_u, equals: "Request({X})"}\n' in text
    assert '        then: {util: 1, set: {a_m: "Move({X})"}}\n' in text
    assert "        then: {util: -0.5, set: {a_m: Move(*)}}\n" in text
    assert "{var: u_u, contains: turn * left}" in text
    assert all(len(line) <= 100 for line in text.splitlines())


def test_settings_defaults_are_not_written_but_extra_settings_are(tmp_path: Path) -> None:
    text = write_yaml(load_text(tmp_path, "full.yaml", FULL_YAML))
    settings = yaml.safe_load(text)["settings"]
    assert settings == {
        "horizon": 2,
        "none_prob": 0.05,
        "user": "u_in",
        "extra": {"monitor": "a_u,a_m"},
    }


TRICKY = [
    "yes",
    "null",
    "None",
    "1.50",
    "0x1F",
    "a: b",
    "#hash",
    "Want({X})",
    "[a, b]",
    "x, y",
    "@at",
    "- dash",
    "? question",
    "it's",
    'say "hi"',
    "~",
    "Ok, moving {X}",
    "*",
    "&anchor",
    "!tag",
    "|pipe",
    "%percent",
    "= equals",
    "café",
]


@pytest.mark.parametrize("value", TRICKY)
def test_values_yaml_would_misread_are_quoted(value: str, tmp_path: Path) -> None:
    outcome = Outcome((BasicEffect("v", EffectMode.SET, value),), Number(1.0), "1")
    rule = Rule("r", RuleKind.PROBABILITY, (Case(TRUE, (outcome,)),))
    domain = Domain(name="tricky", models=(Model("m", ("x",), (rule,)),))
    read_back = _round_trip(domain, tmp_path)
    assert read_back.models[0].rules[0].cases[0].outcomes[0].effects[0].value == value


def test_plain_values_stay_plain() -> None:
    outcome = Outcome((BasicEffect("a_u", EffectMode.SET, "Request(Left)"),), Number(0.5), "0.5")
    rule = Rule("r", RuleKind.PROBABILITY, (Case(TRUE, (outcome,)),))
    text = write_yaml(Domain(name="plain", models=(Model("m", ("u_u",), (rule,)),)))
    assert "then: {prob: 0.5, set: {a_u: Request(Left)}}" in text


def test_an_outcome_setting_one_variable_twice_round_trips(tmp_path: Path) -> None:
    effects = (BasicEffect("v", EffectMode.SET, "a"), BasicEffect("v", EffectMode.SET, "b"))
    rule = Rule("r", RuleKind.PROBABILITY, (Case(TRUE, (Outcome(effects, Number(1.0), "1"),)),))
    domain = Domain(models=(Model("m", ("x",), (rule,)),))
    text = write_yaml(domain)
    assert "set: {v: {values: [a, b]}}" in text
    assert comparable(_round_trip(domain, tmp_path)) == comparable(domain)


def test_long_values_are_written_on_their_line(tmp_path: Path) -> None:
    value = "Say(" + "a very long sentence " * 20 + ")"
    effects = (BasicEffect("u_m", EffectMode.SET, value),)
    rule = Rule("r", RuleKind.PROBABILITY, (Case(TRUE, (Outcome(effects, Number(1.0), "1"),)),))
    domain = Domain(models=(Model("m", ("x",), (rule,)),))
    assert comparable(_round_trip(domain, tmp_path)) == comparable(domain)


def test_imports_are_merged_and_named_in_a_comment(tmp_path: Path) -> None:
    write(tmp_path, "part.yaml", "models: [{id: imported, trigger: a, rules: [{then: {}}]}]")
    original = load_text(tmp_path, "main.yaml", "imports: [part.yaml]\nmodels: []")
    text = write_yaml(original)
    assert text.startswith("# imports merged in: part.yaml\n")
    assert "imports:" not in text
    assert [m.id for m in _round_trip(original, tmp_path).models] == ["imported"]


def test_multi_case_rules_and_empty_outcomes(tmp_path: Path) -> None:
    original = load_text(
        tmp_path,
        "d.yaml",
        """
        models:
          - id: m
            trigger: x
            blocking: true
            rules:
              - id: r
                priority: 3
                cases:
                  - if: {var: x, equals: a}
                    then: []
                  - then: {}
        """,
    )
    text = write_yaml(original)
    assert "    blocking: true\n" in text and "        priority: 3\n" in text
    assert "          - if: {var: x, equals: a}\n            then: []\n" in text
    assert "          - then: {}\n" in text
    assert same_domain(_round_trip(original, tmp_path), original)


ALPHABET = "".join(chr(c) for c in range(32, 127) if chr(c) not in "{}") + "éß€–\t\n"
TEXT = st.text(alphabet=ALPHABET, min_size=1, max_size=12).filter(lambda text: text.strip() != "")


@settings(max_examples=200, derandomize=True, deadline=None, database=None)
@given(variable=TEXT, value=TEXT, condition=TEXT)
def test_any_text_reads_back_exactly(variable: str, value: str, condition: str) -> None:
    outcome = Outcome((BasicEffect(variable, EffectMode.SET, value),), Number(1.0), "1")
    case = Case(BasicCondition("x", Relation.CONTAINS, condition), (outcome,))
    rule = Rule("r", RuleKind.PROBABILITY, (case,))
    domain = Domain(name="any", models=(Model("m", ("x",), (rule,)),))
    with tempfile.TemporaryDirectory() as scratch:
        read_back = _round_trip(domain, Path(scratch))
    assert same_domain(read_back, domain)
