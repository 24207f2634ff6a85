from __future__ import annotations

import numpy as np

from kille.backends.synthetic.renderer import blur_level
from kille.backends.synthetic.textures import STYLES, TEXTURE_SIZE, make_texture


def test_textures_are_deterministic_per_seed() -> None:
    first = make_texture("pattern", (200, 40, 40), 3)
    assert first.shape == (TEXTURE_SIZE, TEXTURE_SIZE, 3) and first.dtype == np.uint8
    assert np.array_equal(first, make_texture("pattern", (200, 40, 40), 3))
    assert not np.array_equal(first, make_texture("pattern", (200, 40, 40), 4))


def _grey(image: np.ndarray) -> np.ndarray:
    return image.astype(np.float64).mean(axis=2).ravel()


def test_instances_of_a_style_share_motifs_and_styles_differ() -> None:
    for style in STYLES:
        if style in ("plain", "skin"):  # no motifs; skin is the hands', not a category family
            continue
        one = _grey(make_texture(style, (120, 120, 120), 1))
        two = _grey(make_texture(style, (120, 120, 120), 2))
        other_style = "fur" if style != "fur" else "print"
        other = _grey(make_texture(other_style, (120, 120, 120), 1))
        same_family = np.corrcoef(one, two)[0, 1]
        assert same_family > 0.2, style
        assert same_family > np.corrcoef(one, other)[0, 1] + 0.1, style


def test_an_explicit_palette_is_used() -> None:
    image = make_texture("pattern", (0, 0, 0), 1, palette=((0, 0, 0), (0, 255, 0)))
    assert image[..., 1].max() > 200 and image[..., 0].max() < 255


def test_far_surfaces_are_prefiltered_more() -> None:
    assert [blur_level(z, 525.0) for z in (0.85, 1.5, 3.0, 9.0)] == [0, 1, 2, 3]
