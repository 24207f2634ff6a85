"""The YAML examples of docs/agent.md are scenarios that load and pass; the state-variable table
names every action the agent carries out."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kille.agent.actions import PerceptionActions
from kille.agent.instructions import InstructionActions
from kille.agent.scenario import run_scenario

DOCS = Path(__file__).resolve().parents[2] / "docs"


def yaml_blocks(path: Path) -> list[str]:
    return re.findall(r"```yaml\n(.*?)```", path.read_text(encoding="utf-8"), re.DOTALL)


def test_the_documented_scenario_passes(tmp_path: Path) -> None:
    blocks = yaml_blocks(DOCS / "agent.md")
    assert blocks
    for number, block in enumerate(blocks):
        path = tmp_path / f"example-{number}.yaml"
        path.write_text(block, encoding="utf-8")
        outcome = run_scenario(path)
        assert outcome.passed, outcome.failure


def test_every_action_is_documented() -> None:
    table = (DOCS / "state-variables.md").read_text(encoding="utf-8")
    actions = PerceptionActions(None, lambda n: [], lambda: None).actions  # type: ignore[arg-type]
    for name in actions:
        assert f"| `{name}" in table, name


def test_the_python_example_runs_and_says_what_its_comments_say(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    text = (DOCS / "agent.md").read_text(encoding="utf-8")
    (block,) = re.findall(r"```python\n(from kille.agent.agent.*?)```", text, re.DOTALL)
    monkeypatch.chdir(tmp_path)
    exec(compile(block, "docs/agent.md", "exec"), {})  # noqa: S102 - the docs' own example
    printed = capsys.readouterr().out.splitlines()
    promised = [m.strip() for m in re.findall(r"print\(.*?\)\s+# (.*)", block)]
    assert printed[0] == promised[0]
    assert printed[2] == promised[1]


def test_every_instruction_action_is_documented() -> None:
    table = (DOCS / "state-variables.md").read_text(encoding="utf-8")
    for name in InstructionActions.actions:
        assert f"| `{name}" in table, name
