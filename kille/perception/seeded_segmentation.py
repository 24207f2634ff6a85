"""Saliency-seeded table-top segmentation with the per-frame work done once for all searches.

Several visual searches segment the same frame, each with its own saliency, so the frame is
prepared once (:meth:`~kille.perception.tabletop.TabletopSegmenter.prepare`: support plane,
points above it on the subsampling grid) and each cluster grown once
(:class:`~kille.perception.clustering.ClusterGrowth`: a search grows the clusters its saliency
reaches first, the next finds them grown). The work of the last :data:`FRAMES_KEPT` frames is
kept: the agent's turn, the searches checking its readings and a live view of the same frame
(from other threads too) share it, whoever asks first doing it while the others wait for it.

The table does not move between frames of a session, so the support plane found for one frame is
kept while it still holds: while at least
:data:`~kille.perception.tabletop.PLANE_KEPT_FRACTION` of the points it had when it was fitted
lie on it in the new frame (checking costs about 1 ms, fitting about 30 ms). A moved camera, a
switched source or a table mostly covered gets a plane fitted anew.
"""

from __future__ import annotations

import dataclasses
import threading
from collections import OrderedDict
from collections.abc import Iterator

import numpy as np
from numpy.typing import NDArray

from kille.frame import RGBDFrame
from kille.perception.clustering import ClusterGrowth
from kille.perception.plane import Plane
from kille.perception.segment import SegmentedObject
from kille.perception.tabletop import PreparedFrame, TabletopSegmenter, grid_saliency

FRAMES_KEPT = 4
"""Frames whose preparation, clusters and objects are kept."""


class _FrameWork:
    """What was worked out for one frame (under its lock, so it is worked out once)."""

    def __init__(self, frame: RGBDFrame) -> None:
        self.frame = frame
        self.lock = threading.Lock()
        self.prepared: PreparedFrame | None = None
        self.growth: ClusterGrowth | None = None
        self.objects: dict[int, SegmentedObject] = {}


class SeededSegmenter:
    """Objects on the support plane, most salient first (or in row order without saliency),
    keeping the support plane from frame to frame and the work of the latest frames.

    Args:
        segmenter: Supplies the support plane and the settings (stride, depth limit, plane
            threshold, cluster radius, smallest cluster).
    """

    def __init__(self, segmenter: TabletopSegmenter | None = None) -> None:
        self.segmenter = segmenter if segmenter is not None else TabletopSegmenter()
        self._plane: Plane | None = None
        self._frames: OrderedDict[int, _FrameWork] = OrderedDict()
        self._lock = threading.Lock()

    def prepare(self, frame: RGBDFrame) -> PreparedFrame:
        """The support plane (the one kept, while it holds) and the points above it (the same
        object again for a frame prepared lately).

        Raises:
            PerceptionError: The frame has no usable plane.
        """
        work = self._work(frame)
        with work.lock:
            if work.prepared is None:
                work.prepared = self.segmenter.prepare(frame, self._plane)
                self._plane = work.prepared.plane
            return work.prepared

    def segments(
        self, prepared: PreparedFrame, saliency: NDArray[np.floating] | None = None
    ) -> Iterator[SegmentedObject]:
        """The objects of a prepared frame, most salient first, ids 0, 1, … in that order (see
        :meth:`~kille.perception.tabletop.TabletopSegmenter.segments`).

        Raises:
            PerceptionError: ``saliency`` does not match the frame.
        """
        values = grid_saliency(prepared, saliency)
        with self._lock:
            work = self._frames.get(id(prepared.frame))
        if work is None or work.prepared is not prepared:  # prepared elsewhere: nothing kept
            return self.segmenter.segments(prepared, saliency)
        with work.lock:
            if work.growth is None:
                work.growth = self.segmenter.growth(prepared)
            growth = work.growth
        return self._objects(work, prepared, growth, values)

    def _objects(
        self,
        work: _FrameWork,
        prepared: PreparedFrame,
        growth: ClusterGrowth,
        saliency: NDArray[np.floating] | None,
    ) -> Iterator[SegmentedObject]:
        for object_id, label in enumerate(growth.labels(saliency)):
            with work.lock:
                known = work.objects.get(label)
                if known is None:
                    known = self.segmenter.segment_of(prepared, growth.members(label), object_id)
                    work.objects[label] = known
            yield known if known.id == object_id else dataclasses.replace(known, id=object_id)

    def _work(self, frame: RGBDFrame) -> _FrameWork:
        """The kept work of ``frame`` (new, and the oldest dropped, for a frame not kept)."""
        with self._lock:
            work = self._frames.get(id(frame))
            if work is None or work.frame is not frame:
                work = self._frames[id(frame)] = _FrameWork(frame)
                while len(self._frames) > FRAMES_KEPT:
                    self._frames.popitem(last=False)
            self._frames.move_to_end(id(frame))
            return work
