"""Saliency-seeded segmentation on a frame prepared once."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace

import numpy as np
import pytest
from search_scenes import scene_frame

from kille.errors import PerceptionError
from kille.perception.seeded_segmentation import FRAMES_KEPT, SeededSegmenter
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


def test_a_frame_is_prepared_and_clustered_once_for_every_search() -> None:
    segmenter = SeededSegmenter()
    frame = scene_frame()
    prepared = segmenter.prepare(frame)
    assert segmenter.prepare(frame) is prepared
    ramp = np.broadcast_to(np.linspace(0.0, 1.0, 640, dtype=np.float32), frame.shape)
    left_first = list(segmenter.segments(prepared, 1.0 - ramp))
    right_first = list(segmenter.segments(prepared, ramp))
    assert [s.id for s in right_first] == list(range(len(left_first)))
    masks = {s.mask.tobytes() for s in left_first}
    assert {s.mask.tobytes() for s in right_first} == masks and len(masks) == 4
    assert ground_truth_label(frame, left_first[0]) != ground_truth_label(frame, right_first[0])
    uncached = list(SeededSegmenter(segmenter.segmenter).segments(prepared, ramp))  # not its own
    assert [s.mask.tobytes() for s in uncached] == [s.mask.tobytes() for s in right_first]
    assert [s.box for s in uncached] == [s.box for s in right_first]


def test_only_the_latest_frames_are_kept() -> None:
    segmenter = SeededSegmenter()
    frames = [scene_frame(seed) for seed in range(FRAMES_KEPT + 1)]
    first = segmenter.prepare(frames[0])
    for frame in frames[1:]:
        segmenter.prepare(frame)
    assert segmenter.prepare(frames[-1]) is segmenter.prepare(frames[-1])
    assert segmenter.prepare(frames[0]) is not first  # dropped: prepared anew


def test_threads_asking_for_one_frame_share_its_work() -> None:
    segmenter = SeededSegmenter()
    frame = scene_frame()
    with ThreadPoolExecutor(4) as pool:
        prepared = list(pool.map(lambda _: segmenter.prepare(frame), range(4)))
        found = list(pool.map(lambda p: list(segmenter.segments(p)), prepared))
    assert all(p is prepared[0] for p in prepared)
    assert all(s.mask is t.mask for f in found for s, t in zip(f, found[0], strict=True))
    assert len(found[0]) == 4
