"""Graded relations from centroids."""

from __future__ import annotations

import pytest

from kille.errors import PerceptionError
from kille.perception.plane import Plane
from kille.perception.relation_constraints import relation_confidence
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
        ("next_to", (0.1, 0.0, 1.5), (0.6, 0.0, 1.5)),
        ("close_to", (0.0, 0.0, 1.6), (0.0, 0.0, 2.2)),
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
