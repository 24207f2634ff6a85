"""OpenDial's example domains played to the end by scripted users: kille's transcripts (actions
and replies) are those Java OpenDial gave for the same scripts (``data/opendial_transcripts``,
written by ``benchmarks/opendial_java.py transcripts``; where OpenDial samples, every transcript
it gave is kept, and kille must follow one of them)."""

from pathlib import Path

import pytest
from opendial_reference import (
    EXAMPLE_DIALOGUES,
    EXAMPLES,
    matches,
    reference_transcripts,
    transcript,
)

from kille.engine import load_domain
from kille.engine.writers.writer import write_yaml


@pytest.mark.parametrize("name", sorted(EXAMPLE_DIALOGUES))
def test_transcript_follows_opendial(name: str) -> None:
    references = reference_transcripts(name)
    assert references, f"no reference transcript for {name}"
    ours = transcript(name)
    problems = [matches(ours, reference) for reference in references]
    assert any(not p for p in problems), "\n".join(min(problems, key=len))


def test_dialogues_are_played_to_the_end() -> None:
    endings = {name: transcript(name)[-1] for name in EXAMPLE_DIALOGUES}
    assert endings["flightbooking"] == "system: Thank you for your order and welcome back!"
    assert endings["pizzas"] == "system: Thank you for your order, goodbye!"
    assert endings["pizzas-v2"] == "system: Thank you for your order, goodbye!"


def test_transcripts_repeat_exactly() -> None:
    assert transcript("flightbooking") == transcript("flightbooking")


@pytest.mark.parametrize("name", sorted(EXAMPLE_DIALOGUES))
def test_converted_domain_plays_the_same(name: str, tmp_path: Path) -> None:
    converted = tmp_path / "converted.yaml"
    converted.write_text(write_yaml(load_domain(EXAMPLES / EXAMPLE_DIALOGUES[name])))
    assert transcript(name, converted) == transcript(name)


def test_utility_rules_value_actions_on_the_values_the_round_began_with() -> None:
    """A utility rule fired in the round a probability rule rewrites what it reads: OpenDial's
    planner values the actions on the old value (its utility nodes hang on the nodes the round
    began with). The reference is Java OpenDial's ``KilleDriver run`` on the domain."""
    domain = Path(__file__).parent / "data" / "utility-round-start.xml"
    ours = transcript("utility-round-start", domain)
    assert ours[3] == "a_m: SawOld"
    assert not matches(ours, reference_transcripts("utility-round-start")[0])
