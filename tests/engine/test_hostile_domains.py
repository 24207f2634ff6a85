"""Hostile domain files: every one is refused by ``kille domain check`` with its file and line,
exit 1 and no traceback; random damage to real domains only ever gives a DomainError. (Time and
memory of the refusals: ``python benchmarks/hostile_domains.py``.)"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from domain_helpers import OPENDIAL
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kille.agent.scenario import load_scenario
from kille.backends.synthetic.scene_reader import parse_scene
from kille.cli import main
from kille.engine.readers.loader import load_domain
from kille.errors import KilleError, SceneError
from kille.parser.lexicon import Lexicon

ROOT = Path(__file__).resolve().parents[2]
HEAD = (
    "version: 1\nname: hostile\nmodels:\n  - id: m\n    trigger: u_u\n    rules:\n      - id: r\n"
)


def _rule(body: str) -> str:
    return HEAD + body


def _bomb(levels: int = 9) -> str:
    lines = ["        then:", "          set:", "            x0: &a0 [lol,lol,lol,lol,lol,lol]"]
    for i in range(1, levels):
        lines.append(f"            x{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * 10) + "]")
    return _rule("\n".join(lines) + "\n")


def _xml_rule(effect: str) -> str:
    rule = f"<rule><case><effect>{effect}</effect></case></rule>"
    return f'<domain><model trigger="u_u">{rule}</model></domain>'


HOSTILE = {
    "recursive-alias.yaml": (
        _rule("        if: {var: u_u, equals: &r [a, *r]}\n        then: {set: {a_u: x}}\n"),
        "recursive alias",
    ),
    "alias-bomb.yaml": (_bomb(), "more than 200,000 nodes"),
    "deep-flow.yaml": (
        _rule("        then: {set: {a_u: " + "[" * 5000 + "]" * 5000 + "}}\n"),
        "nest",
    ),
    "deep-block.yaml": (
        _rule("        then:\n" + "".join("  " * (i + 5) + "- \n" for i in range(300))),
        "nested",
    ),
    "parentheses.yaml": (
        _rule(f'        then: {{prob: "{"(" * 3000}1{")" * 3000}", set: {{a_u: x}}}}\n'),
        "more than 400 tokens",
    ),
    "nested-parentheses.yaml": (
        _rule(f'        then: {{prob: "{"(" * 150}1{")" * 150}", set: {{a_u: x}}}}\n'),
        "nested more than 100 levels",
    ),
    "signs.yaml": (_rule(f'        then: {{prob: "{"- " * 3000}1", set: {{a_u: x}}}}\n'), "tokens"),
    "sum.yaml": (_rule(f'        then: {{prob: "{"1 + " * 3000}1", set: {{a_u: x}}}}\n'), "tokens"),
    "long-value.yaml": (
        _rule('        then: {set: {a_u: "' + "{x}" * 1_700_000 + '"}}\n'),
        "longer than 100,000 characters",
    ),
    "many-slots.yaml": (
        _rule('        if: {var: u_u, equals: "' + "{x} " * 2000 + '"}\n        then: {}\n'),
        "more than 100 slots",
    ),
    "many-wildcards.yaml": (
        _rule('        if: {var: u_u, contains: "' + "* a " * 500 + '"}\n        then: {}\n'),
        "more than 100 slots",
    ),
    "deep.xml": (
        '<domain><model trigger="u">' + "<rule>" * 5000 + "</rule>" * 5000 + "</model></domain>",
        "nested more than 100",
    ),
    "deep-condition.xml": (
        '<domain><model trigger="u"><rule><case><condition>'
        + '<if operator="and">' * 3000
        + "</if>" * 3000
        + "</condition></case></rule></model></domain>",
        "nested more than 100",
    ),
    "encoding.xml": ('<?xml version="1.0" encoding="klingon"?><domain/>', "unknown encoding"),
    "long-value.xml": (_xml_rule('<set var="a" value="' + "{x}" * 1_700_000 + '"/>'), "10,000"),
    "laughs.xml": (
        '<!DOCTYPE d [<!ENTITY a "aaaaaaaaaa">'
        + "".join(f'<!ENTITY {chr(98 + i)} "{("&" + chr(97 + i) + ";") * 10}">' for i in range(7))
        + ']><domain><model trigger="u"><rule><case><effect><set var="x" value="&h;"/>'
        "</effect></case></rule></model></domain>",
        "amplification",
    ),
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_a_hostile_domain_is_refused_with_file_and_line(
    name: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text, message = HOSTILE[name]
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    assert main(["domain", "check", str(path)]) == 1
    err = capsys.readouterr().err
    assert re.match(rf"kille: error: {re.escape(str(path))}:\d+(:\d+)?: ", err), err[:300]
    assert message in err, err[:300]
    assert "Traceback" not in err and len(err) < 1000


@pytest.mark.parametrize("name", ["recursive-alias.yaml", "alias-bomb.yaml", "deep-flow.yaml"])
def test_scenes_scenarios_and_lexicons_refuse_the_same_yaml(name: str, tmp_path: Path) -> None:
    text = HOSTILE[name][0]
    with pytest.raises(SceneError, match=r"not valid YAML") as scene:
        parse_scene(text, "scene.yaml")
    assert scene.value.line is not None
    path = tmp_path / "scenario.yaml"
    path.write_text(text)
    with pytest.raises(KilleError, match="not valid YAML") as scenario:
        load_scenario(path)
    assert scenario.value.line is not None
    with pytest.raises(KilleError, match="not valid YAML") as lexicon:
        Lexicon.parse(text, "lexicon.yaml")
    assert lexicon.value.line is not None


REAL = [
    ROOT / "dialogue_rules" / "kille.yaml",
    ROOT / "dialogue_rules" / "teaching.yaml",
    OPENDIAL / "example-step-by-step_fixed.xml",
    OPENDIAL / "domain1.xml",
]
EDITS = st.lists(
    st.tuples(
        st.floats(0, 1, exclude_max=True),
        st.sampled_from(["flip", "delete", "insert", "duplicate", "truncate"]),
        st.sampled_from(list("{}[]()*&!|:-,'\"<>/=\n #") + ["&a ", "*a", "\t", "\x00", "é"]),
    ),
    min_size=1,
    max_size=4,
)


def _damaged(text: str, edits: list[tuple[float, str, str]]) -> str:
    for where, kind, piece in edits:
        at = int(where * len(text))
        if kind == "flip":
            text = text[:at] + piece + text[at + 1 :]
        elif kind == "delete":
            text = text[:at] + text[at + 20 :]
        elif kind == "insert":
            text = text[:at] + piece + text[at:]
        elif kind == "duplicate":
            text = text[:at] + text[at : at + 200] * 3 + text[at:]
        else:
            text = text[:at]
    return text


@pytest.mark.parametrize("original", REAL, ids=lambda p: p.name)
@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(edits=EDITS)
def test_damaged_real_domains_load_or_are_refused_cleanly(
    original: Path, edits: list[tuple[float, str, str]], tmp_path: Path
) -> None:
    path = tmp_path / original.name
    path.write_text(_damaged(original.read_text(encoding="utf-8"), edits), encoding="utf-8")
    for imported in original.parent.glob("*"):
        if imported.name != original.name and not (tmp_path / imported.name).exists():
            (tmp_path / imported.name).write_bytes(imported.read_bytes())
    try:
        load_domain(path)
    except KilleError as error:
        assert error.path is not None
