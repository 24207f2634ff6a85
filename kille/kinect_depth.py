"""The Kinect v1's depth quantisation, which the synthetic sensor model renders and perception
allows for: depth comes from disparity measured in steps of an eighth of a pixel, so it comes in
steps that grow with the square of the distance (about 3 mm at 1 m, 9 mm at 1.75 m)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

DISPARITY_SCALE = 348.0
"""Focal length × baseline × 8 sub-pixel steps of the Kinect v1 (580 px × 0.075 m × 8): depth is
``DISPARITY_SCALE`` over a whole number of steps."""


def depth_step(depth: NDArray[np.floating]) -> NDArray[np.floating]:
    """The sensor's depth step at each depth (metres)."""
    step: NDArray[np.floating] = np.square(depth) / DISPARITY_SCALE
    return step
