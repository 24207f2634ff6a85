from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from kille.backends.registry import open_backend
from kille.backends.replay.tum import TumFolder, write_tum
from kille.backends.synthetic import SyntheticBackend
from kille.errors import RecordingError

from .recordings import gradient_frame


def _write_folder(folder: Path, colour_times: list[float], depth_times: list[float]) -> None:
    """A TUM folder written by hand, as the TUM benchmark lays it out."""
    (folder / "rgb").mkdir(parents=True)
    (folder / "depth").mkdir()
    colour_lines, depth_lines = ["# color images", "# timestamp filename"], ["# depth maps"]
    for number, stamp in enumerate(colour_times):
        image = np.full((6, 8, 3), (10 * number, 0, 255), dtype=np.uint8)  # BGR on disk
        cv2.imwrite(str(folder / "rgb" / f"{stamp:.6f}.png"), image)
        colour_lines.append(f"{stamp:.6f} rgb/{stamp:.6f}.png")
    for number, stamp in enumerate(depth_times):
        depth = np.full((6, 8), 5000 + 500 * number, dtype=np.uint16)
        depth[0, 0] = 0
        cv2.imwrite(str(folder / "depth" / f"{stamp:.6f}.png"), depth)
        depth_lines.append(f"{stamp:.6f} depth/{stamp:.6f}.png")
    (folder / "rgb.txt").write_text("\n".join(colour_lines) + "\n")
    (folder / "depth.txt").write_text("\n".join(depth_lines) + "\n")


def test_tum_folder_pairs_by_nearest_timestamp_within_20_ms(tmp_path: Path) -> None:
    _write_folder(tmp_path, [1.000, 1.033, 1.066, 1.100], [1.010, 1.030, 1.095, 1.200])
    with open_backend(f"replay:{tmp_path}") as backend:
        frames = list(backend)
    assert [f.timestamp for f in frames] == [1.000, 1.033, 1.100]
    assert [float(f.depth[1, 1]) for f in frames] == pytest.approx([1.0, 1.1, 1.2])
    assert np.isnan(frames[0].depth[0, 0])
    assert tuple(frames[1].rgb[0, 0]) == (255, 0, 10)  # RGB order
    assert frames[0].intrinsics.fx == 525.0


def test_written_folder_replays_what_was_recorded(tmp_path: Path) -> None:
    frames = [gradient_frame(i, 5.0 + i / 30) for i in range(4)]
    assert write_tum(frames, tmp_path / "out") == 4
    with open_backend("replay:out", base_dir=tmp_path) as backend:
        replayed = list(backend)
    assert len(replayed) == 4
    for original, copy in zip(frames, replayed, strict=True):
        assert np.array_equal(original.rgb, copy.rgb)
        assert copy.intrinsics == original.intrinsics
        assert np.allclose(copy.depth, original.depth, atol=1e-4, equal_nan=True)


def test_synthetic_frames_survive_a_round_trip(tmp_path: Path) -> None:
    with SyntheticBackend("small") as backend:
        backend.show("cup-1")
        original = [backend.read(), backend.read()]
    write_tum(original, tmp_path)
    with open_backend(f"replay:{tmp_path}") as replay:
        copy = replay.read()
    assert np.array_equal(np.isnan(copy.depth), np.isnan(original[0].depth))
    assert np.nanmax(np.abs(copy.depth - original[0].depth)) <= 0.5 / 5000 + 1e-6


def test_writing_refuses_to_overwrite_and_needs_increasing_timestamps(tmp_path: Path) -> None:
    write_tum([gradient_frame(0, 1.0)], tmp_path / "a")
    with pytest.raises(RecordingError, match="already holds"):
        write_tum([gradient_frame(0, 1.0)], tmp_path / "a")
    with pytest.raises(RecordingError, match="timestamps must increase"):
        write_tum([gradient_frame(0, 1.0), gradient_frame(1, 1.0)], tmp_path / "b")


def test_missing_index_names_the_file(tmp_path: Path) -> None:
    (tmp_path / "rgb.txt").write_text("")
    with pytest.raises(RecordingError) as caught:
        open_backend(f"replay:{tmp_path}")
    assert caught.value.path == str(tmp_path / "depth.txt")


def test_malformed_index_line_names_file_and_line(tmp_path: Path) -> None:
    _write_folder(tmp_path, [1.0], [1.0])
    (tmp_path / "depth.txt").write_text("# depth\n1.0 depth/1.000000.png\nnot-a-time\n")
    with pytest.raises(RecordingError, match="TIMESTAMP FILENAME") as caught:
        open_backend(f"replay:{tmp_path}")
    assert (caught.value.path, caught.value.line) == (str(tmp_path / "depth.txt"), 3)


def test_corrupt_and_missing_frames_name_the_file(tmp_path: Path) -> None:
    _write_folder(tmp_path, [1.0, 2.0], [1.0, 2.0])
    corrupt = tmp_path / "depth" / "2.000000.png"
    corrupt.write_bytes(b"\x89PNG not really")
    with open_backend(f"replay:{tmp_path}") as backend:
        backend.read()
        with pytest.raises(RecordingError, match="missing or corrupt") as caught:
            backend.read()
    assert caught.value.path == str(corrupt)
    (tmp_path / "rgb" / "1.000000.png").unlink()
    with open_backend(f"replay:{tmp_path}") as backend, pytest.raises(RecordingError) as caught:
        backend.read()
    assert caught.value.path == str(tmp_path / "rgb" / "1.000000.png")


def test_an_eight_bit_depth_image_is_rejected(tmp_path: Path) -> None:
    _write_folder(tmp_path, [1.0], [1.0])
    cv2.imwrite(str(tmp_path / "depth" / "1.000000.png"), np.zeros((6, 8), np.uint8))
    with (
        open_backend(f"replay:{tmp_path}") as backend,
        pytest.raises(RecordingError, match="16-bit"),
    ):
        backend.read()


def test_no_pairs_at_all_is_an_error_at_open(tmp_path: Path) -> None:
    _write_folder(tmp_path, [1.0], [3.0])
    assert TumFolder(tmp_path).scan() == 0
    with pytest.raises(RecordingError, match="no colour/depth pairs"):
        open_backend(f"replay:{tmp_path}")
