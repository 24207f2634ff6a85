"""The planner: best joint action, no action below the threshold, look-ahead with a horizon."""

from pathlib import Path

import pytest
from engine_helpers import make_system

from kille.engine.planner import ForwardPlanner

LOOK_AHEAD = """
initial_state:
  info: unknown
models:
  - id: decide
    trigger: info
    rules:
      - id: act
        cases:
          - if: {var: info, equals: known}
            then: {util: 10, set: {a_m: Act}}
          - then: {util: 1, set: {a_m: Act}}
      - id: ask
        then: {util: 0.5, set: {a_m: Ask}}
  - id: predict
    trigger: a_m
    rules:
      - id: answer
        if: {var: a_m, equals: Ask}
        then: {prob: 0.9, set: {"info^p": known}}
"""


def test_horizon_one_takes_the_best_immediate_action(tmp_path: Path) -> None:
    system = make_system(LOOK_AHEAD, tmp_path, planner=True)
    assert system.query("a_m").prob("Act") == 1.0


def test_longer_horizon_looks_ahead_over_predicted_observations(tmp_path: Path) -> None:
    planning = make_system(LOOK_AHEAD, tmp_path, planner=False, horizon=2)
    assert planning.utility({"a_m": "Act"}) == pytest.approx(1.0)
    expected = 0.5 + 0.8 * (0.9 * 10 + 0.1 * 1)
    assert ForwardPlanner().q_value(planning, {"a_m": "Ask"}, 2) == pytest.approx(expected)
    system = make_system(LOOK_AHEAD, tmp_path, planner=True, horizon=2)
    assert system.query("a_m").prob("Ask") == 1.0
    assert system.query("info^p").prob("known") == pytest.approx(0.9)


def test_no_action_below_the_threshold(tmp_path: Path) -> None:
    domain = """
    initial_state:
      go: true
    models:
      - id: decide
        trigger: go
        rules:
          - id: bad
            then: {util: -1, set: {a_m: Dance}}
          - id: tiny
            then: {util: 0.0005, set: {a_m: Blink}}
    """
    system = make_system(domain, tmp_path, planner=True)
    assert system.query("a_m").prob("None") == 1.0
    assert system.pending_actions() == {}


def test_joint_actions_and_clearing_decisions(tmp_path: Path) -> None:
    domain = """
    initial_state:
      test: {correct: 0.8}
    models:
      - id: decide
        trigger: test
        rules:
          - id: yes
            if: {var: test, equals: correct}
            then: {util: 2, set: {a_ml: SayYes}}
          - id: nod
            if: {var: test, equals: correct}
            then: {util: 1, set: {a_mg: Nod}}
    """
    system = make_system(domain, tmp_path)
    assert set(system.pending_actions()) == {"a_ml", "a_mg"}
    assert system.utility({"a_ml": "SayYes", "a_mg": "Nod"}) == pytest.approx(2.4)
    assert system.utility({"a_ml": "SayYes"}) == pytest.approx(1.6)
    system.clear_decisions()
    assert system.pending_actions() == {}
    assert system.utility({"a_ml": "SayYes"}) == 0.0
