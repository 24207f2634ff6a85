"""Descriptor matching: how many SIFT features of a perceived object match each stored instance.

Two matchers with one interface (``fit(instances)``, then ``match_counts(descriptors)``):

- :class:`PairwiseMatcher`, the paper's reference: FLANN kNN (k = 2) against each instance in
  turn, from the longer descriptor list to the shorter, kept by Lowe's ratio test.
- :class:`IndexedMatcher`: one approximate nearest-neighbour index (FLANN randomised k-d trees)
  over every stored descriptor, with the owning instance of each row in an array (plus a small
  index of recent additions, so that learning does not rebuild the large one). One query of the
  perceived descriptors for their ``neighbours`` nearest stored descriptors gives, per instance, the
  nearest and second-nearest among them, and so the ratio test for every instance at once; the
  cost grows with the logarithm of the memory's size rather than linearly.

:func:`best_matches` finds the perceived keypoints that match one instance best (for locating a
recognised object).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, Self

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError

LOWE_RATIO = 0.75
"""Lowe's ratio: a match counts when its distance is below this fraction of the runner-up's."""
_FLANN_LINEAR = 0
_FLANN_KDTREE = 1


class Matcher(Protocol):
    """Counts the perceived descriptors that match each stored instance."""

    def fit(self, instances: Sequence[NDArray[np.uint8]]) -> Self:
        """Store the instances' descriptor arrays (each N_i×128)."""
        ...

    def partial_fit(self, instances: Sequence[NDArray[np.uint8]]) -> Self:
        """Store more instances, numbered after those already stored."""
        ...

    def match_counts(self, descriptors: NDArray[np.uint8]) -> NDArray[np.int64]:
        """Matches with each fitted instance, capped at the shorter of the two lists."""
        ...


class PairwiseMatcher:
    """The paper's matcher: FLANN kNN against every instance, one at a time.

    Args:
        ratio: Lowe's ratio threshold.
        trees: Randomised k-d trees of each FLANN index.
        checks: Leaves FLANN visits per query (higher: closer to exact).
        exact: Use FLANN's linear (exhaustive) index instead of k-d trees.
        random_state: Seeds OpenCV's random generator before each k-d tree is built, so the same
            input gives the same matches (None: OpenCV's generator runs on).
    """

    def __init__(
        self,
        ratio: float = LOWE_RATIO,
        trees: int = 4,
        checks: int = 64,
        exact: bool = False,
        random_state: int | None = 0,
    ) -> None:
        self.ratio = ratio
        self.trees = trees
        self.checks = checks
        self.exact = exact
        self.random_state = random_state

    def fit(self, instances: Sequence[NDArray[np.uint8]]) -> Self:
        """Keep the instances' descriptors (as float32, which FLANN needs)."""
        self.instances_ = [np.asarray(d, dtype=np.float32) for d in instances]
        index: dict[str, bool | int | float | str] = {"algorithm": _FLANN_LINEAR}
        if not self.exact:
            index = {"algorithm": _FLANN_KDTREE, "trees": self.trees}
        self.matcher_ = cv2.FlannBasedMatcher(index, {"checks": self.checks})
        return self

    def partial_fit(self, instances: Sequence[NDArray[np.uint8]]) -> Self:
        """Keep more instances, numbered after the fitted ones."""
        if not hasattr(self, "instances_"):
            return self.fit(instances)
        self.instances_.extend(np.asarray(d, dtype=np.float32) for d in instances)
        return self

    def match_counts(self, descriptors: NDArray[np.uint8]) -> NDArray[np.int64]:
        """Ratio-test matches with each instance, matching the longer list against the shorter."""
        perceived = np.asarray(descriptors, dtype=np.float32)
        return np.array([self._count(perceived, model) for model in self._fitted()], dtype=np.int64)

    def _fitted(self) -> list[NDArray[np.float32]]:
        if not hasattr(self, "instances_"):
            raise PerceptionError("the matcher has not been fitted")
        return self.instances_

    def _count(self, perceived: NDArray[np.float32], model: NDArray[np.float32]) -> int:
        longer, shorter = (perceived, model) if len(perceived) >= len(model) else (model, perceived)
        if len(shorter) < 2:
            return 0
        _seed(self.random_state)
        pairs = self.matcher_.knnMatch(longer, shorter, k=2)
        matched = sum(
            1
            for pair in pairs
            if len(pair) == 2 and pair[0].distance < self.ratio * pair[1].distance
        )
        return min(matched, len(shorter))


@dataclass(frozen=True, eq=False)
class _Block:
    """One FLANN index over the descriptors of some instances, with each row's owner."""

    index: cv2.flann.Index
    owners: NDArray[np.int64]


class IndexedMatcher:
    """FLANN k-d tree indexes over all stored descriptors: a main one and one of recent additions.

    :meth:`partial_fit` indexes new instances in the small recent index, so learning one more
    object does not rebuild the main index; once the recent index holds more than
    ``rebuild_fraction`` of the main one's descriptors, everything is rebuilt into one index.
    A query looks up both and merges the neighbour lists.

    Args:
        ratio: Lowe's ratio threshold.
        neighbours: Nearest stored descriptors looked up per perceived descriptor. An instance
            with one descriptor among them has its runner-up bounded by the farthest neighbour.
        trees: Randomised k-d trees of each index.
        checks: Leaves visited per query (higher: slower, closer to exact).
        rebuild_fraction: Size of the recent index, relative to the main one, that triggers a
            rebuild.
        random_state: Seeds OpenCV's random generator before an index is built (None: don't).
    """

    def __init__(
        self,
        ratio: float = LOWE_RATIO,
        neighbours: int = 8,
        trees: int = 4,
        checks: int = 64,
        rebuild_fraction: float = 0.25,
        random_state: int | None = 0,
    ) -> None:
        self.ratio = ratio
        self.neighbours = neighbours
        self.trees = trees
        self.checks = checks
        self.rebuild_fraction = rebuild_fraction
        self.random_state = random_state

    def fit(self, instances: Sequence[NDArray[np.uint8]]) -> Self:
        """Build one index over every instance's descriptors."""
        self.instances_ = list(instances)
        self.sizes_ = np.array([len(d) for d in self.instances_], dtype=np.int64)
        self.main_count_ = len(self.instances_)
        self.main_ = self._block(0, self.main_count_)
        self.recent_: _Block | None = None
        return self

    def partial_fit(self, instances: Sequence[NDArray[np.uint8]]) -> Self:
        """Add instances (numbered after the fitted ones) without rebuilding the main index."""
        if not hasattr(self, "instances_"):
            return self.fit(instances)
        self.instances_.extend(instances)
        self.sizes_ = np.array([len(d) for d in self.instances_], dtype=np.int64)
        main_rows = int(self.sizes_[: self.main_count_].sum())
        recent_rows = int(self.sizes_[self.main_count_ :].sum())
        if recent_rows > self.rebuild_fraction * main_rows:
            return self.fit(self.instances_)
        self.recent_ = self._block(self.main_count_, len(self.instances_))
        return self

    def match_counts(self, descriptors: NDArray[np.uint8]) -> NDArray[np.int64]:
        """Ratio-test matches of the perceived descriptors with each instance."""
        if not hasattr(self, "sizes_"):
            raise PerceptionError("the matcher has not been fitted")
        counts = np.zeros(len(self.sizes_), dtype=np.int64)
        blocks = [b for b in (self.main_, self.recent_) if b is not None]
        if not blocks or len(descriptors) == 0:
            return counts
        query = np.asarray(descriptors, dtype=np.float32)
        owners, squared = _merge([self._neighbours(b, query) for b in blocks], self.neighbours)
        counts += np.bincount(_ratio_matches(owners, squared, self.ratio), minlength=len(counts))
        return np.minimum(counts, np.minimum(self.sizes_, len(descriptors)))

    def _block(self, first: int, stop: int) -> _Block | None:
        """An index over instances ``first .. stop - 1`` (None if they have no descriptors)."""
        parts = [np.asarray(d, dtype=np.float32) for d in self.instances_[first:stop]]
        if sum(len(p) for p in parts) == 0:
            return None
        owners = np.repeat(np.arange(first, stop), self.sizes_[first:stop])
        _seed(self.random_state)
        index = cv2.flann.Index(
            np.concatenate(parts), {"algorithm": _FLANN_KDTREE, "trees": self.trees}
        )
        return _Block(index, owners)

    def _neighbours(
        self, block: _Block, query: NDArray[np.float32]
    ) -> tuple[NDArray[np.int64], NDArray[np.float32]]:
        """Owners and squared distances (Q×k) of each query's nearest rows in one block."""
        k = int(min(self.neighbours, len(block.owners)))
        rows, distances = block.index.knnSearch(query, k, params={"checks": self.checks})
        rows = np.asarray(rows).reshape(len(query), k)
        squared = np.asarray(distances, dtype=np.float32).reshape(len(query), k)
        found = rows >= 0  # FLANN marks neighbours it could not fill with -1
        owners = np.where(found, block.owners[np.where(found, rows, 0)], -1)
        return owners, np.where(found, squared, np.inf).astype(np.float32)


def _merge(
    lists: list[tuple[NDArray[np.int64], NDArray[np.float32]]], k: int
) -> tuple[NDArray[np.int64], NDArray[np.float32]]:
    """The k nearest of several neighbour lists of the same queries, nearest first."""
    if len(lists) == 1:
        return lists[0]
    owners = np.concatenate([o for o, _ in lists], axis=1)
    squared = np.concatenate([d for _, d in lists], axis=1)
    order = np.argsort(squared, axis=1, kind="stable")[:, :k]
    return np.take_along_axis(owners, order, axis=1), np.take_along_axis(squared, order, axis=1)


def _seed(random_state: int | None) -> None:
    """Seed OpenCV's generator, which FLANN's randomised k-d trees draw from."""
    if random_state is not None:
        cv2.setRNGSeed(random_state)


def _ratio_matches(
    owners: NDArray[np.int64], squared: NDArray[np.float32], ratio: float
) -> NDArray[np.int64]:
    """Owners of the perceived descriptors that pass the ratio test, one entry per match.

    ``owners`` and ``squared`` are Q×K: the owning instance and squared distance of each query's K
    nearest stored descriptors, nearest first (owner -1 and distance inf: no neighbour). Within
    each instance the first neighbour is its nearest and the next one of the same instance its
    runner-up; without one, the farthest neighbour found bounds the runner-up from below.
    """
    order = np.argsort(owners, axis=1, kind="stable")
    owner = np.take_along_axis(owners, order, axis=1)
    distance = np.take_along_axis(squared, order, axis=1)
    first = np.ones(owner.shape, dtype=bool)
    first[:, 1:] = owner[:, 1:] != owner[:, :-1]
    farthest = np.where(np.isfinite(squared), squared, -np.inf).max(axis=1, keepdims=True)
    runner_up = np.broadcast_to(farthest, owner.shape).copy()
    has_second = np.zeros(owner.shape, dtype=bool)
    has_second[:, :-1] = first[:, :-1] & ~first[:, 1:]
    runner_up[:, :-1][has_second[:, :-1]] = distance[:, 1:][has_second[:, :-1]]
    passed = first & (owner >= 0) & (distance < (ratio**2) * runner_up)
    return owner[passed]


def best_matches(
    perceived: NDArray[np.uint8], model: NDArray[np.uint8], count: int, ratio: float = LOWE_RATIO
) -> NDArray[np.intp]:
    """Indices of the perceived descriptors with the ``count`` shortest ratio-test matches to
    ``model`` (exact search: this runs on one instance only)."""
    if len(perceived) == 0 or len(model) < 2:
        return np.zeros(0, dtype=np.intp)
    pairs = cv2.BFMatcher(cv2.NORM_L2).knnMatch(
        np.asarray(perceived, np.float32), np.asarray(model, np.float32), k=2
    )
    good = [(p[0].distance, p[0].queryIdx) for p in pairs if p[0].distance < ratio * p[1].distance]
    good.sort()
    return np.array([index for _, index in good[:count]], dtype=np.intp)
