import numpy as np
import pytest

from kille.errors import PerceptionError
from kille.perception.plane import fit_dominant_plane


def _table_with_clutter(seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    xz = rng.uniform(-0.5, 0.5, (3000, 2))
    table = np.column_stack([xz[:, 0], 0.4 + 0.3 * xz[:, 1], 1.2 + xz[:, 1]])  # tilted plane
    table += rng.normal(0, 0.002, table.shape)
    clutter = rng.uniform([-0.5, -0.3, 0.6], [0.5, 0.3, 1.5], (1000, 3))
    return np.vstack([table, clutter])


def test_ransac_finds_the_table_among_clutter():
    plane = fit_dominant_plane(_table_with_clutter())
    expected = np.array([0.0, 1.0, -0.3])
    expected /= np.linalg.norm(expected)
    assert abs(np.dot(plane.normal, expected)) == pytest.approx(1.0, abs=1e-3)
    assert plane.inliers >= 2900
    assert plane.distances(np.zeros((1, 3)))[0] > 0  # the camera is on the positive side


def test_distances_are_signed_metres():
    plane = fit_dominant_plane(_table_with_clutter())
    normal = np.asarray(plane.normal)
    on_plane = -plane.offset * normal
    assert plane.distances(on_plane[None, :])[0] == pytest.approx(0.0, abs=1e-9)
    assert plane.distances((on_plane + 0.05 * normal)[None, :])[0] == pytest.approx(0.05)


def test_the_same_seed_gives_the_same_plane():
    points = _table_with_clutter(3)
    assert fit_dominant_plane(points, random_state=7) == fit_dominant_plane(points, random_state=7)


def test_too_few_or_degenerate_points_are_errors():
    with pytest.raises(PerceptionError, match="at least 3 points"):
        fit_dominant_plane(np.zeros((2, 3)))
    with pytest.raises(PerceptionError, match="degenerate"):
        fit_dominant_plane(np.zeros((10, 3)))
