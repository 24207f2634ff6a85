"""``kille run``: transcripts, exit codes, JSON, backend switching and scenario errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kille.agent.scenario import load_scenario
from kille.backends.spec import loop_spec
from kille.cli import main
from kille.errors import ScenarioError

TEACH = """\
backend: synthetic:tabletop
scans: 1
steps:
  - show: cup-1
  - user: This is a cup.
  - expect: {expect}
"""


def write(tmp_path: Path, text: str, name: str = "s.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_transcript_and_success(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", str(write(tmp_path, TEACH.format(expect="ok, I LEARNED a cup")))]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[:2] == ["user: This is a cup.", "kille: OK, I learned a cup."]
    assert out[-1].startswith("passed")


def test_the_first_differing_reply_is_shown(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write(tmp_path, TEACH.format(expect="I learned a mug"))
    assert main(["run", str(path)]) == 1
    last = capsys.readouterr().out.splitlines()[-1]
    assert last == (
        f"FAILED: {path}:6: expected /I learned a mug/, the reply was: OK, I learned a cup."
    )


def test_json_transcript(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "--json", str(write(tmp_path, TEACH.format(expect="cup")))]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["passed"] is True and data["failure"] is None
    assert data["transcript"][1] == {
        "speaker": "kille",
        "text": "OK, I learned a cup.",
        "line": 5,
        "act": "Teach(cup)",
    }


def test_switching_to_a_replay_mid_session(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    recording = tmp_path / "recordings" / "cup-2"
    record = ["record", "--backend", "synthetic:tabletop", "--show", "cup-2", "--frames", "2"]
    assert main([*record, str(recording)]) == 0
    scenario = """\
backend: synthetic:tabletop
scans: 3
steps:
  - show: cup-1
  - user: This is a cup.
  - show: book-1
  - user: This is a book.
  - backend: replay:recordings/cup-2
  - user: What is this?
  - expect: this is a cup
"""
    assert main(["run", str(write(tmp_path, scenario))]) == 0
    assert "passed" in capsys.readouterr().out


def test_replays_loop() -> None:
    assert loop_spec("replay:x") == "replay:x?loop=1"
    assert loop_spec("replay:x?rate=30") == "replay:x?rate=30&loop=1"
    assert loop_spec("replay:x?loop=0") == "replay:x?loop=0"
    assert loop_spec("synthetic:tabletop") == "synthetic:tabletop"


@pytest.mark.parametrize(
    ("text", "line", "message"),
    [
        ("backend: synthetic:tabletop\nsteps: [\n", 3, "not valid YAML"),
        ("- a list\n", None, "a scenario is a mapping"),
        ("backend: synthetic:tabletop\nstep: []\n", 2, "unknown key 'step'"),
        ("steps:\n  - user: hi\n", 1, "'backend' must be a text"),
        ("backend: synthetic:tabletop\nsteps: []\n", 2, "'steps' must be a non-empty list"),
        ("backend: synthetic:tabletop\nscans: 0\nsteps:\n  - user: hi\n", 2, "'scans'"),
        ("backend: synthetic:tabletop\nsteps:\n  - user: hi\n  - say: hi\n", 4, "step 2: a step"),
        ("backend: synthetic:tabletop\nsteps:\n  - user: a\n    expect: b\n", 3, "exactly one"),
        ("backend: synthetic:tabletop\nsteps:\n  - expect: '('\n", 3, "bad regular expression"),
        ("backend: synthetic:tabletop\nsteps:\n  - place: {id: cup-1}\n", 3, "'place' needs"),
        ("backend: synthetic:tabletop\nsteps:\n  - move: {id: cup-1, by: [1]}\n", 3, "'move'"),
        ("backend: synthetic:tabletop\nsteps:\n  - expect: heard\n    heard: x\n", 3, "exactly"),
        ("backend: synthetic:tabletop\nmemory: [a]\nsteps:\n  - user: hi\n", 2, "'memory'"),
        ("backend: x\nsteps:\n  - user: a\n    heard: {a: 0.8, b: 0.7}\n", 3, "step 1: 'heard'"),
        ("backend: x\nsteps:\n  - user: a\n    heard: [a]\n", 3, "n-best list"),
    ],
)
def test_bad_scenarios_name_the_file_and_line(
    tmp_path: Path, text: str, line: int | None, message: str
) -> None:
    path = write(tmp_path, text)
    with pytest.raises(ScenarioError, match=message) as caught:
        load_scenario(path)
    assert caught.value.path == str(path)
    assert caught.value.line == line


@pytest.mark.parametrize(
    ("steps", "line", "message"),
    [
        ("  - show: no-such-thing\n", 5, "step 'show': no object 'no-such-thing'"),
        ("  - place: {id: cup-1, x: 9, y: 9}\n", 5, "step 'place': cannot place"),
        ("  - backend: replay:missing\n", 5, "backend: "),
        ("  - move: {id: cup-3, to: [0, 1, 0]}\n", 5, "not in the scene"),
    ],
)
def test_steps_that_fail_name_the_step(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], steps: str, line: int, message: str
) -> None:
    path = write(tmp_path, f"backend: synthetic:tabletop\nscans: 1\nsteps:\n  - user: hi\n{steps}")
    assert main(["run", str(path)]) == 1
    error = capsys.readouterr().err
    assert error.startswith(f"kille: error: {path}:{line}: ")
    assert message in error


def test_scene_steps_need_a_scene(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    recording = tmp_path / "rec"
    assert main(["record", "--backend", "synthetic:small", "--frames", "1", str(recording)]) == 0
    path = write(tmp_path, "backend: replay:rec\nsteps:\n  - show: cup-1\n")
    assert main(["run", str(path)]) == 1
    assert "this backend cannot change the scene" in capsys.readouterr().err


def test_a_backend_that_cannot_open_names_its_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = write(tmp_path, "# a comment\nbackend: nosuch:thing\nsteps:\n  - user: hi\n")
    assert main(["run", str(path)]) == 1
    assert capsys.readouterr().err.startswith(f"kille: error: {path}:2: backend: ")


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="cannot read the scenario"):
        load_scenario(tmp_path / "nope.yaml")
