"""The named-colour model: shading-tolerant names, the dominant colour, grey is not white (by
reflectance, which :mod:`kille.perception.illumination` estimates; tests/perception/
test_illumination.py renders it)."""

from __future__ import annotations

import numpy as np
import pytest

from kille.perception.colour_names import ColourNames, lightness_modes, rgb_to_lab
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


def reflectance(rgb: tuple[int, int, int], count: int = 50) -> np.ndarray:
    """What the illumination estimate gives a surface, whatever the light: its luminance over
    that of the brightest surface in view (here a white slightly brighter than the author's)."""
    luma = float(np.dot(rgb, (0.299, 0.587, 0.114)))
    return np.full(count, luma / 250.0, dtype=np.float32)


@pytest.mark.parametrize("name", list(AUTHORS))
@pytest.mark.parametrize("factor", [0.6, 0.8, 1.0])
def test_an_author_s_colour_keeps_its_name_in_shade(name: str, factor: float) -> None:
    assert model().dominant(shaded(AUTHORS[name], factor), reflectance(AUTHORS[name])) == name


def test_grey_is_not_white_and_white_is_not_grey_whatever_their_lightness() -> None:
    # a white face in shade is darker than a grey face in full light: reflectance decides
    dim_white, lit_grey = shaded(AUTHORS["white"], 0.4), shaded(AUTHORS["grey"], 1.5)
    assert dim_white[0, 0] < lit_grey[0, 0]
    assert model().dominant(dim_white, reflectance(AUTHORS["white"])) == "white"
    assert model().dominant(lit_grey, reflectance(AUTHORS["grey"])) == "grey"
    assert model().dominant(shaded(AUTHORS["black"], 1.5), reflectance(AUTHORS["black"])) == "black"


def test_a_label_band_does_not_change_the_dominant_colour() -> None:
    body = shaded(AUTHORS["orange"], 0.9, 70)
    band = shaded((240, 240, 235), 0.9, 30)
    shares = model().shares(np.concatenate([body, band]), reflectance(AUTHORS["orange"], 100))
    assert max(shares, key=shares.__getitem__) == "orange"
    assert shares["orange"] == pytest.approx(0.7, abs=0.05)


def test_a_grey_can_with_a_white_band_is_named_by_each_part_not_their_mean() -> None:
    """Three fifths grey, two fifths white: one median of both gives the whole can one name
    (white, where the band covers half of what the camera sees); each lightness mode is named
    by its own."""
    grey, white = AUTHORS["grey"], (240, 240, 235)
    pixels = np.concatenate([shaded(grey, 0.9, 60), shaded(white, 0.9, 40)])
    reflectances = np.concatenate([reflectance(grey, 60), reflectance(white, 40)])
    shares = model().shares(pixels, reflectances)
    assert shares["grey"] == pytest.approx(0.6, abs=0.01)
    assert shares["white"] == pytest.approx(0.4, abs=0.01)


def test_lightness_falls_into_two_modes_only_when_it_clearly_does() -> None:
    rng = np.random.default_rng(0)
    banded = np.concatenate([rng.normal(-0.6, 0.05, 70), rng.normal(0.1, 0.05, 30)])
    modes = lightness_modes(banded)
    assert [mode.size for mode in modes] == [70, 30]
    assert float(modes[0].max()) < float(modes[1].min())
    assert len(lightness_modes(rng.uniform(-0.6, 0.1, 100))) == 1  # shading: a smooth spread
    assert len(lightness_modes(rng.normal(-0.6, 0.05, 100))) == 1
    print_speck = np.concatenate([rng.normal(-0.6, 0.05, 95), rng.normal(0.1, 0.05, 5)])
    assert len(lightness_modes(print_speck)) == 1  # too few for a part of its own
    assert len(lightness_modes(np.full(10, -0.5))) == 1


def test_no_pixels_name_nothing() -> None:
    assert model().shares(np.zeros((0, 3), dtype=np.float32)) == {}
    assert model().dominant(np.zeros((0, 3), dtype=np.float32)) is None
    assert rgb_to_lab(np.zeros((0, 3), dtype=np.uint8)).shape == (0, 3)


def test_gray_is_another_name_for_grey() -> None:
    config = SearchConfig.default()
    gray, grey = config.operators["gray"](), config.operators["grey"]()
    assert isinstance(gray, ColourSaliency) and gray.word == grey.word == "grey"


def test_reflectances_must_be_of_known_words_and_positive() -> None:
    from kille.errors import PerceptionError

    with pytest.raises(PerceptionError, match="reflectances"):
        ColourNames.from_rgb({"white": [[255, 255, 255]]}, reflectances={"grey": 0.5})
    with pytest.raises(PerceptionError, match="reflectances"):
        ColourNames.from_rgb({"white": [[255, 255, 255]]}, reflectances={"white": 0.0})
