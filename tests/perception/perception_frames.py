"""Hand-built RGB-D frames for the perception tests: textured objects at chosen depths."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.frame import KINECT_V1, RGBDFrame
from kille.perception.observation import Observation, Observer

HEIGHT, WIDTH = 480, 640


def texture(seed: int, height: int, width: int, tint: tuple[int, int, int]) -> NDArray[np.uint8]:
    """A SIFT-friendly texture: random shapes over blurred noise, tinted by ``tint``."""
    rng = np.random.default_rng(seed)
    grey = cv2.GaussianBlur(rng.integers(0, 256, (height, width)).astype(np.uint8), (0, 0), 1.5)
    for _ in range(max(height * width // 600, 8)):
        centre = (int(rng.integers(0, width)), int(rng.integers(0, height)))
        radius = int(rng.integers(2, 10))
        cv2.circle(grey, centre, radius, int(rng.integers(0, 256)), -1)
        corner = (int(rng.integers(0, width)), int(rng.integers(0, height)))
        cv2.rectangle(
            grey, corner, (corner[0] + radius, corner[1] + 2 * radius), int(rng.integers(0, 256)), 2
        )
    shade = grey.astype(np.float32)[..., None] / 255.0
    base = np.asarray(tint, np.float32)[None, None, :]
    return np.clip(base * (0.35 + 0.65 * shade), 0, 255).astype(np.uint8)


@dataclass(frozen=True)
class Patch:
    """A fronto-parallel textured rectangle: pixel box (x, y, width, height), depth, look."""

    x: int
    y: int
    width: int
    height: int
    depth: float
    seed: int
    tint: tuple[int, int, int] = (220, 220, 220)


def frame_with(
    patches: list[Patch],
    background_depth: float = 2.0,
    noise: float = 0.0,
    shift: tuple[int, int] = (0, 0),
    seed: int = 0,
) -> RGBDFrame:
    """A frame of textured patches in front of a flat grey background.

    ``shift`` moves every patch by (dx, dy) pixels; ``noise`` adds Gaussian image noise (grey
    levels) and a little depth noise, seeded by ``seed``.
    """
    rng = np.random.default_rng(seed)
    rgb = np.full((HEIGHT, WIDTH, 3), 90, np.uint8)
    depth = np.full((HEIGHT, WIDTH), background_depth, np.float32)
    for patch in sorted(patches, key=lambda p: -p.depth):
        x, y = patch.x + shift[0], patch.y + shift[1]
        rgb[y : y + patch.height, x : x + patch.width] = texture(
            patch.seed, patch.height, patch.width, patch.tint
        )
        depth[y : y + patch.height, x : x + patch.width] = patch.depth
    if noise:
        rgb = np.clip(rgb + rng.normal(0, noise, rgb.shape), 0, 255).astype(np.uint8)
        depth = depth + rng.normal(0, 0.002, depth.shape).astype(np.float32)
    depth[:, :8] = np.nan  # the Kinect's black border
    return RGBDFrame(rgb, depth.astype(np.float32), KINECT_V1)


def observe(
    seed: int,
    *,
    tint: tuple[int, int, int] = (220, 220, 220),
    shift: tuple[int, int] = (0, 0),
    scans: int = 2,
    noise: float = 4.0,
    first_seed: int = 0,
) -> Observation:
    """Observe one textured patch in the depth band over ``scans`` noisy frames."""
    patch = Patch(260, 180, 120, 110, 0.85, seed, tint)
    frames = [
        frame_with([patch], noise=noise, seed=first_seed + k, shift=(shift[0] + k, shift[1]))
        for k in range(scans)
    ]
    return Observer().observe(frames)


def tabletop_frame(boxes: list[tuple[float, float, float, float, int]], seed: int = 0) -> RGBDFrame:
    """A camera 0.6 m above a table, pitched down by 35 degrees, with upright boxes on the table.

    Each box is (x, z, width, height, seed) in metres: across, and forward along the table from
    the camera's foot, its width and height; boxes face the camera.
    """
    camera_height, rotation = 0.6, _pitch(np.radians(35.0))
    us = (np.arange(WIDTH, dtype=np.float64)[None, :] - KINECT_V1.cx) / KINECT_V1.fx
    vs = (np.arange(HEIGHT, dtype=np.float64)[:, None] - KINECT_V1.cy) / KINECT_V1.fy
    downward = rotation[1, 1] * vs + rotation[1, 2] + 0.0 * us  # world y of each pixel's ray
    with np.errstate(divide="ignore", invalid="ignore"):
        depth = np.where(downward > 0, camera_height / downward, np.nan)
    depth = np.where(depth < 4.0, depth, np.nan)
    rgb = texture(seed + 1000, HEIGHT, WIDTH, (150, 120, 90))
    for x, z, width, height, box_seed in sorted(boxes, key=lambda b: -b[1]):
        corners = np.array([[x, camera_height, z], [x, camera_height - height, z]]) @ rotation
        box_depth = float(corners[:, 2].mean())
        v = corners[:, 1] * KINECT_V1.fy / corners[:, 2] + KINECT_V1.cy
        u = np.array([x - width / 2, x + width / 2]) * KINECT_V1.fx / box_depth + KINECT_V1.cx
        v0, v1 = max(int(round(v[1])), 0), min(int(round(v[0])), HEIGHT)
        u0, u1 = max(int(round(u[0])), 0), min(int(round(u[1])), WIDTH)
        rgb[v0:v1, u0:u1] = texture(box_seed, v1 - v0, u1 - u0, (200, 60, 60))
        depth[v0:v1, u0:u1] = box_depth
    return RGBDFrame(rgb, depth.astype(np.float32), KINECT_V1)


def _pitch(angle: float) -> NDArray[np.float64]:
    """Camera-to-world rotation of a camera pitched down by ``angle`` (y down, z forward)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])
