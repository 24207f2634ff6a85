"""The agent's console with piped input: replies, scene commands, state, models, the view."""

from __future__ import annotations

import io
import sys
from pathlib import Path

import cv2
import pytest

from kille.cli import main


def run_console(
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    *lines: str,
    options: tuple[str, ...] = (),
) -> str:
    monkeypatch.setattr(sys, "stdin", io.StringIO("".join(f"{line}\n" for line in lines)))
    assert main(["console", "--scans", "2", *options]) == 0
    return capsys.readouterr().out


def test_piped_session_teaches_and_asks(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    view = tmp_path / "view.png"
    out = run_console(
        monkeypatch,
        capsys,
        ":show cup-1",
        "This is a cup.",
        ":show cup-2",
        "What is this?",
        ":var percept",
        f":view {view} red",
        ":rotate cup-2 30",
        ":place cup-3 0.3 1.5",
        ":remove cup-3",
        ":move cup-2 0.01 0",
        f":save {tmp_path / 'saved'}",
        f":load {tmp_path / 'saved'}",
        ":state",
        ":quit",
        "This is never read.",
    )
    lines = out.splitlines()
    assert "kille: OK, I learned a cup." in lines
    assert any(line.startswith("kille: I think this is a cup") for line in lines)
    assert "percept: Recognised(cup) (1.000)" in lines
    assert f"wrote {view}" in lines
    assert cv2.imread(str(view)).shape == (480, 640, 3)
    assert (tmp_path / "saved" / "objects.json").exists()
    assert any(line.startswith("a_u: AskWhat") for line in lines)
    assert "never read" not in out


def test_bad_commands_and_input_do_not_stop_the_console(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    corrupt = tmp_path / "corrupt"
    corrupt.mkdir()
    (corrupt / "objects.json").write_text("{not json", encoding="utf-8")
    out = run_console(
        monkeypatch,
        capsys,
        ":show no-such-object",
        ":move cup-1 x y",
        ":frobnicate",
        f":load {corrupt}",
        ":view",
        ":backend nosuch:thing",
        "",
        "\x00\x7f zzz",
        "Do you see a blue object?",
    )
    lines = out.splitlines()
    assert any("no object 'no-such-object'" in line for line in lines)
    assert any(line.startswith("error: could not convert") for line in lines)
    assert "Unknown command ':frobnicate'. Type :help for the commands." in lines
    assert any(line.startswith("error:") and "objects.json" in line for line in lines)
    assert any("unknown backend scheme" in line.lower() or "nosuch" in line for line in lines)
    assert lines[-1] == "kille: Yes, I see 2 blue objects."


def test_engine_only_console_still_works(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    domain = tmp_path / "d.yaml"
    domain.write_text(
        "models:\n  - id: m\n    trigger: u_u\n    rules:\n      - if: {var: u_u, contains: hi}\n"
        "        then: {util: 1, set: {u_m: Hello}}\n",
        encoding="utf-8",
    )
    monkeypatch.setattr(sys, "stdin", io.StringIO("hi\n"))
    assert main(["console", "--domain", str(domain)]) == 0
    assert capsys.readouterr().out == "system: Hello\n"


def test_a_corrupt_memory_folder_is_an_error_naming_the_file(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    (tmp_path / "objects.json").write_text("[]", encoding="utf-8")
    before = (tmp_path / "objects.json").read_bytes()
    assert main(["console", "--memory", str(tmp_path)]) == 1
    assert "objects.json" in capsys.readouterr().err
    assert (tmp_path / "objects.json").read_bytes() == before


def test_an_nbest_line_weighs_the_acts(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    out = run_console(
        monkeypatch,
        capsys,
        ":show book-1",
        "This is a box (0.4) ; This is a book (0.5)",
        ":var a_u",
        "hello (2)",
        "Is this a book? (0.9)",
    )
    lines = out.splitlines()
    assert "kille: OK, I learned a book." in lines
    assert "a_u: Teach(book) (0.500), Teach(box) (0.400), None (0.100)" in lines
    assert "error: the probability of 'hello' must lie in [0, 1], not 2" in lines
    assert lines[-1] == "kille: Yes, this is a book."


def test_words_heard_one_by_one_can_be_taken_back_and_get_early_feedback(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    out = run_console(
        monkeypatch,
        capsys,
        ":word Do you see the",
        ":word purple",
        ":revoke",
        ":word red",
        ":revoke 9",
        ":revoke",
        ":word Is there a red",
        ":revoke 2",
        ":word a purple object",
        ":end",
        ":revoke x",
    )
    lines = out.splitlines()
    assert "heard so far: Do you see the" in lines
    assert "kille: I do not see any purple object." in lines
    assert "heard so far: Do you see the red" in lines
    assert "no word to take back" in lines
    assert "heard so far: Is there" in lines
    assert lines.count("kille: I do not see any purple object.") == 2
    assert "kille: I could not find any purple object." in lines
    assert any(line.startswith("error: usage: :revoke [N]") for line in lines)
