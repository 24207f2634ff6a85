"""The tutor's hand is taken out of the held object's segment (scene ``tabletop-hard``)."""

from __future__ import annotations

import numpy as np
import pytest

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene import Scene
from kille.backends.synthetic.scene_reader import load_scene
from kille.errors import PerceptionError
from kille.frame import Intrinsics, RGBDFrame
from kille.perception.hand import HandMask, skin_pixels
from kille.perception.observation import Observer
from kille.perception.segment import segment_from_mask


@pytest.fixture(scope="module")
def hard() -> Scene:
    return load_scene("tabletop-hard")


def _held(scene: Scene, object_id: str, hand: str | None) -> RGBDFrame:
    with SyntheticBackend(scene) as backend:
        backend.hold(hand)
        backend.show(object_id)
        return backend.read()


@pytest.mark.parametrize(
    ("object_id", "hand"), [("apple-1", "hand-1"), ("cup-2", "hand-4"), ("book-3", "hand-2")]
)
def test_the_hand_leaves_the_segment_and_the_object_stays(
    hard: Scene, object_id: str, hand: str
) -> None:
    frame = _held(hard, object_id, hand)
    observer = Observer(hand_mask=None)
    found = observer.focus_segment(frame)
    kept = HandMask().remove(frame, found)
    masks = frame.ground_truth["masks"]
    hand_before = (found.mask & masks[hand]).sum()
    assert hand_before > 0.08 * found.pixel_count  # the hand is part of what depth segments
    assert (kept.mask & masks[hand]).sum() < 0.25 * hand_before
    assert (kept.mask & masks[object_id]).sum() > 0.9 * (found.mask & masks[object_id]).sum()
    assert kept.extent[1] < found.extent[1]  # the wrist no longer stretches its height


def test_an_object_shown_without_a_hand_keeps_its_segment(hard: Scene) -> None:
    frame = _held(hard, "paint-can-1", None)
    found = Observer(hand_mask=None).focus_segment(frame)
    assert HandMask().remove(frame, found) is found


def test_views_take_the_hand_out_and_the_papers_observer_keeps_it(hard: Scene) -> None:
    frame = _held(hard, "apple-1", "hand-3")
    hand = frame.ground_truth["masks"]["hand-3"]
    ours, papers = Observer(hand_mask=HandMask()), Observer()
    with_mask = ours.view(frame, ours.focus_segment(frame))
    without = papers.view(frame, papers.focus_segment(frame))
    assert (with_mask.segment.mask & hand).sum() < 0.25 * (without.segment.mask & hand).sum()
    assert without.size is not None and with_mask.size is not None
    assert with_mask.size[1] < without.size[1]


def _flat_frame(rgb: np.ndarray) -> RGBDFrame:
    depth = np.full(rgb.shape[:2], 0.8, np.float32)
    return RGBDFrame(rgb, depth, Intrinsics(525.0, 525.0, 32.0, 32.0), 0.0)


def test_a_segment_that_is_all_skin_coloured_is_left_whole() -> None:
    rgb = np.zeros((64, 64, 3), np.uint8)
    rgb[...] = (205, 150, 120)  # a skin tone all over: colour cannot tell hand from object
    frame = _flat_frame(rgb)
    mask = np.zeros((64, 64), bool)
    mask[8:56, 16:48] = True
    segment = segment_from_mask(frame, mask, 0)
    assert skin_pixels(rgb)[mask].all()
    assert HandMask().remove(frame, segment) is segment
    rgb[8:40, 16:48] = (40, 90, 200)  # a blue object held by a skin-coloured hand below it
    held = HandMask().remove(_flat_frame(rgb), segment)
    assert held.mask[8:40, 16:48].all() and not held.mask[40:56].any()


def test_bad_parameters_are_refused() -> None:
    with pytest.raises(PerceptionError, match="max_fraction"):
        HandMask(max_fraction=1.0)
