"""Seams: one surface cut into clusters by the depth sensor's steps, joined again.

A Kinect-like sensor measures disparity in fixed steps, so its depth comes in steps that grow
with the square of the distance (:func:`kille.kinect_depth.depth_step`: about 3 mm at 1 m, 9 mm
at 1.75 m, 18 mm at 2.5 m), and each reading is noisy by about half a step. A face seen
obliquely (the side of a box turned from the camera, a box's corner, the upper half of a ball)
puts neighbouring grid points one or several steps apart in depth; past about 1.5 m that is
more than the clustering radius, and the face falls into strips with no point of one within
the radius of the next.

A seam between two grid neighbours (along a row or a column) is *continued* when the surface on
either side runs on across it: the step from one point to the next is the step between the next
two points beyond it, on one side or the other (the same face continued, or the crease of a
corner between two faces), within :data:`STEPS` depth steps along the line of sight and the
clustering radius across it, and is no longer than :data:`LONGEST`. Where one object stands in
front of another, the step across their outline is the gap between them, which neither
surface continues. Two clusters are one object when at least :data:`SHARE` of the grid
neighbours between them (and :data:`LEAST` of them) are continued seams: a seam decided by a
share of many, not by the one pair that noise happens to continue.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from kille.kinect_depth import depth_step

STEPS = 2.0
"""Largest difference along the line of sight between a seam's step and the surface's next
step, in depth steps (quantisation and noise of three readings)."""
LONGEST = 0.05
"""Longest seam step (metres) a surface may continue."""
SHARE = 0.5
"""Share of the grid neighbours between two clusters that must be continued seams."""
LEAST = 3
"""Fewest continued seams between two clusters joined."""


def continued_seams(
    index: NDArray[np.intp], points: NDArray[np.floating], radius: float
) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """Which seams of a grid of points continue a surface.

    Only seams longer than ``radius`` are looked at (shorter ones join clusters anyway).

    Args:
        index: H×W grid: the index into ``points`` of each cell's point, -1 without one.
        points: N×3 points (metres).
        radius: The clustering radius: the most a continued step may differ across the line
            of sight.

    Returns:
        ``across`` (H×W−1: cell (r, c) to (r, c + 1)) and ``down`` (H−1×W: (r, c) to (r + 1, c)).
    """
    across = _continued(index, points, radius)
    down = _continued(index.T, points, radius).T
    return across, down


def _continued(
    index: NDArray[np.intp], points: NDArray[np.floating], radius: float
) -> NDArray[np.bool_]:
    """The seams along each row of an index grid that continue a surface (H×W−1)."""
    continued = np.zeros((index.shape[0], index.shape[1] - 1), dtype=bool)
    padded = np.pad(index, ((0, 0), (1, 1)), constant_values=-1)
    first, second = padded[:, 1:-2], padded[:, 2:-1]
    rows, columns = np.nonzero((first >= 0) & (second >= 0))
    start, stop = first[rows, columns], second[rows, columns]
    step = points[stop] - points[start]
    length = np.linalg.norm(step, axis=1)
    long = (length > radius) & (length <= LONGEST)
    rows, columns, step = rows[long], columns[long], step[long]
    start, stop = start[long], stop[long]
    ray = points[start] / np.linalg.norm(points[start], axis=1, keepdims=True)
    tolerance = STEPS * depth_step(points[start, 2])
    found = np.zeros(len(start), dtype=bool)
    before, after = padded[rows, columns], padded[rows, columns + 3]
    for usable, beside in (
        (before >= 0, points[start] - points[np.maximum(before, 0)]),
        (after >= 0, points[np.maximum(after, 0)] - points[stop]),
    ):
        residual = step - beside
        along = np.einsum("nk,nk->n", residual, ray)
        off = np.linalg.norm(residual - along[:, None] * ray, axis=1)
        found |= usable & (np.abs(along) <= tolerance) & (off <= radius)
    continued[rows[found], columns[found]] = True
    return continued


def seam_pairs(
    clusters: Sequence[NDArray[np.intp]],
    grid: NDArray[np.bool_],
    seams: tuple[NDArray[np.bool_], NDArray[np.bool_]],
) -> list[tuple[int, int]]:
    """Index pairs of the clusters that are one surface cut at continued seams.

    Args:
        clusters: Index arrays into the grid's points, one per cluster.
        grid: bool grid whose True cells, in row-major order, are the points.
        seams: :func:`continued_seams` of the grid's points.
    """
    height, width = grid.shape
    owner = np.full(grid.size, -1, dtype=np.intp)
    cells = np.flatnonzero(grid)
    for index, cluster in enumerate(clusters):
        owner[cells[cluster]] = index
    member = cells[np.concatenate(clusters)] if clusters else np.zeros(0, dtype=np.intp)
    rows, columns = member // width, member % width
    right, below = member[columns < width - 1], member[rows < height - 1]
    across, down = seams
    firsts = owner[np.concatenate([right, below])]
    seconds = owner[np.concatenate([right + 1, below + width])]
    continued = np.concatenate([across[right // width, right % width], down.ravel()[below]])
    between = (seconds >= 0) & (firsts != seconds)
    if not between.any():
        return []
    low = np.minimum(firsts, seconds)[between]
    high = np.maximum(firsts, seconds)[between]
    keys = low * len(clusters) + high
    unique, inverse = np.unique(keys, return_inverse=True)
    neighbours = np.bincount(inverse)
    joined = np.bincount(inverse, weights=continued[between].astype(np.float64))
    chosen = (joined >= LEAST) & (joined >= SHARE * neighbours)
    return [(int(key // len(clusters)), int(key % len(clusters))) for key in unique[chosen]]
