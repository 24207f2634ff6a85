"""The tracker: a track continues while masks overlap by more than half."""

from __future__ import annotations

import numpy as np

from kille.perception.segment import Box, SegmentedObject
from kille.perception.tracking import Tracker, overlap


def square(column: int, row: int = 10, size: int = 10) -> SegmentedObject:
    mask = np.zeros((60, 80), dtype=bool)
    mask[row : row + size, column : column + size] = True
    return SegmentedObject(0, mask, Box(column, row, size, size), (0.0, 0.0, 1.0), size * size, 1.0)


def test_overlap_is_intersection_over_union() -> None:
    assert overlap(square(0).mask, square(0).mask) == 1.0
    assert overlap(square(0).mask, square(5).mask) == 50 / 150
    assert overlap(square(0).mask, square(40).mask) == 0.0
    empty = np.zeros((60, 80), dtype=bool)
    assert overlap(empty, empty) == 0.0


def test_overlapping_objects_keep_their_track() -> None:
    tracker = Tracker()
    first = tracker.update([square(0), square(40)])
    second = tracker.update([square(41), square(1)])
    assert [t.id for t in first] == [1, 2]
    assert [t.id for t in second] == [2, 1]
    assert [t.frames for t in second] == [2, 2]


def test_an_object_that_moved_too_far_starts_a_new_track() -> None:
    tracker = Tracker()
    tracker.update([square(0)])
    (moved,) = tracker.update([square(6)])  # IoU 40/160 = 0.25
    assert moved.id == 2 and moved.frames == 1
    assert [t.id for t in tracker.tracks] == [1, 2]


def test_one_segment_per_track() -> None:
    tracker = Tracker()
    tracker.update([square(0)])
    assignments = tracker.update([square(0), square(1)])
    assert sorted(t.id for t in assignments) == [1, 2]
