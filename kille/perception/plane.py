"""Dominant plane detection by RANSAC: the table the objects stand on."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError


@dataclass(frozen=True)
class Plane:
    """The plane ``normal · p + offset = 0`` with a unit normal pointing towards the camera.

    Attributes:
        normal: Unit normal (x, y, z) in camera coordinates; ``normal · (0, 0, 0) + offset > 0``.
        offset: Signed distance term, in metres (positive: the camera is on the normal's side).
        inliers: Number of points within the fitting threshold.
    """

    normal: tuple[float, float, float]
    offset: float
    inliers: int

    def distances(self, points: NDArray[np.floating]) -> NDArray[np.float64]:
        """Signed distances (metres) of N×3 points: positive on the camera's side."""
        result: NDArray[np.float64] = (
            np.asarray(points, dtype=np.float64) @ np.asarray(self.normal) + self.offset
        )
        return result


def fit_dominant_plane(
    points: NDArray[np.floating],
    threshold: float = 0.01,
    iterations: int = 200,
    evaluation_points: int = 2000,
    random_state: int | np.random.Generator | None = 0,
) -> Plane:
    """The plane through the most points, by RANSAC refined with least squares on its inliers.

    All hypotheses are scored at once on a random subset of the points; the winner's inliers among
    all points are then refitted by total least squares.

    Args:
        points: N×3 finite camera-frame points, in metres.
        threshold: A point within this distance (metres) of a plane supports it.
        iterations: Number of random three-point hypotheses.
        evaluation_points: Size of the random subset the hypotheses are scored on.
        random_state: Seed or generator; the same seed gives the same plane.

    Raises:
        PerceptionError: Fewer than three points, or all hypotheses degenerate.
    """
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[0] < 3 or pts.shape[1] != 3:
        raise PerceptionError(f"plane fitting needs at least 3 points (N×3), got {pts.shape}")
    rng = np.random.default_rng(random_state)
    normals, offsets = _hypotheses(pts[rng.integers(0, len(pts), size=(iterations, 3))])
    if len(normals) == 0:
        raise PerceptionError("no plane found: every sample of three points was degenerate")
    subset = pts[rng.integers(0, len(pts), size=min(evaluation_points, len(pts)))]
    support = np.count_nonzero(np.abs(subset @ normals.T + offsets) < threshold, axis=0)
    best = int(np.argmax(support))
    inliers = pts[np.abs(pts @ normals[best] + offsets[best]) < threshold]
    if len(inliers) >= 3:
        normal, offset = _least_squares_plane(inliers)
    else:
        normal, offset = normals[best], float(offsets[best])
    return _facing_camera(normal, offset, len(inliers))


def _hypotheses(samples: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Unit normals (M×3) and offsets (M) of the planes through each non-degenerate triple."""
    normals = np.cross(samples[:, 1] - samples[:, 0], samples[:, 2] - samples[:, 0])
    lengths = np.linalg.norm(normals, axis=1)
    keep = lengths > 1e-9
    normals = normals[keep] / lengths[keep, None]
    offsets = -np.einsum("ij,ij->i", normals, samples[keep, 0])
    return normals, offsets


def _least_squares_plane(points: NDArray[np.float64]) -> tuple[NDArray[np.float64], float]:
    """The total-least-squares plane of the points (normal = smallest principal axis)."""
    centre = points.mean(axis=0)
    _, _, axes = np.linalg.svd(points - centre, full_matrices=False)
    normal = axes[-1]
    return normal, float(-normal @ centre)


def _facing_camera(normal: NDArray[np.float64], offset: float, inliers: int) -> Plane:
    """Orient the plane so the camera (the origin) lies on the positive side."""
    if offset < 0:
        normal, offset = -normal, -offset
    return Plane((float(normal[0]), float(normal[1]), float(normal[2])), float(offset), inliers)
