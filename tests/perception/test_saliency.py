"""Saliency operators on a synthetic scene: every word's map, confidences and first object."""

from __future__ import annotations

import numpy as np
import pytest
from search_scenes import scene_frame

from kille.errors import PerceptionError
from kille.perception.colour_names import ColourNames, rgb_to_lab
from kille.perception.saliency import (
    AnyOfSaliency,
    ColourSaliency,
    FrameContext,
    HeightSaliency,
    LocationSaliency,
    OrientationSaliency,
    SizeSaliency,
    combined_saliency,
)
from kille.perception.search_config import SearchConfig
from kille.perception.tabletop import TabletopSegmenter
from kille.perception.visual_search import SearchManager

WORDS = [
    "red", "green", "blue", "yellow", "left", "right", "top", "bottom", "centre", "middle",
    "tall", "short", "horizontal", "vertical", "big", "small",
]  # fmt: skip

FIRST_FOUND = {
    "red": "red-box",
    "green": "green-can",
    "blue": "blue-box",
    "yellow": "yellow-board",
    "left": "red-box",
    "right": "blue-box",
    "top": "green-can",  # its top reaches highest in the image
    "centre": "green-can",
    "middle": "green-can",
    "tall": "green-can",
    "horizontal": "yellow-board",
    "vertical": "green-can",
}

# word: (objects that satisfy it, objects that do not); boxes show a top and a side, so they are
# left out of the orientation words.
SATISFIED = {
    "red": ({"red-box"}, {"green-can", "blue-box", "yellow-board"}),
    "green": ({"green-can"}, {"red-box", "blue-box", "yellow-board"}),
    "blue": ({"blue-box"}, {"red-box", "green-can", "yellow-board"}),
    "yellow": ({"yellow-board"}, {"red-box", "green-can", "blue-box"}),
    "white": (set(), {"red-box", "green-can", "blue-box", "yellow-board"}),
    "left": ({"red-box"}, {"green-can", "blue-box", "yellow-board"}),
    "right": ({"blue-box"}, {"red-box", "green-can"}),
    "tall": ({"green-can"}, {"red-box", "blue-box", "yellow-board"}),
    "short": ({"red-box", "blue-box", "yellow-board"}, {"green-can"}),
    "horizontal": ({"yellow-board"}, {"green-can"}),
    "vertical": ({"green-can"}, {"yellow-board"}),
    "big": ({"green-can"}, {"red-box", "blue-box"}),
    "small": ({"red-box", "blue-box"}, {"green-can"}),
}


@pytest.fixture(scope="module")
def judged() -> dict[str, list[tuple[str | None, float, bool]]]:
    """Every word's search over the scene: (label, confidence, satisfied) in the order judged."""
    manager = SearchManager()
    searches = {}
    for word in [*WORDS, "white"]:
        searches[word] = manager.start_search()
        manager.add_constraint(searches[word], word)
    manager.process(scene_frame())
    return {
        word: [(t.label, t.confidence, t.satisfied) for t in manager.judged(search)]
        for word, search in searches.items()
    }


@pytest.fixture(scope="module")
def context() -> FrameContext:
    frame = scene_frame()
    return FrameContext(frame, TabletopSegmenter().plane(frame))


@pytest.mark.parametrize("word", WORDS)
def test_every_word_gives_a_map_in_the_unit_interval(context: FrameContext, word: str) -> None:
    operator = SearchConfig.default().operators[word]()
    values = operator.saliency(context)
    assert values.shape == context.frame.shape and values.dtype == np.float32
    assert 0.0 <= float(values.min()) and float(values.max()) <= 1.0
    assert float(values.max()) > 0.5


@pytest.mark.parametrize(("word", "label"), sorted(FIRST_FOUND.items()))
def test_the_most_salient_object_comes_first(
    judged: dict[str, list[tuple[str | None, float, bool]]], word: str, label: str
) -> None:
    assert judged[word][0][0] == label


def test_bottom_prefers_the_nearest_objects(
    judged: dict[str, list[tuple[str | None, float, bool]]],
) -> None:
    """All objects stand beyond the image middle, so none is at the bottom; the nearest lead."""
    assert judged["bottom"][0][0] in {"red-box", "blue-box"}
    assert not any(satisfied for _, _, satisfied in judged["bottom"])


@pytest.mark.parametrize(("word", "expected"), sorted(SATISFIED.items()))
def test_the_threshold_decides_which_objects_satisfy(
    judged: dict[str, list[tuple[str | None, float, bool]]],
    word: str,
    expected: tuple[set[str], set[str]],
) -> None:
    satisfying = {label for label, _, satisfied in judged[word] if satisfied}
    includes, excludes = expected
    assert includes <= satisfying
    assert not excludes & satisfying


def test_every_object_is_judged_by_every_search(
    judged: dict[str, list[tuple[str | None, float, bool]]],
) -> None:
    expected = {"red-box", "green-can", "blue-box", "yellow-board"}
    for word, results in judged.items():
        assert {label for label, _, _ in results} == expected, word


def test_maps_combine_by_multiplying(context: FrameContext) -> None:
    left, tall = LocationSaliency("left"), HeightSaliency("tall")
    combined = combined_saliency([left, tall], context, smoothing=1)
    assert combined is not None
    np.testing.assert_allclose(combined, left.saliency(context) * tall.saliency(context))
    assert combined_saliency([], context) is None


def test_several_prototypes_of_a_word_use_the_nearest(context: FrameContext) -> None:
    red = ColourNames.from_rgb({"red": [[200, 30, 30]], "blue": [[40, 70, 170]]})
    both = ColourNames.from_rgb({"red": [[200, 30, 30], [40, 70, 170]], "blue": [[40, 70, 170]]})
    single = ColourSaliency("red", red).saliency(context)
    assert np.all(ColourSaliency("red", both).saliency(context) >= single - 1e-6)


def test_alternatives_take_the_best_operator(context: FrameContext) -> None:
    config = SearchConfig.default()
    red, blue = config.operators["red"](), config.operators["blue"]()
    either = AnyOfSaliency((red, blue))
    assert either.word == "red or blue"
    np.testing.assert_allclose(
        either.saliency(context), np.maximum(red.saliency(context), blue.saliency(context))
    )


def test_lab_conversion_matches_known_values() -> None:
    lab = rgb_to_lab(np.asarray([[[255, 255, 255], [0, 0, 0], [255, 0, 0]]], dtype=np.uint8))
    np.testing.assert_allclose(lab[0, 0], [100, 0, 0], atol=1.0)
    np.testing.assert_allclose(lab[0, 1], [0, 0, 0], atol=1.0)
    np.testing.assert_allclose(lab[0, 2], [53.2, 80.1, 67.2], atol=1.5)


@pytest.mark.parametrize(
    "make",
    [
        lambda: LocationSaliency("up"),
        lambda: HeightSaliency("wide"),
        lambda: OrientationSaliency("diagonal"),
        lambda: SizeSaliency("huge"),
    ],
)
def test_operators_refuse_words_they_do_not_handle(make: object) -> None:
    with pytest.raises(PerceptionError):
        make()  # type: ignore[operator]
