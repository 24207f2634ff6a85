"""Which kind of recording a path holds, and ``replay:PATH[?OPTIONS]`` specs."""

from __future__ import annotations

from pathlib import Path

from kille.backends.registry import resolve_path
from kille.backends.replay.backend import Recording, ReplayBackend
from kille.backends.replay.freenect_dump import FreenectDump
from kille.backends.replay.rosbag import RosBag
from kille.backends.replay.tum import TumFolder
from kille.backends.spec import BackendSpec
from kille.errors import RecordingError

FORMATS = ("tum", "freenect", "bag")
"""The recording formats ``replay`` reads."""


def detect_format(path: Path) -> str:
    """``tum``, ``freenect`` or ``bag`` for what ``path`` holds.

    Raises:
        RecordingError: Nothing is there, or nothing kille can replay.
    """
    if not path.exists():
        raise RecordingError("no such recording (file or folder)", path=path)
    if path.is_dir():
        if (path / "rgb.txt").exists() or (path / "depth.txt").exists():
            return "tum"
        if (path / "INDEX.txt").exists():
            return "freenect"
        if (path / "metadata.yaml").exists():
            return "bag"
    elif path.suffix in (".bag", ".db3", ".mcap"):
        return "bag"
    raise RecordingError(
        "not a recording kille can replay: expected a TUM RGB-D folder (rgb.txt, depth.txt),"
        " a libfreenect dump (INDEX.txt), a ROS 1 .bag file or a ROS 2 bag folder (metadata.yaml)",
        path=path,
    )


def open_recording(
    path: Path, kind: str | None = None, colour: str | None = None, depth: str | None = None
) -> Recording:
    """The recording at ``path`` (of ``kind``, or detected)."""
    kind = kind or detect_format(path)
    if kind == "tum":
        return TumFolder(path)
    if kind == "freenect":
        return FreenectDump(path)
    if kind == "bag":
        bag = path.parent if path.suffix in (".db3", ".mcap") else path
        return RosBag(bag, colour_topic=colour, depth_topic=depth)
    raise RecordingError(
        f"unknown recording format {kind!r} (known: {', '.join(FORMATS)})", path=path
    )


def backend_from_spec(spec: BackendSpec, base_dir: Path | None) -> ReplayBackend:
    """``replay:PATH[?loop=1&rate=FPS&format=tum|freenect|bag&colour=TOPIC&depth=TOPIC]``."""
    spec.check_options({"loop", "rate", "format", "colour", "depth"})
    if not spec.target:
        raise RecordingError(f"backend spec {spec.text!r} names no recording: use replay:PATH")
    rate = spec.number("rate")
    recording = open_recording(
        resolve_path(spec.target, base_dir),
        spec.options.get("format"),
        spec.options.get("colour"),
        spec.options.get("depth"),
    )
    return ReplayBackend(recording, loop=spec.flag("loop"), rate=rate or None)
