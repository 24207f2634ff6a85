import numpy as np
import pytest

from kille.perception.colour import histogram_intersection, hue_saturation_histogram


def _image(rgb):
    return np.tile(np.asarray(rgb, np.uint8), (20, 20, 1))


def test_histogram_is_normalised_over_the_mask():
    image = _image((200, 40, 40))
    image[:10] = (40, 40, 200)
    mask = np.zeros((20, 20), bool)
    mask[10:] = True  # only the red half
    histogram = hue_saturation_histogram(image, mask)
    assert histogram.shape == (16 * 8,)
    assert histogram.sum() == pytest.approx(1.0)
    assert histogram.max() == pytest.approx(1.0)


def test_intersection_is_one_for_equal_colours_and_low_for_different_ones():
    mask = np.ones((20, 20), bool)
    red = hue_saturation_histogram(_image((200, 40, 40)), mask)
    yellow = hue_saturation_histogram(_image((220, 210, 40)), mask)
    scores = histogram_intersection(red, np.stack([red, yellow]))
    assert scores == pytest.approx([1.0, 0.0])


def test_an_empty_mask_gives_an_empty_histogram():
    histogram = hue_saturation_histogram(_image((1, 2, 3)), np.zeros((20, 20), bool), 4, 4)
    assert histogram.shape == (16,) and histogram.sum() == 0.0
