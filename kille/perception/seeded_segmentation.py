"""Saliency-seeded table-top segmentation with the per-frame work done once for all searches.

Several visual searches segment the same frame, each with its own saliency, so the frame is
prepared once (:meth:`~kille.perception.tabletop.TabletopSegmenter.prepare`: support plane,
points above it on the subsampling grid) and each search then only clusters
(:meth:`~kille.perception.tabletop.TabletopSegmenter.segments`): the searches share the
preparation and their times measure their own work.

The table does not move between frames of a session, so the support plane found for one frame is
kept while it still holds: while at least
:data:`~kille.perception.tabletop.PLANE_KEPT_FRACTION` of the points it had when it was fitted
lie on it in the new frame (checking costs about 1 ms, fitting about 30 ms). A moved camera, a
switched source or a table mostly covered gets a plane fitted anew.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from numpy.typing import NDArray

from kille.frame import RGBDFrame
from kille.perception.plane import Plane
from kille.perception.segment import SegmentedObject
from kille.perception.tabletop import PreparedFrame, TabletopSegmenter


class SeededSegmenter:
    """Objects on the support plane, most salient first (or in row order without saliency),
    keeping the support plane from frame to frame.

    Args:
        segmenter: Supplies the support plane and the settings (stride, depth limit, plane
            threshold, cluster radius, smallest cluster).
    """

    def __init__(self, segmenter: TabletopSegmenter | None = None) -> None:
        self.segmenter = segmenter if segmenter is not None else TabletopSegmenter()
        self._plane: Plane | None = None

    def prepare(self, frame: RGBDFrame) -> PreparedFrame:
        """The support plane (the one kept, while it holds) and the points above it.

        Raises:
            PerceptionError: The frame has no usable plane.
        """
        prepared = self.segmenter.prepare(frame, self._plane)
        self._plane = prepared.plane
        return prepared

    def segments(
        self, prepared: PreparedFrame, saliency: NDArray[np.floating] | None = None
    ) -> Iterator[SegmentedObject]:
        """The objects of a prepared frame, one cluster at a time (see
        :meth:`~kille.perception.tabletop.TabletopSegmenter.segments`).

        Raises:
            PerceptionError: ``saliency`` does not match the frame.
        """
        return self.segmenter.segments(prepared, saliency)
