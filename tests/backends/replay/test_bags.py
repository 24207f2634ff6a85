from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kille.backends.registry import open_backend
from kille.backends.replay.backend import ReplayBackend
from kille.backends.replay.rosbag import RosBag
from kille.errors import RecordingError

from .recordings import gradient_frame, write_bag

FRAMES = [gradient_frame(i, 100.0 + i / 30) for i in range(3)]


@pytest.mark.parametrize("ros1", [False, True], ids=["ros2", "ros1"])
def test_bag_frames_come_back_with_depth_in_metres_and_intrinsics(
    tmp_path: Path, ros1: bool
) -> None:
    path = tmp_path / ("run.bag" if ros1 else "run")
    write_bag(path, FRAMES, ros1=ros1)
    with open_backend(f"replay:{path}") as backend:
        frames = list(backend)
    assert len(frames) == 3
    for original, replayed in zip(FRAMES, frames, strict=True):
        assert np.array_equal(replayed.rgb, original.rgb)
        assert replayed.timestamp == pytest.approx(original.timestamp)
        assert np.isnan(replayed.depth[0, 0])
        assert np.allclose(replayed.depth[1:], original.depth[1:], atol=0.0006)
        assert replayed.intrinsics == original.intrinsics


def test_float_depth_and_explicit_topics(tmp_path: Path) -> None:
    path = tmp_path / "float"
    write_bag(path, FRAMES, colour_topic="/a", depth_topic="/b", depth_encoding="32FC1")
    with pytest.raises(RecordingError, match="cannot tell the colour image topic.*/a, /b"):
        open_backend(f"replay:{path}")
    with open_backend(f"replay:{path}?colour=/a&depth=/b") as backend:
        frame = backend.read()
    assert np.allclose(frame.depth[1:], FRAMES[0].depth[1:])


def test_a_bag_that_is_not_a_bag_is_a_recording_error(tmp_path: Path) -> None:
    path = tmp_path / "broken.bag"
    path.write_bytes(b"#ROSBAG V2.0\n" + b"\x00garbage" * 10)
    with pytest.raises(RecordingError) as caught:
        ReplayBackend(RosBag(path)).open()
    assert caught.value.path == str(path)
