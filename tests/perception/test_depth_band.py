import numpy as np
import pytest
from perception_frames import Patch, frame_with

from kille.errors import PerceptionError
from kille.perception.depth_band import DepthBandSegmenter
from kille.perception.segment import Box


def test_the_object_in_the_band_is_isolated_from_background_and_foreground():
    near_thing = Patch(20, 20, 60, 60, 0.5, seed=9)  # nearer than the band (a hand, a sensor error)
    frame = frame_with([Patch(250, 180, 120, 100, 0.85, seed=1), near_thing], background_depth=1.6)
    focus = DepthBandSegmenter().focus(frame)
    assert focus.box == Box(250, 180, 120, 100)
    assert focus.pixel_count == 120 * 100
    assert focus.mean_depth == pytest.approx(0.85)
    assert not focus.mask[:, :200].any()


def test_several_objects_in_the_band_are_separated_largest_first():
    frame = frame_with(
        [Patch(100, 200, 60, 60, 0.8, seed=1), Patch(400, 150, 100, 100, 0.9, seed=2)]
    )
    objects = DepthBandSegmenter().segment(frame)
    assert [o.box for o in objects] == [Box(400, 150, 100, 100), Box(100, 200, 60, 60)]
    assert [o.id for o in objects] == [0, 1]
    assert not (objects[0].mask & objects[1].mask).any()


def test_objects_touching_in_the_image_are_cut_at_the_depth_jump():
    frame = frame_with(
        [Patch(200, 200, 100, 80, 0.95, seed=1), Patch(300, 200, 80, 80, 0.75, seed=2)]
    )
    objects = DepthBandSegmenter().segment(frame)
    assert len(objects) == 2
    depths = sorted(round(o.mean_depth, 2) for o in objects)
    assert depths == [0.75, 0.95]


def test_speckle_and_small_components_are_not_objects():
    frame = frame_with([Patch(300, 200, 10, 10, 0.8, seed=1)])
    depth = frame.depth.copy()
    depth[50, 50] = 0.8  # one stray reading
    assert DepthBandSegmenter(min_pixels=200).segment(frame) == []


def test_an_empty_band_has_no_focus():
    frame = frame_with([Patch(300, 200, 80, 80, 1.3, seed=1)])
    with pytest.raises(PerceptionError, match="no object in focus"):
        DepthBandSegmenter().focus(frame)


def test_the_band_is_configurable_and_checked():
    frame = frame_with([Patch(300, 200, 80, 80, 1.3, seed=1)])
    assert DepthBandSegmenter(near=1.2, far=1.5).focus(frame).pixel_count == 6400
    with pytest.raises(PerceptionError, match="near < far"):
        DepthBandSegmenter(near=1.0, far=0.7)


def test_missing_readings_inside_the_object_stay_out_of_its_mask():
    frame = frame_with([Patch(300, 200, 80, 80, 0.8, seed=1)])
    frame.depth[230:240, 330:340] = np.nan
    focus = DepthBandSegmenter(opening=0).focus(frame)
    assert focus.pixel_count == 6400 - 100
    assert np.isfinite(frame.depth[focus.mask]).all()


def test_objects_at_the_image_corners_keep_every_pixel():
    frame = frame_with(
        [Patch(600, 0, 40, 30, 0.8, seed=1), Patch(300, 450, 50, 30, 0.9, seed=2)],
        background_depth=1.6,
    )
    segmenter = DepthBandSegmenter()
    objects = segmenter.segment(frame)
    assert [o.box for o in objects] == [Box(300, 450, 50, 30), Box(600, 0, 40, 30)]
    assert [o.pixel_count for o in objects] == [1500, 1200]
    mask = segmenter.band_mask(frame)
    assert mask.shape == frame.shape and mask.sum() == 2700
    assert (mask == (objects[0].mask | objects[1].mask)).all()
