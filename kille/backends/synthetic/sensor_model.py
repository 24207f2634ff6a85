"""The Kinect-like sensor model: depth noise and quantisation, missing readings, colour noise.

Noise fields (Gaussian depth and colour noise, uniform chances of holes) are drawn once per scene
seed and shifted by a random offset each frame, which keeps frames distinct and deterministic while
costing a slice instead of a million draws.
"""

from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.backends.synthetic.scene import ADAPT_FRAMES, Sensor
from kille.kinect_depth import DISPARITY_SCALE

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
        focal_length: Of the depth camera, in pixels (for projector shadows).
    """

    def __init__(
        self, sensor: Sensor, shape: tuple[int, int], seed: int, focal_length: float = 525.0
    ) -> None:
        self.sensor = sensor
        self.focal_length = focal_length
        self._shape = shape
        self._seed = seed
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
        if sensor.depth_shadows:
            z[projector_shadow(clean, self.focal_length * sensor.baseline)] = np.nan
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
            if self.sensor.edge_holes > 0:
                band = np.ones((1, 2 * self.sensor.edge_holes + 1), np.uint8)
                jump = cv2.dilate(jump.astype(np.uint8), band).astype(bool)
            dropped |= jump & (chance > 1.0 - self.sensor.edge_dropout)
        return dropped

    def colour(
        self,
        rgb: NDArray[np.float32],
        rng: np.random.Generator,
        index: int = 0,
        moving: NDArray[np.bool_] | None = None,
    ) -> NDArray[np.uint8]:
        """Blur what moves, apply auto-exposure and white balance, add the camera's colour
        noise and quantise to uint8.

        Args:
            rgb: The clean rendering (float, 0-255).
            rng: This frame's generator.
            index: The frame's number (exposure and white balance change every ADAPT_FRAMES).
            moving: Pixels of what the hand moves (smeared by ``motion_blur``).
        """
        sensor = self.sensor
        if sensor.motion_blur > 0 and moving is not None and moving.any():
            rgb = _motion_blur(rgb, moving, float(rng.uniform(0, sensor.motion_blur)), rng)
        if sensor.exposure > 0 or sensor.white_balance > 0:
            rgb = rgb * self.gains(index)
        if sensor.colour_noise > 0:
            rgb = rgb + self._window(self._colour_noise, rng)
        return np.clip(rgb, 0, 255).astype(np.uint8)

    def gains(self, index: int) -> NDArray[np.float32]:
        """The red, green and blue gains of auto-exposure × white balance at frame ``index``."""
        rng = np.random.default_rng([self._seed, 3, index // ADAPT_FRAMES])
        exposure = np.exp(rng.normal(0.0, self.sensor.exposure))
        balance = np.exp(rng.normal(0.0, self.sensor.white_balance, 3))
        return np.asarray(exposure * balance, dtype=np.float32)


MAX_SHADOW = 64
"""The widest projector shadow modelled, in pixels."""


def projector_shadow(clean: Depth, focal_baseline: float) -> NDArray[np.bool_]:
    """Pixels the Kinect's projector cannot light: a point is in shadow when a surface up to
    :data:`MAX_SHADOW` pixels to its right (towards the projector) is nearer by more disparity
    than its distance in pixels (disparity: focal length × baseline / depth, in pixels).

    The maximum over shifts k of ``disparity[u + k] - k`` is built by doubling the span."""
    with np.errstate(divide="ignore"):
        disparity = np.where(np.isfinite(clean), focal_baseline / clean, 0.0).astype(np.float32)
    reach = _shifted(disparity, 1) - 1.0
    span = 1
    while span < MAX_SHADOW:
        reach = np.maximum(reach, _shifted(reach, span) - span)
        span *= 2
    return np.asarray(reach > disparity)


def _shifted(values: NDArray[np.float32], shift: int) -> NDArray[np.float32]:
    """``values[:, u + shift]`` at column u (minus infinity past the right edge)."""
    out = np.full_like(values, -np.inf)
    out[:, :-shift] = values[:, shift:]
    return out


def _motion_blur(
    rgb: NDArray[np.float32], moving: NDArray[np.bool_], length: float, rng: np.random.Generator
) -> NDArray[np.float32]:
    """Smear the moving pixels over ``length`` pixels in a random direction (a line kernel), and
    let them bleed over what lies behind their edges, as a moving object's image does."""
    size = int(np.ceil(length))
    if size < 2:
        return rgb
    kernel = np.zeros((2 * size + 1, 2 * size + 1), np.float32)
    angle = float(rng.uniform(0, np.pi))
    dx, dy = np.cos(angle) * length / 2, np.sin(angle) * length / 2
    start = (int(round(size - dx)), int(round(size - dy)))
    end = (int(round(size + dx)), int(round(size + dy)))
    cv2.line(kernel, start, end, 1.0, 1, cv2.LINE_AA)
    kernel /= kernel.sum()
    rows, cols = np.nonzero(moving)
    top, bottom = max(rows.min() - size, 0), rows.max() + size + 1
    left, right = max(cols.min() - size, 0), cols.max() + size + 1
    window = rgb[top:bottom, left:right]
    mask = moving[top:bottom, left:right].astype(np.float32)
    smeared = cv2.filter2D(window * mask[..., None], -1, kernel, borderType=cv2.BORDER_CONSTANT)
    coverage = cv2.filter2D(mask, -1, kernel, borderType=cv2.BORDER_CONSTANT)[..., None]
    out = rgb.copy()
    out[top:bottom, left:right] = smeared + window * (1.0 - coverage)
    return out


def _blank_border(z: Depth, border: tuple[int, int, int, int]) -> None:
    left, top, right, bottom = border
    height, width = z.shape
    z[:, :left] = np.nan
    z[:top, :] = np.nan
    z[:, width - right :] = np.nan
    z[height - bottom :, :] = np.nan
