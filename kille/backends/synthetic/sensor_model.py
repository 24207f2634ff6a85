"""The Kinect-like sensor model: depth noise and quantisation, missing readings, colour noise.

Noise fields (Gaussian depth and colour noise, uniform chances of holes) are drawn once per scene
seed and shifted by a random offset each frame, which keeps frames distinct and deterministic while
costing a slice instead of a million draws.
"""

from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.backends.synthetic.scene import Sensor

DISPARITY_SCALE = 348.0
"""Focal length × baseline × 8 sub-pixel steps of the Kinect v1 (580 px × 0.075 m × 8)."""
EDGE_JUMP = 0.03
"""A depth difference to the neighbouring pixel above this (metres) counts as an edge."""
_MARGIN = 48

Depth = NDArray[np.float32]


class SensorModel:
    """What a Kinect makes of a clean rendering.

    Args:
        sensor: The sensor parameters of the scene.
        shape: Image (height, width).
        seed: Seed of the noise fields.
    """

    def __init__(self, sensor: Sensor, shape: tuple[int, int], seed: int) -> None:
        self.sensor = sensor
        self._shape = shape
        rng = np.random.default_rng([seed, 0])
        padded = (shape[0] + _MARGIN, shape[1] + _MARGIN)
        self._depth_noise = rng.standard_normal(padded, dtype=np.float32)
        colour = rng.standard_normal((*padded, 3), dtype=np.float32) * np.float32(
            sensor.colour_noise
        )
        self._colour_noise = colour
        self._chance = rng.random(padded, dtype=np.float32)

    def _window(self, field: NDArray[np.float32], rng: np.random.Generator) -> NDArray[np.float32]:
        top, left = (int(value) for value in rng.integers(0, _MARGIN, 2))
        return field[top : top + self._shape[0], left : left + self._shape[1]]

    def depth(self, clean: Depth, rng: np.random.Generator) -> Depth:
        """Turn clean depth (inf = nothing hit) into what a Kinect reports (NaN = no reading)."""
        sensor = self.sensor
        z = np.where(np.isfinite(clean), clean, np.float32(np.nan))
        z += self._window(self._depth_noise, rng) * np.float32(sensor.depth_noise) * z * z
        with np.errstate(divide="ignore", invalid="ignore"):
            if sensor.quantise:
                z = np.float32(DISPARITY_SCALE) / np.round(np.float32(DISPARITY_SCALE) / z)
            z[(z < sensor.min_range) | (z > sensor.max_range)] = np.nan
        z[self._dropouts(clean, rng)] = np.nan
        _blank_border(z, sensor.border)
        return z.astype(np.float32, copy=False)

    def _dropouts(self, clean: Depth, rng: np.random.Generator) -> NDArray[np.bool_]:
        chance = self._window(self._chance, rng)
        holes = (chance < self.sensor.hole_rate).astype(np.uint8)
        dropped = cv2.dilate(holes, np.ones((5, 5), np.uint8)).astype(bool)
        if self.sensor.edge_dropout > 0:
            finite = np.where(np.isfinite(clean), clean, np.float32(100.0))
            jump = np.zeros(clean.shape, dtype=bool)
            jump[:, 1:] = np.abs(np.diff(finite, axis=1)) > EDGE_JUMP
            dropped |= jump & (chance > 1.0 - self.sensor.edge_dropout)
        return dropped

    def colour(self, rgb: NDArray[np.float32], rng: np.random.Generator) -> NDArray[np.uint8]:
        """Add the camera's colour noise and quantise to uint8."""
        if self.sensor.colour_noise > 0:
            rgb = rgb + self._window(self._colour_noise, rng)
        return np.clip(rgb, 0, 255).astype(np.uint8)


def _blank_border(z: Depth, border: tuple[int, int, int, int]) -> None:
    left, top, right, bottom = border
    height, width = z.shape
    z[:, :left] = np.nan
    z[:top, :] = np.nan
    z[:, width - right :] = np.nan
    z[height - bottom :, :] = np.nan
