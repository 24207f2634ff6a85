from itertools import islice

import numpy as np
import pytest

from kille.errors import PerceptionError
from kille.perception.clustering import ClusterGrowth, euclidean_clusters


def _blobs() -> np.ndarray:
    rng = np.random.default_rng(0)
    left = rng.normal([-0.2, 0, 1.0], 0.01, (200, 3))
    right = rng.normal([0.2, 0, 1.0], 0.01, (150, 3))
    lone = np.array([[0.0, 0.3, 1.0]])
    return np.vstack([left, right, lone])


def test_points_split_into_euclidean_clusters():
    clusters = list(euclidean_clusters(_blobs(), radius=0.02, min_size=10))
    assert [len(c) for c in clusters] == [200, 150]
    assert set(clusters[0]) == set(range(200))
    assert set(clusters[1]) == set(range(200, 350))


def test_small_clusters_are_skipped():
    assert len(list(euclidean_clusters(_blobs(), radius=0.02, min_size=1))) == 3
    assert len(list(euclidean_clusters(_blobs(), radius=0.02, min_size=180))) == 1


def test_clusters_come_in_saliency_order():
    saliency = np.zeros(351)
    saliency[260] = 1.0  # a point of the right blob is the most salient
    first = next(euclidean_clusters(_blobs(), radius=0.02, min_size=10, saliency=saliency))
    assert 260 in first and len(first) == 150


def test_saliency_clustering_is_lazy():
    saliency = np.linspace(1.0, 0.0, 351)[::-1]  # the lone point and the right blob first
    first_two = list(islice(euclidean_clusters(_blobs(), 0.02, 1, saliency), 2))
    assert [len(c) for c in first_two] == [1, 150]


def test_saliency_needs_one_value_per_point():
    with pytest.raises(PerceptionError, match="saliency has 3 values for 351 points"):
        list(euclidean_clusters(_blobs(), saliency=np.ones(3)))


def _grown(points, radius, min_size, saliency, links):
    """Clusters grown from seed after seed by breadth-first search (the definition)."""
    near = np.linalg.norm(points[:, None] - points[None], axis=-1) <= radius
    for a, b in links:
        near[a, b] = near[b, a] = True
    seeds = np.argsort(-saliency, kind="stable")
    visited = np.zeros(len(points), dtype=bool)
    for seed in seeds:
        if visited[seed]:
            continue
        cluster, frontier = [seed], [seed]
        visited[seed] = True
        while frontier:
            found = np.flatnonzero(near[frontier].any(axis=0) & ~visited)
            visited[found] = True
            cluster += list(found)
            frontier = list(found)
        if len(cluster) >= min_size:
            yield sorted(int(i) for i in cluster)


@pytest.mark.parametrize("seed", range(5))
def test_clusters_are_those_grown_from_seeds_in_saliency_order(seed):
    rng = np.random.default_rng(seed)
    points = rng.uniform(0, 0.3, (400, 3))
    saliency = rng.uniform(0, 1, 400).round(1)  # ties too
    links = rng.integers(0, 400, (10, 2))
    found = [list(c) for c in euclidean_clusters(points, 0.03, 3, saliency, links)]
    assert found == list(_grown(points, 0.03, 3, saliency, links))
    assert len(found) > 3


def test_a_growth_grows_each_cluster_once_for_every_order():
    growth = ClusterGrowth(_blobs(), radius=0.02, min_size=10)
    left_first = [growth.members(label) for label in growth.labels()]
    saliency = np.zeros(351)
    saliency[260] = 1.0
    right_first = [growth.members(label) for label in growth.labels(saliency)]
    assert [len(c) for c in left_first] == [200, 150]
    assert [len(c) for c in right_first] == [150, 200]
    assert right_first[0] is left_first[1] and right_first[1] is left_first[0]  # grown once


def _four_blobs() -> np.ndarray:
    """Two blobs that are one object's parts (x -0.3 and -0.1), one far off (x 0.3), a lone
    point."""
    rng = np.random.default_rng(1)
    parts = [rng.normal([x, 0, 1.0], 0.004, (100, 3)) for x in (-0.3, -0.1, 0.3)]
    return np.vstack([*parts, [[0.0, 0.5, 1.0]]])


def _join_first_two(clusters: list[np.ndarray]) -> list[list[int]]:
    """Joins the clusters holding points 0 and 100 (the two parts), pairwise."""
    parts = [i for i, c in enumerate(clusters) if 0 in c or 100 in c]
    return [parts] + [[i] for i in range(len(clusters)) if i not in parts]


def test_a_join_grows_only_the_clusters_in_reach():
    reach = {0: np.arange(200), 100: np.arange(200)}  # the parts reach each other only

    def join_reach(members: np.ndarray) -> np.ndarray:
        return reach.get(int(members[0]), np.zeros(0, dtype=np.intp))

    growth = ClusterGrowth(_four_blobs(), 0.02, 10, join=_join_first_two, join_reach=join_reach)
    first = next(iter(growth.labels()))
    assert len(growth.members(first)) == 200  # the two parts, joined before handed out
    assert (growth._label[200:] < 0).all()  # the far blob and the lone point not grown
    assert [len(growth.members(label)) for label in growth.labels()] == [200, 100]
