"""The object memory: the paper's lazy learner over stored SIFT observations.

Every learned observation is kept as a :class:`StoredInstance` (its descriptors, keypoint
locations, colour histogram, size and label). Recognition scores the perceived object against
every instance by the harmonic mean of ``#matched / #model`` and ``#matched / #perceived`` (that
is ``2 · matched / (model + perceived)``), blended with colour similarity, size similarity
(:func:`size_similarity`) and shape similarity (:func:`~kille.perception.shape.shape_similarity`:
the visible surface's bulges and silhouette, from its depth points), averaged over the scans of
the observation: objects of a category tend to be of a size and a shape, which SIFT cannot see
across instances with different prints. Labels are
ranked by their best instance; a label's score is the mean of its leading run of instances, those
ranked above any instance of another label (the paper: "if there are several top-ranking
candidates of the same category, their category is returned with their mean recognition
score").

A memory may be read from several threads while one of them teaches (a page's views recognise
objects while a turn learns one): every method that reads or changes the instances holds the
memory's lock.
"""

from __future__ import annotations

import collections.abc
import functools
import threading
import typing
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Self

import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.perception.colour import histogram_intersection
from kille.perception.features import LOCATION_FEATURES, ObjectFeatures
from kille.perception.matching import (
    LOWE_RATIO,
    IndexedMatcher,
    Matcher,
    PairwiseMatcher,
    best_matches,
)
from kille.perception.observation import Observation
from kille.perception.shape import shape_similarity

MATCHERS = ("indexed", "pairwise")
SIZE_WEIGHT = 0.2
"""The default weight of size similarity in recognition scores."""
SHAPE_WEIGHT = 0.1
"""The default weight of shape similarity in recognition scores."""
SIZE_TOLERANCE = 0.15
"""Standard deviation of the log ratio of two widths (or heights) in :func:`size_similarity`:
about 15 % apart is one standard deviation."""


def size_similarity(
    size: tuple[float, float] | None, sizes: Sequence[tuple[float, float] | None]
) -> NDArray[np.float64]:
    """How alike a perceived width × height (metres) is to each stored one, in [0, 1]:
    ``exp(-(log(w/w_i)² + log(h/h_i)²) / (2 · SIZE_TOLERANCE²))``; 0 where a size is unknown."""
    if size is None or min(size) <= 0:
        return np.zeros(len(sizes))
    known = np.array([s if s is not None and min(s) > 0 else (np.nan, np.nan) for s in sizes])
    ratios = np.log(np.asarray(size, dtype=np.float64)[None, :] / known.reshape(-1, 2))
    similarity = np.exp(-np.sum(ratios**2, axis=1) / (2 * SIZE_TOLERANCE**2))
    return np.asarray(np.nan_to_num(similarity, nan=0.0), dtype=np.float64)


@dataclass(frozen=True, eq=False)
class StoredInstance:
    """One learned observation.

    Attributes:
        label: The category name the tutor gave.
        features: The SIFT features of the observation's representative scan.
        colour: That scan's normalised hue-saturation histogram.
        size: That scan's width and height in metres (what the segment's points span), or None
            (memories saved before sizes were kept).
        shape: That scan's shape descriptor (:func:`~kille.perception.shape.shape_descriptor`),
            or None (memories saved before shapes were kept, or too few depth points).
    """

    label: str
    features: ObjectFeatures
    colour: NDArray[np.float32]
    size: tuple[float, float] | None = None
    shape: NDArray[np.float32] | None = None

    @property
    def nbytes(self) -> int:
        """Bytes of array data this instance keeps."""
        return self.features.nbytes + int(self.colour.nbytes)


@dataclass(frozen=True)
class Recognition:
    """The answer to "what is this?".

    Attributes:
        label: The best label, or None when the memory is empty.
        score: Its score in [0, 1] (0.0 when the memory is empty).
        ranking: Every known label with its score, best first.
        location: Centroid (x, y, z, metres) of the perceived keypoints that best match the winning
            instance (the observation's own location when nothing matched).
        threshold: The best label's calibrated score below which the object is unknown (see
            :meth:`ObjectMemory.unknown_threshold`).
    """

    label: str | None
    score: float
    ranking: tuple[tuple[str, float], ...]
    location: tuple[float, float, float]
    threshold: float = 0.0

    @property
    def known(self) -> bool:
        """Whether the object is the best label's at all: its score reaches the threshold."""
        return self.label is not None and self.score >= self.threshold


@dataclass(frozen=True)
class Reliability:
    """How well the memory knows one category, by leave-one-out recognition of its instances.

    Attributes:
        label: The category.
        instances: How many instances of it are stored.
        accuracy: Fraction of its instances recognised as it by the rest of the memory (0 with a
            single instance: one example is not enough to know).
        margin: Mean over its instances of the own label's score minus the best other label's
            score (the paper's Correct-NextIncorrect); higher is more distinct.
    """

    label: str
    instances: int
    accuracy: float
    margin: float


UNKNOWN_FLOOR = 0.18
"""No label needs less than this score from one cue alone: an object of a category never taught
scores up to about this against one that was by colour alone (a red toy car against a red apple),
whatever the others taught."""
UNKNOWN_SIZE_FLOOR = 0.14
"""The floor when the object's size agrees with the label's best instance (see
:data:`SIZE_AGREES`) and no shape is known (a memory saved before shapes were kept): size and
the rest of the score corroborate each other. A new instance of a taught category (another print
on the same shape) shares little SIFT and often no colour with the taught one, and scores
0.15–0.3 mostly by its size."""
UNKNOWN_GEOMETRY_FLOOR = 0.12
"""The floor when both the object's size and its shape agree with the label's best instance
(:data:`SIZE_AGREES`, :data:`SHAPE_AGREES`): two geometric cues that a new print does not change
corroborate the rest of the score."""
UNKNOWN_UNLIKE_FLOOR = 0.22
"""The floor when the object's shape is known and neither it nor the size agrees with the label's
best instance: an object of another form (a new shoe against a taught cup of its colour, or the
narrow end of a taught object) needs SIFT or colour well beyond what one cue alone gives."""
SIZE_AGREES = 0.6
"""Size similarity (:func:`size_similarity`) at which an object's size agrees with an instance's:
widths and heights within about 15 %."""
SHAPE_AGREES = 0.3
"""Shape similarity (:func:`~kille.perception.shape.shape_similarity`, mean over the scans) at
which an object's shape agrees with an instance's: descriptors within about 1.5
:data:`~kille.perception.shape.SHAPE_TOLERANCE`."""
UNKNOWN_CEILING = 0.5
"""No label needs more than this score."""
UNKNOWN_MARGIN = 0.02
"""An object must beat the calibrating score (another label's examples' match) by this much."""
UNKNOWN_LOOKALIKES = 1
"""Other labels, closest first, left out of the calibration besides the object's runner-up: a
category taught with the label's shape (the cup and the paint can) matches it as a new instance
does, and would set the threshold above every new instance."""

P = typing.ParamSpec("P")
R = typing.TypeVar("R")
Method = collections.abc.Callable[typing.Concatenate["ObjectMemory", P], R]


def _locked(method: Method[P, R]) -> Method[P, R]:
    """The method, run holding the memory's lock."""

    @functools.wraps(method)
    def locked(self: ObjectMemory, /, *args: P.args, **kwargs: P.kwargs) -> R:
        with self._lock:
            return method(self, *args, **kwargs)

    return locked


class ObjectMemory:
    """Learn, recognise and forget objects by their stored observations.

    Args:
        matcher: ``"indexed"`` (one ANN index over all descriptors) or ``"pairwise"`` (the paper's
            instance-by-instance FLANN matching).
        colour_weight: Weight of colour similarity in an instance's score, in [0, 1] (0 with
            ``size_weight`` 0: SIFT only, as in the paper).
        size_weight: Weight of size similarity (None: :data:`SIZE_WEIGHT`, or less where colour
            leaves less).
        shape_weight: Weight of shape similarity (None: :data:`SHAPE_WEIGHT`, or less where
            colour and size leave less); the three weights sum to at most 1, SIFT has the rest.
        ratio: Lowe's ratio threshold.
        neighbours: Neighbours per descriptor the indexed matcher looks up.
        location_features: Best matches whose keypoints locate a recognised object.
        random_state: Seed of FLANN's randomised trees (None: unseeded, results may vary).
        refuse_unknown: Whether an object scoring below its best label's calibrated threshold
            is unknown (False: the closest match is always named, as the paper's algorithm did).
    """

    def __init__(
        self,
        matcher: str = "indexed",
        colour_weight: float = 0.25,
        ratio: float = LOWE_RATIO,
        size_weight: float | None = None,
        neighbours: int = 8,
        shape_weight: float | None = None,
        location_features: int = LOCATION_FEATURES,
        random_state: int | None = 0,
        refuse_unknown: bool = True,
    ) -> None:
        if matcher not in MATCHERS:
            raise PerceptionError(f"unknown matcher {matcher!r} (known: {', '.join(MATCHERS)})")
        if not 0.0 <= colour_weight <= 1.0:
            raise PerceptionError(f"colour_weight must be in [0, 1], got {colour_weight}")
        if size_weight is None:
            size_weight = min(SIZE_WEIGHT, 1.0 - colour_weight)
        if not 0.0 <= size_weight <= 1.0 - colour_weight + 1e-9:
            raise PerceptionError(
                f"size_weight must be in [0, 1 - colour_weight], got {size_weight}"
            )
        if shape_weight is None:
            shape_weight = max(min(SHAPE_WEIGHT, 1.0 - colour_weight - size_weight), 0.0)
        if not 0.0 <= shape_weight <= 1.0 - colour_weight - size_weight + 1e-9:
            raise PerceptionError(
                f"shape_weight must be in [0, 1 - colour_weight - size_weight], got {shape_weight}"
            )
        if not 0.0 < ratio <= 1.0:
            raise PerceptionError(f"ratio must be in (0, 1], got {ratio}")
        if neighbours < 2:
            raise PerceptionError(f"neighbours must be at least 2, got {neighbours}")
        self.matcher = matcher
        self.colour_weight = colour_weight
        self.size_weight = size_weight
        self.shape_weight = shape_weight
        self.ratio = ratio
        self.neighbours = neighbours
        self.location_features = location_features
        self.random_state = random_state
        self.refuse_unknown = refuse_unknown
        self.instances_: list[StoredInstance] = []
        self._fitted: Matcher | None = None
        self._thresholds: dict[str, tuple[dict[str, float], float]] = {}
        self._lock = threading.RLock()

    # -- learning ---------------------------------------------------------------------------

    @_locked
    def fit(self, observations: Sequence[Observation], labels: Sequence[str]) -> Self:
        """Forget everything, then learn each observation under its label."""
        if len(observations) != len(labels):
            raise PerceptionError(f"{len(observations)} observations but {len(labels)} labels")
        self.instances_ = []
        self._fitted = None
        self._thresholds = {}
        for observation, label in zip(observations, labels, strict=True):
            self.learn(observation, label)
        return self

    def learn(self, observation: Observation, label: str) -> StoredInstance:
        """Store the observation's representative scan under ``label``."""
        view = observation.representative
        return self.add(
            StoredInstance(_checked_label(label), view.features, view.colour, view.size, view.shape)
        )

    @_locked
    def add(self, instance: StoredInstance) -> StoredInstance:
        """Store an instance as it is (loading a saved memory uses this)."""
        self.instances_.append(instance)
        self._thresholds = {}
        if self._fitted is not None:
            self._fitted = self._fitted.partial_fit([instance.features.descriptors])
        return instance

    @_locked
    def unlearn_last(self) -> StoredInstance:
        """Remove and return the most recently learned instance.

        Raises:
            PerceptionError: The memory is empty.
        """
        if not self.instances_:
            raise PerceptionError("nothing to unlearn: the object memory is empty")
        self._fitted = None
        self._thresholds = {}
        return self.instances_.pop()

    @_locked
    def forget(self, label: str) -> int:
        """Remove every instance of ``label``; returns how many there were.

        Raises:
            PerceptionError: No instance has that label.
        """
        kept = [instance for instance in self.instances_ if instance.label != label]
        removed = len(self.instances_) - len(kept)
        if removed == 0:
            raise PerceptionError(f"nothing to forget: no object is called {label!r}")
        self.instances_ = kept
        self._fitted = None
        self._thresholds = {}
        return removed

    @_locked
    def rename_last(self, label: str) -> StoredInstance:
        """Give the most recently learned instance another label.

        Raises:
            PerceptionError: The memory is empty.
        """
        if not self.instances_:
            raise PerceptionError("nothing to rename: the object memory is empty")
        last = self.instances_[-1]
        renamed = replace(last, label=_checked_label(label))
        self.instances_[-1] = renamed
        self._thresholds = {}
        return renamed

    def empty_like(self) -> ObjectMemory:
        """A new, empty memory with the same settings."""
        return ObjectMemory(
            matcher=self.matcher,
            colour_weight=self.colour_weight,
            size_weight=self.size_weight,
            shape_weight=self.shape_weight,
            ratio=self.ratio,
            neighbours=self.neighbours,
            location_features=self.location_features,
            random_state=self.random_state,
            refuse_unknown=self.refuse_unknown,
        )

    @_locked
    def without(self, label: str) -> ObjectMemory:
        """A memory of the same settings that was never taught ``label``: every other instance."""
        memory = self.empty_like()
        for instance in self.instances_:
            if instance.label != label:
                memory.add(instance)
        return memory

    @property
    def labels(self) -> list[str]:
        """The known labels, sorted."""
        return sorted({instance.label for instance in self.instances_})

    # -- recognition ------------------------------------------------------------------------

    @_locked
    def instance_scores(self, observation: Observation) -> NDArray[np.float64]:
        """Score of the observation against each stored instance, averaged over its scans."""
        per_view = [
            self._scores(v.features.descriptors, v.colour, v.size, v.shape)
            for v in observation.views
        ]
        return np.mean(per_view, axis=0) if self.instances_ else np.zeros(0)

    @_locked
    def recognise(self, observation: Observation) -> Recognition:
        """The best label for the observation, with the full ranking and the object's location."""
        if not self.instances_:
            return Recognition(None, 0.0, (), observation.location)
        scores = self.instance_scores(observation)
        ranking = self._label_ranking(scores, np.ones(len(scores), dtype=bool))
        best = int(np.argmax(scores))
        label, score = ranking[0]
        location = self._locate(observation, best)
        runner_up = ranking[1][0] if len(ranking) > 1 else None
        threshold = 0.0
        if self.refuse_unknown:
            instance = self.instances_[best]
            sized = self.size_weight > 0 and _size_agrees(observation, instance)
            shaped = _shape_agrees(observation, instance) if self.shape_weight > 0 else None
            threshold = self.unknown_threshold(label, runner_up, sized, shaped)
        return Recognition(label, score, ranking, location, threshold)

    @_locked
    def unknown_threshold(
        self,
        label: str,
        runner_up: str | None = None,
        size_agrees: bool = False,
        shape_agrees: bool | None = None,
    ) -> float:
        """The score an object needs to be a ``label`` at all, calibrated on the memory.

        From the memory's own score distributions: the *others* are the scores of every other
        label's instances against the label's instances (how well things that are not a
        ``label`` match it; per other label, its best), the *own* the leave-one-out scores of
        the label's instances against its other instances. The threshold is the highest other
        score, leaving out the runner-up and the :data:`UNKNOWN_LOOKALIKES` closest other
        labels, plus :data:`UNKNOWN_MARGIN`; at least a floor set by the geometric cues that
        corroborate the score (:func:`unknown_floor`), never above the lowest own score (a
        taught example must stay known) nor :data:`UNKNOWN_CEILING`.

        Args:
            label: The best label.
            runner_up: The second-best label of the object judged: its own scores against
                ``label`` are left out of the others. An object that looks like both (a new
                cup beside the paint cans of one shape) is one of two *known* categories, a
                question for the ranking ("it might also be a paint can"), not an unknown one.
            size_agrees: Whether the object's size agrees with the label's best instance
                (:data:`SIZE_AGREES`) and size counts in the scores.
            shape_agrees: Whether its shape agrees with that instance's (:data:`SHAPE_AGREES`),
                or None when either shape is unknown or shape does not count.

        Raises:
            PerceptionError: The label is unknown.
        """
        if label not in self._thresholds:
            self._thresholds[label] = self._calibrate(label)
        others, ceiling = self._thresholds[label]
        rest = sorted((s for other, s in others.items() if other != runner_up), reverse=True)
        highest = rest[UNKNOWN_LOOKALIKES] if len(rest) > UNKNOWN_LOOKALIKES else 0.0
        floor = unknown_floor(size_agrees, shape_agrees)
        return float(min(max(highest + UNKNOWN_MARGIN, floor), ceiling))

    def _calibrate(self, label: str) -> tuple[dict[str, float], float]:
        """The best score of each other label against the label, and the threshold's ceiling
        (the lowest own score, at most :data:`UNKNOWN_CEILING`)."""
        members = np.asarray([i.label == label for i in self.instances_])
        if not members.any():
            raise PerceptionError(f"no object is called {label!r}")
        own: list[float] = []
        others: dict[str, float] = {}
        for index, instance in enumerate(self.instances_):
            scores = self._instance_scores(instance)
            mine = members.copy()
            mine[index] = False
            if not mine.any():
                continue
            best = float(scores[mine].max())
            if members[index]:
                own.append(best)
            else:
                others[instance.label] = max(others.get(instance.label, 0.0), best)
        return others, float(min([UNKNOWN_CEILING, *own]))

    @_locked
    def reliability(self, label: str) -> Reliability:
        """Leave-one-out recognition of the label's instances by the rest of the memory.

        Raises:
            PerceptionError: The label is unknown.
        """
        members = [i for i, instance in enumerate(self.instances_) if instance.label == label]
        if not members:
            raise PerceptionError(f"no object is called {label!r}")
        correct, margins = 0, []
        for member in members:
            instance = self.instances_[member]
            others = np.ones(len(self.instances_), dtype=bool)
            others[member] = False
            scores = self._instance_scores(instance)
            ranking = dict(self._label_ranking(scores, others))
            own = ranking.pop(label, 0.0)
            rival = max(ranking.values(), default=0.0)
            correct += int(len(members) > 1 and own > rival)
            margins.append(own - rival)
        return Reliability(label, len(members), correct / len(members), float(np.mean(margins)))

    # -- internals --------------------------------------------------------------------------

    def _matcher(self) -> Matcher:
        """The matcher, fitted to the current instances (rebuilt after any change)."""
        if self._fitted is None:
            matcher: Matcher = (
                IndexedMatcher(self.ratio, self.neighbours, random_state=self.random_state)
                if self.matcher == "indexed"
                else PairwiseMatcher(self.ratio, random_state=self.random_state)
            )
            self._fitted = matcher.fit([i.features.descriptors for i in self.instances_])
        return self._fitted

    def _instance_scores(self, instance: StoredInstance) -> NDArray[np.float64]:
        """A stored instance's scores against every instance (itself included)."""
        features = instance.features.descriptors
        return self._scores(features, instance.colour, instance.size, instance.shape)

    def _scores(
        self,
        descriptors: NDArray[np.uint8],
        colour: NDArray[np.float32],
        size: tuple[float, float] | None = None,
        shape: NDArray[np.float32] | None = None,
    ) -> NDArray[np.float64]:
        """Blended SIFT, colour, size and shape score of one scan against each instance."""
        if not self.instances_:
            return np.zeros(0)
        matched = self._matcher().match_counts(descriptors).astype(np.float64)
        sizes = np.array([len(i.features) for i in self.instances_], dtype=np.float64)
        total = sizes + len(descriptors)
        sift = np.divide(2.0 * matched, total, out=np.zeros_like(total), where=total > 0)
        colours = histogram_intersection(colour, np.stack([i.colour for i in self.instances_]))
        sift_weight = 1.0 - self.colour_weight - self.size_weight - self.shape_weight
        blended = sift_weight * sift + self.colour_weight * colours
        if self.size_weight > 0:
            sizes_alike = size_similarity(size, [i.size for i in self.instances_])
            blended += self.size_weight * sizes_alike
        if self.shape_weight > 0:
            shapes_alike = shape_similarity(shape, [i.shape for i in self.instances_])
            blended += self.shape_weight * shapes_alike
        return blended

    def _label_ranking(
        self, scores: NDArray[np.float64], included: NDArray[np.bool_]
    ) -> tuple[tuple[str, float], ...]:
        """Labels by best instance; each scored by the mean of its leading run of instances."""
        order = [int(i) for i in np.argsort(-scores, kind="stable") if included[i]]
        runs: dict[str, list[float]] = {}
        open_label: str | None = None
        for index in order:
            label = self.instances_[index].label
            if label not in runs:
                runs[label] = []
                open_label = label
            if label == open_label:
                runs[label].append(float(scores[index]))
            else:
                open_label = None
        return tuple((label, float(np.mean(values))) for label, values in runs.items())

    def _locate(self, observation: Observation, instance: int) -> tuple[float, float, float]:
        """Centroid of the perceived keypoints best matching one instance, taken from the scan
        with the most keypoints that has any match."""
        model = self.instances_[instance].features.descriptors
        for view in sorted(observation.views, key=lambda v: -len(v.features)):
            matches = best_matches(
                view.features.descriptors, model, self.location_features, self.ratio
            )
            centroid = view.features.centroid(matches)
            if centroid is not None:
                return centroid
        return observation.location


def _size_agrees(observation: Observation, instance: StoredInstance) -> bool:
    """Whether the observation's size agrees with the instance's (mean over its scans)."""
    alike = [size_similarity(view.size, [instance.size])[0] for view in observation.views]
    return float(np.mean(alike)) >= SIZE_AGREES


def _shape_agrees(observation: Observation, instance: StoredInstance) -> bool | None:
    """Whether the observation's shape agrees with the instance's (mean over its scans with a
    descriptor), or None when either is unknown."""
    shapes = [view.shape for view in observation.views if view.shape is not None]
    if instance.shape is None or not shapes:
        return None
    alike = shape_similarity(instance.shape, shapes)
    return float(np.mean(alike)) >= SHAPE_AGREES


def unknown_floor(size_agrees: bool, shape_agrees: bool | None) -> float:
    """The least score an object needs, by the geometric cues that agree with the label's best
    instance: :data:`UNKNOWN_GEOMETRY_FLOOR` when size and shape agree,
    :data:`UNKNOWN_SIZE_FLOOR` when size agrees and no shape is known,
    :data:`UNKNOWN_UNLIKE_FLOOR` when neither agrees, else (one of two agrees, or no shape is
    known and the size disagrees) :data:`UNKNOWN_FLOOR`."""
    if size_agrees:
        if shape_agrees is None:
            return UNKNOWN_SIZE_FLOOR
        return UNKNOWN_GEOMETRY_FLOOR if shape_agrees else UNKNOWN_FLOOR
    return UNKNOWN_UNLIKE_FLOOR if shape_agrees is False else UNKNOWN_FLOOR


def _checked_label(label: str) -> str:
    """The label stripped of surrounding space; an empty label is an error."""
    cleaned = label.strip()
    if not cleaned:
        raise PerceptionError("an object label must not be empty")
    return cleaned
