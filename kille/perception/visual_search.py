"""Visual searches steered by language: start one, add constraints word by word, read its tokens.

The search manager is the paper's interface between language and vision: ``start_search`` returns
an id, ``add_constraint`` routes a word to the processor that advertises it (a saliency operator
for adjectives and locations, the cluster detector for nouns), ``add_relation`` relates the search
to a landmark search, ``process`` runs every search on a frame and ``tokens`` returns the tracked
objects that satisfy the search, with their confidences. Several searches run side by side.

With attention, the maps of a search's operators are multiplied and the segmentation grows the
most salient cluster first; without, clusters come in row order from the top of the image and are
checked in a random order. Every token records the thread's CPU time from the start of the frame's
processing until it was judged, so the time to find a referent can be compared between the modes.
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.learned_nouns import LearnedNounOperator, NounRecogniser
from kille.perception.relation_constraints import relation_confidence, support_confidence
from kille.perception.saliency import (
    AnyOfSaliency,
    FrameContext,
    LocationSaliency,
    SaliencyOperator,
    combined_saliency,
)
from kille.perception.search_config import SearchConfig
from kille.perception.seeded_segmentation import SeededSegmenter
from kille.perception.segment import SegmentedObject, segment_from_mask
from kille.perception.tabletop import PreparedFrame, TabletopSegmenter
from kille.perception.tracking import Tracker, overlap

FOUND = "found"
NOT_FOUND = "not-found"
AMBIGUOUS = "ambiguous"


def referent_outcome(quantifier: str, count: int) -> str:
    """What a determiner makes of ``count`` matching objects.

    Existentials (a, any, some) need at least one, referentials (the, and demonstratives) exactly
    one, universals (all, every, each) accept any number but none.

    Returns:
        ``found``, ``not-found`` or ``ambiguous``.
    """
    if count == 0:
        return NOT_FOUND
    if quantifier in ("referential", "demonstrative") and count > 1:
        return AMBIGUOUS
    return FOUND


@dataclass(frozen=True, eq=False)
class SearchToken:
    """One object a search judged in a frame.

    Attributes:
        track: The tracker's id for the object (stable across frames while it overlaps).
        segment: The segmented object.
        confidences: Word (or ``relation(sN)``) → graded confidence in [0, 1].
        satisfied: Every confidence reached the threshold and every word had a processor.
        order: 1-based position in which the search judged the object in this frame.
        seconds: CPU seconds from the start of the search's processing of the frame (saliency,
            clustering, judging; the support plane is found beforehand) until it was judged.
        label: The scene's id of the object when the frame carries ground truth, else None.
    """

    track: int
    segment: SegmentedObject
    confidences: Mapping[str, float]
    satisfied: bool
    order: int
    seconds: float
    label: str | None = None

    @property
    def confidence(self) -> float:
        """The weakest confidence (1 without constraints)."""
        return min(self.confidences.values(), default=1.0)

    @property
    def name(self) -> str:
        """The scene id when known, else ``track-N``."""
        return self.label if self.label is not None else f"track-{self.track}"


@dataclass(frozen=True)
class SearchConstraints:
    """The words of a search: its modifiers in order, its noun, its (relation, landmark) pairs."""

    words: tuple[str, ...]
    noun: str | None
    relations: tuple[tuple[str, int], ...]


@dataclass
class _Search:
    id: int
    operators: list[SaliencyOperator] = field(default_factory=list)
    words: list[str] = field(default_factory=list)
    noun: str | None = None
    noun_operator: SaliencyOperator | None = None
    support: bool = False
    relations: list[tuple[str, int]] = field(default_factory=list)
    unsupported: list[str] = field(default_factory=list)
    tracker: Tracker = field(default_factory=Tracker)
    judged: tuple[SearchToken, ...] = ()
    relative: bool = False

    @property
    def all_operators(self) -> list[SaliencyOperator]:
        """The modifiers' operators and a taught noun's."""
        noun = [] if self.noun_operator is None else [self.noun_operator]
        return [*self.operators, *noun]


class SearchManager:
    """Runs visual searches on frames.

    Args:
        config: Routing table and settings (the packaged configuration by default).
        attention: Seed the segmentation with the searches' saliency (False: row order, random
            checking order).
        random_state: Seed of the checking order without attention.
        learned: Nouns the tutor taught (:mod:`kille.perception.learned_nouns`), checked by
            recognition; without, only the configuration's generic nouns are known.
    """

    def __init__(
        self,
        config: SearchConfig | None = None,
        attention: bool = True,
        random_state: int | None = 0,
        learned: NounRecogniser | None = None,
    ) -> None:
        self.config = config if config is not None else SearchConfig.default()
        self.attention = attention
        self.learned = learned
        self._rng = np.random.default_rng(random_state)
        self._segmenter = SeededSegmenter(TabletopSegmenter(**self.config.segmentation))
        self._searches: dict[int, _Search] = {}
        self._next_id = 1
        self._preparation_seconds = 0.0
        self._context: FrameContext | None = None

    def fresh_copy(self) -> SearchManager:
        """A manager with the same configuration, mode, taught nouns and segmenter (its kept
        support plane), and no searches."""
        seed = int(self._rng.integers(2**31))
        copy = SearchManager(self.config, self.attention, seed, self.learned)
        copy._segmenter = self._segmenter  # the same camera: the support plane found holds
        return copy

    @property
    def segmenter(self) -> SeededSegmenter:
        """The segmenter (shared with the copies: views of a frame share its work)."""
        return self._segmenter

    @property
    def searches(self) -> tuple[int, ...]:
        """The ids of the searches that have not ended."""
        return tuple(self._searches)

    def start_search(self, relative: bool = False) -> int:
        """Start a new search (it finds every object until constrained); return its id.

        Args:
            relative: Location words relative to the other candidates ("the one on the left",
                the grounder's choice for definite references); False: the image position, as
                the saliency operator gives it ("is there an object on the left?").
        """
        search_id = self._next_id
        self._next_id += 1
        self._searches[search_id] = _Search(search_id, relative=relative)
        return search_id

    def relative(self, search_id: int) -> bool:
        """Whether the search's location words are relative to the other candidates."""
        return self._search(search_id).relative

    def add_constraint(self, search_id: int, word: str) -> bool:
        """Narrow the search by a word (red, left, tall, horizontal, or a noun such as object).

        A noun replaces the search's earlier noun (the head noun replaces the placeholder).

        Returns:
            False when no processor advertises the word: the search then satisfies nothing, and
            :meth:`unsupported` names the word.
        """
        search = self._search(search_id)
        if word in self.config.operators:
            search.operators.append(self.config.operators[word]())
            search.words.append(word)
            return True
        if word in self.config.nouns or word in self.config.surfaces or self._taught(word):
            self.set_type(search_id, word)
            return True
        search.unsupported.append(word)
        return False

    def add_alternatives(self, search_id: int, words: Sequence[str]) -> bool:
        """Narrow the search by any of several words ("red or blue"): the best one counts.

        Returns:
            False when a word has no processor (see :meth:`unsupported`).
        """
        search = self._search(search_id)
        missing = [word for word in words if word not in self.config.operators]
        if missing:
            search.unsupported.extend(missing)
            return False
        operator = AnyOfSaliency(tuple(self.config.operators[word]() for word in words))
        search.operators.append(operator)
        search.words.append(operator.word)
        return True

    def set_type(self, search_id: int, noun: str) -> bool:
        """Set the search's noun (replacing the earlier one); False if no detector handles it."""
        search = self._search(search_id)
        if search.noun is not None and search.noun in search.unsupported:
            search.unsupported.remove(search.noun)
        search.noun = noun
        search.noun_operator = None
        search.support = noun in self.config.surfaces
        if noun in self.config.nouns or search.support:
            return True
        if self.learned is not None and self._taught(noun):
            search.noun_operator = LearnedNounOperator(noun, self.learned)
            return True
        search.unsupported.append(noun)
        return False

    def _taught(self, noun: str) -> bool:
        return self.learned is not None and self.learned.knows(noun)

    def add_relation(self, search_id: int, relation: str, landmark: int) -> bool:
        """Require the search's objects to stand in ``relation`` to an object of ``landmark``.

        Returns:
            False when no processor advertises the relation (see :meth:`unsupported`).
        """
        search = self._search(search_id)
        self._search(landmark)
        if relation not in self.config.relations.words:
            search.unsupported.append(relation)
            return False
        search.relations.append((relation, landmark))
        return True

    def constraints(self, search_id: int) -> SearchConstraints:
        """What the search looks for so far."""
        search = self._search(search_id)
        return SearchConstraints(tuple(search.words), search.noun, tuple(search.relations))

    def unsupported(self, search_id: int) -> tuple[str, ...]:
        """The words of the search that no processor handles."""
        return tuple(self._search(search_id).unsupported)

    def end_search(self, search_id: int) -> None:
        """Stop the search and forget it."""
        self._search(search_id)
        del self._searches[search_id]

    @property
    def preparation_seconds(self) -> float:
        """CPU seconds the last :meth:`process` spent preparing the frame (support plane, points
        above it); not counted in the tokens' times, as all searches share it."""
        return self._preparation_seconds

    def rank_words(self, token: SearchToken, processor: str) -> list[tuple[str, float]]:
        """The words a processor advertises, by their confidence for a token of the last frame
        (best first): what colour is it?

        Raises:
            PerceptionError: No frame was processed yet.
        """
        context = self._context  # the last frame's, with what its searches computed
        if context is None:
            raise PerceptionError("no frame processed yet")
        words = [w for w in self.config.operators if self.config.processor_of(w) == processor]
        ranked = [(w, self.config.operators[w]().confidence(context, token.segment)) for w in words]
        return sorted(ranked, key=lambda pair: -pair[1])

    def process(
        self, frame: RGBDFrame, pinned: Mapping[int, SegmentedObject] | None = None
    ) -> None:
        """Run every search on the frame, then judge their relations to each other's tokens.

        Args:
            frame: The frame.
            pinned: Searches (by id) that judge one given object of the frame only, instead of
                every object on the table: the object in focus for "this" and "it"
                (:class:`~kille.agent.grounding.Grounder`).
        """
        pinned = pinned or {}
        start = time.thread_time()
        prepared = self._segmenter.prepare(frame)
        self._preparation_seconds = time.thread_time() - start
        context = FrameContext(frame, prepared.plane, prepared.stride, prepared.above)
        self._context = context
        for search in self._searches.values():
            search.judged = self._judge_frame(search, context, prepared, pinned.get(search.id))
        for search in reversed(list(self._searches.values())):  # landmarks open later
            if search.relations:
                search.judged = tuple(
                    self._with_relations(search, t, context) for t in search.judged
                )

    def tokens(self, search_id: int) -> tuple[SearchToken, ...]:
        """The objects of the last processed frame that satisfy the search, in the order found."""
        return tuple(t for t in self._search(search_id).judged if t.satisfied)

    def judged(self, search_id: int) -> tuple[SearchToken, ...]:
        """Every object the search judged in the last frame, satisfying or not, in order."""
        return self._search(search_id).judged

    def _search(self, search_id: int) -> _Search:
        try:
            return self._searches[search_id]
        except KeyError:
            message = f"no visual search {search_id} (it ended or never started)"
            raise PerceptionError(message) from None

    def _segments(
        self,
        search: _Search,
        context: FrameContext,
        prepared: PreparedFrame,
        pinned: SegmentedObject | None = None,
    ) -> Iterator[SegmentedObject]:
        """The search's objects in the order they are judged (the support alone for a search
        for the table, the pinned object alone for a pinned search)."""
        if pinned is not None:
            yield pinned
            return
        if search.support:
            yield support_segment(prepared)
            return
        if not self.attention:
            found = list(self._segmenter.segments(prepared))
            for index in self._rng.permutation(len(found)):
                yield found[int(index)]
            return
        saliency = combined_saliency(search.all_operators, context)
        yield from self._segmenter.segments(prepared, saliency)

    def _judge_frame(
        self,
        search: _Search,
        context: FrameContext,
        prepared: PreparedFrame,
        pinned: SegmentedObject | None = None,
    ) -> tuple[SearchToken, ...]:
        start = time.thread_time()
        judged: list[tuple[SegmentedObject, dict[str, float], float]] = []
        for segment in self._segments(search, context, prepared, pinned):
            confidences = {op.word: op.confidence(context, segment) for op in search.all_operators}
            judged.append((segment, confidences, time.thread_time() - start))
        self._relative_locations(search, context, judged)
        tracks = search.tracker.update([segment for segment, _, _ in judged])
        return tuple(
            SearchToken(
                track.id,
                segment,
                confidences,
                self._satisfies(search, confidences),
                order,
                seconds,
                None if search.support else ground_truth_label(context.frame, segment),
            )
            for order, (track, (segment, confidences, seconds)) in enumerate(
                zip(tracks, judged, strict=True), start=1
            )
        )

    def _relative_locations(
        self,
        search: _Search,
        context: FrameContext,
        judged: list[tuple[SegmentedObject, dict[str, float], float]],
    ) -> None:
        """Location words relative to the others (the grounding paper's "relative location"):
        among the objects that satisfy the search's other words, when two or more do, positions
        are measured from the leftmost to the rightmost and from the
        topmost to the bottommost of them, so "the left one" is the leftmost candidate and "the
        one in the middle" the middle one wherever they stand in the image (up and down in the
        image for the middle: :data:`CENTRE_WORDS`). Along a direction in which the candidates
        do not spread (less than :data:`LEAST_SPREAD` of the image), and for a single candidate,
        the image position counts."""
        located = [op for op in search.operators if isinstance(op, LocationSaliency)]
        if not search.relative or not located or len(judged) < 2:
            return
        words = {op.word for op in located}
        threshold = self.config.threshold_of
        candidates = [
            (segment, confidences)
            for segment, confidences, _ in judged
            if all(v >= threshold(w) for w, v in confidences.items() if w not in words)
        ]
        if len(candidates) < 2:
            return
        places = [located[0].centroid(context, segment) for segment, _ in candidates]
        relative = list(zip(*(_spread(axis) for axis in zip(*places, strict=True)), strict=True))
        for op in located:
            centre = op.word in CENTRE_WORDS
            for (_, confidences), (across, down), (_, image_down) in zip(
                candidates, relative, places, strict=True
            ):
                confidences[op.word] = op.value_at(across, image_down if centre else down)

    def _satisfies(self, search: _Search, confidences: Mapping[str, float]) -> bool:
        if search.unsupported:
            return False
        threshold = self.config.threshold_of
        return all(value >= threshold(word) for word, value in confidences.items())

    def _with_relations(
        self, search: _Search, token: SearchToken, context: FrameContext
    ) -> SearchToken:
        confidences = dict(token.confidences)
        plane = context.plane
        points = context.points[context.members(token.segment)]
        for relation, landmark_id in search.relations:
            if self._search(landmark_id).support:
                value = (
                    support_confidence(relation, points, plane) if self.tokens(landmark_id) else 0.0
                )
                confidences[f"{relation}(s{landmark_id})"] = value
                continue
            landmarks = [
                other
                for other in self.tokens(landmark_id)
                if overlap(other.segment.mask, token.segment.mask) <= 0.5
            ]
            confidences[f"{relation}(s{landmark_id})"] = max(
                (
                    relation_confidence(
                        relation,
                        points,
                        context.points[context.members(other.segment)],
                        plane,
                        self.config.relations,
                    )
                    for other in landmarks
                ),
                default=0.0,
            )
        return SearchToken(
            token.track,
            token.segment,
            confidences,
            self._satisfies(search, confidences),
            token.order,
            token.seconds,
            token.label,
        )


CENTRE_WORDS = frozenset({"centre", "middle"})
"""Location words measured across among the objects, and up and down in the image (the objects
on a table stand at different depths, so their rows differ: the middle one is not the one whose
row is in the middle)."""
LEAST_SPREAD = 0.05
"""The least spread of the candidates' positions (a fraction of the image) along a direction for
location words to be measured among them there."""


def _spread(values: Sequence[float]) -> list[float]:
    """Positions rescaled from their least (0) to their greatest (1); as they are when they
    spread less than :data:`LEAST_SPREAD`."""
    low, high = min(values), max(values)
    if high - low < LEAST_SPREAD:
        return list(values)
    return [(value - low) / (high - low) for value in values]


def support_segment(prepared: PreparedFrame) -> SegmentedObject:
    """The support surface as a segment: the pixels within the plane threshold of it."""
    frame = prepared.frame
    points = frame.points().reshape(-1, 3)
    usable = np.isfinite(points).all(axis=1)
    mask = np.zeros(len(points), dtype=bool)
    distances = prepared.plane.distances(points[usable])
    mask[usable] = np.abs(distances) <= prepared.plane_threshold
    return segment_from_mask(frame, mask.reshape(frame.shape), -1)


def ground_truth_label(frame: RGBDFrame, segment: SegmentedObject) -> str | None:
    """The scene id covering most of the segment's pixels, when the frame has ground truth."""
    labels = frame.ground_truth.get("labels")
    ids = frame.ground_truth.get("label_ids")
    if not isinstance(labels, np.ndarray) or not isinstance(ids, tuple):
        return None
    values = labels[segment.mask]
    values = values[values > 0]
    if values.size == 0:
        return None
    return str(ids[int(np.bincount(values).argmax()) - 1])
