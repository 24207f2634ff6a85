"""Colour of a segmented object: a hue-saturation histogram, compared by intersection.

SIFT works on grey values, so objects of similar shape and texture but different colour (the
paper's cap and banana) look alike to it; the histogram tells them apart.

A camera's auto white balance and exposure change the colours of everything in the frame by one
gain per channel (the von Kries model), and hue moves with them: greyish and brownish objects
change hue bins under a few per cent of white-balance drift. :func:`grey_world_gains` estimates
those gains from the scene around the object (the grey-world assumption, Buchsbaum 1980: the
surround averages to grey) so that histograms of one object under two white balances agree.
"""

from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import NDArray

HUE_BINS = 16
SATURATION_BINS = 8
_STRIDE = 4
"""Every how many rows and columns the surround is sampled."""


def grey_world_gains(rgb: NDArray[np.uint8], mask: NDArray[np.bool_]) -> NDArray[np.float64]:
    """Per-channel gains that make the pixels outside ``mask`` average to grey (their mean
    brightness kept); ones when there are none. Clipped pixels are kept: leaving them out would
    change the sample with the exposure, and bias the estimate more than they do."""
    surround = rgb[::_STRIDE, ::_STRIDE][~mask[::_STRIDE, ::_STRIDE]].astype(np.float64)
    if surround.shape[0] == 0:
        return np.ones(3)
    means = surround.mean(axis=0)
    return np.asarray(means.mean() / np.maximum(means, 1.0), dtype=np.float64)


def balanced_histogram(
    rgb: NDArray[np.uint8],
    mask: NDArray[np.bool_],
    hue_bins: int = HUE_BINS,
    saturation_bins: int = SATURATION_BINS,
) -> NDArray[np.float32]:
    """:func:`hue_saturation_histogram` of the masked pixels after the grey-world correction
    (:func:`grey_world_gains`) of the frame's white balance."""
    rows, columns = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if rows.size == 0:
        return hue_saturation_histogram(rgb, mask, hue_bins, saturation_bins)
    box = slice(rows[0], rows[-1] + 1), slice(columns[0], columns[-1] + 1)
    corrected = np.clip(rgb[box] * grey_world_gains(rgb, mask), 0, 255).astype(np.uint8)
    return hue_saturation_histogram(corrected, mask[box], hue_bins, saturation_bins)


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
