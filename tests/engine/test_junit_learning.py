"""Port of OpenDial's JUnit test ``opendial.domains.LearningTest.testIS2013`` (test/opendial/
domains/LearningTest.java): ``domain-is.xml`` with the parameters of ``params-is.xml``, no
planner; observing ``a_u = Move(Left)`` raises the first component of the Dirichlet ``theta_1``
by more than 0.04 and no other component by 0.04 or more."""

from dataclasses import replace
from pathlib import Path

from kille.engine import DialogueSystem, load_domain

DOMAINS = Path(__file__).parent / "data/opendial_repository/test/domains"


def mean(system: DialogueSystem) -> tuple[float, ...]:
    found = system.query("theta_1").mean()
    assert isinstance(found, tuple)
    return found


def test_is2013() -> None:
    parameters = load_domain(DOMAINS / "params-is.xml").parameters
    domain = replace(load_domain(DOMAINS / "domain-is.xml"), parameters=parameters)
    system = DialogueSystem(domain, planner=False)
    system.start()
    before = mean(system)
    system.add_content("a_u", {"Move(Left)": 1.0, "Move(Right)": 0.0, "None": 0.0})
    system.clear_decisions()
    after = mean(system)
    assert len(after) == 8
    assert after[0] - before[0] > 0.04
    assert all(a - b < 0.04 for a, b in zip(after[1:], before[1:], strict=True))
