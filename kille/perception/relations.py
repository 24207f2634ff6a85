"""Spatial relations: the target's position relative to the landmark's, classified by a linear SVC.

As in the paper, the target's centroid minus the landmark's (x across, y down, z away from the
camera, metres) describes the arrangement, the classes are the tutor's descriptions ("to the left
of", "behind", "near", ...) and the model is retrained whenever an example arrives. Beyond the
paper, the offset's length is a fourth feature: topological descriptions ("near", "close to")
depend on distance, which no linear function of the offset alone can express. Probabilities
are the softmax of the linear SVC's decision values (a sigmoid with two descriptions); with a
single description known it gets probability 1. Features are centred and scaled before the SVC,
each by its spread over the examples but never by less than :data:`MIN_SCALE`: with a few examples
a dimension the tutor did not vary (1 mm of height between two objects side by side) would
otherwise be blown up until the noise of the next observation decides the description.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Self

import numpy as np
from numpy.typing import NDArray
from sklearn.svm import LinearSVC

from kille.errors import PerceptionError

DESCRIPTIONS = ("to the left of", "to the right of", "in front of", "behind", "near", "close to")
"""The paper's six descriptions (any other string is a description too)."""

Point = tuple[float, float, float]

MIN_SCALE = 0.05
"""Metres: the least spread a feature is scaled by (below it, a spread is observation noise)."""


@dataclass(frozen=True)
class RelationExample:
    """One taught relation: ``description`` holds for a target at ``offset`` from the landmark.

    Attributes:
        description: What the tutor said, e.g. "to the left of".
        offset: Target centroid minus landmark centroid (x, y, z), metres.
    """

    description: str
    offset: Point


def relative_offset(target: Point, landmark: Point) -> Point:
    """The target's position in a frame centred on the landmark."""
    x, y, z = (float(t) - float(m) for t, m in zip(target, landmark, strict=True))
    return (x, y, z)


class RelationClassifier:
    """Linear SVC over relative offsets and their lengths, with a probability per description.

    Args:
        C: Inverse regularisation strength of the linear SVC.
        sharpness: Scale of the decision values before the softmax (higher: more confident).
        random_state: Seed of the SVC's coordinate descent.
    """

    def __init__(self, C: float = 1.0, sharpness: float = 2.0, random_state: int = 0) -> None:
        self.C = C
        self.sharpness = sharpness
        self.random_state = random_state

    def fit(
        self, offsets: NDArray[np.floating] | Sequence[Point], descriptions: Sequence[str]
    ) -> Self:
        """Train on offsets (N×3) labelled with descriptions.

        Raises:
            PerceptionError: No examples, or offsets and descriptions of different lengths.
        """
        features = _features(offsets)
        if len(features) == 0 or len(features) != len(descriptions):
            raise PerceptionError(
                f"relations need examples: {len(features)} offsets,"
                f" {len(descriptions)} descriptions"
            )
        self.classes_ = np.array(sorted(set(descriptions)))
        self.shift_ = features.mean(axis=0)
        self.scale_ = np.maximum(features.std(axis=0), MIN_SCALE)
        self.model_: LinearSVC | None = None
        if len(self.classes_) > 1:
            self.model_ = LinearSVC(C=self.C, random_state=self.random_state).fit(
                self._scaled(features), np.asarray(descriptions)
            )
        return self

    def _scaled(self, features: NDArray[np.float64]) -> NDArray[np.float64]:
        scaled: NDArray[np.float64] = (features - self.shift_) / self.scale_
        return scaled

    def predict_proba(self, offsets: NDArray[np.floating] | Sequence[Point]) -> NDArray[np.float64]:
        """N×K probabilities, columns in the order of ``classes_``."""
        if not hasattr(self, "classes_"):
            raise PerceptionError("the relation classifier has not been fitted")
        features = _features(offsets)
        if self.model_ is None:
            return np.ones((len(features), 1))
        decision = np.asarray(
            self.model_.decision_function(self._scaled(features)), dtype=np.float64
        )
        if decision.ndim == 1:
            decision = np.stack([-decision, decision], axis=1) / 2.0
        logits = self.sharpness * decision
        logits -= logits.max(axis=1, keepdims=True)
        weights = np.exp(logits)
        result: NDArray[np.float64] = weights / weights.sum(axis=1, keepdims=True)
        return result


def _features(offsets: NDArray[np.floating] | Sequence[Point]) -> NDArray[np.float64]:
    """N×4: each offset (x, y, z) followed by its length."""
    points = np.asarray(offsets, dtype=np.float64).reshape(-1, 3)
    return np.column_stack([points, np.linalg.norm(points, axis=1)])


class RelationModel:
    """The taught relations: examples that arrive one by one, and the classifier refitted on them.

    Args:
        C: Passed to :class:`RelationClassifier`.
        sharpness: Passed to :class:`RelationClassifier`.
        random_state: Passed to :class:`RelationClassifier`.
    """

    def __init__(self, C: float = 1.0, sharpness: float = 2.0, random_state: int = 0) -> None:
        self.C = C
        self.sharpness = sharpness
        self.random_state = random_state
        self.examples_: list[RelationExample] = []
        self.classifier_: RelationClassifier | None = None

    def fit(self, examples: Sequence[RelationExample]) -> Self:
        """Replace the examples and refit."""
        self.examples_ = list(examples)
        self.classifier_ = None
        if self.examples_:
            self.classifier_ = RelationClassifier(self.C, self.sharpness, self.random_state).fit(
                [e.offset for e in self.examples_], [e.description for e in self.examples_]
            )
        return self

    def learn(self, description: str, target: Point, landmark: Point) -> RelationExample:
        """Add one example (target and landmark centroids) and refit."""
        cleaned = description.strip()
        if not cleaned:
            raise PerceptionError("a relation description must not be empty")
        example = RelationExample(cleaned, relative_offset(target, landmark))
        self.fit([*self.examples_, example])
        return example

    def describe(self, target: Point, landmark: Point) -> dict[str, float]:
        """Probability of each known description for the target relative to the landmark, most
        probable first (empty when nothing has been taught)."""
        if self.classifier_ is None:
            return {}
        probabilities = self.classifier_.predict_proba([relative_offset(target, landmark)])[0]
        order = np.argsort(-probabilities, kind="stable")
        return {str(self.classifier_.classes_[i]): float(probabilities[i]) for i in order}
