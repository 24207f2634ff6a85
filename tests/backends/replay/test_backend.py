from __future__ import annotations

from pathlib import Path

import pytest

from kille.backends.base import FINITE, LOOP, RATE
from kille.backends.registry import create_backend, open_backend
from kille.backends.replay import backend as replay_module
from kille.backends.replay.backend import ReplayBackend
from kille.backends.replay.tum import TumFolder, write_tum
from kille.errors import BackendError, EndOfStream, RecordingError

from .recordings import gradient_frame


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    write_tum([gradient_frame(i, 10.0 + i * 0.1) for i in range(3)], tmp_path / "rec")
    return tmp_path / "rec"


def test_without_loop_the_stream_ends(folder: Path) -> None:
    with open_backend(f"replay:{folder}") as backend:
        assert FINITE in backend.capabilities and {LOOP, RATE} <= backend.capabilities
        for _ in range(3):
            backend.read()
        with pytest.raises(EndOfStream):
            backend.read()


def test_loop_starts_again_with_increasing_timestamps(folder: Path) -> None:
    with open_backend(f"replay:{folder}?loop=1") as backend:
        assert FINITE not in backend.capabilities
        stamps = [backend.read().timestamp for _ in range(7)]
    assert stamps == pytest.approx([10.0, 10.1, 10.2, 10.3, 10.4, 10.5, 10.6])


def test_rate_paces_reads(folder: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    clock = [100.0]
    sleeps: list[float] = []

    def sleep(seconds: float) -> None:
        sleeps.append(seconds)
        clock[0] += seconds

    monkeypatch.setattr(replay_module.time, "monotonic", lambda: clock[0])
    monkeypatch.setattr(replay_module.time, "sleep", sleep)
    with open_backend(f"replay:{folder}?rate=10") as backend:
        backend.read()
        clock[0] += 0.03
        backend.read()
        backend.read()
    assert sleeps == pytest.approx([0.07, 0.1])


def test_reopening_starts_from_the_beginning(folder: Path) -> None:
    backend = ReplayBackend(TumFolder(folder))
    with backend:
        backend.read()
        backend.read()
    with backend:
        assert backend.read().timestamp == pytest.approx(10.0)


def test_bad_options_and_targets(tmp_path: Path, folder: Path) -> None:
    with pytest.raises(BackendError, match="unknown option.*speed"):
        create_backend(f"replay:{folder}?speed=2")
    with pytest.raises(BackendError, match="rate='-1'"):
        create_backend(f"replay:{folder}?rate=-1")
    with pytest.raises(RecordingError, match="no such recording") as caught:
        create_backend("replay:nothing-here", base_dir=tmp_path)
    assert caught.value.path == str(tmp_path / "nothing-here")
    (tmp_path / "empty").mkdir()
    with pytest.raises(RecordingError, match="TUM RGB-D folder"):
        create_backend(f"replay:{tmp_path / 'empty'}")
    with pytest.raises(RecordingError, match="names no recording"):
        create_backend("replay:")
