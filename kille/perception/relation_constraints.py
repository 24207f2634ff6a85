"""Graded spatial relations between two segmented objects, from their footprints on the table.

A relation constraint ("the book behind the cup") holds between a candidate and a landmark with
a confidence in [0, 1]. The semantics (docs/visual-search.md), in the robot's frame of
reference on the support plane (right = the camera's x projected on the table, away = its
viewing direction projected on the table):

- **projective** (``left_of``, ``right_of``, ``in_front_of``, ``behind``): the direction from
  the *nearest point of the landmark's footprint* to the centre of the target's footprint; the
  confidence falls linearly with its angle from the relation's axis, 1 on it, 0.5 at 45°, 0 at
  90° (an object beside a landmark is not behind it, however far back its centre lies; a wide
  landmark has objects behind any part of it). A target over the landmark's footprint is in no
  projective relation to it.
- **topological**: ``close_to`` and ``next_to`` from the gap between the footprints (0.5 at
  ``close`` metres), ``near`` likewise with the larger ``near_gap``.
- **vertical** (``on``, ``under``, ``above``, ``below``): the centroids' offset along the
  table's normal (a sigmoid over ``scale``), for ``on``/``under`` times horizontal closeness.

Footprints are the 5th–95th percentile boxes of the objects' visible points in table
coordinates.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.perception.plane import Plane
from kille.perception.search_config import RelationSettings

Point = tuple[float, float, float]
Points = NDArray[np.floating]

AXES = {"left_of": (-1.0, 0.0), "right_of": (1.0, 0.0), "behind": (0.0, 1.0),
        "in_front_of": (0.0, -1.0)}  # fmt: skip
"""Projective relations: their axis in table coordinates (right, away)."""
TOPOLOGICAL = ("close_to", "next_to", "near")
ON_THE_SUPPORT = 0.03
"""An object whose lowest points are within this many metres of the support stands on it."""


def relation_confidence(
    relation: str, target: Points, landmark: Points, plane: Plane, settings: RelationSettings
) -> float:
    """How well ``relation`` holds from the target's points to the landmark's (N×3, camera).

    Raises:
        PerceptionError: The relation is not one the settings advertise.
    """
    if relation not in settings.words:
        known = ", ".join(sorted(settings.words))
        raise PerceptionError(f"no processor for the relation {relation!r} (known: {known})")
    target_points, landmark_points = _finite(target), _finite(landmark)
    if len(target_points) == 0 or len(landmark_points) == 0:
        return 0.0
    if relation in AXES or relation in TOPOLOGICAL:
        target_box = footprint(target_points, plane)
        landmark_box = footprint(landmark_points, plane)
        if relation in AXES:
            return projective(relation, target_box, landmark_box)
        gap = box_gap(target_box, landmark_box)
        half = settings.near_gap if relation == "near" else settings.close
        return _clip(1.0 - gap / (2.0 * half))
    offset = target_points.mean(axis=0) - landmark_points.mean(axis=0)
    normal = np.asarray(plane.normal)
    up = float(offset @ normal)  # the normal points up, away from the table
    across = offset - up * normal
    if relation in ("above", "below"):
        return _sigmoid((up if relation == "above" else -up) / settings.scale)
    closeness = _clip(1.0 - float(np.linalg.norm(across)) / settings.near)
    if relation == "on":
        return _sigmoid(up / settings.scale) * closeness
    if relation == "under":
        return _sigmoid(-up / settings.scale) * closeness
    raise PerceptionError(f"the relation {relation!r} is advertised but not implemented")


def support_confidence(relation: str, target: Points, plane: Plane) -> float:
    """A relation to the support surface itself ("on the table"): ``on`` holds for an object
    whose lowest points lie within :data:`ON_THE_SUPPORT` of the plane; the others do not."""
    points = _finite(target)
    if relation != "on" or len(points) == 0:
        return 0.0
    lowest = float(np.percentile(plane.distances(points), 5))
    return (
        _clip(1.0 - max(lowest - ON_THE_SUPPORT, 0.0) / ON_THE_SUPPORT) if lowest >= -0.02 else 0.0
    )


def table_axes(plane: Plane) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Unit vectors (camera frame) of the table's right and away directions."""
    normal = np.asarray(plane.normal, dtype=np.float64)
    right = np.array([1.0, 0.0, 0.0]) - normal[0] * normal
    right /= np.linalg.norm(right)
    away = np.array([0.0, 0.0, 1.0]) - normal[2] * normal
    away -= (away @ right) * right
    away /= np.linalg.norm(away)
    return right, away


def footprint(points: Points, plane: Plane) -> tuple[float, float, float, float]:
    """(right min, right max, away min, away max) of the points on the table (5th–95th pct)."""
    right, away = table_axes(plane)
    across, depth = points @ right, points @ away
    low_x, high_x = np.percentile(across, [5, 95])
    low_y, high_y = np.percentile(depth, [5, 95])
    return float(low_x), float(high_x), float(low_y), float(high_y)


def projective(
    relation: str,
    target: tuple[float, float, float, float],
    landmark: tuple[float, float, float, float],
) -> float:
    """1 − angle / 90° between the relation's axis and the direction from the landmark's
    footprint to the target's centre (0 when the centre is over the footprint)."""
    centre = (0.5 * (target[0] + target[1]), 0.5 * (target[2] + target[3]))
    nearest = (min(max(centre[0], landmark[0]), landmark[1]),
               min(max(centre[1], landmark[2]), landmark[3]))  # fmt: skip
    offset = np.subtract(centre, nearest)
    length = float(np.linalg.norm(offset))
    if length < 0.005:
        return 0.0
    cosine = float(offset @ np.asarray(AXES[relation])) / length
    return _clip(1.0 - math.degrees(math.acos(max(-1.0, min(1.0, cosine)))) / 90.0)


def box_gap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    """Distance between two footprint boxes (0 when they overlap)."""
    dx = max(b[0] - a[1], a[0] - b[1], 0.0)
    dy = max(b[2] - a[3], a[2] - b[3], 0.0)
    return math.hypot(dx, dy)


def _finite(points: Points) -> NDArray[np.float64]:
    array = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return array[np.isfinite(array).all(axis=1)]


def _sigmoid(value: float) -> float:
    return 1.0 / (1.0 + math.exp(-value))


def _clip(value: float) -> float:
    return min(max(value, 0.0), 1.0)
