import numpy as np
import pytest
from perception_frames import Patch, frame_with

from kille.errors import PerceptionError
from kille.perception.segment import Box, segment_from_mask


def test_box_expands_and_clips_to_the_image():
    assert Box(5, 10, 20, 30).expanded(8, (480, 640)) == Box(0, 2, 33, 46)
    assert Box(630, 470, 10, 10).expanded(5, (480, 640)) == Box(625, 465, 15, 15)


def test_box_slices_cut_out_its_pixels():
    image = np.arange(100).reshape(10, 10)
    rows, columns = Box(2, 3, 4, 5).slices()
    assert image[rows, columns].shape == (5, 4)
    assert image[rows, columns][0, 0] == 32


def test_segment_from_mask_measures_box_centroid_and_pixels():
    frame = frame_with([Patch(300, 220, 40, 40, 0.8, seed=1)])
    mask = np.zeros(frame.shape, bool)
    mask[220:260, 300:340] = True
    segment = segment_from_mask(frame, mask, 3)
    assert segment.id == 3
    assert segment.box == Box(300, 220, 40, 40)
    assert segment.pixel_count == 1600
    assert segment.mean_depth == pytest.approx(0.8)
    x, y, z = segment.centroid
    assert x == pytest.approx((319.5 - 319.5) * 0.8 / 525, abs=1e-6)
    assert y == pytest.approx((239.5 - 239.5) * 0.8 / 525, abs=1e-6)
    assert z == pytest.approx(0.8)


def test_segment_drops_pixels_without_depth():
    frame = frame_with([Patch(0, 100, 40, 40, 0.8, seed=1)])  # columns 0..7 have no reading
    mask = np.zeros(frame.shape, bool)
    mask[100:140, 0:40] = True
    segment = segment_from_mask(frame, mask, 0)
    assert segment.pixel_count == 32 * 40
    assert segment.box.x == 8


def test_segment_without_depth_or_of_wrong_shape_is_an_error():
    frame = frame_with([])
    empty = np.zeros(frame.shape, bool)
    empty[:, :8] = True
    with pytest.raises(PerceptionError, match="no pixel with a depth reading"):
        segment_from_mask(frame, empty, 0)
    with pytest.raises(PerceptionError, match="shape"):
        segment_from_mask(frame, np.ones((4, 4), bool), 0)
