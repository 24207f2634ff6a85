"""Nothing learned is lost: loads are whole or change nothing, every memory file is checked, bad
files are refused by name, stale temporaries go, files follow the umask."""

from __future__ import annotations

import io
import json
import os
import stat
import sys
import time
from pathlib import Path

import pytest

from kille.agent.agent import Agent
from kille.backends.registry import open_backend
from kille.cli import main
from kille.errors import ModelFileError
from kille.evaluation.reporting import Report
from kille.memory_folder import MANIFEST_FILE, MemoryFolder

TEACH = [":show cup-1", "This is a cup.", ":show book-1", "This is a zorp."]


@pytest.fixture(scope="module")
def taught(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A memory holding a cup and a taught noun ("zorp"), saved by the console."""
    memory = tmp_path_factory.mktemp("taught") / "memory"
    with open_backend("synthetic:tabletop") as backend:
        agent = Agent(backend, memory=memory, scans=1, told_of_changes=True).setup()
        agent.backend.show("cup-1")  # type: ignore[attr-defined]
        agent.notice_scene_change()
        assert agent.say("This is a cup.").replies == ("OK, I learned a cup.",)
        agent.backend.show("book-1")  # type: ignore[attr-defined]
        agent.notice_scene_change()
        assert agent.say("This is a zorp.").replies == ("OK, I learned a zorp.",)
    return memory


def _copy(taught: Path, tmp_path: Path) -> Path:
    target = tmp_path / "memory"
    target.mkdir()
    for path in taught.iterdir():
        (target / path.name).write_bytes(path.read_bytes())
    return target


def _agent(memory: Path | None, salvage: bool = False) -> Agent:
    backend = open_backend("synthetic:tabletop")
    return Agent(backend, memory=memory, scans=1, salvage=salvage).setup()


def _console(
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    *lines: str,
    options: tuple[str, ...] = (),
) -> tuple[str, str]:
    monkeypatch.setattr(sys, "stdin", io.StringIO("".join(f"{line}\n" for line in lines)))
    assert main(["console", "--scans", "1", *options]) == 0
    captured = capsys.readouterr()
    return captured.out, captured.err


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_a_save_writes_a_manifest_of_every_file(taught: Path) -> None:
    manifest = json.loads((taught / MANIFEST_FILE).read_text())
    names = {p.name for p in taught.iterdir()} - {MANIFEST_FILE}
    assert set(manifest["files"]) == names and manifest["pending"] == {}
    assert {"objects.json", "relations.json", "lexicon.yaml"} <= names


@pytest.mark.parametrize("target", ["missing", "empty", "foreign"])
def test_loading_no_memory_is_an_error_that_changes_nothing(
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    tmp_path: Path,
    taught: Path,
    target: str,
) -> None:
    memory = _copy(taught, tmp_path)
    folder = tmp_path / target
    if target != "missing":
        folder.mkdir()
    if target == "foreign":
        (folder / "notes.txt").write_text("my shopping list\n")
    before = _snapshot(memory)
    out, _ = _console(
        monkeypatch,
        capsys,
        f":load {folder}",
        ":show cup-1",
        "What is this?",
        ":show book-1",
        "This is a box.",
        options=("--memory", str(memory)),
    )
    assert f"error: {folder}: " in out and "loaded" not in out
    assert "kille: I think this is a cup" in out
    # The autosave after "This is a box." kept the cup and the zorp.
    labels = [i["label"] for i in json.loads((memory / "objects.json").read_text())["instances"]]
    assert labels == ["cup", "zorp", "box"]
    assert "zorp" in (memory / "lexicon.yaml").read_text()
    assert before.keys() <= _snapshot(memory).keys() | {n for n in before if n.endswith(".npz")}


@pytest.mark.parametrize(
    ("name", "old", "new"),
    [
        ("objects.json", '"label": "cup"', '"label": "bup"'),
        (
            "relations.json",
            '"examples": []',
            '"examples": [{"description": "on", "offset": [0, 0, 0]}]',
        ),
        ("lexicon.yaml", "zorp", "zorq"),
    ],
)
def test_a_damaged_file_is_refused_by_name_and_salvage_reads_the_rest(
    tmp_path: Path, taught: Path, name: str, old: str, new: str
) -> None:
    memory = _copy(taught, tmp_path)
    damaged = memory / name
    text = damaged.read_text()
    assert old in text
    damaged.write_text(text.replace(old, new, 1))
    before = _snapshot(memory)
    with pytest.raises(ModelFileError, match="damaged") as raised:
        _agent(memory)
    assert raised.value.path == str(damaged)
    with open_backend("synthetic:tabletop") as backend:
        agent = Agent(backend, scans=1).setup()
        with pytest.raises(ModelFileError, match="damaged"):
            agent.load_from(memory)
    assert _snapshot(memory) == before
    agent = _agent(memory, salvage=True)
    assert agent.skipped == [damaged] or (name == "objects.json" and damaged in agent.skipped)
    assert _snapshot(memory) == before, "salvaging reads, it does not write"
    labels = agent.perception.memory.labels
    assert ("cup" in labels) == (name != "objects.json")
    assert agent.parser.lexicon.knows_noun("zorp") == (name != "lexicon.yaml")
    agent.save()
    assert (memory / f"{name}.damaged").read_bytes() == before[name]
    assert _agent(memory).perception.memory.labels == labels


def test_a_memory_without_manifest_is_refused_then_adopted_with_salvage(
    tmp_path: Path, taught: Path
) -> None:
    memory = _copy(taught, tmp_path)
    (memory / MANIFEST_FILE).unlink()
    with pytest.raises(ModelFileError, match="no manifest.json .*--salvage"):
        _agent(memory)
    agent = _agent(memory, salvage=True)
    assert set(agent.perception.memory.labels) == {"cup", "zorp"}
    agent.save()
    assert set(_agent(memory).perception.memory.labels) == {"cup", "zorp"}


@pytest.mark.parametrize("name", ["objects.json", "relations.json", "lexicon.yaml"])
def test_deeply_nested_files_are_refused_and_the_console_goes_on(
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    tmp_path: Path,
    taught: Path,
    name: str,
) -> None:
    memory = _copy(taught, tmp_path)
    nested = "[" * 100_000 + "]" * 100_000
    MemoryFolder(memory).write({name: nested.encode()})  # checksummed: only its content is bad
    with pytest.raises(ModelFileError, match="nest") as raised:
        _agent(memory)
    assert raised.value.path == str(memory / name)
    out, _ = _console(monkeypatch, capsys, f":load {memory}", ":show cup-1", "This is a cup.")
    assert f"error: {memory / name}" in out and "nest" in out
    assert "kille: OK, I learned a cup." in out


def test_stale_temporaries_are_removed_when_a_memory_is_opened(
    tmp_path: Path, taught: Path
) -> None:
    memory = _copy(taught, tmp_path)
    stale = [memory / ".lexicon.yaml.kille-0123abcd.tmp", memory / ".objects.json.k2_9zq8x"]
    fresh = memory / ".relations.json.kille-89abcdef.tmp"
    for path in [*stale, fresh]:
        path.write_text("half a file")
    old = time.time() - 3600
    for path in stale:
        os.utime(path, (old, old))
    (memory / ".notes.txt.k2_9zq8x").write_text("not ours")
    _agent(memory)
    assert not any(p.exists() for p in stale)
    assert fresh.exists(), "a young temporary may belong to a save in progress"
    assert (memory / ".notes.txt.k2_9zq8x").exists()


def test_files_written_honour_the_umask(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    previous = os.umask(0o022)
    try:
        _console(
            monkeypatch,
            capsys,
            *TEACH,
            f":save {tmp_path / 'saved'}",
            f":view {tmp_path / 'view.png'}",
            options=("--memory", str(tmp_path / "memory")),
        )
        main(
            ["record", "--backend", "synthetic:small", "--frames", "2", str(tmp_path / "recording")]
        )
        main(
            [
                "domain",
                "convert",
                str(Path("dialogue_rules") / "kille.yaml"),
                "-o",
                str(tmp_path / "converted.yaml"),
            ]
        )
        report = Report("figures")
        report.text("nothing to report")
        report.write(tmp_path / "report" / "report.md")
    finally:
        os.umask(previous)
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert len(written) > 10
    modes = {p.relative_to(tmp_path): stat.S_IMODE(p.stat().st_mode) for p in written}
    assert all(mode == 0o644 for mode in modes.values()), modes
