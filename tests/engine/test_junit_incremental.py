"""Port of OpenDial's JUnit test ``opendial.inference.IncrementalTest.test1`` (test/opendial/
inference/IncrementalTest.java) on ``test/domains/incremental-domain.xml``: user input arriving
in units that are concatenated until the utterance is committed, with OpenDial's expected values
and tolerances. (The Java test also checks that the rule node ``nlu`` stays in OpenDial's network
while the input is incremental; kille keeps no rule nodes. Its sleeps wait for OpenDial's
threads; kille updates synchronously.)"""

from pathlib import Path

import pytest

from kille.engine import DialogueSystem, load_domain

DOMAIN = Path(__file__).parent / "data/opendial_repository/test/domains/incremental-domain.xml"


def values(system: DialogueSystem, variable: str) -> set[str]:
    return {str(value) for value, _ in system.query(variable).items()}


def test1() -> None:
    system = DialogueSystem(load_domain(DOMAIN))
    system.start()
    system.add_content("s_u", "busy")  # OpenDial's default speech_user variable
    system.add_incremental_content("u_u", "go", follow_previous=False)
    assert "go" in values(system, "u_u")
    system.add_incremental_content("u_u", {"forward": 0.7, "backward": 0.2}, follow_previous=True)
    assert "go forward" in values(system, "u_u")
    assert system.query("u_u").prob("go backward") == pytest.approx(0.2, abs=0.001)
    assert system.is_incremental("u_u")
    system.add_content("s_u", "None")
    system.add_incremental_content("u_u", "please", follow_previous=True)
    assert system.query("u_u").prob("go please") == pytest.approx(0.1, abs=0.001)
    system.commit("u_u")
    assert not system.is_incremental("u_u")
    system.add_incremental_content("u_u", {"I said go backward": 0.3}, follow_previous=True)
    assert system.query("a_u").prob("Request(Backward)") == pytest.approx(0.82, abs=0.05)
    assert "I said go backward" in values(system, "u_u")
    system.commit("u_u")
    system.add_incremental_content("u_u", "yes that is right", follow_previous=False)
    assert "yes that is right" in values(system, "u_u")
