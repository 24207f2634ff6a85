"""The YAML examples of docs/agent.md are scenarios that load and pass; the state-variable table
names every action the agent carries out."""

from __future__ import annotations

import re
from pathlib import Path

from kille.agent.actions import PerceptionActions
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
