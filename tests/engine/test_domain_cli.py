"""``kille domain check``, ``convert`` and ``simulate``, called in-process."""

from pathlib import Path

import pytest
from domain_helpers import OPENDIAL, write

from kille.cli import main
from kille.engine.readers.loader import load_domain
from kille.engine.writers.domain_compare import same_domain

BROKEN = """
models:
  - id: m
    trigger: x
    rules:
      - id: r
        then: {set: {a: b}}
        priorty: 2
"""


def test_check_prints_a_summary(capsys: pytest.CaptureFixture[str]) -> None:
    path = OPENDIAL / "example-step-by-step_fixed.xml"
    assert main(["domain", "check", str(path)]) == 0
    out = capsys.readouterr().out
    assert out == (
        f"{path}: ok: domain 'example-step-by-step_fixed': 4 models, 6 rules (4 utility), "
        "0 initial variables, 0 parameters, 0 imports\n"
    )


def test_check_of_an_invalid_domain_exits_1_with_the_error_on_stderr(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write(tmp_path, "broken.yaml", BROKEN)
    assert main(["domain", "check", str(path)]) == 1
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err == (
        f"kille: error: {path}:7:9: rule 'r': unknown key 'priorty' in a rule "
        "(known: id, priority, cases, if, then)\n"
    )


def test_convert_to_stdout(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    assert main(["domain", "convert", str(OPENDIAL / "domain2.xml")]) == 0
    text = capsys.readouterr().out
    assert text.startswith("version: 1\nname: domain2\n")
    converted = load_domain(write(tmp_path, "domain2.yaml", text))
    assert same_domain(converted, load_domain(OPENDIAL / "domain2.xml"))


def test_convert_to_a_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "step.yaml"
    source = OPENDIAL / "example-step-by-step_fixed.xml"
    assert main(["domain", "convert", str(source), "-o", str(out)]) == 0
    assert capsys.readouterr().err == f"wrote {out}\n"
    assert same_domain(load_domain(out), load_domain(source))
    assert [p.name for p in tmp_path.iterdir()] == ["step.yaml"]  # no temporary file left


def test_failed_convert_leaves_the_output_as_it_was(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = write(tmp_path, "out.yaml", "old content\n")
    broken = write(tmp_path, "broken.yaml", BROKEN)
    assert main(["domain", "convert", str(broken), "-o", str(out)]) == 1
    assert out.read_text() == "old content\n"
    assert "unknown key 'priorty'" in capsys.readouterr().err


def test_convert_into_a_missing_directory_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / "missing" / "out.yaml"
    assert main(["domain", "convert", str(OPENDIAL / "domain3.xml"), "-o", str(target)]) == 1
    assert f"kille: error: {target}: cannot write" in capsys.readouterr().err


def test_domain_needs_a_sub_command(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exited:
        main(["domain"])
    assert exited.value.code == 2


def test_check_warns_of_a_read_nothing_writes_with_the_nearest_name(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "typo.yaml"
    path.write_text(
        "models:\n"
        "  - id: search\n"
        "    trigger: a_u\n"
        "    rules:\n"
        "      - id: find\n"
        "        then: {set: {search_referents: [a, b]}}\n"
        "  - id: answer\n"
        "    trigger: search_referents\n"
        "    rules:\n"
        "      - id: reply\n"
        "        if: {var: search_referent, length: 1}\n"
        "        then: {set: {u_m: found}}\n"
        "      - id: fact\n"
        "        if: {var: percept, equals: cup}\n"
        "        then: {set: {u_m: cup}}\n"
    )
    assert main(["domain", "check", str(path)]) == 0
    captured = capsys.readouterr()
    assert captured.err == (
        f"{path}:11:13: warning: rule 'reply': reads 'search_referent', which nothing writes;"
        " did you mean 'search_referents'?\n"
    )
    assert "ok:" in captured.out


EXAMPLES = Path(__file__).parent / "data/opendial_repository/domains/examples"


def test_simulate_prints_each_turn_and_the_parameters(capsys: pytest.CaptureFixture[str]) -> None:
    arguments = [
        "domain",
        "simulate",
        str(EXAMPLES / "example-step-by-step_params.xml"),
        "--user",
        str(EXAMPLES / "example-simulator.xml"),
        "--turns",
        "4",
    ]
    assert main(arguments) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert sum(line.startswith("system: a_m=") for line in lines) == 4
    assert sum(line.startswith("observed: a_u: ") for line in lines) == 4
    assert lines[-2].startswith("parameter theta_repeat: mean ")
    assert main(arguments) == 0
    assert capsys.readouterr().out == out  # the simulated user draws from a seeded generator


def test_simulate_refuses_zero_turns(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["domain", "simulate", "a.xml", "--user", "b.xml", "--turns", "0"])
    assert "must be at least 1" in capsys.readouterr().err
