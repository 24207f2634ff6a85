"""Graded spatial relations between two segmented objects, from their centroids.

A relation constraint ("the book next to the cup") holds between a candidate and a landmark with
a confidence in [0, 1]. Directions use camera coordinates (x right, z away from the camera) and
heights above the support surface, so "on" and "under" are about the table's up direction.
"""

from __future__ import annotations

import math

import numpy as np

from kille.errors import PerceptionError
from kille.perception.plane import Plane
from kille.perception.search_config import RelationSettings

Point = tuple[float, float, float]


def relation_confidence(
    relation: str, target: Point, landmark: Point, plane: Plane, settings: RelationSettings
) -> float:
    """How well ``relation`` holds from the target's centroid to the landmark's.

    Raises:
        PerceptionError: The relation is not one the settings advertise.
    """
    if relation not in settings.words:
        known = ", ".join(sorted(settings.words))
        raise PerceptionError(f"no processor for the relation {relation!r} (known: {known})")
    offset = np.subtract(target, landmark)
    normal = np.asarray(plane.normal)
    up = float(offset @ normal)  # the normal points up, away from the table
    across = offset - up * normal
    scale = settings.scale
    if relation in ("next_to", "close_to"):
        return _clip(1.0 - float(np.linalg.norm(offset)) / settings.near)
    directional = {
        "left_of": -offset[0],
        "right_of": offset[0],
        "in_front_of": -offset[2],
        "behind": offset[2],
        "above": up,
        "below": -up,
    }
    if relation in directional:
        return _sigmoid(float(directional[relation]) / scale)
    closeness = _clip(1.0 - float(np.linalg.norm(across)) / settings.near)
    if relation == "on":
        return _sigmoid(up / scale) * closeness
    if relation == "under":
        return _sigmoid(-up / scale) * closeness
    raise PerceptionError(f"the relation {relation!r} is advertised but not implemented")


def _sigmoid(value: float) -> float:
    return 1.0 / (1.0 + math.exp(-value))


def _clip(value: float) -> float:
    return min(max(value, 0.0), 1.0)
