"""Port of OpenDial's JUnit test ``opendial.inference.RuleAndParams``
(test/opendial/inference/RuleAndParams.java) on ``rulesandparams.xml``: a prediction whose
probability is a Dirichlet parameter, and the parameter's posterior once the prediction meets
the evidence, with OpenDial's expected values and tolerances. (Its checks on the Bayesian
network's nodes and edges are Java internals kille has no counterpart for.)"""

from pathlib import Path

import pytest

from kille.engine import DialogueSystem, load_domain

DOMAIN = Path(__file__).parent / "data/opendial_repository/test/domains/rulesandparams.xml"


def test_rule_and_params() -> None:
    system = DialogueSystem(load_domain(DOMAIN))
    system.start()
    assert first(system.query("theta_moves").mean()) == pytest.approx(0.2, abs=0.02)
    assert system.query("a_u^p").prob("I want left") == pytest.approx(0.12, abs=0.03)
    system.add_content("a_u", {"I want left": 0.8, "I want forward": 0.1})
    assert first(system.query("theta_moves").mean()) == pytest.approx(2.0 / 6, abs=0.07)
    system.add_content("a_m", "turning left")
    assert system.query("a_u^p").prob("I want left") == pytest.approx(0.23, abs=0.04)


def first(mean: object) -> float:
    """The first component of a vector mean (Java's ``getMean()[0]``)."""
    assert isinstance(mean, tuple)
    return mean[0]
