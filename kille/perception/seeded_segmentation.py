"""Saliency-seeded table-top segmentation with the per-frame work done once for all searches.

:class:`~kille.perception.tabletop.TabletopSegmenter` fits the support plane and prepares the point
cloud inside every ``segment`` call. Several visual searches segment the same frame, each with its
own saliency, so here the frame is prepared once (support plane from the table-top segmenter,
points above it on the subsampling grid) and each search then only clusters: the searches share
the preparation and their times measure their own work. The clustering is the table-top
segmenter's hook, :func:`kille.perception.clustering.euclidean_clusters`, seeded by saliency.

The table does not move between frames of a session, so the support plane found for one frame is
kept while it still holds: while at least :data:`PLANE_KEPT_FRACTION` of the points it had when
it was fitted lie on it in the new frame (checking costs about 1 ms, fitting about 30 ms). A
moved camera, a switched source or a table mostly covered gets a plane fitted anew.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.backends.frame import RGBDFrame
from kille.errors import PerceptionError
from kille.perception.clustering import euclidean_clusters
from kille.perception.plane import Plane
from kille.perception.segment import SegmentedObject, segment_from_mask
from kille.perception.tabletop import TabletopSegmenter

PLANE_KEPT_FRACTION = 0.95
"""Share of its fitted inliers a kept support plane must still have in a new frame."""


@dataclass(frozen=True, eq=False)
class PreparedFrame:
    """A frame ready for clustering: its support plane and the grid points above it.

    Attributes:
        frame: The RGB-D frame.
        plane: The support surface.
        stride: Pixel step of the grid.
        above: bool grid (H/stride × W/stride): usable points clear of the plane, on its near side.
        points: The grid points above the plane (N×3), in row-major grid order.
        full_above: bool H×W: the same test at full resolution (object masks are cut to it).
    """

    frame: RGBDFrame
    plane: Plane
    stride: int
    above: NDArray[np.bool_]
    points: NDArray[np.float32]
    full_above: NDArray[np.bool_]


class SeededSegmenter:
    """Objects on the support plane, most salient first (or in row order without saliency).

    Args:
        segmenter: Supplies the support plane and the settings (stride, depth limit, plane
            threshold, cluster radius, smallest cluster).
    """

    def __init__(self, segmenter: TabletopSegmenter | None = None) -> None:
        self.segmenter = segmenter if segmenter is not None else TabletopSegmenter()
        self._plane: Plane | None = None

    def prepare(self, frame: RGBDFrame) -> PreparedFrame:
        """Fit the support plane and find the points above it.

        Raises:
            PerceptionError: The frame has no usable plane.
        """
        settings = self.segmenter
        points = frame.points()
        with np.errstate(invalid="ignore"):
            usable = np.isfinite(points[..., 2]) & (points[..., 2] <= settings.max_depth)
        plane = self._support_plane(frame, points, usable)
        distances = plane.distances(np.nan_to_num(points.reshape(-1, 3))).reshape(frame.shape)
        full_above = usable & (distances > settings.plane_threshold)
        above = full_above[:: settings.stride, :: settings.stride]
        grid_points = points[:: settings.stride, :: settings.stride][above]
        return PreparedFrame(frame, plane, settings.stride, above, grid_points, full_above)

    def _support_plane(
        self, frame: RGBDFrame, points: NDArray[np.float32], usable: NDArray[np.bool_]
    ) -> Plane:
        """The plane kept from an earlier frame while it still holds (checked on the grid of the
        frame's ``usable`` ``points``), else one fitted anew."""
        kept, stride = self._plane, self.segmenter.stride
        if kept is not None:
            grid = points[::stride, ::stride][usable[::stride, ::stride]]
            on_plane = np.abs(kept.distances(grid)) < self.segmenter.plane_threshold
            if np.count_nonzero(on_plane) >= PLANE_KEPT_FRACTION * kept.inliers:
                return kept
        self._plane = self.segmenter.plane(frame)
        return self._plane

    def segments(
        self, prepared: PreparedFrame, saliency: NDArray[np.floating] | None = None
    ) -> Iterator[SegmentedObject]:
        """Yield the objects one cluster at a time, ids 0, 1, … in the order found.

        Args:
            prepared: The frame from :meth:`prepare`.
            saliency: Optional H×W map in [0, 1]; clusters then grow from the most salient
                point first. Without it, seeds go in row order from the top of the image.

        Raises:
            PerceptionError: ``saliency`` does not match the frame.
        """
        grid_saliency = None
        if saliency is not None:
            if np.shape(saliency) != prepared.frame.shape:
                raise PerceptionError(
                    f"saliency map has shape {np.shape(saliency)}, frame {prepared.frame.shape}"
                )
            stride = prepared.stride
            grid_saliency = np.asarray(saliency)[::stride, ::stride][prepared.above]
        positions = np.flatnonzero(prepared.above)
        clusters = euclidean_clusters(
            prepared.points,
            self.segmenter.cluster_radius,
            self.segmenter.min_points,
            saliency=grid_saliency,
        )
        for object_id, cluster in enumerate(clusters):
            mask = _full_mask(positions[cluster], prepared)
            yield segment_from_mask(prepared.frame, mask & prepared.full_above, object_id)


def _full_mask(positions: NDArray[np.intp], prepared: PreparedFrame) -> NDArray[np.bool_]:
    """The full-resolution mask of the grid cells of one cluster."""
    grid = np.zeros_like(prepared.above, dtype=np.uint8)
    grid.flat[positions] = 1
    height, width = prepared.frame.shape
    stride = prepared.stride
    rows, columns = prepared.above.shape
    upsampled = cv2.resize(grid, (columns * stride, rows * stride), interpolation=cv2.INTER_NEAREST)
    return upsampled[:height, :width].astype(bool)
