"""Euclidean clustering of 3-D points, optionally grown from the most salient point first.

This is the hook of incremental visual search (Schlangen et al.'s modification of PCL's Euclidean
clustering): rather than thresholding a saliency map, points are visited in order of decreasing
saliency, the cluster around the most salient unvisited point is grown greedily and handed out at
once, then the next. A consumer can stop after the first cluster it likes; the salient objects
come out first (with a ``join``, a cluster that may be joined is joined before it is handed
out, with the clusters within its ``join_reach`` grown for it: the rest stay ungrown).

:class:`ClusterGrowth` keeps the clusters grown on one point set, so the searches of one frame,
each visiting the points in the order of its own saliency, grow each cluster once between them
(the clusters are the same whatever the order: the connected parts of the points within the
radius of each other).
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from itertools import chain

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix, csr_matrix
from scipy.spatial import cKDTree

from kille.errors import PerceptionError


class ClusterGrowth:
    """The clusters of one point set, each grown once, when a seed in it is first visited.

    Two points are in one cluster when a chain of points, each within ``radius`` of the next
    (or joined by one of ``links``), joins them. Thread-safe: searches on other threads share
    the clusters grown.

    Args:
        points: N×3 finite points, in metres.
        radius: Largest gap (metres) between neighbouring points of one cluster.
        min_size: Smallest cluster handed out.
        links: Optional K×2 index pairs that belong together whatever their distance (the
            table-top segmenter links the rows of a surface seen at a grazing angle).
        split: Optionally parts a grown cluster into several (sorted index arrays covering it;
            the table-top segmenter parts stacked objects), each a cluster of its own.
        join: Optionally groups clusters (grown, split) into objects, each group the indices
            (into the list it is given) of the clusters joined into one (the table-top
            segmenter joins the parts of an object seen on either side of a nearer one,
            :mod:`kille.perception.amodal`, slivers, :mod:`kille.perception.slivers`, and the
            pieces of a face cut apart by the depth steps, :mod:`kille.perception.seams`).
            Its decisions must be pairwise: two clusters are joined, or not, whatever else
            the list holds.
        join_reach: With ``join``: the points whose clusters a grown cluster may be joined
            with (none: it cannot be joined). Before a cluster that may be is handed out, the
            clusters of its reach are grown and ``join`` applied to them and it, again with
            the reach of what it was joined into until nothing more joins; a cluster that may
            not is handed out as it is grown, so a search reaching its target first still
            grows little else. A cluster handed out is never joined afterwards (the reach must
            hold every point of every cluster ``join`` would join it with).
    """

    def __init__(
        self,
        points: NDArray[np.floating],
        radius: float = 0.02,
        min_size: int = 50,
        links: NDArray[np.intp] | None = None,
        split: Callable[[NDArray[np.intp]], list[NDArray[np.intp]]] | None = None,
        join: Callable[[list[NDArray[np.intp]]], list[list[int]]] | None = None,
        join_reach: Callable[[NDArray[np.intp]], NDArray[np.intp]] | None = None,
    ) -> None:
        self._points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        self.radius = radius
        self.min_size = min_size
        self._tree = cKDTree(self._points)
        self._linked = _link_matrix(links, len(self._points))
        self._split = split
        self._join = join
        self._join_reach = join_reach
        self._settled: set[int] = set()
        self._visited = np.zeros(len(self._points), dtype=bool)
        self._label = np.full(len(self._points), -1, dtype=np.intp)
        self._members: list[NDArray[np.intp]] = []
        self._lock = threading.Lock()

    def labels(self, saliency: NDArray[np.floating] | None = None) -> Iterator[int]:
        """The clusters of at least ``min_size`` points as they are reached, by decreasing
        ``saliency`` of the seeds (ties keep index order), else by index; each is grown when
        first reached (see :meth:`members`).

        Raises:
            PerceptionError: ``saliency`` does not have one value per point.
        """
        handed: set[int] = set()
        for seed in _seed_order(len(self._points), saliency):
            label = int(self._label[seed])
            if label in handed:
                continue
            if label < 0:
                label = self._grown(int(seed))
            if self._join is not None:
                label = self._joined(label)
                if label in handed:
                    continue
            handed.add(label)
            if len(self._members[label]) >= self.min_size:
                yield label

    def members(self, label: int) -> NDArray[np.intp]:
        """The cluster's points: a sorted array of indices into the points."""
        return self._members[label]

    def _joined(self, label: int) -> int:
        """The label of the cluster ``label`` once joined with what ``join`` joins it with
        among the clusters of its reach (itself when nothing joins)."""
        assert self._join is not None
        while label not in self._settled:
            members = self._members[label]
            reach = members if self._join_reach is None else self._join_reach(members)
            if len(reach) == 0:
                self._settled.add(label)
                return label
            for point in reach[self._label[reach] < 0]:
                if self._label[point] < 0:
                    self._grown(int(point))
            with self._lock:
                label = int(self._label[members[0]])  # joined meanwhile by another thread?
                near = sorted({label, *map(int, self._label[reach])} - {-1})
                near = [
                    other
                    for other in near
                    if len(self._members[other]) and (other == label or other not in self._settled)
                ]
                group = next(
                    (
                        g
                        for g in self._join([self._members[i] for i in near])
                        if near.index(label) in g
                    ),
                    [],
                )
                together = [near[index] for index in group]
                if len(together) < 2:
                    self._settled.add(label)
                    return label
                self._merge(together)
                label = min(together)
        return label

    def _merge(self, labels: list[int]) -> None:
        """The clusters ``labels`` made one, under the smallest label (the others left empty;
        lock held)."""
        first = min(labels)
        joined = np.sort(np.concatenate([self._members[i] for i in labels]))
        self._label[joined] = first
        for other in labels:
            self._members[other] = np.zeros(0, dtype=np.intp)
        self._members[first] = joined

    def _grown(self, seed: int) -> int:
        with self._lock:
            label = int(self._label[seed])
            if label < 0:
                cluster = _grow(
                    self._tree, self._points, seed, self.radius, self._visited, self._linked
                )
                parts = [cluster] if self._split is None else self._split(cluster)
                for part in parts:
                    self._label[part] = len(self._members)
                    self._members.append(part)
                label = int(self._label[seed])
            return label


def euclidean_clusters(
    points: NDArray[np.floating],
    radius: float = 0.02,
    min_size: int = 50,
    saliency: NDArray[np.floating] | None = None,
    links: NDArray[np.intp] | None = None,
) -> Iterator[NDArray[np.intp]]:
    """Yield clusters of points, each a sorted array of indices into ``points``.

    Two points are in one cluster when a chain of points, each within ``radius`` of the next
    (or joined by one of ``links``), joins them. Clusters are grown from seeds taken in order:
    by decreasing ``saliency`` when it is given (ties keep index order), else by index.
    Clusters of fewer than ``min_size`` points are skipped (their points are not seeds again).

    Args:
        points: N×3 finite points, in metres.
        radius: Largest gap (metres) between neighbouring points of one cluster.
        min_size: Smallest cluster handed out.
        saliency: Optional N saliency values in [0, 1], one per point.
        links: Optional K×2 index pairs that belong together whatever their distance (the
            table-top segmenter links the rows of a surface seen at a grazing angle).

    Raises:
        PerceptionError: ``saliency`` does not have one value per point.
    """
    growth = ClusterGrowth(points, radius, min_size, links)
    for label in growth.labels(saliency):
        yield growth.members(label)


def _seed_order(count: int, saliency: NDArray[np.floating] | None) -> NDArray[np.intp]:
    """Point indices in the order clusters are seeded."""
    if saliency is None:
        return np.arange(count)
    values = np.asarray(saliency, dtype=np.float64).ravel()
    if values.shape != (count,):
        raise PerceptionError(f"saliency has {values.size} values for {count} points")
    return np.argsort(-values, kind="stable")


def _link_matrix(links: NDArray[np.intp] | None, count: int) -> csr_matrix | None:
    """The links as a symmetric sparse adjacency matrix (None without links)."""
    if links is None or len(links) == 0:
        return None
    pairs = np.asarray(links, dtype=np.intp).reshape(-1, 2)
    rows = np.concatenate([pairs[:, 0], pairs[:, 1]])
    columns = np.concatenate([pairs[:, 1], pairs[:, 0]])
    ones = np.ones(len(rows), dtype=np.int8)
    return coo_matrix((ones, (rows, columns)), shape=(count, count)).tocsr()


def _grow(
    tree: cKDTree,
    points: NDArray[np.float64],
    seed: int,
    radius: float,
    visited: NDArray[np.bool_],
    linked: csr_matrix | None = None,
) -> NDArray[np.intp]:
    """Breadth-first growth of the cluster around ``seed``; marks its points visited."""
    visited[seed] = True
    members = [np.array([seed])]
    frontier = members[0]
    while frontier.size:
        neighbours = tree.query_ball_point(points[frontier], radius, return_sorted=False)
        found = np.fromiter(chain.from_iterable(neighbours), dtype=np.intp)
        if linked is not None:
            found = np.concatenate([found, linked[frontier].indices.astype(np.intp)])
        candidates = np.unique(found)
        frontier = candidates[~visited[candidates]]
        visited[frontier] = True
        members.append(frontier)
    return np.sort(np.concatenate(members))
