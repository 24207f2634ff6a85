"""Every scenario in scenarios/ passes: the paper's eight games, active learning, grounding and
the tutorial."""

from pathlib import Path

import pytest

from kille.agent.scenario import run_scenario

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


@pytest.mark.parametrize("path", sorted(SCENARIOS.glob("*.yaml")), ids=lambda p: p.stem)
def test_scenario_passes(path: Path) -> None:
    outcome = run_scenario(path)
    assert outcome.failure is None
    assert any(line.speaker == "kille" for line in outcome.transcript)


def test_every_game_has_a_scenario() -> None:
    names = {path.name for path in SCENARIOS.glob("*.yaml")}
    for game in range(1, 9):
        assert any(name.startswith(f"game{game}-") for name in names)
    assert {"tutorial.yaml", "active-learning.yaml", "grounding.yaml"} <= names
