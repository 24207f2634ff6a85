"""Observations: what perception saw of one object over consecutive scans."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.colour import HUE_BINS, SATURATION_BINS, balanced_histogram
from kille.perception.depth_band import DepthBandSegmenter
from kille.perception.features import ObjectFeatures, SiftExtractor
from kille.perception.hand import HandMask
from kille.perception.segment import SegmentedObject
from kille.perception.shape import shape_descriptor


@dataclass(frozen=True, eq=False)
class View:
    """One object in one scan.

    Attributes:
        segment: Where the object is in the frame.
        features: Its SIFT features.
        colour: Its normalised hue-saturation histogram (float32, flattened), after the frame's
            white balance was corrected from the scene around it.
        timestamp: The frame's timestamp.
        shape: The visible surface's shape descriptor
            (:func:`~kille.perception.shape.shape_descriptor`), or None when unknown.
    """

    segment: SegmentedObject
    features: ObjectFeatures
    colour: NDArray[np.float32]
    timestamp: float
    shape: NDArray[np.float32] | None = None

    @property
    def size(self) -> tuple[float, float] | None:
        """Width and height (metres) the object's points span, or None when unknown."""
        width, height, _ = self.segment.extent
        return (width, height) if width > 0 and height > 0 else None


@dataclass(frozen=True, eq=False)
class Observation:
    """One object seen in one or more consecutive scans (the paper averages over 10).

    Attributes:
        views: The scans, oldest first (never empty).
    """

    views: tuple[View, ...]

    def __post_init__(self) -> None:
        if not self.views:
            raise PerceptionError("an observation needs at least one view")

    @property
    def representative(self) -> View:
        """The view with the most keypoints (the earliest of equals): what learning stores."""
        return max(self.views, key=lambda view: len(view.features))

    @property
    def location(self) -> tuple[float, float, float]:
        """Mean over the views of the centroid of the 20 strongest keypoints (the segment's
        centroid for a view without keypoints), in metres."""
        centroids = [
            view.features.strongest_centroid() or view.segment.centroid for view in self.views
        ]
        x, y, z = np.mean(np.asarray(centroids, dtype=np.float64), axis=0)
        return (float(x), float(y), float(z))


class Segmenter(Protocol):
    """What the observer needs of a segmenter (depth band or table-top)."""

    def segment(self, frame: RGBDFrame) -> Iterable[SegmentedObject]:
        """The objects in the frame."""
        ...


class Observer:
    """Turns frames into observations: segmentation, the holding hand taken out, SIFT and colour
    per scan.

    Args:
        segmenter: Finds the objects in a frame (default: the 0.7–1.0 m depth band).
        extractor: Computes SIFT features (default: :class:`SiftExtractor` defaults).
        hue_bins: Hue bins of the colour histogram.
        saturation_bins: Saturation bins of the colour histogram.
        track_distance: Largest move (metres) of an object's centroid between two scans for
            :meth:`observe_all` to treat it as the same object.
        hand_mask: Takes the hand of a tutor who holds objects up out of each segment before
            features are computed (None, the default: segments are used as found, as the
            paper's algorithm did on its glass pedestals; a skin-coloured lower part of an
            object shown without a hand would be taken for one).
    """

    def __init__(
        self,
        segmenter: Segmenter | None = None,
        extractor: SiftExtractor | None = None,
        hue_bins: int = HUE_BINS,
        saturation_bins: int = SATURATION_BINS,
        track_distance: float = 0.05,
        hand_mask: HandMask | None = None,
    ) -> None:
        self.segmenter: Segmenter = segmenter or DepthBandSegmenter()
        self.extractor = extractor or SiftExtractor()
        self.hue_bins = hue_bins
        self.saturation_bins = saturation_bins
        self.track_distance = track_distance
        self.hand_mask = hand_mask

    def view(self, frame: RGBDFrame, segment: SegmentedObject) -> View:
        """Features and colour of one segmented object (without the hand holding it)."""
        if self.hand_mask is not None:
            segment = self.hand_mask.remove(frame, segment)
        colour = balanced_histogram(frame.rgb, segment.mask, self.hue_bins, self.saturation_bins)
        features = self.extractor.extract(frame, segment)
        return View(segment, features, colour, frame.timestamp, shape_descriptor(frame, segment))

    def focus_segment(self, frame: RGBDFrame) -> SegmentedObject:
        """The object in focus: the largest one the segmenter finds.

        Raises:
            PerceptionError: The frame holds no object.
        """
        focus = self._largest(frame)
        if focus is None:
            raise PerceptionError(f"no object in focus in the frame at t={frame.timestamp:.3f}")
        return focus

    def in_focus(self, frame: RGBDFrame) -> SegmentedObject | None:
        """The object in focus as :meth:`observe` sees it (the holding hand taken out), or None
        when nothing is shown."""
        focus = self._largest(frame)
        if focus is None or self.hand_mask is None:
            return focus
        return self.hand_mask.remove(frame, focus)

    def observe(self, frames: Sequence[RGBDFrame]) -> Observation:
        """The object in focus over consecutive frames; a frame without one adds no view.

        Raises:
            PerceptionError: No frames, or no object in any of them.
        """
        if not frames:
            raise PerceptionError("nothing to observe: no frames")
        focused = [(frame, self._largest(frame)) for frame in frames]
        views = [self.view(frame, focus) for frame, focus in focused if focus is not None]
        if not views:
            raise PerceptionError(f"no object in focus in any of the {len(frames)} frame(s)")
        return Observation(tuple(views))

    def observe_all(self, frames: Sequence[RGBDFrame]) -> list[Observation]:
        """Every object of the first frame, followed through the later frames.

        An object is followed to the nearest segment of the next frame within
        ``track_distance``; when it has none there, that frame adds no view to it.

        Raises:
            PerceptionError: No frames.
        """
        if not frames:
            raise PerceptionError("nothing to observe: no frames")
        tracks = [[self.view(frames[0], s)] for s in self.segmenter.segment(frames[0])]
        for frame in frames[1:]:
            segments = list(self.segmenter.segment(frame))
            for track, segment in zip(tracks, self._associate(tracks, segments), strict=True):
                if segment is not None:
                    track.append(self.view(frame, segment))
        return [Observation(tuple(track)) for track in tracks]

    def _largest(self, frame: RGBDFrame) -> SegmentedObject | None:
        """The segment with the most pixels, or None when the frame holds none."""
        segments = list(self.segmenter.segment(frame))
        return max(segments, key=lambda segment: segment.pixel_count) if segments else None

    def _associate(
        self, tracks: list[list[View]], segments: list[SegmentedObject]
    ) -> list[SegmentedObject | None]:
        """For each track, the nearest unclaimed segment within ``track_distance`` (greedy)."""
        claimed: set[int] = set()
        chosen: list[SegmentedObject | None] = []
        for track in tracks:
            last = np.asarray(track[-1].segment.centroid)
            best, best_distance = None, self.track_distance
            for index, segment in enumerate(segments):
                distance = float(np.linalg.norm(np.asarray(segment.centroid) - last))
                if index not in claimed and distance <= best_distance:
                    best, best_distance = index, distance
            if best is not None:
                claimed.add(best)
            chosen.append(None if best is None else segments[best])
        return chosen
