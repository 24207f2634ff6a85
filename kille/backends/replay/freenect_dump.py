"""libfreenect ``record`` dumps (the input of fakenect).

A dump folder holds ``INDEX.txt``, one file name per line in recording order: ``d-TIME-STAMP.pgm``
(raw 11-bit depth), ``r-TIME-STAMP.ppm`` (RGB) and ``a-TIME-STAMP.dump`` (accelerometer, ignored),
where TIME is the host clock in seconds and STAMP the device's frame counter. Raw depth becomes
metres as in :mod:`kille.backends.kinect_depth`.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from kille.backends.kinect_depth import metres_to_raw, raw_to_metres
from kille.backends.replay.backend import Recording
from kille.backends.replay.intrinsics_file import read_intrinsics
from kille.backends.replay.pairing import pair_by_time
from kille.backends.replay.pnm import read_pnm, write_pnm
from kille.errors import RecordingError
from kille.frame import KINECT_V1, RGBDFrame

MAX_DIFFERENCE = 1 / 30
"""Colour and depth of one dump pair when they are at most one frame period apart (seconds)."""

_NAME = re.compile(r"^([dra])-(\d+(?:\.\d*)?)-(\d+)\.(pgm|ppm|dump)$")


class FreenectDump(Recording):
    """A libfreenect record dump folder.

    Args:
        path: The folder holding ``INDEX.txt``.
        max_difference: Largest colour/depth time difference that still pairs (seconds).
    """

    def __init__(self, path: Path, max_difference: float = MAX_DIFFERENCE) -> None:
        super().__init__(path)
        self.max_difference = max_difference
        self._pairs: list[tuple[float, Path, Path]] = []
        self._intrinsics = KINECT_V1

    def scan(self) -> int:
        """Read ``INDEX.txt`` and pair each colour frame with the nearest depth frame."""
        colour, depth = self._read_index()
        pairs = pair_by_time([t for t, _ in colour], [t for t, _ in depth], self.max_difference)
        self._pairs = [(colour[i][0], colour[i][1], depth[j][1]) for i, j in pairs]
        self._intrinsics = read_intrinsics(self.path)
        return len(self._pairs)

    def _read_index(self) -> tuple[list[tuple[float, Path]], list[tuple[float, Path]]]:
        index = self.path / "INDEX.txt"
        try:
            lines = index.read_text(encoding="ascii").splitlines()
        except (OSError, UnicodeDecodeError) as error:
            reason = getattr(error, "strerror", None) or "not a text file"
            raise RecordingError(f"cannot read the dump index: {reason}", path=index) from None
        streams: dict[str, list[tuple[float, Path]]] = {"r": [], "d": [], "a": []}
        for number, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            match = _NAME.match(line.strip())
            if match is None:
                raise RecordingError(
                    f"expected a name like d-TIME-STAMP.pgm, got {line.strip()!r}",
                    path=index,
                    line=number,
                )
            streams[match.group(1)].append((float(match.group(2)), self.path / line.strip()))
        return streams["r"], streams["d"]

    def frames(self) -> Iterator[RGBDFrame]:
        """Decode the paired frames in colour order."""
        for timestamp, colour_path, depth_path in self._pairs:
            rgb = read_pnm(colour_path)
            raw = read_pnm(depth_path)
            if rgb.ndim != 3 or rgb.dtype != np.uint8:
                raise RecordingError("expected an RGB PPM frame", path=colour_path)
            if raw.ndim != 2 or raw.dtype != np.uint16:
                raise RecordingError("expected a 16-bit PGM depth frame", path=depth_path)
            if raw.shape != rgb.shape[:2]:
                raise RecordingError("depth and colour frames differ in size", path=depth_path)
            rgb8 = np.asarray(rgb, dtype=np.uint8)
            depth = raw_to_metres(np.asarray(raw, dtype=np.uint16))
            yield RGBDFrame(rgb8, depth, self._intrinsics, timestamp)


def write_dump(frames: list[RGBDFrame], folder: Path, start_time: float = 1.0e9) -> None:
    """Write frames as a libfreenect record dump (for tests and fakenect).

    Each frame becomes a depth file then a colour file, 1 ms apart, at ``start_time`` plus the
    frame's timestamp.
    """
    folder.mkdir(parents=True, exist_ok=True)
    lines: list[str] = []
    for number, frame in enumerate(frames):
        moment = start_time + frame.timestamp
        depth_name = f"d-{moment:f}-{number * 1001}.pgm"
        colour_name = f"r-{moment + 0.001:f}-{number * 1001 + 1}.ppm"
        write_pnm(folder / depth_name, metres_to_raw(frame.depth))
        write_pnm(folder / colour_name, frame.rgb)
        lines += [depth_name, colour_name]
    (folder / "INDEX.txt").write_text("\n".join(lines) + "\n", encoding="ascii")
