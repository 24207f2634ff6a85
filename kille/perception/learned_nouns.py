"""Taught nouns as visual-search words: an object is a "cup" when the object memory would call it
one.

The cluster detector knows generic nouns only ("object", "thing"); a noun the tutor taught is
checked by recognising each candidate object against the object memory (SIFT and colour, as
"What is this?" is answered). Its saliency map back-projects the colour histograms of the
label's instances, so with attention the objects of the taught colours are grown first.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.frame import RGBDFrame
from kille.perception.colour import grey_world_gains
from kille.perception.observation import Observation
from kille.perception.perceiver import Perception
from kille.perception.saliency import FloatMap, FrameContext
from kille.perception.segment import SegmentedObject

MIN_SCORE = 0.18
"""The recognition score below which an object is not called by a taught noun (it is unknown).
On the bundled scene the right label of an object on the table scores 0.19–0.57, the best wrong
one 0.11–0.21."""


class NounRecogniser(Protocol):
    """What a search needs to check taught nouns (here from a local memory; the distributed
    dialogue node asks the perception node, :mod:`kille.net.noun_ranking`)."""

    @property
    def min_score(self) -> float:
        """See :data:`MIN_SCORE`."""
        ...

    def knows(self, noun: str) -> bool:
        """Whether ``noun`` was taught."""
        ...

    def ranking(self, context: FrameContext, segment: SegmentedObject) -> dict[str, float]:
        """Every taught label's recognition score for the segment."""
        ...

    def colour_likelihood(self, noun: str, context: FrameContext) -> FloatMap:
        """Per region point in [0, 1]: how typical its colour is of ``noun``."""
        ...


class LearnedNouns:
    """The nouns a perception's object memory was taught, for
    :class:`~kille.perception.visual_search.SearchManager`.

    Args:
        perception: Whose memory names the objects (read anew at every use: learning counts at
            once).
        min_score: See :data:`MIN_SCORE`.
    """

    def __init__(self, perception: Perception, min_score: float = MIN_SCORE) -> None:
        self.perception = perception
        self.min_score = min_score

    def knows(self, noun: str) -> bool:
        """Whether the memory has an instance called ``noun``."""
        return any(instance.label == noun for instance in self.perception.memory.instances_)

    def ranking(self, context: FrameContext, segment: SegmentedObject) -> dict[str, float]:
        """Every known label's score for the segment (recognised once per frame and object)."""
        key = ("learned-nouns", segment.box, segment.pixel_count)
        if key not in context.memo:
            context.memo[key] = self.scores(context.frame, segment)
        ranking: dict[str, float] = context.memo[key]
        return ranking

    def scores(self, frame: RGBDFrame, segment: SegmentedObject) -> dict[str, float]:
        """Every known label's score for one segmented object of one frame, best first."""
        view = self.perception.observer.view(frame, segment)
        return dict(self.perception.memory.recognise(Observation((view,))).ranking)

    def colour_likelihood(self, noun: str, context: FrameContext) -> FloatMap:
        """Per region point in [0, 1]: how common its hue and saturation are on the instances
        called ``noun`` (their mean histogram, scaled to a maximum of 1)."""
        memory, observer = self.perception.memory, self.perception.observer
        histograms = [i.colour for i in memory.instances_ if i.label == noun]
        if not histograms or context.rows.size == 0:
            return np.zeros(context.rows.size, dtype=np.float32)
        mean = np.mean(histograms, axis=0).reshape(observer.hue_bins, observer.saturation_bins)
        peak = float(mean.max())
        if peak <= 0:
            return np.zeros(context.rows.size, dtype=np.float32)
        rgb = _balanced_points(context)
        hsv = cv2.cvtColor(np.ascontiguousarray(rgb[:, None, :]), cv2.COLOR_RGB2HSV)[:, 0, :]
        hue_bins, saturation_bins = observer.hue_bins, observer.saturation_bins
        hue = np.minimum(hsv[:, 0].astype(np.intp) * hue_bins // 180, hue_bins - 1)
        saturation = hsv[:, 1].astype(np.intp) * saturation_bins // 256
        result: FloatMap = (mean[hue, saturation] / peak).astype(np.float32)
        return result


def _balanced_points(context: FrameContext) -> NDArray[np.uint8]:
    """The region's points in the frame's colours after the grey-world white-balance correction
    of what lies around them, as the instances' histograms were made
    (:func:`~kille.perception.colour.balanced_histogram`)."""
    frame, stride = context.frame.rgb, context.stride
    sampled = frame[::stride, ::stride]
    marked = np.zeros(sampled.shape[:2], dtype=bool)
    marked[context.rows, context.columns] = True
    region = marked.repeat(stride, axis=0).repeat(stride, axis=1)
    region = region[: frame.shape[0], : frame.shape[1]]
    points = sampled[context.rows, context.columns]
    return np.clip(points * grey_world_gains(frame, region), 0, 255).astype(np.uint8)


@dataclass(frozen=True)
class LearnedNounOperator:
    """A taught noun as a search operator (see :class:`LearnedNouns`).

    Attributes:
        word: The noun.
        nouns: Who knows the taught nouns.
    """

    word: str
    nouns: NounRecogniser

    def saliency(self, context: FrameContext) -> FloatMap:
        """The back-projected colour histograms of the noun's instances."""
        return context.to_map(self.nouns.colour_likelihood(self.word, context))

    def confidence(self, context: FrameContext, segment: SegmentedObject) -> float:
        """In [0, 1], at least 0.5 exactly when the noun is the object's best label and scores at
        least ``min_score``: the smaller of own / (own + best rival) and own / (2 min_score)."""
        ranking = self.nouns.ranking(context, segment)
        own = ranking.get(self.word, 0.0)
        if own <= 0:
            return 0.0
        rival = max((score for label, score in ranking.items() if label != self.word), default=0.0)
        return float(min(own / (own + rival), own / (2 * self.nouns.min_score), 1.0))
