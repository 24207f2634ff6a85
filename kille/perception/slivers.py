"""Slivers: an upright strip of grid points beside an object, cut off from it at a grazing angle.

The side face of a tall box turned almost edge-on to the camera spreads each grid column over
several centimetres of depth, more than the clustering radius, so its last columns can come out
as a cluster of their own: an upright strip at most :data:`WIDEST` grid columns wide and
:data:`UPRIGHT` times as tall, standing against the object's edge. Such a strip is joined to
the object when, on most of its rows
(:data:`LEAST_ROWS_BESIDE`), the object has a point in the next grid column, at most
:func:`bridge` away in 3-D (the same face continued, seen obliquely), and the strip reaches no
higher or lower above the support than the object does (within :data:`HEIGHT_TOLERANCE`). A
strip of another object standing behind would be farther than the bridge, or reach other
heights.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from kille.kinect_depth import depth_step

WIDEST = 5
"""Grid columns a sliver spans at most."""
UPRIGHT = 4.0
"""A sliver spans at least this many times as many grid rows as columns (an upright strip: a
small object half hidden beside another is not one)."""
BRIDGE = 0.025
"""Largest 3-D gap (metres, median over its rows) between a sliver and the object's edge, short
of a depth step (see :func:`bridge`)."""
LEAST_ROWS_BESIDE = 0.6
"""Share of the sliver's rows on which the object has a point in the next column."""
HEIGHT_TOLERANCE = 0.01
"""How far (metres) a sliver may reach above or below the object's heights."""


def bridge(depth: NDArray[np.floating]) -> NDArray[np.floating]:
    """The largest gap between a sliver and its object at a depth (metres): :data:`BRIDGE` and
    one depth step of the sensor (:func:`~kille.kinect_depth.depth_step`: the gaps across
    an edge-on face come in its steps, 2.0, 2.5 or 3.0 cm at 1.3 m)."""
    return BRIDGE + depth_step(depth)


def sliver_pairs(
    clusters: Sequence[NDArray[np.intp]],
    grid: NDArray[np.bool_],
    points: NDArray[np.floating],
    heights: NDArray[np.floating],
) -> list[tuple[int, int]]:
    """(sliver, object) index pairs of the clusters: each sliver with the object it belongs to.

    Args:
        clusters: Index arrays into ``points``, one per cluster.
        grid: bool grid whose True cells, in row-major order, are ``points``.
        points: The grid's points above the support (N×3, metres).
        heights: Each point's height above the support (metres).
    """
    width = grid.shape[1]
    cells = np.flatnonzero(grid)
    owner = np.full(grid.size, -1, dtype=np.intp)
    position = np.full(grid.size, -1, dtype=np.intp)
    position[cells] = np.arange(len(cells))
    for index, cluster in enumerate(clusters):
        owner[cells[cluster]] = index
    pairs = []
    for index, cluster in enumerate(clusters):
        flat = cells[cluster]
        across, down = np.ptp(flat % width) + 1, np.ptp(flat // width) + 1
        if across > WIDEST or down < UPRIGHT * across:
            continue
        found = _beside(index, flat, width, owner, position, points)
        if found is None:
            continue
        other, gap = found
        own, theirs = heights[cluster], heights[clusters[other]]
        within = (own.min() >= theirs.min() - HEIGHT_TOLERANCE) and (
            own.max() <= theirs.max() + HEIGHT_TOLERANCE
        )
        if gap <= bridge(np.median(points[cluster, 2])) and within:
            pairs.append((index, other))
    return pairs


def _beside(
    index: int,
    flat: NDArray[np.intp],
    width: int,
    owner: NDArray[np.intp],
    position: NDArray[np.intp],
    points: NDArray[np.floating],
) -> tuple[int, float] | None:
    """The cluster beside the strip on most of its rows and the median 3-D gap to it."""
    rows = np.unique(flat // width)
    best: tuple[int, float] | None = None
    for step in (-1, 1):
        edge = {}
        for row in rows:
            own = flat[flat // width == row]
            cell = int(own.min() - 1) if step < 0 else int(own.max() + 1)
            if cell // width == row and owner[cell] >= 0 and owner[cell] != index:
                edge[int(row)] = (cell, int(own.min() if step < 0 else own.max()))
        if not edge:
            continue
        neighbours = np.bincount([owner[cell] for cell, _ in edge.values()])
        other = int(np.argmax(neighbours))
        if neighbours[other] < LEAST_ROWS_BESIDE * len(rows):
            continue
        gaps = [float(np.linalg.norm(points[position[cell]] - points[position[mine]]))
                for cell, mine in edge.values() if owner[cell] == other]  # fmt: skip
        gap = float(np.median(gaps))
        if best is None or gap < best[1]:
            best = (other, gap)
    return best
