"""OpenDial's own test cases: every probability and utility OpenDial 1.4 computes, reproduced from
the XML domains as they are and from the YAML they convert into."""

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from kille.engine.domain import Domain
from kille.engine.readers.loader import load_domain
from kille.engine.system import DialogueSystem
from kille.engine.writers.writer import write_yaml

DATA = Path(__file__).parent / "data" / "opendial"
CASES: list[dict[str, Any]] = yaml.safe_load((DATA / "cases.yaml").read_text(encoding="utf-8"))


def from_xml(name: str, _: Path) -> Domain:
    return load_domain(DATA / name)


def from_converted_yaml(name: str, directory: Path) -> Domain:
    converted = directory / (Path(name).stem + ".yaml")
    converted.write_text(write_yaml(load_domain(DATA / name)), encoding="utf-8")
    return load_domain(converted)


def run_case(case: dict[str, Any], domain: Domain) -> DialogueSystem:
    system = DialogueSystem(domain, planner=case["planner"], settings=case.get("settings"))
    system.start()
    for step in case.get("steps", []):
        if "add_content" in step:
            system.add_content(step["add_content"]["var"], step["add_content"]["dist"])
        elif "user_input" in step:
            system.add_user_input(step["user_input"])
        elif step.get("clear_decisions"):
            system.clear_decisions()
        else:
            raise AssertionError(f"unknown step {step}")
    return system


@pytest.mark.parametrize("read", [from_xml, from_converted_yaml], ids=["xml", "yaml"])
@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_conformance(
    case: dict[str, Any], read: Callable[[str, Path], Domain], tmp_path: Path
) -> None:
    system = run_case(case, read(case["domain"], tmp_path))
    for expectation in case["expect"]:
        if "prob" in expectation:
            e = expectation["prob"]
            got = system.query(e["var"]).prob(str(e["value"]))
            assert got == pytest.approx(e["expected"], abs=e["tol"]), e
        elif "utility" in expectation:
            e = expectation["utility"]
            actions = {var: str(value) for var, value in e["actions"].items()}
            assert system.utility(actions) == pytest.approx(e["expected"], abs=e["tol"]), e
        else:
            e = expectation["absent"]
            assert system.query(e["var"]).prob(str(e["value"])) == 0.0, e


def test_every_case_is_checked() -> None:
    assert len(CASES) == 18
    assert {case["domain"] for case in CASES} == {p.name for p in DATA.glob("*.xml")}
