from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kille.backends.registry import open_backend
from kille.cli import main


def test_record_writes_a_tum_folder_of_any_backend(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "cup"
    assert (
        main(
            ["record", "--backend", "synthetic:small", "--show", "cup-1", "--frames", "3", str(out)]
        )
        == 0
    )
    assert capsys.readouterr().out == f"wrote 3 frames to {out}\n"
    assert len((out / "rgb.txt").read_text().splitlines()) == 3 + 3
    with open_backend(f"replay:{out}") as replay:
        frames = list(replay)
    assert [f.timestamp for f in frames] == pytest.approx([0.0, 1 / 30, 2 / 30], abs=1e-6)
    with np.errstate(invalid="ignore"):
        assert ((frames[0].depth > 0.7) & (frames[0].depth < 1.0)).sum() > 1000


def test_record_stops_when_the_source_ends(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    main(["record", "--backend", "synthetic:small", "--frames", "2", str(tmp_path / "a")])
    capsys.readouterr()
    assert (
        main(
            [
                "record",
                "--backend",
                f"replay:{tmp_path / 'a'}",
                "--frames",
                "10",
                str(tmp_path / "b"),
            ]
        )
        == 0
    )
    assert capsys.readouterr().out.startswith("wrote 2 frames")


def test_record_errors_are_reported_not_raised(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["record", "--backend", "webcam:0", "--frames", "1", str(tmp_path)]) == 1
    assert "known backends" in capsys.readouterr().err
    spec = f"replay:{tmp_path}"
    assert (
        main(["record", "--backend", spec, "--show", "cup-1", "--frames", "1", str(tmp_path / "x")])
        == 1
    )
    assert "kille: error:" in capsys.readouterr().err
    main(["record", "--backend", "synthetic:small", "--frames", "1", str(tmp_path / "c")])
    capsys.readouterr()
    assert (
        main(["record", "--backend", "synthetic:small", "--frames", "1", str(tmp_path / "c")]) == 1
    )
    assert "already holds a TUM recording" in capsys.readouterr().err
    assert (
        main(["record", "--backend", "synthetic:small", "--frames", "0", str(tmp_path / "d")]) == 1
    )
