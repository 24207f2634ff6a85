"""The search manager: several searches, routing, relations, tracking, determiner outcomes."""

from __future__ import annotations

import pytest
from search_scenes import scene_frame

from kille.errors import PerceptionError
from kille.perception.seeded_segmentation import SeededSegmenter
from kille.perception.visual_search import (
    AMBIGUOUS,
    FOUND,
    NOT_FOUND,
    SearchConstraints,
    SearchManager,
    referent_outcome,
)


def labels(manager: SearchManager, search: int) -> list[str | None]:
    return [token.label for token in manager.tokens(search)]


def test_searches_run_side_by_side() -> None:
    manager = SearchManager()
    red, blue, anything = manager.start_search(), manager.start_search(), manager.start_search()
    assert len({red, blue, anything}) == 3
    manager.add_constraint(red, "red")
    manager.add_constraint(blue, "blue")
    manager.add_constraint(anything, "object")
    manager.process(scene_frame())
    assert labels(manager, red) == ["red-box"]
    assert labels(manager, blue) == ["blue-box"]
    assert len(labels(manager, anything)) == 4


def test_constraints_accumulate() -> None:
    manager = SearchManager()
    search = manager.start_search()
    manager.add_constraint(search, "short")
    manager.process(scene_frame())
    assert len(manager.tokens(search)) == 3
    manager.add_constraint(search, "left")
    manager.process(scene_frame())
    (token,) = manager.tokens(search)
    assert token.label == "red-box" and set(token.confidences) == {"short", "left"}
    assert token.confidence == min(token.confidences.values())
    assert manager.constraints(search) == SearchConstraints(("short", "left"), None, ())


def test_rank_words_orders_a_processors_words_for_a_token() -> None:
    manager = SearchManager()
    search = manager.start_search()
    manager.add_constraint(search, "tall")
    manager.process(scene_frame())
    (tall,) = manager.tokens(search)
    ranked = manager.rank_words(tall, "colour")
    assert ranked[0][0] == "green"
    assert [c for _, c in ranked] == sorted((c for _, c in ranked), reverse=True)
    assert manager.rank_words(tall, "height")[0][0] == "tall"
    with pytest.raises(PerceptionError, match="no frame"):
        SearchManager().rank_words(tall, "colour")


def test_word_without_processor_satisfies_nothing_and_is_named() -> None:
    manager = SearchManager()
    search = manager.start_search()
    assert not manager.add_constraint(search, "sparkly")
    manager.process(scene_frame())
    assert manager.tokens(search) == ()
    assert manager.unsupported(search) == ("sparkly",)


def test_head_noun_replaces_the_earlier_noun() -> None:
    manager = SearchManager()
    search = manager.start_search()
    assert not manager.set_type(search, "zorp")
    assert manager.unsupported(search) == ("zorp",)
    assert manager.set_type(search, "object")
    assert manager.unsupported(search) == ()
    assert manager.constraints(search).noun == "object"


def test_ended_search_is_gone() -> None:
    manager = SearchManager()
    search = manager.start_search()
    manager.end_search(search)
    assert manager.searches == ()
    with pytest.raises(PerceptionError, match=f"no visual search {search}"):
        manager.tokens(search)


def test_relation_to_a_landmark_search() -> None:
    manager = SearchManager()
    red, blue = manager.start_search(), manager.start_search()
    manager.add_constraint(red, "red")
    manager.add_constraint(blue, "blue")
    right_of_red, left_of_red = manager.start_search(), manager.start_search()
    assert manager.add_relation(right_of_red, "right_of", red)
    assert manager.add_relation(left_of_red, "left_of", red)
    blue_left_of_red = manager.start_search()
    manager.add_constraint(blue_left_of_red, "blue")
    manager.add_relation(blue_left_of_red, "left_of", red)
    manager.process(scene_frame())
    # the board behind, 49° off the axis from the red box, is vague for "right of": either way
    right = labels(manager, right_of_red)
    assert {"green-can", "blue-box"} <= set(right) <= {"green-can", "blue-box", "yellow-board"}
    assert labels(manager, left_of_red) == []
    assert labels(manager, blue_left_of_red) == []


def test_unknown_relation_is_unsupported() -> None:
    manager = SearchManager()
    first, second = manager.start_search(), manager.start_search()
    assert not manager.add_relation(first, "inside_of", second)
    assert manager.unsupported(first) == ("inside_of",)


def test_with_attention_the_target_is_judged_first() -> None:
    manager = SearchManager(attention=True)
    search = manager.start_search()
    for word in ("short", "blue"):
        manager.add_constraint(search, word)
    manager.process(scene_frame())
    (token,) = manager.tokens(search)
    assert token.order == 1 and token.seconds > 0
    assert manager.preparation_seconds > 0


def test_without_attention_clusters_come_in_row_order_and_are_checked_randomly() -> None:
    prepared = SeededSegmenter().prepare(scene_frame())
    tops = [segment.box.y for segment in SeededSegmenter().segments(prepared)]
    assert tops == sorted(tops)
    orders = set()
    for seed in range(6):
        manager = SearchManager(attention=False, random_state=seed)
        search = manager.start_search()
        manager.add_constraint(search, "blue")
        manager.process(scene_frame())
        orders.add(manager.tokens(search)[0].order)
        judged = manager.judged(search)
        assert [t.seconds for t in judged] == sorted(t.seconds for t in judged)
    assert len(orders) > 1


def test_tracks_continue_across_frames() -> None:
    manager = SearchManager()
    search = manager.start_search()
    manager.add_constraint(search, "object")
    manager.process(scene_frame(3))
    first = {t.label: t.track for t in manager.tokens(search)}
    manager.process(scene_frame(4))  # the same scene, other sensor noise
    second = {t.label: t.track for t in manager.tokens(search)}
    assert first == second and len(first) == 4


@pytest.mark.parametrize(
    ("quantifier", "outcomes"),
    [
        ("existential", (NOT_FOUND, FOUND, FOUND)),
        ("referential", (NOT_FOUND, FOUND, AMBIGUOUS)),
        ("demonstrative", (NOT_FOUND, FOUND, AMBIGUOUS)),
        ("universal", (NOT_FOUND, FOUND, FOUND)),
    ],
)
def test_referent_outcomes(quantifier: str, outcomes: tuple[str, str, str]) -> None:
    assert tuple(referent_outcome(quantifier, count) for count in (0, 1, 3)) == outcomes
