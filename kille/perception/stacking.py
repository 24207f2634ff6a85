"""Stacked objects: one cluster of points split at the top face of the object below.

An object put on another touches it, so Euclidean clustering grows the two as one cluster. The
top face of the lower object shows where they meet: seen from the camera above the table, a
horizontal face puts many points at one height, so the cluster's height profile (its points'
distances from the support plane) has a peak there, well below the cluster's top, where a single
box, cylinder or ball has none (its side faces spread evenly over the heights; its own top face
is its highest points). The points above that face are the upper object, the rest the lower one
(which then stands for the support the upper one stands on). Colour is not used: a two-coloured
object (a label, a print) stays one object.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

BIN = 0.005
"""Height bins of the profile (metres)."""
FACE_BINS = 2
"""Bins a horizontal face may spread over (sensor noise, a slightly tilted plane)."""
LEAST_STEP = 0.02
"""A face that separates two objects lies at least this far above the table and below the
cluster's top (metres)."""
FACE_RATIO = 1.8
"""A face holds at least this many times the points of a typical height band of the cluster and
of the part above it: an object standing behind another shows more points per band above the
front one's top than below it, but no face there."""


def stacked_parts(
    cluster: NDArray[np.intp], heights: NDArray[np.floating], min_points: int
) -> list[NDArray[np.intp]]:
    """The objects a cluster holds, lowest first: the cluster itself, or split at the highest
    top face of a lower object (the upper part split again, for a stack of three).

    Args:
        cluster: Indices of the cluster's points.
        heights: Every point's height above the support plane (metres), indexed as ``cluster``.
        min_points: Fewest points of an object: a split leaving fewer on either side is not made.
    """
    own = heights[cluster]
    cut = face_height(own, min_points)
    if cut is None:
        return [cluster]
    upper = own > cut
    return [cluster[~upper], *stacked_parts(cluster[upper], heights, min_points)]


def face_height(heights: NDArray[np.floating], min_points: int) -> float | None:
    """The height just above the highest horizontal face inside the height profile, with at
    least ``min_points`` points on either side of it; None when there is none."""
    if len(heights) < 2 * min_points:
        return None
    top = float(np.percentile(heights, 98))
    counts, edges = np.histogram(heights, np.arange(0.0, top + BIN, BIN))
    if len(counts) < FACE_BINS:
        return None
    bands = np.convolve(counts, np.ones(FACE_BINS, dtype=np.int64), mode="valid")
    typical = FACE_BINS * float(np.median(counts[counts > 0]))
    for start in range(len(bands) - 1, -1, -1):
        low, high = edges[start], edges[start + FACE_BINS]
        if low < LEAST_STEP or high > top - LEAST_STEP:
            continue
        above_face = counts[start + FACE_BINS :]
        peak = FACE_RATIO * max(typical, FACE_BINS * _median_of_nonzero(above_face))
        if bands[start] < max(peak, min_points / 2):
            continue
        cut = float(high)
        above = int(np.count_nonzero(heights > cut))
        if min_points <= above <= len(heights) - min_points:
            return cut
    return None


def _median_of_nonzero(counts: NDArray[np.int64]) -> float:
    """The median of the non-zero counts (0 for none)."""
    filled = counts[counts > 0]
    return float(np.median(filled)) if filled.size else 0.0
