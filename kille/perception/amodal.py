"""Amodal completion: the parts of one object seen on either side of a nearer one joined again.

An object partly hidden behind a nearer one that is taller in the image (a big box behind a tall
bottle) shows as two clusters of points, one on each side of the occluder, with no points
between them: Euclidean clustering cannot join them. As in amodal completion, two clusters are
one object when, on the image rows they share, every grid cell between them is covered by a
point nearer to the camera than both (the occluder: no cell of the table or of anything farther
shows through; cells without a depth reading are left out), and their surfaces continue each
other behind it: they stand on the support at the same height and reach the same top (within
:data:`HEIGHT_TOLERANCE`), share colours (the histograms of their pixels' hues, which shading
leaves about alone, each sector counted with its neighbours, overlap by at least
:data:`LEAST_COMMON_COLOUR`: a label or print on one side leaves some of the body's colour in
view), and on each shared row
the lines of depth against position at their facing edges meet across the gap within
:data:`DEPTH_TOLERANCE` (one plane continued, or two faces of a box meeting at a corner behind
the occluder). Two objects side by side behind an occluder with table visible between
them, or at different depths, stay two.

Only side-by-side parts are joined (a gap along image rows: an occluder standing on the table
hides an upright band of what is behind it).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

HEIGHT_TOLERANCE = 0.015
"""Largest difference of bottom or top height above the support of two parts (metres)."""
DEPTH_TOLERANCE = 0.02
"""Largest depth step where two parts' surfaces meet behind the occluder (metres)."""
HUE_BINS = 12
"""Hue sectors of the colour histograms (30° each), besides one bin for the near-neutral."""
NEUTRAL = 0.06
"""A colour whose chromaticity (r, g, b over r + g + b) lies this close to neutral (a third each,
in the chromaticity plane's hue coordinates) has no hue."""
LEAST_COMMON_COLOUR = 0.2
"""Least overlap (histogram intersection) of two parts' colour histograms."""
NEARER = 0.01
"""A gap cell covers the parts when it is at least this much nearer than both (metres)."""
OPEN_SHARE = 0.05
"""Largest share of the gap's cells through which something farther shows."""
LEAST_ROWS = 3
"""Fewest shared grid rows with a gap between the parts."""
GAP_ROW_SHARE = 0.6
"""Share of the rows both parts occupy that must have a gap covered between them."""
EDGE_CELLS = 6
"""Grid cells at each part's facing edge whose depths give its line on a row."""
LEAST_POINTS = 10
"""Clusters of fewer grid points are not considered as parts."""


@dataclass(frozen=True)
class _Part:
    """One cluster as a candidate part: its grid cells and what they show."""

    rows: NDArray[np.intp]
    columns: NDArray[np.intp]
    bottom: float
    top: float
    colours: NDArray[np.float64]


def amodal_pairs(
    clusters: Sequence[NDArray[np.intp]],
    grid: NDArray[np.bool_],
    points: NDArray[np.floating],
    heights: NDArray[np.floating],
    depth: NDArray[np.floating],
    rgb: NDArray[np.uint8],
) -> list[tuple[int, int]]:
    """Index pairs of the clusters that are parts of one object seen on either side of a
    nearer one.

    Args:
        clusters: Index arrays into ``points``, one per cluster.
        grid: bool grid whose True cells, in row-major order, are ``points``.
        points: The grid's points above the support (N×3, metres).
        heights: Each point's height above the support (metres).
        depth: The grid's depth (metres; NaN without a reading), the shape of ``grid``.
        rgb: The grid's colours (uint8), the shape of ``grid`` × 3.
    """
    cells = np.flatnonzero(grid)
    width = grid.shape[1]
    position = np.full(grid.size, -1, dtype=np.intp)
    position[cells] = np.arange(len(cells))
    bins = np.zeros(grid.size, dtype=np.intp)
    bins[cells] = hue_bins(rgb.reshape(-1, 3)[cells])
    parts: dict[int, _Part] = {}
    for index, cluster in enumerate(clusters):
        if len(cluster) >= LEAST_POINTS:
            flat, own = cells[cluster], heights[cluster]
            histogram = np.bincount(bins[flat], minlength=HUE_BINS + 1) / len(flat)
            low, high = (float(v) for v in np.percentile(own, [2, 98]))
            parts[index] = _Part(flat // width, flat % width, low, high, histogram)
    keys = sorted(parts)
    return [
        (first, second)
        for rank, first in enumerate(keys)
        for second in keys[rank + 1 :]
        if _alike(parts[first], parts[second])
        and _continued(parts[first], parts[second], grid, depth, points, position, width)
    ]


def _alike(first: _Part, second: _Part) -> bool:
    """Same bottom and top above the support, colours in common, sharing image rows."""
    return (
        abs(first.bottom - second.bottom) <= HEIGHT_TOLERANCE
        and abs(first.top - second.top) <= HEIGHT_TOLERANCE
        and _common_colour(first.colours, second.colours) >= LEAST_COMMON_COLOUR
        and first.rows.min() <= second.rows.max()
        and second.rows.min() <= first.rows.max()
    )


def hue_bins(rgb: NDArray[np.uint8]) -> NDArray[np.intp]:
    """Each colour's histogram bin: its hue sector (0 to :data:`HUE_BINS` − 1), or
    :data:`HUE_BINS` for a near-neutral one."""
    colours = rgb.astype(np.float64) + 1.0
    red, green, blue = (colours / colours.sum(axis=1, keepdims=True)).T
    across, up = red - (green + blue) / 2.0, np.sqrt(3.0) / 2.0 * (green - blue)
    sector = np.floor((np.arctan2(up, across) % (2 * np.pi)) / (2 * np.pi) * HUE_BINS)
    neutral = np.hypot(across, up) < NEUTRAL
    return np.where(neutral, HUE_BINS, np.minimum(sector, HUE_BINS - 1)).astype(np.intp)


def _common_colour(first: NDArray[np.float64], second: NDArray[np.float64]) -> float:
    """The overlap of two colour histograms, each hue sector counted with its neighbours (a
    hue near a sector's edge falls on either side of it in light and shade)."""
    spread = [_spread_hues(histogram) for histogram in (first, second)]
    return float(np.minimum(*spread).sum()) / 3.0


def _spread_hues(histogram: NDArray[np.float64]) -> NDArray[np.float64]:
    """The histogram with each hue sector's count added to both neighbours' (the neutral bin
    tripled, so every bin weighs alike)."""
    hues = histogram[:HUE_BINS]
    spread = hues + np.roll(hues, 1) + np.roll(hues, -1)
    return np.append(spread, 3.0 * histogram[HUE_BINS])


def _continued(
    first: _Part,
    second: _Part,
    grid: NDArray[np.bool_],
    depth: NDArray[np.floating],
    points: NDArray[np.floating],
    position: NDArray[np.intp],
    width: int,
) -> bool:
    """Whether a nearer surface covers the gap between the parts on the rows they share and
    their surfaces meet behind it."""
    ordered = first.columns.mean() <= second.columns.mean()
    left, right = (first, second) if ordered else (second, first)
    shared = np.intersect1d(left.rows, right.rows)
    if shared.size < LEAST_ROWS:
        return False
    gap_rows = covered = opened = met = 0
    for row in shared:
        own_left = np.sort(left.columns[left.rows == row])
        own_right = np.sort(right.columns[right.rows == row])
        start, stop = int(own_left[-1]) + 1, int(own_right[0])
        if stop <= start:
            continue
        near = np.nanmin([depth[row, start - 1], depth[row, stop]]) - NEARER
        between = depth[row, start:stop]
        readings = np.isfinite(between)
        hidden = readings & grid[row, start:stop] & (between < near)
        gap_rows += 1
        covered += int(np.count_nonzero(hidden))
        opened += int(np.count_nonzero(readings & ~hidden))
        edges = (own_left[-EDGE_CELLS:], own_right[:EDGE_CELLS])
        lines = [_line(points[position[row * width + columns]]) for columns in edges]
        met += _meet(lines[0], lines[1], points[position[row * width + start - 1]],
                     points[position[row * width + stop]])  # fmt: skip
    return (
        gap_rows >= max(LEAST_ROWS, GAP_ROW_SHARE * shared.size)
        and covered > 0
        and opened <= OPEN_SHARE * (covered + opened)
        and met >= GAP_ROW_SHARE * gap_rows
    )


def _line(edge: NDArray[np.floating]) -> tuple[float, float]:
    """Depth against camera x along one row's edge cells: (slope, intercept); flat for one."""
    x, z = edge[:, 0].astype(np.float64), edge[:, 2].astype(np.float64)
    if len(x) < 2 or np.ptp(x) < 1e-6:
        return 0.0, float(np.mean(z))
    slope, intercept = np.polyfit(x, z, 1)
    return float(slope), float(intercept)


def _meet(
    left: tuple[float, float],
    right: tuple[float, float],
    left_edge: NDArray[np.floating],
    right_edge: NDArray[np.floating],
) -> bool:
    """Whether the two lines come within :data:`DEPTH_TOLERANCE` of each other between the
    parts' facing edges."""
    ends = np.array([left_edge[0], right_edge[0]], dtype=np.float64)
    difference = (left[0] - right[0]) * ends + (left[1] - right[1])
    crossing = bool(difference[0] * difference[1] <= 0)
    return crossing or float(np.min(np.abs(difference))) <= DEPTH_TOLERANCE
