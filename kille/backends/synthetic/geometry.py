"""Rotations and the camera's frame for the synthetic renderer.

Camera coordinates are those of :class:`~kille.frame.RGBDFrame`: x right, y down, z
forward. World coordinates: x right, y away from the camera, z up.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from kille.backends.synthetic.scene import Camera

Matrix = NDArray[np.float64]


def rotation(yaw: float, pitch: float = 0.0, roll: float = 0.0) -> Matrix:
    """Object-to-world rotation: yaw about z, then pitch about y, then roll about x (degrees)."""
    a, b, c = np.radians([yaw, pitch, roll])
    about_z = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    about_y = np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])
    about_x = np.array([[1, 0, 0], [0, np.cos(c), -np.sin(c)], [0, np.sin(c), np.cos(c)]])
    return np.asarray(about_z @ about_y @ about_x, dtype=np.float64)


def camera_to_world(camera: Camera) -> Matrix:
    """The 4×4 transform from camera coordinates to world coordinates."""
    position = np.asarray(camera.position, dtype=np.float64)
    forward = np.asarray(camera.look_at, dtype=np.float64) - position
    forward /= np.linalg.norm(forward)
    up = np.array([0.0, 0.0, 1.0])
    right = np.cross(forward, up)
    if np.linalg.norm(right) < 1e-6:
        right = np.array([1.0, 0.0, 0.0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    transform = np.eye(4)
    transform[:3, :3] = np.stack([right, down, forward], axis=1)
    transform[:3, 3] = position
    return transform


def pixel_rays(camera: Camera) -> NDArray[np.float32]:
    """World directions (H×W×3) of the rays through each pixel, scaled so camera z is 1.

    A hit at ray parameter ``t`` thus lies at depth ``t`` in camera coordinates.
    """
    k = camera.intrinsics
    us = (np.arange(camera.width, dtype=np.float64) - k.cx) / k.fx
    vs = (np.arange(camera.height, dtype=np.float64) - k.cy) / k.fy
    grid = np.stack(np.broadcast_arrays(us[None, :], vs[:, None], np.ones((1, 1))), axis=-1)
    rotation_cw = camera_to_world(camera)[:3, :3]
    return np.ascontiguousarray(grid @ rotation_cw.T, dtype=np.float32)
