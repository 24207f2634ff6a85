"""The colour of light by its correlated colour temperature (Kelvin), as sRGB channel gains.

Shared by the synthetic renderer (which lights its scenes with it) and the colour naming (which
estimates the light in a frame and discounts it). A black body's chromaticity follows Kim et
al.'s cubic fit of the Planckian locus (CIE 1931 xy, 1667–25000 K); its XYZ (Y = 1) in linear
sRGB, divided by that of :data:`NEUTRAL` K, gives the gains, which are then sRGB-encoded
(gamma 1/2.2) because kille's images, and the renderer's shading, are in encoded values. The
neutral light has gains (1, 1, 1); the gains keep the luminance at 1 (Rec. 601 weights).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from kille.errors import KilleError

NEUTRAL = 6500.0
"""Kelvin of white light (gains 1, 1, 1): daylight, as sRGB's D65 white point."""
RANGE = (1667.0, 25000.0)
"""Temperatures the locus fit covers."""
LUMINANCE = np.asarray([0.299, 0.587, 0.114])
"""Rec. 601 luma weights of R, G, B."""
_XYZ_TO_RGB = np.asarray(
    [[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]]
)


def _xy(kelvin: float) -> tuple[float, float]:
    """Chromaticity of a black body (Kim et al. 2002)."""
    t = kelvin
    if t < 4000.0:
        x = -0.2661239e9 / t**3 - 0.2343589e6 / t**2 + 0.8776956e3 / t + 0.179910
    else:
        x = -3.0258469e9 / t**3 + 2.1070379e6 / t**2 + 0.2226347e3 / t + 0.240390
    if t < 2222.0:
        y = -1.1063814 * x**3 - 1.34811020 * x**2 + 2.18555832 * x - 0.20219683
    elif t < 4000.0:
        y = -0.9549476 * x**3 - 1.37418593 * x**2 + 2.09137015 * x - 0.16748867
    else:
        y = 3.0817580 * x**3 - 5.87338670 * x**2 + 3.75112997 * x - 0.37001483
    return x, y


def _linear_rgb(kelvin: float) -> NDArray[np.float64]:
    x, y = _xy(kelvin)
    rgb: NDArray[np.float64] = _XYZ_TO_RGB @ np.asarray([x / y, 1.0, (1.0 - x - y) / y])
    return rgb


def light_gains(kelvin: float) -> NDArray[np.float64]:
    """The encoded sRGB gains (R, G, B) of light of this temperature, luminance 1.

    Raises:
        KilleError: The temperature is outside :data:`RANGE`.
    """
    if not RANGE[0] <= kelvin <= RANGE[1]:
        raise KilleError(f"a light's colour temperature must be {RANGE[0]:g}-{RANGE[1]:g} K, "
                         f"not {kelvin:g}")  # fmt: skip
    linear = np.clip(_linear_rgb(kelvin) / _linear_rgb(NEUTRAL), 1e-3, None)
    encoded = linear ** (1.0 / 2.2)
    gains: NDArray[np.float64] = encoded / float(encoded @ LUMINANCE)
    return gains
