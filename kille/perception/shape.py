"""The shape of an object's visible surface, from its depth points: what SIFT and colour miss.

Two prints on one shape share no keypoints, but the depth sensor sees the same surface. A
segment's 3D points are fitted by a quadric ``z = c + a·x + b·y + p·x² + q·y² + r·x·y`` (least
squares, refitted without the points far off it: stray readings, mixed pixels at depth edges,
a finger). Its curvatures along the image's
horizontal and vertical (``2p``, ``2q``), times the half-width and half-height the points span,
are dimensionless *bulges*: about 1–1.4 along a sphere's or cylinder's round section, 0 along a
box's flat face or a cylinder's axis. With the silhouette's *fill* (the share of its bounding box
the segment covers: 1 for a box, π/4 for an ellipse) they make a :data:`SHAPE_SIZE`-vector that a
turn about the vertical axis changes little for round objects and a new print never does.
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.frame import RGBDFrame
from kille.perception.segment import SegmentedObject

SHAPE_SIZE = 3
"""Entries of a shape descriptor: horizontal bulge, vertical bulge, fill."""
SHAPE_TOLERANCE = 0.25
"""Standard deviation of one descriptor entry's difference between two presentations of a
shape, in :func:`shape_similarity`."""
MIN_POINTS = 60
"""Fewest interior points a surface is fitted to; fewer give no descriptor."""
MAX_POINTS = 3000
"""Most points fitted: a larger segment is sampled at a regular stride."""
_ERODE = 2
_OUTLIER = 3.0
_FITS = 3
_NOISE = 0.001
"""A depth residual (metres) below which no reading is an outlier: the Kinect v1's noise."""


def shape_descriptor(frame: RGBDFrame, segment: SegmentedObject) -> NDArray[np.float32] | None:
    """The segment's bulges and fill (see the module), or None when too few points remain."""
    rows, columns = segment.box.slices()
    mask = segment.mask[rows, columns].astype(np.uint8)
    fill = float(mask.sum()) / float(mask.size) if mask.size else 0.0
    kernel = np.ones((2 * _ERODE + 1, 2 * _ERODE + 1), np.uint8)
    inner = cv2.erode(mask, kernel, borderType=cv2.BORDER_CONSTANT, borderValue=0).astype(bool)
    depth = frame.depth[rows, columns]
    v, u = np.nonzero(inner & np.isfinite(depth))
    if len(v) < MIN_POINTS:
        return None
    stride = max(len(v) // MAX_POINTS, 1)
    v, u = v[::stride], u[::stride]
    k = frame.intrinsics
    z = depth[v, u].astype(np.float64)
    x = (u + segment.box.x - k.cx) * z / k.fx
    y = (v + segment.box.y - k.cy) * z / k.fy
    points = np.stack([x, y, z], axis=1)
    curvature = _curvatures(points)
    if curvature is None:
        return None
    half = (np.ptp(points[:, 0]) / 2.0, np.ptp(points[:, 1]) / 2.0)
    bulges = [float(np.clip(k * h, -2.0, 2.0)) for k, h in zip(curvature, half, strict=True)]
    return np.array([*bulges, fill], dtype=np.float32)


def _curvatures(points: NDArray[np.float64]) -> tuple[float, float] | None:
    """Curvatures ``2p`` and ``2q`` of the robust quadric fit, positive where the surface bulges
    towards the camera.

    Readings farther from the median depth than the object is wide are dropped first (stray
    and mixed pixels: no surface of the object lies there); then the fit is repeated without
    the points off it by more than :data:`_OUTLIER` robust standard deviations (1.4826 × the
    median absolute residual)."""
    x, y, z = points[:, 0] - points[:, 0].mean(), points[:, 1] - points[:, 1].mean(), points[:, 2]
    reach = max(float(np.ptp(x)), float(np.ptp(y))) / 2.0
    keep = np.abs(z - np.median(z)) <= reach
    design = np.stack([np.ones_like(x), x, y, x * x, y * y, x * y], axis=1)
    for _ in range(_FITS):
        if keep.sum() < MIN_POINTS:
            return None
        kept = design[keep]
        try:  # the normal equations: a 6 × 6 system, far cheaper than an SVD of the points
            coefficients = np.linalg.solve(kept.T @ kept, kept.T @ z[keep])
        except np.linalg.LinAlgError:  # the points on a line: no surface to fit
            return None
        residuals = z - design @ coefficients
        scale = 1.4826 * float(np.median(np.abs(residuals[keep])))
        keep = np.abs(residuals) <= _OUTLIER * max(scale, _NOISE)
    return (2.0 * float(coefficients[3]), 2.0 * float(coefficients[4]))


def shape_similarity(
    shape: NDArray[np.float32] | None, shapes: Sequence[NDArray[np.float32] | None]
) -> NDArray[np.float64]:
    """How alike a descriptor is to each stored one, in [0, 1]:
    ``exp(-|d - d_i|² / (2 · SHAPE_TOLERANCE²))``; 0 where a descriptor is unknown."""
    result = np.zeros(len(shapes))
    if shape is None:
        return result
    for index, other in enumerate(shapes):
        if other is not None:
            difference = np.asarray(shape, np.float64) - np.asarray(other, np.float64)
            result[index] = np.exp(-float(difference @ difference) / (2 * SHAPE_TOLERANCE**2))
    return result
