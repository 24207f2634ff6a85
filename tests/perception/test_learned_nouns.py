"""Taught nouns as visual-search words: objects are found by what the object memory calls them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kille.backends.registry import open_backend
from kille.frame import RGBDFrame
from kille.perception.learned_nouns import LearnedNounOperator, LearnedNouns
from kille.perception.perceiver import Perception
from kille.perception.saliency import FrameContext
from kille.perception.seeded_segmentation import SeededSegmenter
from kille.perception.visual_search import SearchManager


@pytest.fixture(scope="module")
def taught() -> tuple[Perception, RGBDFrame]:
    """A perception taught a cup, an apple and a paint can, and a frame of the table with them on
    it (an untaught paint can, a grey cylinder of the cup's form, would be a second cup to a
    memory of one cup: docs/visual-search.md)."""
    perception = Perception()
    with open_backend("synthetic:tabletop") as backend:
        for item, label in (("cup-1", "cup"), ("apple-1", "apple"), ("paint-can-1", "paint can")):
            backend.show(item)  # type: ignore[attr-defined]
            perception.learn(label, perception.observe([backend.read() for _ in range(3)]))
        backend.show(None)  # type: ignore[attr-defined]
        return perception, backend.read()


def found(manager: SearchManager, frame: RGBDFrame, *words: str) -> list[str | None]:
    """The scene ids of the objects a search for ``words`` (the last one the noun) finds."""
    search = manager.start_search()
    for word in words[:-1]:
        manager.add_constraint(search, word)
    manager.set_type(search, words[-1])
    manager.process(frame)
    labels = [token.label for token in manager.tokens(search)]
    manager.end_search(search)
    return labels


def test_taught_nouns_find_their_objects(taught: tuple[Perception, RGBDFrame]) -> None:
    perception, frame = taught
    manager = SearchManager(learned=LearnedNouns(perception))
    assert found(manager, frame, "cup") == ["cup-1"]
    assert found(manager, frame, "apple") == ["apple-1"]
    assert found(manager, frame, "red", "apple") == ["apple-1"]
    assert found(manager, frame, "blue", "apple") == []
    assert len(found(manager, frame, "object")) > 2


def test_untaught_nouns_stay_unsupported(taught: tuple[Perception, RGBDFrame]) -> None:
    perception, _ = taught
    manager = SearchManager(learned=LearnedNouns(perception))
    search = manager.start_search()
    assert not manager.set_type(search, "teddy")
    assert manager.unsupported(search) == ("teddy",)
    assert manager.set_type(search, "cup") and manager.unsupported(search) == ()
    without = SearchManager()
    assert not without.set_type(without.start_search(), "cup")


def test_learning_and_forgetting_count_at_once(
    taught: tuple[Perception, RGBDFrame], tmp_path: Path
) -> None:
    perception, frame = taught
    perception.save(tmp_path)
    copy = Perception().load(tmp_path)
    manager = SearchManager(learned=LearnedNouns(copy))
    assert found(manager, frame, "cup") == ["cup-1"]
    copy.forget("cup")
    search = manager.start_search()
    assert not manager.set_type(search, "cup")


def test_an_object_is_a_noun_only_when_it_scores_enough(
    taught: tuple[Perception, RGBDFrame],
) -> None:
    perception, frame = taught
    strict = SearchManager(learned=LearnedNouns(perception, min_score=1.0))
    assert found(strict, frame, "cup") == []
    manager = SearchManager(learned=LearnedNouns(perception))
    search = manager.start_search()
    manager.set_type(search, "cup")
    manager.process(frame)
    confidences = {t.label: t.confidences["cup"] for t in manager.judged(search)}
    assert confidences["cup-1"] >= 0.5 > confidences["apple-1"]
    assert all(0.0 <= value <= 1.0 for value in confidences.values())


def test_the_saliency_of_a_noun_is_its_colours(taught: tuple[Perception, RGBDFrame]) -> None:
    perception, frame = taught
    nouns = LearnedNouns(perception)
    prepared = SeededSegmenter().prepare(frame)
    context = FrameContext(frame, prepared.plane, prepared.stride, prepared.above)
    saliency = LearnedNounOperator("apple", nouns).saliency(context)
    labels, ids = frame.ground_truth["labels"], frame.ground_truth["label_ids"]
    apple = labels == ids.index("apple-1") + 1
    cup = labels == ids.index("cup-1") + 1
    assert saliency.shape == frame.shape and 0.0 <= saliency.min() and saliency.max() <= 1.0
    assert float(np.mean(saliency[apple])) > 2 * float(np.mean(saliency[cup]))
