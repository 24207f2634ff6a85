"""The named-colour model: shading-tolerant names, the dominant colour, grey is not white."""

from __future__ import annotations

import numpy as np
import pytest

from kille.perception.colour_names import ColourNames, reference_lightness, rgb_to_lab
from kille.perception.saliency import ColourSaliency
from kille.perception.search_config import SearchConfig

AUTHORS = {
    "red": (200, 35, 35), "green": (45, 150, 60), "blue": (40, 70, 175), "yellow": (232, 205, 50),
    "orange": (235, 125, 30), "purple": (125, 55, 150), "pink": (235, 140, 175),
    "brown": (120, 80, 45), "white": (238, 238, 232), "grey": (128, 128, 128),
    "black": (32, 32, 34),
}  # fmt: skip


def model() -> ColourNames:
    operator = SearchConfig.default().operators["red"]()
    assert isinstance(operator, ColourSaliency)
    return operator.model


def shaded(rgb: tuple[int, int, int], factor: float, count: int = 50) -> np.ndarray:
    pixels = np.clip(np.asarray([rgb] * count, dtype=np.float64) * factor, 0, 255)
    return rgb_to_lab(pixels.astype(np.uint8))


@pytest.mark.parametrize("name", list(AUTHORS))
@pytest.mark.parametrize("factor", [0.6, 0.8, 1.0])
def test_an_author_s_colour_keeps_its_name_in_shade(name: str, factor: float) -> None:
    # the frame's bright reference dims with the light (a white wall, lit alike)
    reference = float(shaded((238, 238, 232), factor)[0, 0])
    assert model().dominant(shaded(AUTHORS[name], factor), reference) == name


def test_grey_is_not_white_and_white_is_not_grey() -> None:
    reference = 95.0
    assert model().dominant(shaded(AUTHORS["grey"], 1.0), reference) == "grey"
    assert model().dominant(shaded(AUTHORS["white"], 0.85), reference) == "white"


def test_a_label_band_does_not_change_the_dominant_colour() -> None:
    body = shaded(AUTHORS["orange"], 0.9, 70)
    band = shaded((240, 240, 235), 0.9, 30)
    shares = model().shares(np.concatenate([body, band]), 95.0)
    assert max(shares, key=shares.__getitem__) == "orange"
    assert shares["orange"] == pytest.approx(0.7, abs=0.05)


def test_no_pixels_name_nothing() -> None:
    assert model().shares(np.zeros((0, 3), dtype=np.float32)) == {}
    assert model().dominant(np.zeros((0, 3), dtype=np.float32)) is None
    assert rgb_to_lab(np.zeros((0, 3), dtype=np.uint8)).shape == (0, 3)
    assert reference_lightness(np.zeros((0, 3), dtype=np.float32)) == 100.0


def test_gray_is_another_name_for_grey() -> None:
    config = SearchConfig.default()
    gray, grey = config.operators["gray"](), config.operators["grey"]()
    assert isinstance(gray, ColourSaliency) and gray.word == grey.word == "grey"
