"""Tracking segmented objects from frame to frame by overlap.

An object of the new frame continues a track when its mask overlaps the track's last mask by more
than half (intersection over union > 0.5); otherwise it starts a new track.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from kille.perception.segment import SegmentedObject

OVERLAP = 0.5


def overlap(first: NDArray[np.bool_], second: NDArray[np.bool_]) -> float:
    """Intersection over union of two masks (0 when both are empty)."""
    union = int(np.count_nonzero(first | second))
    return int(np.count_nonzero(first & second)) / union if union else 0.0


@dataclass(frozen=True, eq=False)
class Track:
    """One tracked object: its id, its latest segmentation and how many frames it was seen."""

    id: int
    segment: SegmentedObject
    frames: int = 1


class Tracker:
    """Associates each frame's objects with the tracks of the frames before.

    Args:
        min_overlap: Intersection over union above which an object continues a track.
    """

    def __init__(self, min_overlap: float = OVERLAP) -> None:
        self.min_overlap = min_overlap
        self._tracks: dict[int, Track] = {}
        self._next_id = 1

    @property
    def tracks(self) -> tuple[Track, ...]:
        """Every track so far, oldest first."""
        return tuple(self._tracks.values())

    def update(self, segments: Sequence[SegmentedObject]) -> list[Track]:
        """Assign each segment to a track (one segment per track); return them in input order."""
        free = dict(self._tracks)
        assigned: list[Track] = []
        for segment in segments:
            match = self._best_match(segment, free)
            if match is None:
                track = Track(self._next_id, segment)
                self._next_id += 1
            else:
                del free[match.id]
                track = Track(match.id, segment, match.frames + 1)
            self._tracks[track.id] = track
            assigned.append(track)
        return assigned

    def _best_match(self, segment: SegmentedObject, free: dict[int, Track]) -> Track | None:
        best, best_overlap = None, self.min_overlap
        for track in free.values():
            value = overlap(segment.mask, track.segment.mask)
            if value > best_overlap:
                best, best_overlap = track, value
        return best
