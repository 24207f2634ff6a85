from __future__ import annotations

import subprocess
import sys
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import usb.core

from kille.backends.kinect import KinectBackend, find_kinect_parts, load_freenect
from kille.backends.registry import create_backend, open_backend
from kille.backends.replay.freenect_dump import write_dump
from kille.backends.synthetic import SyntheticBackend
from kille.cli import main
from kille.errors import BackendError, DeviceError
from kille.frame import RGBDFrame

SHIM = """
#include <libfreenect.h>
/* Debian's fakenect lacks this symbol, which libfreenect_sync needs; a pinhole stand-in. */
void freenect_camera_to_world(freenect_device *dev, int cx, int cy, int wz, double *wx, double *wy)
{
    (void)dev;
    *wx = (cx - 319.5) * wz / 580.0;
    *wy = (cy - 239.5) * wz / 580.0;
}
"""


def _usb_device(product: int, bus: int, address: int) -> SimpleNamespace:
    return SimpleNamespace(idVendor=0x045E, idProduct=product, bus=bus, address=address)


def test_discovery_lists_the_three_kinect_parts(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    attached = [_usb_device(0x02AD, 1, 9), _usb_device(0x02B0, 1, 7), _usb_device(0x02AE, 1, 8)]
    attached.append(_usb_device(0x0745, 1, 3))  # a Microsoft mouse is not a Kinect
    monkeypatch.setattr(usb.core, "find", lambda **kwargs: iter(attached))
    parts = find_kinect_parts()
    assert [(p.part, p.address) for p in parts] == [("motor", 7), ("camera", 8), ("audio", 9)]
    assert main(["devices"]) == 0
    out = capsys.readouterr().out
    assert "Kinect camera 045e:02ae  bus 001 device 008" in out
    assert "motor" in out and "audio" in out


def test_devices_says_plainly_when_there_is_no_kinect(capsys: pytest.CaptureFixture[str]) -> None:
    # the real pyusb and libusb of this machine, which has no Kinect attached
    assert main(["devices"]) == 0
    assert capsys.readouterr().out == "no Kinect found\n"


def test_missing_libusb_gives_the_fix(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_backend(**kwargs: object) -> None:
        raise usb.core.NoBackendError("No backend available")

    monkeypatch.setattr(usb.core, "find", no_backend)
    with pytest.raises(DeviceError, match="apt-get install libusb-1.0-0"):
        find_kinect_parts()


def test_missing_pyusb_gives_the_fix(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "usb.core", None)
    with pytest.raises(DeviceError, match=r"pip install 'kille\[kinect\]'"):
        find_kinect_parts()


def test_missing_binding_gives_the_fix(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "freenect", None)
    with pytest.raises(DeviceError, match="libfreenect-dev"):
        load_freenect()
    with pytest.raises(DeviceError, match="not installed"):
        open_backend("kinect")


def test_no_device_is_a_device_error_through_the_real_library() -> None:
    with pytest.raises(DeviceError, match="no Kinect with index 0: no Kinect found"):
        KinectBackend(0, "raw").open()


def test_kinect_specs() -> None:
    backend = create_backend("kinect:1?depth=raw")
    assert isinstance(backend, KinectBackend)
    assert (backend.index, backend.depth_mode) == (1, "raw")
    assert create_backend("kinect").index == 0  # type: ignore[attr-defined]
    with pytest.raises(BackendError, match="must be a number"):
        create_backend("kinect:front")
    with pytest.raises(BackendError, match="unknown Kinect depth mode"):
        create_backend("kinect?depth=ir")


def _fakenect_environment(frames: list[RGBDFrame], folder: Path) -> dict[str, str]:
    """The environment of a process whose libfreenect is fakenect replaying `frames` from a
    dump in `folder`, with the one symbol Debian's fakenect lacks preloaded."""
    found = sorted(Path("/usr/lib").glob("*/fakenect/libfreenect.so.0.5"))
    assert found, (
        "fakenect is missing: apt-get install libfreenect0.5 (.ci/install-system-packages)"
    )
    write_dump(frames, folder / "dump")
    shim = folder / "camera_to_world.so"
    (folder / "shim.c").write_text(SHIM)
    subprocess.run(["gcc", "-shared", "-fPIC", "-o", str(shim), str(folder / "shim.c")], check=True)
    return {
        "PATH": "/usr/bin:/bin",
        "FAKENECT_PATH": str(folder / "dump"),
        "LD_LIBRARY_PATH": str(found[0].parent),
        "LD_PRELOAD": str(shim),
        "PYTHONPATH": ":".join(sys.path),
    }


@pytest.mark.slow
def test_frames_through_libfreenect_replaying_a_dump_with_fakenect(tmp_path: Path) -> None:
    pytest.importorskip(
        "freenect", reason="needs libfreenect's Python binding: pip install 'kille[kinect]'"
    )
    with SyntheticBackend("small", seed=2) as scene:
        scene.show("book-1")
        frames = [scene.read() for _ in range(5)]
    # fakenect plays the dump at its recorded pace and stops at its end: one second of it (the
    # five frames over and over) leaves the two reads plenty of time on a busy machine
    played = [replace(frames[i % 5], timestamp=i / 30) for i in range(30)]
    environment = _fakenect_environment(played, tmp_path)
    command = "import sys; from kille.cli import main; sys.exit(main(sys.argv[1:]))"
    out = tmp_path / "recorded"
    spec = "kinect:0?depth=raw"
    result = subprocess.run(
        [sys.executable, "-c", command, "record", "--backend", spec, "--frames", "2", str(out)],
        env=environment,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert "wrote 2 frames" in result.stdout
    with open_backend(f"replay:{out}") as replay:
        recorded = list(replay)
    assert len(recorded) == 2
    # the sync API hands out the latest colour and depth images, which need not be one dump pair
    for copy in recorded:
        assert any(np.array_equal(copy.rgb, original.rgb) for original in frames)
        assert any(_same_depth(copy.depth, original.depth) for original in frames)


def _same_depth(copy: np.ndarray, original: np.ndarray) -> bool:
    """Equal up to one raw 11-bit step (about 0.0028 z² m) plus the TUM PNG rounding."""
    if not np.array_equal(np.isnan(copy), np.isnan(original)):
        return False
    return bool(np.nanmax(np.abs(copy - original) - 0.0015 * original**2) < 2e-4)


class FakeBinding:
    """Stands in for libfreenect's binding: the calls KinectBackend makes, with canned frames."""

    DEPTH_11BIT, DEPTH_REGISTERED, VIDEO_RGB = 0, 4, 0

    def __init__(self, devices: int = 1, frames: int = 2) -> None:
        self.devices = devices
        self.frames = frames
        self.calls: list[str] = []

    def init(self) -> object:
        return object()

    def num_devices(self, context: object) -> int:
        return self.devices

    def shutdown(self, context: object) -> None:
        self.calls.append("shutdown")

    def sync_get_depth(self, index: int, mode: int) -> tuple[np.ndarray, int] | None:
        self.calls.append(f"depth {index} {mode}")
        if self.frames == 0:
            return None
        self.frames -= 1
        millimetres = np.full((480, 640), 850, dtype=np.uint16)
        millimetres[:, :10] = 0
        return millimetres, 1

    def sync_get_video(self, index: int, mode: int) -> tuple[np.ndarray, int]:
        return np.full((480, 640, 3), 7, dtype=np.uint8), 2

    def sync_stop(self) -> None:
        self.calls.append("stop")


def test_registered_depth_is_read_in_millimetres(monkeypatch: pytest.MonkeyPatch) -> None:
    binding = FakeBinding()
    monkeypatch.setitem(sys.modules, "freenect", binding)
    with open_backend("kinect:0") as backend:
        frame = backend.read()
        assert np.isnan(frame.depth[:, :10]).all()
        assert np.allclose(frame.depth[:, 10:], 0.85)
        assert frame.rgb[0, 0, 0] == 7 and frame.intrinsics.fx == 525.0
        backend.read()
        with pytest.raises(DeviceError, match="delivers no frames"):
            backend.read()
    assert binding.calls[:2] == ["shutdown", "depth 0 4"] and binding.calls[-1] == "stop"


def test_an_index_beyond_the_attached_kinects_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "freenect", FakeBinding(devices=1))
    with pytest.raises(DeviceError, match="no Kinect with index 1: 1 Kinect"):
        open_backend("kinect:1")


def test_devices_tells_when_frames_cannot_be_read_yet(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(usb.core, "find", lambda **kwargs: iter([_usb_device(0x02AE, 2, 4)]))
    monkeypatch.setitem(sys.modules, "freenect", None)
    assert main(["devices"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("Kinect camera")
    assert out[1].startswith("cannot read frames yet: the freenect binding is not installed")


SOAK = """
import hashlib, sys
import numpy as np
from kille.backends.registry import open_backend
from kille.perception.colour import hue_saturation_histogram
with open_backend("kinect:0?depth=raw") as camera:
    for _ in range(int(sys.argv[1])):
        frame = camera.read()
        before = hashlib.sha1(frame.rgb.tobytes() + frame.depth.tobytes()).digest()
        hue_saturation_histogram(frame.rgb, np.isfinite(frame.depth))
        assert hashlib.sha1(frame.rgb.tobytes() + frame.depth.tobytes()).digest() == before
print("read", sys.argv[1])
"""


@pytest.mark.slow
def test_soak_frames_own_their_memory_through_fakenect(tmp_path: Path) -> None:
    """Four processes read 40 frames each through libfreenect (fakenect) and work on them while
    the library delivers the next: a frame that pointed into its buffers would change or crash."""
    with SyntheticBackend("small", seed=3) as scene:
        scene.show("book-1")
        frames = [scene.read() for _ in range(6)]
    # ten seconds of playback (fakenect stops at the end of a dump): more than the reads need
    played = [replace(frames[i % 6], timestamp=i / 6) for i in range(60)]
    environment = _fakenect_environment(played, tmp_path)
    processes = [
        subprocess.Popen(
            [sys.executable, "-c", SOAK, "40"],
            env=environment,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(4)
    ]
    for process in processes:
        out, err = process.communicate(timeout=180)
        assert process.returncode == 0, f"exit {process.returncode}: {err[-2000:]}"
        assert out.strip() == "read 40"


def test_frames_are_copied_out_of_the_binding_buffers(monkeypatch: pytest.MonkeyPatch) -> None:
    binding = FakeBinding()
    video = np.full((480, 640, 3), 7, dtype=np.uint8)
    depth = np.full((480, 640), 900, dtype=np.uint16)
    monkeypatch.setattr(binding, "sync_get_video", lambda index, mode: (video, 1))
    monkeypatch.setattr(binding, "sync_get_depth", lambda index, mode: (depth, 1))
    monkeypatch.setitem(sys.modules, "freenect", binding)
    with open_backend("kinect:0?depth=raw") as camera:
        frame = camera.read()
    assert not np.shares_memory(frame.rgb, video) and frame.rgb.flags.owndata
    video[:] = 0  # the library reuses its buffer for the next frame
    depth[:] = 0
    assert int(frame.rgb[0, 0, 0]) == 7 and np.isfinite(frame.depth).any()
