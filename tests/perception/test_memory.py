import threading
import time

import numpy as np
import pytest
from perception_frames import observe

from kille.errors import PerceptionError
from kille.perception.matching import PairwiseMatcher
from kille.perception.memory import (
    UNKNOWN_FLOOR,
    UNKNOWN_SIZE_FLOOR,
    ObjectMemory,
    StoredInstance,
)

RED, YELLOW = (250, 130, 110), (190, 170, 30)  # equally bright: the same to SIFT


def _memory(taught, **settings) -> ObjectMemory:
    memory = ObjectMemory(**settings)
    for label, observation in taught.items():
        memory.learn(observation, label)
    return memory


@pytest.mark.parametrize("matcher", ["indexed", "pairwise"])
def test_every_taught_object_is_recognised_later(matcher, taught, probes):
    memory = _memory(taught, matcher=matcher)
    for label, probe in probes.items():
        recognition = memory.recognise(probe)
        assert recognition.label == label
        assert recognition.ranking[0] == (label, recognition.score)
        assert [name for name, _ in recognition.ranking[1:]] == sorted(
            (name for name, _ in recognition.ranking[1:]),
            key=lambda name: -dict(recognition.ranking)[name],
        )
        assert set(dict(recognition.ranking)) == set(taught)
        shared = memory.colour_weight + memory.size_weight  # cues alike for every object here
        assert recognition.score > 2 * recognition.ranking[1][1] - shared


def test_the_sift_score_is_the_harmonic_mean_of_the_two_match_ratios(taught, probes):
    memory = _memory(
        {"cup": taught["cup"]},
        colour_weight=0.0,
        size_weight=0.0,
        shape_weight=0.0,
        matcher="pairwise",
    )
    probe = probes["cup"]
    stored = [taught["cup"].representative.features.descriptors]
    matcher = PairwiseMatcher(random_state=memory.random_state).fit(stored)
    matched = matcher.match_counts(probe.views[0].features.descriptors)[0]
    model, perceived = len(taught["cup"].representative.features), len(probe.views[0].features)
    harmonic = 2 / (model / matched + perceived / matched)
    single_view = observe(1, shift=(25, 12), noise=6.0, first_seed=100, scans=1)
    assert memory.instance_scores(single_view)[0] == pytest.approx(harmonic)


def test_scores_are_averaged_over_the_scans(taught, probes):
    memory = _memory(taught)
    probe = probes["book"]
    per_view = [memory.instance_scores(type(probe)((view,))) for view in probe.views]
    assert memory.instance_scores(probe) == pytest.approx(np.mean(per_view, axis=0))


def test_a_category_scores_the_mean_of_its_leading_instances(taught, probes):
    memory = _memory(taught)
    memory.learn(probes["cup"], "cup")  # a second, closer instance of the cup
    scores = memory.instance_scores(probes["cup"])
    recognition = memory.recognise(probes["cup"])
    assert recognition.label == "cup"
    assert recognition.score == pytest.approx((scores[0] + scores[-1]) / 2)


def test_the_location_is_where_the_best_matches_are(taught, probes):
    recognition = _memory(taught).recognise(probes["shoe"])
    x, y, z = recognition.location
    # The patch spans columns 285..405 at 0.85 m after the probe's shift of 25 px.
    assert (285 - 319.5) * 0.85 / 525 <= x <= (405 - 319.5) * 0.85 / 525
    assert z == pytest.approx(0.85, abs=0.01)


def test_colour_separates_objects_sift_confuses():
    cap, banana = observe(7, tint=RED), observe(7, tint=YELLOW)
    probe = observe(7, tint=YELLOW, shift=(20, 10), first_seed=50)
    sift_only = ObjectMemory(colour_weight=0.0, size_weight=0.0, shape_weight=0.0)
    sift_only.learn(cap, "cap")
    sift_only.learn(banana, "banana")
    sift_scores = dict(sift_only.recognise(probe).ranking)
    assert abs(sift_scores["cap"] - sift_scores["banana"]) < 0.15  # SIFT barely tells them apart
    with_colour = ObjectMemory(colour_weight=0.3)
    with_colour.learn(cap, "cap")
    with_colour.learn(banana, "banana")
    recognition = with_colour.recognise(probe)
    assert recognition.label == "banana"
    assert recognition.score - dict(recognition.ranking)["cap"] > 0.2


def test_unlearn_forget_and_rename(taught, probes):
    memory = _memory(taught)
    memory.learn(probes["car"], "box")  # a mishearing
    assert memory.unlearn_last().label == "box"
    assert "box" not in memory.labels
    memory.learn(probes["car"], "box")
    renamed = memory.rename_last("car")
    assert isinstance(renamed, StoredInstance) and renamed.label == "car"
    assert memory.instances_[-1].label == "car"
    assert memory.forget("car") == 2
    assert memory.recognise(probes["car"]).label != "car"
    assert memory.labels == sorted(set(taught) - {"car"})


def test_bad_requests_are_errors(taught, probes):
    memory = ObjectMemory()
    for operation in (memory.unlearn_last, lambda: memory.rename_last("x")):
        with pytest.raises(PerceptionError, match="empty"):
            operation()
    with pytest.raises(PerceptionError, match="no object is called 'mug'"):
        memory.forget("mug")
    with pytest.raises(PerceptionError, match="must not be empty"):
        memory.learn(taught["cup"], "  ")
    with pytest.raises(PerceptionError, match="unknown matcher"):
        ObjectMemory(matcher="magic")
    with pytest.raises(PerceptionError, match="colour_weight"):
        ObjectMemory(colour_weight=2.0)
    with pytest.raises(PerceptionError, match="ratio"):
        ObjectMemory(ratio=0.0)
    with pytest.raises(PerceptionError, match="neighbours"):
        ObjectMemory(neighbours=1)


def test_an_empty_memory_recognises_nothing(probes):
    recognition = ObjectMemory().recognise(probes["cup"])
    assert recognition.label is None and recognition.score == 0.0 and recognition.ranking == ()
    assert recognition.location == probes["cup"].location


def test_reliability_grows_with_examples(taught, probes):
    memory = _memory(taught)
    single = memory.reliability("cup")
    assert single.instances == 1 and single.accuracy == 0.0 and single.margin < 0
    memory.learn(probes["cup"], "cup")
    double = memory.reliability("cup")
    assert double.instances == 2 and double.accuracy == 1.0 and double.margin > 0.2
    with pytest.raises(PerceptionError):
        memory.reliability("unicorn")


def test_fit_replaces_what_was_learned(taught, probes):
    memory = _memory(taught)
    assert memory.recognise(probes["cup"]).label == "cup"
    assert memory.fit([taught["cup"], taught["book"]], ["mug", "novel"]) is memory
    assert memory.labels == ["mug", "novel"]
    assert memory.recognise(probes["book"]).label == "novel"
    with pytest.raises(PerceptionError, match="1 observations but 2 labels"):
        memory.fit([taught["cup"]], ["a", "b"])


def test_indexed_and_pairwise_memories_give_the_same_answers(taught, probes):
    indexed, pairwise = _memory(taught), _memory(taught, matcher="pairwise")
    for probe in probes.values():
        a, b = indexed.recognise(probe), pairwise.recognise(probe)
        assert a.label == b.label
        assert a.score == pytest.approx(b.score, abs=0.05)


@pytest.mark.parametrize("matcher", ["indexed", "pairwise"])
def test_an_object_learned_after_recognising_is_recognised(matcher, taught, probes):
    memory = ObjectMemory(matcher=matcher)
    for label in ("cup", "book", "car"):
        memory.learn(taught[label], label)
    assert memory.recognise(probes["shoe"]).label != "shoe"
    memory.learn(taught["shoe"], "shoe")  # the fitted matcher grows instead of being rebuilt
    assert memory.recognise(probes["shoe"]).label == "shoe"
    assert memory.recognise(probes["cup"]).label == "cup"


def test_an_untaught_object_is_unknown_while_taught_ones_are_known(taught, probes):
    # SIFT only: the hand-built test objects share colours and sizes, which the blend would count
    known = {label: taught[label] for label in ("cup", "book", "car", "shoe")}
    memory = _memory(known, colour_weight=0.0, size_weight=0.0, shape_weight=0.0)
    for label in ("cup", "book", "car", "shoe"):
        assert memory.recognise(probes[label]).known
    for stranger in ("apple", "bear"):
        recognition = memory.recognise(probes[stranger])
        assert not recognition.known
        assert recognition.score < recognition.threshold


def test_the_papers_algorithm_names_the_closest_match_of_an_untaught_object(taught, probes):
    known = {label: taught[label] for label in ("cup", "book", "car", "shoe")}
    settings = {
        "matcher": "pairwise",
        "colour_weight": 0.0,
        "size_weight": 0.0,
        "shape_weight": 0.0,
    }
    refusing, naming = _memory(known, **settings), _memory(known, refuse_unknown=False, **settings)
    for stranger in ("apple", "bear"):
        refused, named = refusing.recognise(probes[stranger]), naming.recognise(probes[stranger])
        assert not refused.known and named.known and named.threshold == 0.0
        assert (named.label, named.score) == (refused.label, refused.score)


def test_the_unknown_threshold_is_calibrated_per_label(taught, probes):
    memory = _memory(taught, colour_weight=0.25, size_weight=0.0)  # others match at 0.27-0.33
    thresholds = {label: memory.unknown_threshold(label) for label in taught}
    for label, threshold in thresholds.items():
        others = [memory.instance_scores(taught[o])[list(taught).index(label)] for o in taught
                  if o != label]  # fmt: skip
        # one example: above every other label's match but the closest look-alike's
        assert threshold > sorted(others)[-2]
    assert len(set(thresholds.values())) > 1
    memory.learn(probes["cup"], "cup")  # a second example: it must stay known
    assert memory.unknown_threshold("cup") <= memory.instance_scores(probes["cup"])[0]
    assert memory.recognise(probes["cup"]).known
    with pytest.raises(PerceptionError):
        memory.unknown_threshold("unicorn")


def test_the_runner_up_does_not_raise_the_threshold_it_shares(taught, probes):
    """An object like both the best label and its runner-up (a new cup among paint cans of one
    shape) is one of two known categories: only the other labels' likeness counts."""
    memory = _memory(taught, colour_weight=0.25, size_weight=0.0)  # others match at 0.27-0.33
    alone = memory.unknown_threshold("cup")
    shared = [memory.unknown_threshold("cup", runner_up=o) for o in taught if o != "cup"]
    assert all(0.18 <= threshold <= alone for threshold in shared)
    assert min(shared) < alone  # leaving out the closest other label lowers it
    assert memory.unknown_threshold("cup", runner_up="no such label") == memory.unknown_threshold(
        "cup"
    )


def test_a_size_that_agrees_lowers_the_floor_of_the_threshold(taught, probes):
    """Two cues, the size and the rest of the score, may accept what one alone may not: a new
    instance of a category (another print on its shape) scores mostly by its size."""
    memory = ObjectMemory(colour_weight=0.0, size_weight=0.2, shape_weight=0.0)  # size alone
    for index, (label, observation) in enumerate(taught.items()):  # sizes far apart
        view = observation.representative
        side = 0.05 * 1.5**index
        memory.add(StoredInstance(label, view.features, view.colour, (side, side)))
    for label in taught:
        alone, shaped = memory.unknown_threshold(label), memory.unknown_threshold(label, None, True)
        assert (alone, shaped) == (UNKNOWN_FLOOR, UNKNOWN_SIZE_FLOOR)  # the others match little
    recognition = memory.recognise(probes["cup"])  # about the size of no stored instance
    assert recognition.threshold == memory.unknown_threshold("cup", recognition.ranking[1][0])
    sized = ObjectMemory(colour_weight=0.0, size_weight=0.2, shape_weight=0.0)
    for label, observation in taught.items():
        sized.learn(observation, label)
    recognition = sized.recognise(probes["cup"])  # the same object: its size agrees
    runner_up = recognition.ranking[1][0]
    assert recognition.threshold == sized.unknown_threshold("cup", runner_up, size_agrees=True)
    sizeless = _memory(
        taught, colour_weight=0.0, size_weight=0.0, shape_weight=0.0
    )  # size not in the scores
    recognition = sizeless.recognise(probes["cup"])
    runner_up = recognition.ranking[1][0]
    assert recognition.threshold == sizeless.unknown_threshold("cup", runner_up)


def test_a_memory_without_a_label_is_one_never_taught_it(taught, probes):
    memory = _memory(taught, colour_weight=0.1, size_weight=0.1, refuse_unknown=False)
    untaught = memory.without("cup")
    assert "cup" not in untaught.labels and len(untaught.labels) == len(taught) - 1
    assert (untaught.colour_weight, untaught.size_weight) == (0.1, 0.1)
    assert not untaught.refuse_unknown and memory.labels == sorted(taught)  # the original stays
    assert untaught.recognise(probes["cup"]).label != "cup"


@pytest.mark.slow  # a soak: teaching while another thread reads
def test_recognising_on_another_thread_while_teaching_sees_a_whole_memory(taught, probes):
    # a page's views recognise objects at a high rate while a turn teaches: every reading sees
    # the memory before or after a change, never half way (a matcher of N instances beside
    # N + 1 of them failed with "operands could not be broadcast together")
    memory = ObjectMemory()
    memory.learn(taught["cup"], "cup")
    stop, errors, labels = threading.Event(), [], set()

    def read() -> None:
        while not stop.is_set():
            try:
                recognition = memory.recognise(probes["book"])
                labels.update(name for name, _ in recognition.ranking)
                memory.unknown_threshold("cup")
            except Exception as error:  # noqa: BLE001 (the test reports every failure)
                errors.append(repr(error))
            time.sleep(0.0005)

    reader = threading.Thread(target=read)
    reader.start()
    try:
        for _ in range(3):
            for label, observation in taught.items():
                memory.learn(observation, label)
                time.sleep(0.003)
            memory.forget("car")
            memory.rename_last("teddy")
            memory.unlearn_last()
    finally:
        stop.set()
        reader.join(timeout=30)
    assert not errors, errors[:3]
    assert labels >= {"cup", "book"}
    assert memory.recognise(probes["book"]).label == "book"
