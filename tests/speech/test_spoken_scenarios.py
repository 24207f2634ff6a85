"""Spoken scenarios: the tutorial spoken by a synthetic voice, recordings as steps, errors."""

from __future__ import annotations

from pathlib import Path

import pytest

from kille.agent.scenario import load_scenario, run_scenario
from kille.errors import ScenarioError
from kille.speech.audio import write_wav
from kille.speech.synthesis import cached_speech

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


def write_scenario(tmp_path: Path, steps: str) -> Path:
    path = tmp_path / "spoken.yaml"
    path.write_text(f"backend: synthetic:tabletop\nscans: 2\nsteps:\n{steps}", "utf-8")
    return path


def test_recordings_as_steps(tmp_path: Path) -> None:
    write_wav(tmp_path / "cup.wav", cached_speech("festival:kal_diphone", "This is a cup."))
    write_wav(tmp_path / "what.wav", cached_speech("festival:kal_diphone", "What is this?"))
    path = write_scenario(
        tmp_path,
        "  - show: cup-1\n"
        "  - user: This is a cup.\n    audio: cup.wav\n"
        "  - expect: OK, I learned a cup.\n"
        "  - audio: what.wav\n"
        "  - expect: I think this is a cup\n",
    )
    outcome = run_scenario(path)
    assert outcome.passed, outcome.failure
    assert [(t.speaker, t.text) for t in outcome.transcript][:2] == [
        ("user", "This is a cup."),
        ("heard", "this is a cup"),
    ]
    assert ("heard", "what is this") in [(t.speaker, t.text) for t in outcome.transcript]


def test_a_missing_recording_names_the_step(tmp_path: Path) -> None:
    path = write_scenario(tmp_path, "  - show: cup-1\n  - audio: missing.wav\n")
    with pytest.raises(ScenarioError, match=r"spoken\.yaml:5: step 'audio': .*missing\.wav"):
        run_scenario(path)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("noise: loud\n", "'noise' is a signal-to-noise ratio"),
        ("voice: 3\n", "'voice' must be a text"),
    ],
)
def test_bad_speech_settings(tmp_path: Path, text: str, message: str) -> None:
    path = write_scenario(tmp_path, "  - user: hello\n")
    path.write_text(text + path.read_text("utf-8"), "utf-8")
    with pytest.raises(ScenarioError, match=message):
        load_scenario(path)


def test_heard_and_audio_do_not_mix(tmp_path: Path) -> None:
    path = write_scenario(tmp_path, "  - user: hi\n    heard: ho\n    audio: a.wav\n")
    with pytest.raises(ScenarioError, match="exactly one of"):
        load_scenario(path)
