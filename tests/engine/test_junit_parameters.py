"""Port of OpenDial's JUnit test ``opendial.domains.ParametersTest`` (test/opendial/domains/
ParametersTest.java): rules whose probabilities and utilities are parameters (``params.xml``
read into ``testwithparams.xml`` and ``testwithparams2.xml``, and ``testparams3.xml``), with
OpenDial's expected values and tolerances. The Java test detaches the planner and drops the
pending decisions before each input; ``testParam1``'s count of Bayesian-network nodes is a Java
internal and is left out."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from statistics import NormalDist

import pytest

from kille.engine import DialogueSystem, load_domain
from kille.engine.conditions import groundings
from kille.engine.distributions import Gaussian, Uniform
from kille.engine.domain import Domain
from kille.engine.expressions import evaluate
from kille.engine.values import Value

DOMAINS = Path(__file__).parent / "data/opendial_repository/test/domains"
PARAMETERS = load_domain(DOMAINS / "params.xml").parameters
EXACT = 0.1
"""``inference.EXACT_THRESHOLD`` in testParam1 and testParam2."""


def with_parameters(name: str) -> Domain:
    """A domain with ``params.xml``'s parameters (Java's ``domain.setParameters(params)``)."""
    return replace(load_domain(DOMAINS / name), parameters=PARAMETERS)


def started(domain: Domain, planner: bool = False) -> DialogueSystem:
    system = DialogueSystem(domain, planner=planner)
    system.start()
    return system


def cdf(system: DialogueSystem, variable: str, x: float) -> float:
    """P(variable <= x) of a parameter's density."""
    density = system.query(variable).density
    if isinstance(density, Gaussian):
        assert isinstance(density.mean, float) and isinstance(density.variance, float)
        return NormalDist(density.mean, density.variance**0.5).cdf(x)
    assert isinstance(density, Uniform)
    return min(1.0, max(0.0, (x - density.low) / (density.high - density.low)))


def first_mean(system: DialogueSystem, variable: str) -> float:
    mean = system.query(variable).mean()
    assert mean is not None
    return mean[0] if isinstance(mean, tuple) else mean


def parameter_value(
    domain: Domain, model: int, rule: int, inputs: dict[str, Value], effect: str, values: dict
) -> float:
    """The parameter of an effect of a rule for ``inputs``, evaluated with ``values`` (Java's
    ``rule.getOutput(input).getParameter(effect).getValue(values)``)."""
    variable, _, value = effect.partition("=")

    def lookup(name: str) -> Value:
        return inputs[name]

    for case in domain.models[model].rules[rule].cases:
        if groundings(case.condition, lookup, dict(inputs)):
            for outcome in case.outcomes:
                if any((e.variable, e.value) == (variable, value) for e in outcome.effects):
                    return evaluate(outcome.weight, values)
            break
    raise AssertionError(f"no outcome {effect} for {inputs}")


def user_input(system: DialogueSystem, text: str) -> None:
    """The Java test's ``removeNodes(actions); removeNodes(utilities); addContent(u_u, text)``."""
    system.clear_decisions()
    system.add_content("u_u", text)


def test_param1() -> None:
    system = started(with_parameters("testwithparams.xml"))
    assert "theta_1" in system.variables()
    assert cdf(system, "theta_1", 0.5) == pytest.approx(0.5, abs=EXACT)
    assert cdf(system, "theta_1", 5) == pytest.approx(0.99, abs=EXACT)
    assert cdf(system, "theta_2", 1) == pytest.approx(0.07, abs=EXACT)
    assert cdf(system, "theta_2", 2) == pytest.approx(0.5, abs=EXACT)
    system.add_content("u_u", "hello there")
    hand = system.utility({"u_m": "yeah yeah talk to my hand"})
    interesting = system.utility({"u_m": "so interesting!"})
    assert hand > 0
    assert interesting > 1.7
    assert hand < interesting


def test_param2() -> None:
    system = started(with_parameters("testwithparams.xml"))
    assert "theta_3" in system.variables()
    assert cdf(system, "theta_3", 0.6) == pytest.approx(0.0, abs=EXACT)
    assert cdf(system, "theta_3", 0.8) == pytest.approx(0.5, abs=EXACT)
    assert cdf(system, "theta_3", 0.95) == pytest.approx(1.0, abs=EXACT)
    system.add_content("u_u", "brilliant")
    assert system.query("a_u").prob("Approval") == pytest.approx(0.8, abs=0.05)


def test_param3() -> None:
    domain = with_parameters("testwithparams.xml")
    theta = {"theta_4": (0.36, 0.64)}
    value = parameter_value(domain, 0, 1, {"u_u": "no no"}, "a_u=Disapproval", theta)
    assert value == pytest.approx(0.64, abs=0.01)
    system = started(domain)
    user_input(system, "no no")
    assert first_mean(system, "theta_4") == pytest.approx(0.36, abs=0.1)
    assert system.query("a_u").prob("Disapproval") == pytest.approx(0.64, abs=0.1)


def test_param4() -> None:
    """Java's ``paramTest4``: the prediction of the user's name meets it twice."""
    domain = with_parameters("testwithparams.xml")
    theta = {"theta_5": (0.36, 0.24, 0.40)}
    value = parameter_value(domain, 1, 0, {"u_u": "my name is"}, "u_u^p=Pierre", theta)
    assert value == pytest.approx(0.36, abs=0.01)
    system = started(domain)
    for text in ("my name is", "Pierre", "my name is", "Pierre"):
        user_input(system, text)
    assert first_mean(system, "theta_5") == pytest.approx(0.3, abs=0.12)


def test_param5() -> None:
    domain = with_parameters("testwithparams2.xml")
    theta = {"theta_6": 2.1, "theta_7": 1.3}
    value = parameter_value(domain, 0, 0, {"u_u": "brilliant"}, "a_u=Approval", theta)
    assert value == pytest.approx(0.74, abs=0.01)
    system = started(domain)
    user_input(system, "brilliant")
    assert first_mean(system, "theta_6") == pytest.approx(1.0, abs=0.08)
    assert system.query("a_u").prob("Approval") == pytest.approx(0.63, abs=0.08)
    assert system.query("a_u").prob("Irony") == pytest.approx(0.3, abs=0.08)


def test_param6() -> None:
    system = started(load_domain(DOMAINS / "testparams3.xml"), planner=True)
    table = system.query("b")
    assert len(table.items()) == 6
    assert table.prob("something else") == pytest.approx(0.45, abs=0.05)
    assert table.prob("value: first with type 1") == pytest.approx(0.175, abs=0.05)
    assert table.prob("value: second with type 2") == pytest.approx(0.05, abs=0.05)
