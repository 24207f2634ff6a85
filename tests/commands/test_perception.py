"""The perception commands, run in-process through ``kille.cli.main`` on frame-list backends."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "perception"))

from perception_frames import Patch, frame_with  # noqa: E402

from kille import cli  # noqa: E402
from kille.backends.base import FunctionBackend  # noqa: E402
from kille.backends.registry import register_scheme  # noqa: E402

TEXTURES = {"cup": 1, "book": 2, "car": 3}


def _frames(seed: int, shift: int = 0, first_seed: int = 0, count: int = 3):
    patch = Patch(260, 180, 120, 110, 0.85, seed)
    return [
        frame_with([patch], noise=4, shift=(shift + k, 0), seed=first_seed + k)
        for k in range(count)
    ]


def _frames_backend(spec, base_dir):
    """``frames-test:NAME``: a few frames of one textured object, or of two objects for 'pair'."""
    if spec.target == "pair":
        patches = [Patch(100, 200, 90, 80, 0.8, 2), Patch(400, 150, 100, 100, 0.9, 3)]
        return FunctionBackend.from_frames([frame_with(patches)])
    seed, _, probe = spec.target.partition("-")
    shift, first = (20, 50) if probe else (0, 0)
    return FunctionBackend.from_frames(_frames(TEXTURES[seed], shift, first))


@pytest.fixture(autouse=True)
def _only_perception_commands(monkeypatch):
    register_scheme("frames-test", _frames_backend)
    monkeypatch.setattr(cli, "COMMAND_MODULES", ("kille.commands.perception",))


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_perceive_lists_the_objects_as_json(capsys):
    code, out, _ = _run(capsys, "perceive", "--backend", "frames-test:pair", "--json")
    assert code == 0
    objects = json.loads(out)["objects"]
    assert [o["box"] for o in objects] == [[400, 150, 100, 100], [100, 200, 90, 80]]
    assert [o["id"] for o in objects] == [0, 1]
    assert objects[0]["centroid"][2] == pytest.approx(0.9, abs=1e-3)
    assert all(o["features"] > 20 for o in objects)


def test_perceive_prints_a_readable_list(capsys):
    code, out, _ = _run(capsys, "perceive", "--backend", "frames-test:pair")
    assert code == 0
    assert out.splitlines()[0] == "2 object(s)"
    assert "box [400, 150, 100, 100]" in out


def test_teach_recognise_and_forget(capsys, tmp_path):
    memory = str(tmp_path / "memory")
    for label in TEXTURES:
        code, out, _ = _run(
            capsys,
            "teach",
            "--backend",
            f"frames-test:{label}",
            "--label",
            label,
            "--memory",
            memory,
        )
        assert code == 0 and f"learned '{label}' from 3 scan(s)" in out
    assert (tmp_path / "memory" / "objects.json").exists()

    code, out, _ = _run(
        capsys, "recognise", "--backend", "frames-test:book-probe", "--memory", memory, "--json"
    )
    assert code == 0
    result = json.loads(out)
    assert result["label"] == "book"
    assert result["ranking"][0] == ["book", result["score"]]
    assert {label for label, _ in result["ranking"]} == set(TEXTURES)

    code, out, _ = _run(capsys, "forget", "--memory", memory, "--label", "book")
    assert code == 0 and "forgot 1 instance(s) of 'book'" in out
    code, out, _ = _run(
        capsys,
        "recognise",
        "--backend",
        "frames-test:book-probe",
        "--memory",
        memory,
        "--matcher",
        "pairwise",
    )
    assert code == 0 and not out.startswith("book")


def test_teach_with_fewer_frames_than_scans_uses_all_of_them(capsys, tmp_path):
    code, out, _ = _run(
        capsys,
        "teach",
        "--backend",
        "frames-test:cup",
        "--label",
        "cup",
        "--memory",
        str(tmp_path),
        "--scans",
        "2",
    )
    assert code == 0 and "from 2 scan(s)" in out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["forget", "--memory", "MEMORY", "--label", "unicorn"], "no object is called 'unicorn'"),
        (["recognise", "--backend", "frames-test:cup", "--memory", "EMPTY"], "knows no objects"),
        (["forget", "--memory", "EMPTY/none", "--label", "cup"], "no memory directory"),
        (["perceive", "--backend", "nonsense:thing"], "unknown backend 'nonsense'"),
        (
            [
                "teach",
                "--backend",
                "frames-test:cup",
                "--label",
                "x",
                "--memory",
                "MEMORY",
                "--show",
                "a",
            ],
            "cannot present objects",
        ),
        (
            [
                "teach",
                "--backend",
                "frames-test:cup",
                "--label",
                "x",
                "--memory",
                "MEMORY",
                "--scans",
                "0",
            ],
            "--scans must be at least 1",
        ),
    ],
)
def test_mistakes_are_reported_as_errors(capsys, tmp_path, argv, message):
    memory = tmp_path / "memory"
    _run(capsys, "teach", "--backend", "frames-test:cup", "--label", "cup", "--memory", str(memory))
    (tmp_path / "empty").mkdir()
    argv = [
        a.replace("MEMORY", str(memory)).replace("EMPTY", str(tmp_path / "empty")) for a in argv
    ]
    code, _, err = _run(capsys, *argv)
    assert code == 1
    assert err.startswith("kille: error:") and message in err


def test_a_corrupt_memory_is_reported_and_left_alone(capsys, tmp_path):
    index = tmp_path / "objects.json"
    index.write_text('{"format": "kille-object-memory", "version": 3}')
    code, _, err = _run(
        capsys, "teach", "--backend", "frames-test:cup", "--label", "cup", "--memory", str(tmp_path)
    )
    assert code == 1 and str(index) in err and "unknown kille-object-memory version 3" in err
    assert index.read_text() == '{"format": "kille-object-memory", "version": 3}'
