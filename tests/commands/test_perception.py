"""The perception commands, run in-process through ``kille.cli.main`` on synthetic scenes."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from kille import cli
from kille.backends.base import FunctionBackend
from kille.backends.registry import open_backend, register_scheme
from kille.backends.replay.tum import write_tum


def _two_presentations(spec, base_dir):
    """``presented-twice:ID``: a finite source of two frames of the small scene's object ID."""
    with open_backend("synthetic:small") as scene:
        scene.show(spec.target)
        frames = [scene.read(), scene.read()]
    return FunctionBackend.from_frames(frames)


@pytest.fixture(autouse=True)
def _only_perception_commands(monkeypatch):
    register_scheme("presented-twice", _two_presentations)
    monkeypatch.setattr(cli, "COMMAND_MODULES", ("kille.commands.perception",))


@pytest.fixture(scope="module")
def taught_cup(tmp_path_factory):
    """A memory directory that knows one cup."""
    memory = tmp_path_factory.mktemp("taught") / "memory"
    cli.main(
        [
            "teach",
            "--backend",
            "synthetic:small",
            "--show",
            "cup-1",
            "--label",
            "cup",
            "--memory",
            str(memory),
            "--scans",
            "1",
        ]
    )
    return memory


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _teach(capsys, memory, object_id, label, scans="2", *options):
    return _run(
        capsys,
        "teach",
        *options,
        "--backend",
        "synthetic:small",
        "--show",
        object_id,
        "--label",
        label,
        "--memory",
        str(memory),
        "--scans",
        scans,
    )


def test_perceive_lists_the_objects_on_the_table_as_json(capsys):
    code, out, _ = _run(
        capsys, "perceive", "--backend", "synthetic:small", "--segmenter", "tabletop", "--json"
    )
    assert code == 0
    objects = json.loads(out)["objects"]
    assert [o["id"] for o in objects] == [0, 1]
    assert sorted(round(o["centroid"][0], 1) for o in objects) == [-0.2, 0.2]
    assert all(len(o["box"]) == 4 and o["features"] > 10 and o["pixels"] > 500 for o in objects)


def test_perceive_prints_the_object_in_focus(capsys):
    code, out, _ = _run(capsys, "perceive", "--backend", "synthetic:small", "--show", "book-1")
    assert code == 0
    assert out.splitlines()[0] == "1 object(s)"
    assert "centroid=(" in out and "features" in out
    code, out, _ = _run(capsys, "perceive", "--backend", "synthetic:small")  # nothing shown
    assert code == 0 and out.splitlines()[0] == "0 object(s)"


def test_teach_recognise_and_forget(capsys, tmp_path):
    memory = tmp_path / "memory"
    for object_id, label in (("cup-1", "cup"), ("book-1", "book"), ("apple-1", "apple")):
        code, out, _ = _teach(capsys, memory, object_id, label)
        assert code == 0 and f"learned '{label}' from 2 scan(s)" in out
    assert (memory / "objects.json").exists() and (memory / "relations.json").exists()

    recognise = ["recognise", "--backend", "synthetic:small?seed=3", "--show", "book-1"]
    code, out, _ = _run(capsys, *recognise, "--memory", str(memory), "--scans", "2", "--json")
    assert code == 0
    result = json.loads(out)
    assert result["label"] == "book"
    assert result["ranking"][0] == ["book", result["score"]]
    assert {label for label, _ in result["ranking"]} == {"cup", "book", "apple"}

    code, out, _ = _run(capsys, "forget", "--memory", str(memory), "--label", "book")
    assert code == 0 and "forgot 1 instance(s) of 'book'" in out
    code, out, _ = _run(
        capsys, *recognise, "--memory", str(memory), "--scans", "1", "--matcher", "pairwise"
    )
    assert code == 0 and not out.startswith("book")


def test_teach_uses_every_frame_of_a_source_shorter_than_the_scans(capsys, tmp_path):
    code, out, _ = _run(
        capsys,
        "teach",
        "--backend",
        "presented-twice:cup-2",
        "--label",
        "cup",
        "--memory",
        str(tmp_path),
    )
    assert code == 0 and "from 2 scan(s)" in out


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["forget", "--memory", "MEMORY", "--label", "unicorn"], "no object is called 'unicorn'"),
        (["recognise", "--backend", "synthetic:small", "--memory", "EMPTY"], "knows no objects"),
        (["forget", "--memory", "EMPTY/none", "--label", "cup"], "no memory directory"),
        (["perceive", "--backend", "nonsense:thing"], "unknown backend 'nonsense'"),
        (
            ["perceive", "--backend", "presented-twice:cup-1", "--show", "cup-1"],
            "cannot present objects",
        ),
        (
            [
                "teach",
                "--backend",
                "synthetic:small",
                "--label",
                "x",
                "--memory",
                "M",
                "--scans",
                "0",
            ],
            "--scans must be at least 1",
        ),
    ],
)
def test_mistakes_are_reported_as_errors(capsys, tmp_path, taught_cup, argv, message):
    memory = taught_cup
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
    code, _, err = _teach(capsys, tmp_path, "cup-1", "cup")
    assert code == 1 and str(index) in err and "has no manifest.json" in err and "--salvage" in err
    code, _, err = _teach(capsys, tmp_path, "cup-1", "cup", "2", "--salvage")
    assert code == 1 and str(index) in err and "unknown kille-object-memory version 3" in err
    assert index.read_text() == '{"format": "kille-object-memory", "version": 3}'


def test_a_damaged_memory_file_is_refused_and_salvage_reads_the_rest(capsys, tmp_path, taught_cup):
    taught_cup = Path(shutil.copytree(taught_cup, tmp_path / "memory"))
    relations = taught_cup / "relations.json"
    relations.write_text(relations.read_text().replace("[]", "[ ]"))
    before = sorted((p.name, p.read_bytes()) for p in taught_cup.iterdir())
    code, _, err = _teach(capsys, taught_cup, "cup-1", "cup")
    assert code == 1 and f"{relations}: damaged" in err
    assert sorted((p.name, p.read_bytes()) for p in taught_cup.iterdir()) == before
    code, _, err = _teach(capsys, taught_cup, "cup-1", "cup", "2", "--salvage")
    assert code == 0 and f"skipped the damaged file {relations}" in err
    assert (taught_cup / "relations.json.damaged").read_bytes() == dict(before)["relations.json"]


def _record(folder, object_id, scans, seed):
    """A TUM RGB-D recording of the small scene's object presented for ``scans`` frames."""
    with open_backend(f"synthetic:small?seed={seed}") as scene:
        scene.show(object_id)
        scene.jitter()
        write_tum([scene.read() for _ in range(scans)], folder)
    return folder


def test_teach_and_recognise_from_recordings(capsys, tmp_path):
    memory = str(tmp_path / "memory")
    for object_id, label in (("cup-1", "cup"), ("book-1", "book")):
        recording = _record(tmp_path / object_id, object_id, scans=3, seed=1)
        code, out, _ = _run(
            capsys,
            "teach",
            "--backend",
            f"replay:{recording}",
            "--label",
            label,
            "--memory",
            memory,
        )
        assert code == 0 and "from 3 scan(s)" in out  # all of a recording shorter than N
    probe = _record(tmp_path / "probe", "cup-1", scans=2, seed=9)
    code, out, _ = _run(
        capsys, "recognise", "--backend", f"replay:{probe}", "--memory", memory, "--json"
    )
    assert code == 0 and json.loads(out)["label"] == "cup"


def test_the_json_shown_in_the_docs_is_what_the_commands_print(capsys, tmp_path):
    doc = (Path(__file__).resolve().parents[2] / "docs" / "perception.md").read_text()
    shown = [json.loads(line) for line in doc.splitlines() if line.startswith("{")]
    perceived, recognised = (next(s for s in shown if key in s) for key in ("objects", "label"))
    code, out, _ = _run(
        capsys, "perceive", "--backend", "synthetic:small", "--segmenter", "tabletop", "--json"
    )
    printed = json.loads(out)["objects"]
    assert code == 0 and len(printed) == len(perceived["objects"])
    for now, documented in zip(printed, perceived["objects"], strict=True):
        assert set(now) == set(documented)
        assert now["centroid"] == pytest.approx(documented["centroid"], abs=0.01)
    _teach(capsys, tmp_path, "book-1", "book", scans="1")
    code, out, _ = _run(
        capsys,
        "recognise",
        "--backend",
        "synthetic:small",
        "--show",
        "book-1",
        "--memory",
        str(tmp_path),
        "--scans",
        "1",
        "--json",
    )
    assert set(json.loads(out)) == set(recognised)


def test_perceive_says_why_it_sees_nothing_and_names_what_it_sees(capsys) -> None:
    code, out, _ = _run(capsys, "perceive", "--backend", "synthetic:tabletop")
    assert code == 0 and out.startswith("0 object(s)")
    assert "--segmenter tabletop" in out and "presentation area" in out
    code, out, _ = _run(
        capsys, "perceive", "--backend", "synthetic:tabletop", "--segmenter", "tabletop"
    )
    lines = out.splitlines()[1:]
    assert code == 0 and all(line.startswith("  segment ") for line in lines)
    shown = [line.rsplit("shows ", 1)[-1] for line in lines]
    assert len(shown) == len(set(shown)), "a segment is one physical object, reported once"
    assert {"book-1", "shoe-box-1", "teddy-bear-1"} <= set(shown)
    code, out, _ = _run(capsys, "perceive", "--backend", "synthetic:small", "--show", "cup-1")
    assert out.splitlines()[1].endswith("shows cup-1")
