"""``kille ground``, run in-process through ``kille.cli.main`` on a scene file the test writes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from kille import cli

SCENE = {
    "version": 1,
    "objects": [
        {
            "id": name,
            "category": "thing",
            "shape": "box",
            "size": [0.08, 0.08, 0.06],
            "colour": colour,
            "place": {"x": x, "y": 1.4},
        }
        for name, colour, x in (("red-1", [200, 30, 30], -0.2), ("blue-1", [40, 70, 170], 0.2))
    ],
}


@pytest.fixture
def backend(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> str:
    monkeypatch.setattr(cli, "COMMAND_MODULES", ("kille.commands.ground",))
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(SCENE))
    return f"synthetic:{path}"


@pytest.mark.parametrize("mode", [[], ["--no-attention"]])
def test_json_reply_referents_and_seconds(
    backend: str, mode: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["ground", "--backend", backend, "--json", *mode, "Do you see the red object?"]
    assert cli.main(argv) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["reply"] == "Yes: the red object is the one on the left."
    assert result["referents"] == ["red-1"]
    assert isinstance(result["seconds"], float) and result["seconds"] > 0
    assert result["act"] == "AskSee(def,[red],object)"


def test_text_output(backend: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["ground", "--backend", backend, "Is there a green object?"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "I could not find any green object."
    assert lines[2:] == ["referents: -", "time: -"]


def test_unknown_backend_is_an_error(backend: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["ground", "--backend", "nowhere:x", "Do you see it?"]) == 1
    assert "unknown backend" in capsys.readouterr().err


def test_incremental_output_narrows_word_by_word(
    backend: str, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["ground", "--backend", backend, "--incremental", "Do you see the blue object?"]
    assert cli.main(argv) == 0
    lines = capsys.readouterr().out.splitlines()
    word, candidates = lines[3].split(maxsplit=1)
    assert word == "the" and set(candidates.removeprefix("e1: ").split(", ")) == {"red-1", "blue-1"}
    assert lines[4].split(maxsplit=1) == ["blue", "e1: blue-1"]
    assert lines[6].startswith("Yes: the blue object is the one on the ")


def test_a_bare_description_is_grounded(capsys) -> None:
    assert cli.main(["ground", "--backend", "synthetic:tabletop", "the red object"]) == 0
    out = capsys.readouterr().out
    assert "act: Mention(def,[red],object)" in out and "nothing to look for" not in out
    found = next(line for line in out.splitlines() if line.startswith("referents: "))
    assert sorted(found.removeprefix("referents: ").split(", ")) == ["apple-1", "car-1"]
