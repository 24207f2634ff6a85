"""Analytic shapes for ray casting, in the object's own frame (centred, axis-aligned, z up).

Rays share one origin (the camera), given in the object's frame, and have one direction per pixel.
Each shape answers the ray parameter of the first hit (``inf`` for a miss) and, for hit points, the
outward normals and surface coordinates in metres (so textures stay attached to the surface).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from kille.errors import SceneError

Array = NDArray[np.float32]


class Shape(Protocol):
    """What the renderer needs from a shape."""

    def intersect(self, origin: Array, directions: Array) -> Array:
        """Ray parameter of the first hit per direction (N×3 → N), inf where the ray misses."""
        ...

    def surface(self, points: Array) -> tuple[Array, Array]:
        """Unit normals (N×3) and surface coordinates in metres (N×2) at points on the surface."""
        ...


def make_shape(kind: str, size: tuple[float, float, float]) -> Shape:
    """The shape ``kind`` (box, cylinder, sphere, ellipsoid, hand) with full extents ``size``."""
    half = (np.asarray(size, dtype=np.float32) / 2).astype(np.float32)
    if kind == "box":
        return Box(half)
    if kind == "cylinder":
        return Cylinder(half)
    if kind in ("sphere", "ellipsoid"):
        return Ellipsoid(half)
    if kind == "hand":
        return Hand.of_size(half)
    raise SceneError(f"unknown shape {kind!r}")


def _nearest_positive(*candidates: Array) -> Array:
    stacked = np.stack(candidates)
    stacked = np.where(stacked > 1e-6, stacked, np.inf)
    return np.asarray(stacked.min(axis=0), dtype=np.float32)


@dataclass(frozen=True, eq=False)
class Box:
    """An axis-aligned box with half extents ``half``."""

    half: Array

    def intersect(self, origin: Array, directions: Array) -> Array:
        """Slab test."""
        entry = np.full(len(directions), -np.inf, dtype=np.float32)
        exit_ = np.full(len(directions), np.inf, dtype=np.float32)
        with np.errstate(divide="ignore", invalid="ignore"):
            for axis in range(3):
                inverse = 1.0 / directions[:, axis]
                near = (-self.half[axis] - origin[axis]) * inverse
                far = (self.half[axis] - origin[axis]) * inverse
                entry = np.fmax(entry, np.fmin(near, far))
                exit_ = np.fmin(exit_, np.fmax(near, far))
        hit = (entry <= exit_) & (exit_ > 0)
        return np.where(hit, np.where(entry > 0, entry, exit_), np.inf).astype(np.float32)

    def surface(self, points: Array) -> tuple[Array, Array]:
        """Face normals; each face's two in-plane coordinates, offset so faces differ."""
        scaled = np.abs(points) / self.half
        axis = np.argmax(scaled, axis=1)
        sign = np.sign(points[np.arange(len(points)), axis])
        normals = np.zeros_like(points)
        normals[np.arange(len(points)), axis] = sign
        first = np.where(axis == 0, points[:, 1], points[:, 0])
        second = np.where(axis == 2, points[:, 1], points[:, 2])
        face = axis * 2 + (sign > 0)
        coords = np.stack([first + 0.083 * face, second + 0.061 * face], axis=1)
        return normals, coords.astype(np.float32)


@dataclass(frozen=True, eq=False)
class Ellipsoid:
    """An ellipsoid with semi-axes ``half`` (a sphere when they are equal)."""

    half: Array

    def intersect(self, origin: Array, directions: Array) -> Array:
        """Quadratic in the frame where the ellipsoid is the unit sphere."""
        o = origin / self.half
        d = directions / self.half
        a = np.einsum("ij,ij->i", d, d)
        b = 2.0 * d @ o
        c = float(o @ o) - 1.0
        disc = b * b - 4 * a * c
        root = np.sqrt(np.maximum(disc, 0))
        t = _nearest_positive((-b - root) / (2 * a), (-b + root) / (2 * a))
        return np.where(disc >= 0, t, np.inf).astype(np.float32)

    def surface(self, points: Array) -> tuple[Array, Array]:
        """Gradient normals; longitude and height as coordinates."""
        gradient = points / (self.half**2)
        normals = gradient / np.linalg.norm(gradient, axis=1, keepdims=True)
        radius = float(self.half[:2].mean())
        longitude = np.arctan2(points[:, 1], points[:, 0]) + np.pi
        latitude = np.arcsin(np.clip(points[:, 2] / self.half[2], -1, 1))
        coords = np.stack([longitude * radius, latitude * float(self.half[2])], axis=1)
        return normals.astype(np.float32), coords.astype(np.float32)


@dataclass(frozen=True, eq=False)
class Cylinder:
    """An upright elliptic cylinder: semi-axes ``half[0]``, ``half[1]``, half height ``half[2]``."""

    half: Array

    def intersect(self, origin: Array, directions: Array) -> Array:
        """Side (quadratic in x, y) and both caps."""
        o, d = origin[:2] / self.half[:2], directions[:, :2] / self.half[:2]
        a = np.einsum("ij,ij->i", d, d)
        b = 2.0 * d @ o
        c = float(o @ o) - 1.0
        disc = b * b - 4 * a * c
        root = np.sqrt(np.maximum(disc, 0))
        with np.errstate(divide="ignore", invalid="ignore"):
            side = [(-b - root) / (2 * a), (-b + root) / (2 * a)]
            side = [
                np.where((disc >= 0) & self._within_height(origin, directions, t), t, np.inf)
                for t in side
            ]
            caps = [(z - origin[2]) / directions[:, 2] for z in (-self.half[2], self.half[2])]
        caps = [np.where(self._within_rim(origin, directions, t), t, np.inf) for t in caps]
        return _nearest_positive(*side, *caps)

    def _within_height(self, origin: Array, directions: Array, t: Array) -> NDArray[np.bool_]:
        return np.asarray(np.abs(origin[2] + t * directions[:, 2]) <= self.half[2])

    def _within_rim(self, origin: Array, directions: Array, t: Array) -> NDArray[np.bool_]:
        with np.errstate(invalid="ignore"):
            xy = (origin[:2] + t[:, None] * directions[:, :2]) / self.half[:2]
        return np.asarray(np.einsum("ij,ij->i", xy, xy) <= 1.0)

    def surface(self, points: Array) -> tuple[Array, Array]:
        """Side: radial normals, arc length and height; caps: up/down normals and x, y."""
        rim = (points[:, 0] / self.half[0]) ** 2 + (points[:, 1] / self.half[1]) ** 2
        on_cap = (np.abs(points[:, 2]) >= self.half[2] * 0.999) & (rim < 0.999)
        radial = np.stack(
            [
                points[:, 0] / self.half[0] ** 2,
                points[:, 1] / self.half[1] ** 2,
                np.zeros(len(points)),
            ],
            axis=1,
        )
        radial /= np.maximum(np.linalg.norm(radial, axis=1, keepdims=True), 1e-9)
        cap_normal = np.stack(
            [np.zeros(len(points)), np.zeros(len(points)), np.sign(points[:, 2])], axis=1
        )
        normals = np.where(on_cap[:, None], cap_normal, radial)
        arc = (np.arctan2(points[:, 1], points[:, 0]) + np.pi) * float(self.half[:2].mean())
        side = np.stack([arc, points[:, 2]], axis=1)
        cap = points[:, :2] + np.float32(0.3)
        coords = np.where(on_cap[:, None], cap, side)
        return normals.astype(np.float32), coords.astype(np.float32)


HAND_PARTS = (
    ((0.0, -0.9, 0.59), (0.8, 0.1, 0.11)),
    ((0.05, -0.9, 0.81), (0.85, 0.1, 0.11)),
    ((0.0, -0.3, 0.256), (0.9, 0.6, 0.17)),
    ((0.1, -0.08, -0.28), (0.45, 0.45, 0.51)),
)
HAND_CONTACT = (0.0, -0.75, 0.45)
"""A hand holding an object from below, as (centre, semi-axes) of ellipsoids in fractions of
the hand's half extents: two fingers lying across the front (−y) of what it holds, the palm under
it, the wrist below; z up. :data:`HAND_CONTACT` (same fractions) is where the held object's
lowest front point rests."""


@dataclass(frozen=True, eq=False)
class Hand:
    """A hand: a union of ellipsoids (palm, wrist, two fingers); the fingers face −y."""

    parts: tuple[tuple[Array, Ellipsoid], ...]

    @classmethod
    def of_size(cls, half: Array) -> Hand:
        """The hand of :data:`HAND_PARTS` scaled to half extents ``half``."""
        return cls(
            tuple(
                (
                    np.asarray(c, dtype=np.float32) * half,
                    Ellipsoid(np.asarray(a, np.float32) * half),
                )
                for c, a in HAND_PARTS
            )
        )

    def intersect(self, origin: Array, directions: Array) -> Array:
        """The nearest hit over the parts."""
        hits = [part.intersect(origin - centre, directions) for centre, part in self.parts]
        return np.asarray(np.min(np.stack(hits), axis=0), dtype=np.float32)

    def surface(self, points: Array) -> tuple[Array, Array]:
        """Each point takes the normal of the part whose surface it lies on; x, z coordinates."""
        residual = np.stack(
            [
                np.abs(np.linalg.norm((points - centre) / part.half, axis=1) - 1.0)
                for centre, part in self.parts
            ]
        )
        nearest = np.argmin(residual, axis=0)
        normals = np.zeros_like(points)
        for index, (centre, part) in enumerate(self.parts):
            chosen = nearest == index
            if chosen.any():
                normals[chosen] = part.surface(points[chosen] - centre)[0]
        coords = np.stack([points[:, 0] + points[:, 1], points[:, 2]], axis=1)
        return normals, coords.astype(np.float32)
