"""Binary PGM/PPM files as libfreenect's ``record`` writes them.

The header is ``P5 W H 65535`` (depth) or ``P6 W H 255`` (colour) on one line. ``record`` writes
the 16-bit depth samples in the machine's byte order (little-endian on the PCs it runs on), not the
big-endian order of the PNM standard, and fakenect reads them back the same way.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from kille.errors import RecordingError

_CHANNELS = {b"P5": 1, b"P6": 3}


def read_pnm(path: Path) -> NDArray[Any]:
    """The image of a binary PGM (H×W) or PPM (H×W×3); 16-bit samples read little-endian.

    Raises:
        RecordingError: Missing file, bad header or truncated data.
    """
    try:
        data = path.read_bytes()
    except OSError as error:
        raise RecordingError(f"cannot read frame: {error.strerror}", path=path) from None
    end = data.find(b"\n")
    fields = data[:end].split() if end > 0 else []
    if len(fields) != 4 or fields[0] not in _CHANNELS or not all(f.isdigit() for f in fields[1:]):
        raise RecordingError("not a libfreenect PGM/PPM frame (bad header)", path=path)
    width, height, maximum = (int(f) for f in fields[1:])
    channels = _CHANNELS[fields[0]]
    dtype = np.dtype("<u2") if maximum > 255 else np.dtype(np.uint8)
    expected = width * height * channels * dtype.itemsize
    body = data[end + 1 :]
    if len(body) < expected:
        raise RecordingError(
            f"truncated frame: {len(body)} bytes of image data, expected {expected}", path=path
        )
    image = np.frombuffer(body[:expected], dtype=dtype).astype(dtype.newbyteorder("="))
    shape = (height, width) if channels == 1 else (height, width, 3)
    return image.reshape(shape)


def write_pnm(path: Path, image: NDArray[np.uint8] | NDArray[np.uint16]) -> None:
    """Write an image the way libfreenect's ``record`` does."""
    if image.ndim == 2:
        header = f"P5 {image.shape[1]} {image.shape[0]} 65535\n"
        body = image.astype("<u2").tobytes()
    else:
        header = f"P6 {image.shape[1]} {image.shape[0]} 255\n"
        body = image.astype(np.uint8).tobytes()
    path.write_bytes(header.encode("ascii") + body)
