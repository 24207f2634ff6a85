from __future__ import annotations

import numpy as np
import pytest

from kille.backends.synthetic.shapes import make_shape

ORIGIN = np.array([0.0, -1.0, 0.0], dtype=np.float32)  # one metre in front, looking along +y
AHEAD = np.array([[0.0, 1.0, 0.0]], dtype=np.float32)
MISS = np.array([[1.0, 1.0, 0.0]], dtype=np.float32)


@pytest.mark.parametrize(
    ("kind", "size", "distance"),
    [
        ("sphere", (0.2, 0.2, 0.2), 0.9),
        ("ellipsoid", (0.2, 0.4, 0.1), 0.8),
        ("box", (0.2, 0.3, 0.1), 0.85),
        ("cylinder", (0.2, 0.5, 0.3), 0.75),
    ],
)
def test_rays_hit_the_near_surface_and_miss_beside(
    kind: str, size: tuple[float, float, float], distance: float
) -> None:
    shape = make_shape(kind, size)
    assert shape.intersect(ORIGIN, AHEAD)[0] == pytest.approx(distance)
    assert np.isinf(shape.intersect(ORIGIN, MISS)[0])
    hit = ORIGIN + distance * AHEAD
    normals, coords = shape.surface(hit.astype(np.float32))
    assert np.allclose(normals[0], (0.0, -1.0, 0.0), atol=1e-5)
    assert coords.shape == (1, 2)


def test_cylinder_cap_is_hit_from_above() -> None:
    shape = make_shape("cylinder", (0.2, 0.2, 0.2))
    origin = np.array([0.0, 0.0, 1.0], dtype=np.float32)
    down = np.array([[0.0, 0.0, -1.0]], dtype=np.float32)
    assert shape.intersect(origin, down)[0] == pytest.approx(0.9)
    normals, _ = shape.surface(np.array([[0.0, 0.0, 0.1]], dtype=np.float32))
    assert np.allclose(normals[0], (0.0, 0.0, 1.0))


def test_box_faces_get_different_surface_coordinates() -> None:
    shape = make_shape("box", (0.2, 0.2, 0.2))
    points = np.array([[0.0, -0.1, 0.0], [0.0, 0.1, 0.0], [0.1, 0.0, 0.0]], dtype=np.float32)
    _, coords = shape.surface(points)
    assert len({tuple(np.round(c, 4)) for c in coords}) == 3
