"""Saliency-seeded segmentation on a frame prepared once."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from search_scenes import scene_frame

from kille.errors import PerceptionError
from kille.perception.seeded_segmentation import SeededSegmenter
from kille.perception.visual_search import ground_truth_label


def test_prepared_frame_keeps_the_points_above_the_table() -> None:
    prepared = SeededSegmenter().prepare(scene_frame())
    assert prepared.above.shape == (240, 320)
    assert len(prepared.points) == int(prepared.above.sum())
    heights = prepared.plane.distances(prepared.points)
    assert float(heights.min()) > 0.0


def test_every_object_is_found_once_with_disjoint_masks() -> None:
    segmenter = SeededSegmenter()
    frame = scene_frame()
    segments = list(segmenter.segments(segmenter.prepare(frame)))
    assert [s.id for s in segments] == list(range(len(segments)))
    found = sorted(str(ground_truth_label(frame, s)) for s in segments)
    assert found == ["blue-box", "green-can", "red-box", "yellow-board"]
    total = np.sum([s.mask for s in segments], axis=0)
    assert int(total.max()) == 1


def test_saliency_decides_the_first_object() -> None:
    segmenter = SeededSegmenter()
    frame = scene_frame()
    prepared = segmenter.prepare(frame)
    ramp = np.broadcast_to(np.linspace(0.0, 1.0, 640, dtype=np.float32), frame.shape)
    for saliency, label in ((1.0 - ramp, "red-box"), (ramp, "blue-box")):
        first = next(segmenter.segments(prepared, saliency))
        assert ground_truth_label(frame, first) == label


def test_a_saliency_map_of_the_wrong_shape_is_an_error() -> None:
    segmenter = SeededSegmenter()
    prepared = segmenter.prepare(scene_frame())
    with pytest.raises(PerceptionError, match="saliency map"):
        next(segmenter.segments(prepared, np.ones((4, 4))))


def test_the_support_plane_is_kept_while_it_holds() -> None:
    segmenter = SeededSegmenter()
    frame = scene_frame()
    first = segmenter.prepare(frame).plane
    noisy = replace(frame, depth=frame.depth + np.float32(0.001))
    assert segmenter.prepare(noisy).plane is first
    lowered = replace(frame, depth=frame.depth * np.float32(1.1))  # the camera moved back
    refitted = segmenter.prepare(lowered).plane
    assert refitted is not first and refitted.offset == pytest.approx(first.offset * 1.1, rel=0.02)
    fresh = SeededSegmenter().prepare(lowered).plane
    assert refitted.normal == pytest.approx(fresh.normal) and refitted.offset == fresh.offset
