"""Shared helpers for the backend tests."""

from __future__ import annotations

import numpy as np
import pytest

from kille.frame import RGBDFrame


def make_frame(
    value: int = 0, timestamp: float = 0.0, height: int = 4, width: int = 6
) -> RGBDFrame:
    """A tiny frame whose colour is ``value`` everywhere and depth 1 m."""
    rgb = np.full((height, width, 3), value, dtype=np.uint8)
    depth = np.ones((height, width), dtype=np.float32)
    return RGBDFrame(rgb, depth, timestamp=timestamp)


@pytest.fixture
def frames() -> list[RGBDFrame]:
    """Three distinguishable tiny frames."""
    return [make_frame(value, timestamp=value / 10) for value in (10, 20, 30)]
