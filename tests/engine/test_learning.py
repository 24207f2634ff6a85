"""Parameters learn: Dirichlet posteriors from observations that meet predictions, Gaussian
utility parameters from demonstrated decisions."""

from pathlib import Path

import pytest
from engine_helpers import make_system

DIRICHLET = """
parameters:
  theta: {dirichlet: [1, 1]}
models:
  - id: predict
    trigger: turn
    rules:
      - id: guess
        then:
          - {prob: "theta[0]", set: {"a_u^p": "yes"}}
          - {prob: "theta[1]", set: {"a_u^p": "no"}}
"""


def test_dirichlet_parameter_learns_from_observations(tmp_path: Path) -> None:
    system = make_system(DIRICHLET, tmp_path, sample_count=2000)
    before = system.query("theta").mean()
    assert before == pytest.approx((0.5, 0.5))
    system.add_content("turn", 1)
    assert system.query("a_u^p").prob("yes") == pytest.approx(0.5, abs=0.03)
    for turn in range(5):
        system.add_content("a_u", "yes")
        system.add_content("turn", turn + 2)
    mean = system.query("theta").mean()
    assert isinstance(mean, tuple)
    assert mean[0] == pytest.approx(6 / 7, abs=0.05)  # the conjugate posterior Dirichlet(6, 1)
    assert system.query("a_u^p").prob("yes") == pytest.approx(6 / 7, abs=0.05)


GAUSSIAN = """
parameters:
  theta_move: {gaussian: {mean: 0, variance: 1}}
models:
  - id: decide
    trigger: a_u
    rules:
      - id: move
        then: {util: theta_move, set: {a_m: Move}}
      - id: ask
        then: {util: 0.5, set: {a_m: Ask}}
"""


def test_gaussian_utility_parameter_learns_from_decisions(tmp_path: Path) -> None:
    system = make_system(GAUSSIAN, tmp_path)
    for turn in range(6):
        system.add_content("a_u", f"Request({turn})")
        assert system.utility({"a_m": "Ask"}) == pytest.approx(0.5)
        system.learn_from_decision({"a_m": "Move"})
    mean = system.query("theta_move").mean()
    assert isinstance(mean, float) and mean > 0.5
    assert system.query("a_m").prob("Move") == 1.0
    system.add_content("a_u", "Request(again)")
    assert system.utility({"a_m": "Move"}) > system.utility({"a_m": "Ask"})
