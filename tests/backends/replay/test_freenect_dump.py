from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kille.backends.kinect_depth import NO_READING, metres_to_raw, raw_to_metres
from kille.backends.registry import open_backend
from kille.backends.replay.freenect_dump import write_dump
from kille.errors import RecordingError

from .recordings import gradient_frame


def test_raw_depth_follows_the_libfreenect_formula() -> None:
    raw = np.array([0, 500, 800, 1000, NO_READING], dtype=np.uint16)
    expected = 0.1236 * np.tan(raw[:4] / 2842.5 + 1.1863)
    metres = raw_to_metres(raw)
    assert metres.dtype == np.float32
    assert np.allclose(metres[:4], expected, rtol=1e-6)
    assert np.isnan(metres[4])
    assert metres_to_raw(np.array([np.nan], dtype=np.float32))[0] == NO_READING
    assert np.array_equal(metres_to_raw(metres[:4]), raw[:4])


def test_dump_replays_with_pairs_and_metres(tmp_path: Path) -> None:
    frames = [gradient_frame(i, i / 30) for i in range(3)]
    write_dump(frames, tmp_path)
    index = (tmp_path / "INDEX.txt").read_text().split()
    assert index[0].startswith("d-") and index[1].startswith("r-") and len(index) == 6
    with open_backend(f"replay:{tmp_path}") as backend:
        replayed = list(backend)
    assert len(replayed) == 3
    assert np.array_equal(replayed[2].rgb, frames[2].rgb)
    assert np.isnan(replayed[0].depth[0, 0])
    # one raw step is about 3 mm at 1.5 m
    assert np.nanmax(np.abs(replayed[0].depth - frames[0].depth)) < 0.005


def test_accelerometer_entries_are_ignored(tmp_path: Path) -> None:
    write_dump([gradient_frame(0, 0.0)], tmp_path)
    (tmp_path / "a-1000000000.000000-7.dump").write_bytes(b"\x00" * 20)
    with (tmp_path / "INDEX.txt").open("a") as index:
        index.write("a-1000000000.000000-7.dump\n")
    with open_backend(f"replay:{tmp_path}") as backend:
        assert len(list(backend)) == 1


def test_truncated_frame_names_the_file(tmp_path: Path) -> None:
    write_dump([gradient_frame(0, 0.0)], tmp_path)
    depth_file = next(tmp_path.glob("d-*.pgm"))
    depth_file.write_bytes(depth_file.read_bytes()[:100])
    with (
        open_backend(f"replay:{tmp_path}") as backend,
        pytest.raises(RecordingError, match="truncated") as caught,
    ):
        backend.read()
    assert caught.value.path == str(depth_file)


def test_bad_index_line_names_the_line(tmp_path: Path) -> None:
    write_dump([gradient_frame(0, 0.0)], tmp_path)
    with (tmp_path / "INDEX.txt").open("a") as index:
        index.write("holiday.jpg\n")
    with pytest.raises(RecordingError, match="d-TIME-STAMP.pgm") as caught:
        open_backend(f"replay:{tmp_path}")
    assert caught.value.line == 3
