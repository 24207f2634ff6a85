"""Kinect v1 raw 11-bit depth and metres (the standard libfreenect approximation).

``metres = 0.1236 * tan(raw / 2842.5 + 1.1863)``; kille takes it up to :data:`MAX_METRES`
(raw 1057) and reads everything beyond, and 2047, as no reading.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

NO_READING = 2047
"""The raw 11-bit value of a pixel without depth."""
MAX_METRES = 10.0
"""Raw values that would mean more than this are taken as no reading."""

_RAW = np.arange(2048, dtype=np.float64)
_METRES = 0.1236 * np.tan(_RAW / 2842.5 + 1.1863)
_METRES[~((_METRES > 0) & (_METRES < MAX_METRES))] = np.nan
_METRES[NO_READING:] = np.nan
_TABLE = _METRES.astype(np.float32)


def raw_to_metres(raw: NDArray[np.uint16]) -> NDArray[np.float32]:
    """Raw 11-bit Kinect depth to metres; NaN for no reading (beyond 10 m, 2047 and above)."""
    return _TABLE[np.minimum(raw, NO_READING)]


def metres_to_raw(depth: NDArray[np.float32]) -> NDArray[np.uint16]:
    """Metres to the nearest raw 11-bit value (NaN and out-of-range → 2047)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        raw = (np.arctan(depth / 0.1236) - 1.1863) * 2842.5
    valid = np.isfinite(raw) & (raw >= 0) & (depth < MAX_METRES)
    return np.where(valid, np.round(raw), NO_READING).astype(np.uint16)


def millimetres_to_metres(depth: NDArray[np.uint16]) -> NDArray[np.float32]:
    """libfreenect's registered / millimetre depth to metres; 0 means no reading."""
    metres = depth.astype(np.float32) / np.float32(1000.0)
    metres[depth == 0] = np.nan
    return metres
