"""Graded relations from footprints: projective by the angle from the landmark's extent."""

from __future__ import annotations

import numpy as np
import pytest

from kille.errors import PerceptionError
from kille.perception.plane import Plane
from kille.perception.relation_constraints import relation_confidence, support_confidence
from kille.perception.search_config import SearchConfig

TABLE = Plane((0.0, -1.0, 0.0), 0.5, 100)  # camera y points down; the table's up is -y
SETTINGS = SearchConfig.default().relations


def confidence(relation: str, target: tuple[float, float, float]) -> float:
    return relation_confidence(relation, target, (0.0, 0.0, 1.5), TABLE, SETTINGS)


@pytest.mark.parametrize(
    ("relation", "holds", "fails"),
    [
        ("left_of", (-0.2, 0.0, 1.5), (0.2, 0.0, 1.5)),
        ("right_of", (0.2, 0.0, 1.5), (-0.2, 0.0, 1.5)),
        ("in_front_of", (0.0, 0.0, 1.2), (0.0, 0.0, 1.8)),
        ("behind", (0.0, 0.0, 1.8), (0.0, 0.0, 1.2)),
        ("next_to", (0.05, 0.0, 1.5), (0.6, 0.0, 1.5)),
        ("close_to", (0.0, 0.0, 1.56), (0.0, 0.0, 2.2)),
        ("on", (0.0, -0.1, 1.5), (0.0, 0.1, 1.5)),
        ("under", (0.0, 0.1, 1.5), (0.0, -0.1, 1.5)),
        ("above", (0.3, -0.2, 1.5), (0.3, 0.2, 1.5)),
        ("below", (0.3, 0.2, 1.5), (0.3, -0.2, 1.5)),
    ],
)
def test_relation_holds_one_way_only(
    relation: str, holds: tuple[float, float, float], fails: tuple[float, float, float]
) -> None:
    assert confidence(relation, holds) > 0.6
    assert confidence(relation, fails) < 0.1


def test_on_needs_the_target_over_the_landmark() -> None:
    assert confidence("on", (0.5, -0.1, 1.5)) < 0.1


def test_unknown_relation_is_refused() -> None:
    with pytest.raises(PerceptionError, match="inside"):
        confidence("inside", (0.0, 0.0, 1.5))


def box(x: tuple[float, float], z: tuple[float, float], top: float = 0.1) -> np.ndarray:
    """Points of an object's footprint x × z (camera frame), from the table (y 0.5) up."""
    xs, zs, ys = np.meshgrid(np.linspace(*x, 9), np.linspace(*z, 9), [0.5, 0.5 - top])
    return np.stack([xs.ravel(), ys.ravel(), zs.ravel()], axis=1)


LANDMARK = box((-0.05, 0.05), (1.45, 1.55))


def between(relation: str, target: np.ndarray, landmark: np.ndarray = LANDMARK) -> float:
    return relation_confidence(relation, target, landmark, TABLE, SETTINGS)


def test_an_object_beside_the_landmark_is_not_behind_it_however_far_back() -> None:
    beside = box((0.15, 0.2), (1.55, 1.6))  # its centre 8 cm farther, but 10 cm to the side
    assert between("behind", beside) < 0.5
    assert between("right_of", beside) > 0.5


def test_behind_counts_from_the_landmark_s_extent() -> None:
    wide = box((-0.3, 0.3), (1.45, 1.55))
    behind_its_end = box((0.22, 0.26), (1.62, 1.66))  # beside a narrow landmark's centre line
    assert between("behind", behind_its_end, wide) > 0.9
    assert between("behind", behind_its_end) < 0.5


def test_projective_confidence_is_half_at_45_degrees() -> None:
    diagonal = box((0.099, 0.101), (1.649, 1.651))  # 5 cm right of and 10 cm behind the corner
    assert between("behind", diagonal) == pytest.approx(
        1.0 - np.degrees(np.arctan(0.5)) / 90, abs=0.03
    )


def test_a_target_over_the_landmark_is_in_no_projective_relation() -> None:
    assert between("behind", box((-0.01, 0.01), (1.49, 1.51))) == 0.0


def test_near_reaches_farther_than_close_to() -> None:
    twelve_cm_away = box((0.17, 0.2), (1.45, 1.55))
    assert between("near", twelve_cm_away) > 0.5 > between("close_to", twelve_cm_away)


def test_on_the_table_holds_for_what_stands_on_it() -> None:
    standing = box((0.0, 0.05), (1.4, 1.45))
    lifted = standing - np.asarray([0.0, 0.1, 0.0])
    assert support_confidence("on", standing, TABLE) == 1.0
    assert support_confidence("on", lifted, TABLE) == 0.0
    assert support_confidence("behind", standing, TABLE) == 0.0
