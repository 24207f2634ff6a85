"""Table-top segmentation: remove the dominant plane, cluster what stands on it."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from numpy.typing import NDArray

from kille.backends.frame import RGBDFrame
from kille.errors import PerceptionError
from kille.perception.clustering import euclidean_clusters
from kille.perception.plane import Plane, fit_dominant_plane
from kille.perception.segment import SegmentedObject, segment_from_mask


class TabletopSegmenter:
    """Objects standing on the supporting plane, found by Euclidean clustering.

    The point cloud is subsampled on a pixel grid (every ``stride``-th row and column). Planes are
    found one after another by seeded RANSAC (each on the points the earlier ones left); of those
    parallel to the dominant one, the nearest to the camera is the support (a table, not the floor
    beneath it). Points on or behind the support are dropped, the rest clustered; each cluster's
    mask is brought back to full resolution.

    Args:
        stride: Pixel step of the subsampling grid.
        max_depth: Points farther than this (metres) are ignored.
        plane_threshold: Points within this distance (metres) of a plane belong to it.
        plane_iterations: RANSAC hypotheses per plane.
        max_planes: Planes looked for before choosing the support.
        min_plane_fraction: A plane needs at least this fraction of the points to count.
        parallel_degrees: Largest angle between the dominant plane and a candidate support.
        cluster_radius: Largest gap (metres) inside one object.
        min_points: Smallest cluster, in subsampled points.
        random_state: Seed of the RANSAC sampling.
    """

    def __init__(
        self,
        *,
        stride: int = 2,
        max_depth: float = 2.5,
        plane_threshold: float = 0.012,
        plane_iterations: int = 200,
        max_planes: int = 3,
        min_plane_fraction: float = 0.1,
        parallel_degrees: float = 20.0,
        cluster_radius: float = 0.02,
        min_points: int = 40,
        random_state: int = 0,
    ) -> None:
        self.stride = stride
        self.max_depth = max_depth
        self.plane_threshold = plane_threshold
        self.plane_iterations = plane_iterations
        self.max_planes = max_planes
        self.min_plane_fraction = min_plane_fraction
        self.parallel_degrees = parallel_degrees
        self.cluster_radius = cluster_radius
        self.min_points = min_points
        self.random_state = random_state

    def planes(self, frame: RGBDFrame) -> list[Plane]:
        """The large planes of the frame, largest first.

        Raises:
            PerceptionError: The frame has fewer than three usable points.
        """
        points = frame.points()[:: self.stride, :: self.stride].reshape(-1, 3)
        remaining = points[self._usable(points)]
        needed = self.min_plane_fraction * len(remaining)
        found: list[Plane] = []
        rng = np.random.default_rng(self.random_state)
        while len(found) < self.max_planes and (not found or len(remaining) >= max(needed, 3)):
            plane = fit_dominant_plane(
                remaining, self.plane_threshold, self.plane_iterations, random_state=rng
            )
            if found and plane.inliers < needed:
                break
            found.append(plane)
            remaining = remaining[np.abs(plane.distances(remaining)) >= self.plane_threshold]
        return found

    def plane(self, frame: RGBDFrame) -> Plane:
        """The supporting plane: of the planes parallel to the dominant one, the nearest.

        Raises:
            PerceptionError: The frame has fewer than three usable points.
        """
        planes = self.planes(frame)
        dominant = np.asarray(planes[0].normal)
        limit = np.cos(np.radians(self.parallel_degrees))
        parallel = [p for p in planes if abs(float(np.dot(p.normal, dominant))) >= limit]
        return min(parallel, key=lambda p: p.offset)

    def segment(
        self, frame: RGBDFrame, saliency: NDArray[np.floating] | None = None
    ) -> Iterator[SegmentedObject]:
        """Yield the objects on the table, ids 0, 1, ... in the order they are found.

        Args:
            frame: The RGB-D frame.
            saliency: Optional H×W map in [0, 1]; objects then come most salient first (see
                :func:`kille.perception.clustering.euclidean_clusters`).

        Raises:
            PerceptionError: The frame has no usable plane, or ``saliency`` has the wrong shape.
        """
        if saliency is not None and np.shape(saliency) != frame.shape:
            raise PerceptionError(
                f"saliency map has shape {np.shape(saliency)}, frame {frame.shape}"
            )
        plane = self.plane(frame)
        full_points = frame.points()
        above_full = self._above(full_points.reshape(-1, 3), plane).reshape(frame.shape)
        grid_above = above_full[:: self.stride, :: self.stride]
        grid_points = full_points[:: self.stride, :: self.stride][grid_above]
        grid_saliency = None
        if saliency is not None:
            grid_saliency = np.asarray(saliency)[:: self.stride, :: self.stride][grid_above]
        flat_positions = np.flatnonzero(grid_above)
        clusters = euclidean_clusters(
            grid_points, self.cluster_radius, self.min_points, saliency=grid_saliency
        )
        for object_id, cluster in enumerate(clusters):
            mask = self._full_mask(flat_positions[cluster], grid_above.shape, frame.shape)
            yield segment_from_mask(frame, mask & above_full, object_id)

    def _usable(self, points: NDArray[np.float32]) -> NDArray[np.bool_]:
        """Points with a reading no farther than ``max_depth``."""
        with np.errstate(invalid="ignore"):
            return np.isfinite(points[:, 2]) & (points[:, 2] <= self.max_depth)

    def _above(self, points: NDArray[np.float32], plane: Plane) -> NDArray[np.bool_]:
        """Usable points on the camera's side of the plane, clear of it."""
        usable = self._usable(points)
        above = np.zeros(len(points), dtype=bool)
        above[usable] = plane.distances(points[usable]) > self.plane_threshold
        return above

    def _full_mask(
        self, flat_positions: NDArray[np.intp], grid_shape: tuple[int, ...], shape: tuple[int, int]
    ) -> NDArray[np.bool_]:
        """A full-resolution mask covering the grid cells of one cluster."""
        rows, columns = np.unravel_index(flat_positions, grid_shape)
        top, left = int(rows.min()), int(columns.min())
        cells = np.zeros((int(rows.max()) - top + 1, int(columns.max()) - left + 1), dtype=bool)
        cells[rows - top, columns - left] = True
        block = cells.repeat(self.stride, axis=0).repeat(self.stride, axis=1)
        mask = np.zeros(shape, dtype=bool)
        y, x = top * self.stride, left * self.stride
        height, width = min(block.shape[0], shape[0] - y), min(block.shape[1], shape[1] - x)
        mask[y : y + height, x : x + width] = block[:height, :width]
        return mask
