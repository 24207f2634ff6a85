"""Colour of a segmented object: a hue-saturation histogram, compared by intersection.

SIFT works on grey values, so objects of similar shape and texture but different colour (the
paper's cap and banana) look alike to it; the histogram tells them apart.
"""

from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import NDArray

HUE_BINS = 16
SATURATION_BINS = 8


def hue_saturation_histogram(
    rgb: NDArray[np.uint8],
    mask: NDArray[np.bool_],
    hue_bins: int = HUE_BINS,
    saturation_bins: int = SATURATION_BINS,
) -> NDArray[np.float32]:
    """The normalised (sums to 1) hue × saturation histogram of the masked pixels, flattened.

    An empty mask gives all zeros.
    """
    hsv = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2HSV)
    histogram = cv2.calcHist(
        [hsv], [0, 1], mask.astype(np.uint8), [hue_bins, saturation_bins], [0, 180, 0, 256]
    ).ravel()
    total = float(histogram.sum())
    return (histogram / total if total > 0 else histogram).astype(np.float32)


def histogram_intersection(
    histogram: NDArray[np.floating], stored: NDArray[np.floating]
) -> NDArray[np.float64]:
    """Similarity in [0, 1] of one normalised histogram with each row of an M×B array: the mass
    they share."""
    rows = np.asarray(stored, dtype=np.float64).reshape(-1, np.size(histogram))
    result: NDArray[np.float64] = np.minimum(
        rows, np.asarray(histogram, dtype=np.float64)[None, :]
    ).sum(axis=1)
    return result
