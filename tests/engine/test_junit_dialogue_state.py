"""Port of OpenDial's JUnit test ``opendial.domains.DialogueStateTest`` (test/opendial/domains/
DialogueStateTest.java) on ``test/domains/domain1.xml``: the state a started system reaches
without the planner, with pruning off (``testStateCopy``) and on (``testStateCopy2``), read from
a copy of the state. (``testStateCopy``'s checks on the distribution of a rule node are Java
internals: kille keeps no rule nodes in its state.)"""

from pathlib import Path

import pytest

from kille.engine import DialogueSystem, load_domain

DOMAIN = Path(__file__).parent / "data/opendial_repository/test/domains/domain1.xml"
A_U2 = [("[HowAreYou]", 0.2), ("[Greet, HowAreYou]", 0.7), ("[]", 0.1)]


@pytest.mark.parametrize(
    ("test", "prune_threshold", "tolerance"),
    [("testStateCopy", 0.0, 0.01), ("testStateCopy2", 0.01, 0.08)],
)
def test_state_copy(test: str, prune_threshold: float, tolerance: float) -> None:
    system = DialogueSystem(
        load_domain(DOMAIN), planner=False, settings={"prune_threshold": prune_threshold}
    )
    system.start()
    copy = system.simulation()
    for value, expected in A_U2:
        assert copy.query("a_u2").prob(value) == pytest.approx(expected, abs=tolerance), test
