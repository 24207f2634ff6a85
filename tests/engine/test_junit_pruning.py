"""Port of OpenDial's JUnit test ``opendial.domains.PruningTest`` (test/opendial/domains/
PruningTest.java) on ``test/domains/domain1.xml``: the pruned state of a started system (planner
attached), with OpenDial's expected values and its tolerance of 0.1. (``testPruning0`` counts the
nodes of OpenDial's Bayesian network, rule nodes included; kille has no rule nodes, so the port
checks the state variables and that no evidence is left, its second half.)"""

from pathlib import Path

import pytest

from kille.engine import DialogueSystem, load_domain

DOMAIN = Path(__file__).parent / "data/opendial_repository/test/domains/domain1.xml"
TOLERANCE = 0.1


@pytest.fixture(scope="module")
def system() -> DialogueSystem:
    started = DialogueSystem(load_domain(DOMAIN))
    started.start()
    return started


def check(system: DialogueSystem, variable: str, value: str, expected: float) -> None:
    assert system.query(variable).prob(value) == pytest.approx(expected, abs=TOLERANCE)


def test_pruning0(system: DialogueSystem) -> None:
    assert not any(v.endswith("^p") for v in system.variables())  # predictions met and gone
    assert {"a_u", "i_u", "direction", "o", "o2", "a_u2", "a_u3"} <= set(system.variables())


def test_pruning1(system: DialogueSystem) -> None:
    check(system, "a_u", "Greeting", 0.8)
    check(system, "a_u", "None", 0.2)


def test_pruning2(system: DialogueSystem) -> None:
    check(system, "i_u", "Inform", 0.7 * 0.8)
    check(system, "i_u", "None", 1 - 0.7 * 0.8)


def test_pruning3(system: DialogueSystem) -> None:
    check(system, "direction", "straight", 0.79)
    check(system, "direction", "left", 0.20)
    check(system, "direction", "right", 0.01)


def test_pruning4(system: DialogueSystem) -> None:
    check(system, "o", "and we have var1=value2", 0.3)
    check(system, "o", "and we have localvar=value1", 0.2)
    check(system, "o", "and we have localvar=value3", 0.31)


def test_pruning5(system: DialogueSystem) -> None:
    check(system, "o2", "here is value1", 0.35)
    check(system, "o2", "and value2 is over there", 0.07)
    check(system, "o2", "value3, finally", 0.28)


def test_pruning6(system: DialogueSystem) -> None:
    """New evidence on ``var1`` put in a copy of the state without an update: ``o`` unchanged."""
    copy = system.simulation()
    copy.observe("var1", {"value2": 0.9, None: 0.1})
    check(copy, "o", "and we have var1=value2", 0.3)
    check(copy, "o", "and we have localvar=value1", 0.2)
    check(copy, "o", "and we have localvar=value3", 0.31)


def test_pruning7(system: DialogueSystem) -> None:
    check(system, "a_u2", "[Greet, HowAreYou]", 0.7)
    check(system, "a_u2", "none", 0.1)
    check(system, "a_u2", "[HowAreYou]", 0.2)


def test_pruning8(system: DialogueSystem) -> None:
    """``a_u3`` is the set of two variables OpenDial names itself (``a_u3^...``); each holds one
    dialogue act."""
    created = sorted(v for v in system.variables() if "a_u3^" in v)
    assert len(created) == 2
    first, last = created
    greet, how = (first, last) if system.query(first).prob("Greet") > 0 else (last, first)
    check(system, "a_u3", f"[{how},{greet}]", 0.7)
    check(system, "a_u3", "none", 0.1)
    check(system, "a_u3", f"[{how}]", 0.2)
    check(system, greet, "Greet", 0.7)
    check(system, how, "HowAreYou", 0.9)
