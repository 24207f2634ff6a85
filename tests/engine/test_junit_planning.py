"""Port of OpenDial's JUnit test ``opendial.modules.PlanningTest``
(test/opendial/modules/PlanningTest.java): planning at horizons 1 to 3 on ``domain3.xml``,
``basicplanning.xml`` and ``planning2.xml``, with OpenDial's expected values (tolerance 0.01,
``InferenceChecks.EXACT_THRESHOLD``)."""

from pathlib import Path

import pytest

from kille.engine import DialogueSystem, load_domain

DOMAINS = Path(__file__).parent / "data/opendial_repository/test/domains"


def started(name: str, **settings: object) -> DialogueSystem:
    system = DialogueSystem(load_domain(DOMAINS / name), settings=settings or None)
    system.start()
    return system


def test_planning() -> None:
    system = started("domain3.xml")
    assert len(system.variables()) == 3
    assert system.query("a_m3").prob("Do") == pytest.approx(1.0, abs=0.01)
    assert system.query("obj(a_m3)").prob("A") == pytest.approx(1.0, abs=0.01)


def test_planning2() -> None:
    system = started("basicplanning.xml")
    assert "a_m" not in system.variables()
    assert len(system.variables()) == 2


def test_planning3() -> None:
    system = started("basicplanning.xml", horizon=2)
    assert system.query("a_m").prob("AskRepeat") == pytest.approx(1.0, abs=0.01)


def test_planning4() -> None:
    system = started("planning2.xml", horizon=3)
    system.add_content("a_u", {"Ask(Coffee)": 0.95, "Ask(Tea)": 0.02})
    assert system.query("a_m").prob("Do(Coffee)") == pytest.approx(1.0, abs=0.01)


def test_planning5() -> None:
    system = started("planning2.xml", horizon=3)
    system.add_content("a_u", {"Ask(Coffee)": 0.3, "Ask(Tea)": 0.3})
    assert system.query("a_m").prob("AskRepeat") == pytest.approx(1.0, abs=0.01)
