"""``kille domain convert`` writes YAML for every domain that loads, and the YAML domain behaves
as the original: every domain the project ships or tests with."""

from __future__ import annotations

from pathlib import Path

import pytest
from domain_helpers import OPENDIAL

from kille.cli import main
from kille.engine.readers.loader import load_domain
from kille.engine.system import DialogueSystem
from kille.engine.values import format_value
from kille.engine.writers.domain_compare import comparable
from kille.errors import DomainError, EngineError

ROOT = Path(__file__).resolve().parents[2]
CONVERT = Path(__file__).parent / "data" / "convert"
DOMAINS = sorted(
    [
        *(ROOT / "dialogue_rules").glob("*.yaml"),
        *OPENDIAL.glob("*.xml"),
        CONVERT / "example-pizzas.xml",
        CONVERT / "example-flightbooking.xml",
    ]
)
TURNS = [
    {"hello": 1.0},
    {"I want a pizza with ham": 0.6, "I want a big pizza": 0.3},
    {"I want to fly to Oslo": 0.8},
    {"yes": 0.7, "no": 0.2},
]


def _state(system: DialogueSystem) -> dict[str, list[tuple[str, float]]]:
    state = {}
    for variable in system.variables():
        marginal = system.query(variable)
        if marginal.density is not None:
            state[variable] = [(marginal.density.describe(), 1.0)]
        else:
            state[variable] = sorted((format_value(v), round(p, 6)) for v, p in marginal.items())
    return state


def _run(domain_path: Path) -> list[dict[str, list[tuple[str, float]]]]:
    system = DialogueSystem(load_domain(domain_path), planner=False)
    system.start()
    states = [_state(system)]
    for turn in TURNS:
        system.add_user_input(turn)
        states.append(_state(system))
    return states


@pytest.mark.parametrize("path", DOMAINS, ids=lambda p: p.name)
def test_every_domain_converts_and_behaves_the_same(
    path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    output = tmp_path / f"{path.stem}.yaml"
    assert main(["domain", "convert", str(path), "-o", str(output)]) == 0
    assert "Traceback" not in capsys.readouterr().err
    assert comparable(load_domain(output)) == comparable(load_domain(path))
    assert _run(output) == _run(path)


REPOSITORY = Path(__file__).parent / "data" / "opendial_repository"
REPOSITORY_DOMAINS = sorted(REPOSITORY.glob("**/*.xml"))
"""The 82 XML domains of OpenDial's repository (``domains/`` and ``test/domains/``)."""


@pytest.mark.slow  # 82 domains: about a minute
@pytest.mark.parametrize("path", REPOSITORY_DOMAINS, ids=lambda p: str(p.relative_to(REPOSITORY)))
def test_every_opendial_domain_round_trips(
    path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Each domain of OpenDial's repository converts to YAML that loads as the same domain and
    plays the same turns; one OpenDial refuses is refused by ``convert`` too, with the reason."""
    output = tmp_path / f"{path.stem}.yaml"
    try:
        original = load_domain(path)
    except DomainError as error:
        assert main(["domain", "convert", str(path), "-o", str(output)]) != 0
        err = capsys.readouterr().err
        assert "Traceback" not in err and error.message.split(":")[0] in err
        assert not output.exists()
        return
    assert main(["domain", "convert", str(path), "-o", str(output)]) == 0
    assert "Traceback" not in capsys.readouterr().err
    assert comparable(load_domain(output)) == comparable(original)
    assert _behaviour(output) == _behaviour(path)


def _behaviour(path: Path) -> object:
    """The states of :func:`_run`, or the error it stops with (its message and rule: a domain
    whose parameters OpenDial's tests read from another file cannot play alone)."""
    try:
        return _run(path)
    except EngineError as error:
        return error.message, error.rule
