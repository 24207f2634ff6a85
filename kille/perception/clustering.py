"""Euclidean clustering of 3-D points, handed out most salient first.

This is the hook of incremental visual search (Schlangen et al.'s modification of PCL's Euclidean
clustering): rather than thresholding a saliency map, clusters are handed out in order of their
most salient point, so the salient objects come first and a consumer can stop after the first one
it likes. Clusters are what growing from seed after seed would find: the connected parts of the
graph joining points within the radius (found at once by :func:`find_clusters`, a few
milliseconds for a frame's grid); the saliency only orders them (:meth:`Clusters.order`), so the
searches of one frame share its clustering.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from kille.errors import PerceptionError


@dataclass(frozen=True, eq=False)
class Clusters:
    """The clusters of a point set.

    Attributes:
        count: The number of points clustered.
        members: The clusters of at least the least size, each a sorted array of indices into
            the points, ordered by their first index (the row order of a grid).
    """

    count: int
    members: tuple[NDArray[np.intp], ...]

    def order(self, saliency: NDArray[np.floating] | None = None) -> list[int]:
        """Indices into :attr:`members` in the order seeds would reach them: by each cluster's
        most salient point (the earliest point breaks ties), or by first index without
        ``saliency``.

        Raises:
            PerceptionError: ``saliency`` does not have one value per point.
        """
        if saliency is None:
            return list(range(len(self.members)))
        values = np.asarray(saliency, dtype=np.float64).ravel()
        if values.shape != (self.count,):
            raise PerceptionError(f"saliency has {values.size} values for {self.count} points")
        rank = np.empty(self.count, dtype=np.intp)
        rank[np.argsort(-values, kind="stable")] = np.arange(self.count)
        firsts = [int(rank[cluster].min()) for cluster in self.members]
        return sorted(range(len(self.members)), key=firsts.__getitem__)


def find_clusters(
    points: NDArray[np.floating],
    radius: float = 0.02,
    min_size: int = 50,
    links: NDArray[np.intp] | None = None,
) -> Clusters:
    """The clusters of ``points``: two points are in one cluster when a chain of points, each
    within ``radius`` of the next (or joined by one of ``links``), joins them; clusters of fewer
    than ``min_size`` points are left out.

    Args:
        points: N×3 finite points, in metres.
        radius: Largest gap (metres) between neighbouring points of one cluster.
        min_size: Smallest cluster kept.
        links: Optional K×2 index pairs that belong together whatever their distance (the
            table-top segmenter links the rows of a surface seen at a grazing angle).
    """
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    count = len(pts)
    if count == 0:
        return Clusters(0, ())
    pairs = cKDTree(pts).query_pairs(radius, output_type="ndarray")
    if links is not None and len(links):
        pairs = np.concatenate([pairs, np.asarray(links, dtype=pairs.dtype).reshape(-1, 2)])
    graph = coo_matrix(
        (np.ones(len(pairs), dtype=np.int8), (pairs[:, 0], pairs[:, 1])), shape=(count, count)
    )
    _, labels = connected_components(graph, directed=False)
    by_label = np.argsort(labels, kind="stable")  # each cluster's points in index order
    sizes = np.bincount(labels)
    parts = np.split(by_label, np.cumsum(sizes)[:-1])
    kept = sorted((part for part in parts if len(part) >= min_size), key=lambda p: int(p[0]))
    return Clusters(count, tuple(part.astype(np.intp) for part in kept))


def euclidean_clusters(
    points: NDArray[np.floating],
    radius: float = 0.02,
    min_size: int = 50,
    saliency: NDArray[np.floating] | None = None,
    links: NDArray[np.intp] | None = None,
) -> Iterator[NDArray[np.intp]]:
    """Yield the clusters of ``points`` (see :func:`find_clusters`), each a sorted array of
    indices into ``points``: by decreasing ``saliency`` of their most salient point when it is
    given (ties keep index order), else by index.

    Raises:
        PerceptionError: ``saliency`` does not have one value per point.
    """
    clusters = find_clusters(points, radius, min_size, links)
    for index in clusters.order(saliency):
        yield clusters.members[index]
