"""TUM RGB-D folders: ``rgb.txt`` and ``depth.txt`` index files, ``rgb/`` and ``depth/`` PNGs.

Index lines are ``TIMESTAMP FILENAME`` (``#`` starts a comment). Depth PNGs are 16-bit with 5000
units per metre and 0 for no reading. Colour and depth are paired by nearest timestamp within
20 ms. kille also writes (and reads, when present) ``intrinsics.yaml`` with fx, fy, cx, cy.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.backends.replay.backend import Recording
from kille.backends.replay.intrinsics_file import read_intrinsics, write_intrinsics
from kille.backends.replay.pairing import TUM_MAX_DIFFERENCE, pair_by_time
from kille.errors import RecordingError
from kille.frame import KINECT_V1, RGBDFrame

DEPTH_SCALE = 5000.0
"""TUM depth PNG units per metre."""


class TumFolder(Recording):
    """A TUM RGB-D folder.

    Args:
        path: The folder holding ``rgb.txt`` and ``depth.txt``.
        max_difference: Largest colour/depth time difference that still pairs (seconds).
    """

    def __init__(self, path: Path, max_difference: float = TUM_MAX_DIFFERENCE) -> None:
        super().__init__(path)
        self.max_difference = max_difference
        self._pairs: list[tuple[float, Path, Path]] = []
        self._intrinsics = KINECT_V1

    def scan(self) -> int:
        """Read both index files and pair their entries."""
        colour = _read_index(self.path / "rgb.txt")
        depth = _read_index(self.path / "depth.txt")
        pairs = pair_by_time([t for t, _ in colour], [t for t, _ in depth], self.max_difference)
        self._pairs = [
            (colour[i][0], self.path / colour[i][1], self.path / depth[j][1]) for i, j in pairs
        ]
        self._intrinsics = read_intrinsics(self.path)
        return len(self._pairs)

    def frames(self) -> Iterator[RGBDFrame]:
        """Decode the paired PNGs in colour order."""
        for timestamp, colour_path, depth_path in self._pairs:
            rgb = read_colour_png(colour_path)
            depth = read_depth_png(depth_path)
            if depth.shape != rgb.shape[:2]:
                raise RecordingError(
                    f"depth image is {depth.shape[1]}x{depth.shape[0]} but its colour image"
                    f" {colour_path.name} is {rgb.shape[1]}x{rgb.shape[0]}",
                    path=depth_path,
                )
            yield RGBDFrame(rgb, depth, self._intrinsics, timestamp)


def _read_index(path: Path) -> list[tuple[float, str]]:
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as error:
        raise RecordingError(f"cannot read TUM index: {error.strerror}", path=path) from None
    entries: list[tuple[float, str]] = []
    for number, line in enumerate(lines, start=1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        fields = text.split()
        try:
            if len(fields) != 2:
                raise ValueError
            entries.append((float(fields[0]), fields[1]))
        except ValueError:
            raise RecordingError(
                f"expected 'TIMESTAMP FILENAME', got {text!r}", path=path, line=number
            ) from None
    return entries


def read_colour_png(path: Path) -> NDArray[np.uint8]:
    """An 8-bit colour image as RGB.

    Raises:
        RecordingError: Missing, unreadable or not a colour image.
    """
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise RecordingError("colour image is missing or corrupt", path=path)
    if image.dtype != np.uint8 or image.ndim != 3 or image.shape[2] not in (3, 4):
        raise RecordingError(f"not an 8-bit colour image ({image.dtype}, {image.shape})", path=path)
    code = cv2.COLOR_BGR2RGB if image.shape[2] == 3 else cv2.COLOR_BGRA2RGB
    return np.asarray(cv2.cvtColor(image, code), dtype=np.uint8)


def read_depth_png(path: Path) -> NDArray[np.float32]:
    """A 16-bit TUM depth PNG in metres, NaN where it is 0.

    Raises:
        RecordingError: Missing, unreadable or not a single-channel 16-bit image.
    """
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise RecordingError("depth image is missing or corrupt", path=path)
    if image.dtype != np.uint16 or image.ndim != 2:
        raise RecordingError(f"not a 16-bit depth image ({image.dtype}, {image.shape})", path=path)
    depth = image.astype(np.float32) / np.float32(DEPTH_SCALE)
    depth[image == 0] = np.nan
    return depth


def write_tum(frames: Iterable[RGBDFrame], folder: Path) -> int:
    """Write frames as a TUM RGB-D folder (created if needed); returns how many were written.

    The index files are written last, so an interrupted recording has none and is not mistaken for
    a complete one.

    Raises:
        RecordingError: The folder already holds a recording, or a file cannot be written.
    """
    if (folder / "rgb.txt").exists() or (folder / "depth.txt").exists():
        raise RecordingError("already holds a TUM recording; choose another folder", path=folder)
    colour_lines: list[str] = []
    depth_lines: list[str] = []
    intrinsics = None
    previous = 0.0
    try:
        (folder / "rgb").mkdir(parents=True, exist_ok=True)
        (folder / "depth").mkdir(exist_ok=True)
        for frame in frames:
            if colour_lines and frame.timestamp <= previous:
                raise RecordingError(
                    f"frame timestamps must increase ({frame.timestamp} after {previous})",
                    path=folder,
                )
            previous = frame.timestamp
            name = f"{frame.timestamp:.6f}.png"
            _write_png(folder / "rgb" / name, np.ascontiguousarray(frame.rgb[:, :, ::-1]))
            _write_png(folder / "depth" / name, depth_to_png_units(frame.depth))
            colour_lines.append(f"{frame.timestamp:.6f} rgb/{name}")
            depth_lines.append(f"{frame.timestamp:.6f} depth/{name}")
            intrinsics = frame.intrinsics
        if intrinsics is not None:
            write_intrinsics(folder, intrinsics)
        _write_index(folder / "depth.txt", "depth maps", depth_lines)
        _write_index(folder / "rgb.txt", "color images", colour_lines)
    except OSError as error:
        raise RecordingError(
            f"cannot write recording: {error.strerror}", path=error.filename or folder
        ) from None
    return len(colour_lines)


def depth_to_png_units(depth: NDArray[np.float32]) -> NDArray[np.uint16]:
    """Metres to TUM 16-bit units (NaN → 0, clipped to the 16-bit range)."""
    scaled = np.nan_to_num(depth * np.float32(DEPTH_SCALE), nan=0.0, posinf=0.0, neginf=0.0)
    result: NDArray[np.uint16] = np.clip(np.round(scaled), 0, 65535).astype(np.uint16)
    return result


def _write_png(path: Path, image: NDArray[np.integer]) -> None:
    if not cv2.imwrite(str(path), image):
        raise RecordingError("cannot write image", path=path)


def _write_index(path: Path, kind: str, lines: list[str]) -> None:
    header = [f"# {kind}", "# file: written by kille record", "# timestamp filename"]
    temporary = path.with_name(path.name + ".tmp")
    temporary.write_text("\n".join(header + lines) + "\n", encoding="utf-8")
    temporary.replace(path)
