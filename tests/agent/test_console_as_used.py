"""The console as a person uses it: Ctrl-C, blank lines, summarised state, objects and absolute
placement, errors in the user's terms, a view with a legend that knows taught nouns."""

from __future__ import annotations

import builtins
import io
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from kille.cli import main
from kille.engine.state import Marginal


def _console(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], *lines: str
) -> list[str]:
    monkeypatch.setattr(sys, "stdin", io.StringIO("".join(f"{line}\n" for line in lines)))
    assert main(["console", "--scans", "1"]) == 0
    return capsys.readouterr().out.splitlines()


def test_ctrl_c_cancels_the_line_and_ctrl_d_quits(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    typed: list[object] = [
        KeyboardInterrupt(),
        ":show cup-1",
        KeyboardInterrupt(),
        "This is a cup.",
    ]

    def fake_input(prompt: str = "") -> str:
        if not typed:
            raise EOFError
        item = typed.pop(0)
        if isinstance(item, BaseException):
            raise item
        return str(item)

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    monkeypatch.setattr(builtins, "input", fake_input)
    monkeypatch.setattr(sys, "stdin", Terminal())
    assert main(["console", "--scans", "1"]) == 0
    assert "kille: OK, I learned a cup." in capsys.readouterr().out.splitlines()


def test_piped_blank_lines_are_skipped(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    lines = _console(monkeypatch, capsys, "", "   ", ":show cup-1", "", "This is a cup.", "")
    assert lines == ["kille: OK, I learned a cup."]


def test_a_sampled_variable_is_summarised_unless_asked_for_in_full() -> None:
    samples = {float(v): 1 / 1000 for v in np.linspace(0.0, 1.0, 1000)}
    marginal = Marginal("theta", samples, None)
    summary = marginal.describe()
    assert summary == "theta ~ 1000 samples: mean 0.5, 5% 0.049, median 0.499, 95% 0.95"
    assert len(marginal.describe(full=True)) > 10_000
    many = Marginal("word", {f"w{i}": 1 / 20 for i in range(20)}, None).describe()
    assert many.endswith("... 12 more (--full)")


def test_objects_are_listed_and_placed_anywhere(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    lines = _console(
        monkeypatch,
        capsys,
        ":move cup-1 to -0.3 1.2",
        ":move book-1 to 0.8 1.0 0.4",
        ":show apple-1",
        ":remove car-1",
        ":objects",
        ":place cup-1 9 9",
    )
    assert "cup-1 (cup): on the table at (-0.30, 1.20, 0.05) m, turned 0°" in lines
    assert "book-1 (book): off the table at (0.80, 1.00, 0.40) m, turned 0°" in lines
    assert any(line.startswith("apple-1 (apple): in focus at") for line in lines)
    assert "car-1 (car): removed" in lines
    error = next(line for line in lines if line.startswith("error:"))
    assert error.startswith("error: synthetic:tabletop: cannot place 'cup-1'")
    assert "site-packages" not in error and ".yaml" not in error


def test_the_view_has_a_legend_no_tint_without_words_and_knows_taught_nouns(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    plain, book = tmp_path / "plain.png", tmp_path / "book.png"
    lines = _console(
        monkeypatch,
        capsys,
        ":show book-1",
        "This is a book.",
        ":show none",
        f":view {plain}",
        f":view {book} book",
    )
    assert f"wrote {plain}" in lines and f"wrote {book}" in lines, lines
    drawn = cv2.imread(str(plain))
    with __import__("kille.backends.registry", fromlist=["open_backend"]).open_backend(
        "synthetic:tabletop"
    ) as backend:
        original = cv2.cvtColor(backend.read().rgb, cv2.COLOR_RGB2BGR)
    top = slice(0, 300)  # above the legend; outlines aside, the image is untouched
    changed = np.any(np.abs(drawn[top].astype(int) - original[top].astype(int)) > 40, axis=2)
    assert changed.mean() < 0.05, "no heat map without words"
    legend = drawn[-60:, :200]
    assert (legend == 30).all(axis=2).mean() > 0.3
    assert not np.array_equal(cv2.imread(str(book)), drawn)
