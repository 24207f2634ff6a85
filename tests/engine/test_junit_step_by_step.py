"""Port of OpenDial's JUnit test ``opendial.domains.StepByStepTest.domain``
(test/opendial/domains/StepByStepTest.java): the ten tutorial turns on
``test/domains/example-step-by-step_params.xml`` without the planner, with OpenDial's expected
utilities and tolerances after each turn (the decisions are dropped before the next turn)."""

from pathlib import Path

import pytest

from kille.engine import DialogueSystem, load_domain

DOMAIN = (
    Path(__file__).parent / "data/opendial_repository/test/domains/example-step-by-step_params.xml"
)
TURNS: list[tuple[dict[str, float], str | None, float]] = [
    # user input, the Move action checked and its expected utility (AskRepeat: 0 ± 0.3)
    ({"move a little bit left": 0.4, "please move a little right": 0.3}, "Move(Left)", -0.1),
    ({"move a little bit left": 0.5, "please move a little left": 0.2}, "Move(Left)", 0.2),
    ({"now move right please": 0.8}, "Move(Right)", 0.3),
    ({"move left": 0.7}, "Move(Left)", 0.2),
    ({"turn left": 0.32, "move left again": 0.3}, "Move(Left)", 0.1),
    ({"and do that again": 0.0}, None, 0.0),
    ({"turn left": 1.0}, "Move(Left)", 0.5),
    ({"turn right": 0.4}, "Move(Right)", -0.1),
    ({"please turn right": 0.8}, "Move(Right)", 0.3),
    ({"and turn a bit left": 0.3, "move a bit left": 0.3}, "Move(Left)", 0.1),
]


def test_domain() -> None:
    system = DialogueSystem(load_domain(DOMAIN), planner=False)
    system.start()
    for nbest, move, expected in TURNS:
        system.add_user_input(nbest)
        if move is not None:
            assert system.utility({"a_m": "AskRepeat"}) == pytest.approx(0.0, abs=0.3), nbest
            assert system.utility({"a_m": move}) == pytest.approx(expected, abs=0.15), nbest
        system.clear_decisions()
