import numpy as np
import pytest

from kille.errors import PerceptionError
from kille.perception.matching import (
    IndexedMatcher,
    PairwiseMatcher,
    _ratio_matches,
    best_matches,
)


def _descriptors(observations):
    return [o.representative.features.descriptors for o in observations.values()]


@pytest.mark.parametrize(
    "matcher", [PairwiseMatcher(), PairwiseMatcher(exact=True), IndexedMatcher()]
)
def test_the_same_object_matches_far_more_than_others(matcher, taught, probes):
    matcher.fit(_descriptors(taught))
    for position, probe in enumerate(probes.values()):
        counts = matcher.match_counts(probe.views[0].features.descriptors)
        assert int(np.argmax(counts)) == position
        others = np.delete(counts, position)
        assert counts[position] > 3 * max(others.max(), 1)


def test_indexed_and_pairwise_rank_instances_alike(taught, probes):
    stored = _descriptors(taught)
    pairwise = PairwiseMatcher(exact=True).fit(stored)
    indexed = IndexedMatcher().fit(stored)
    for probe in probes.values():
        descriptors = probe.views[0].features.descriptors
        a, b = pairwise.match_counts(descriptors), indexed.match_counts(descriptors)
        assert np.argmax(a) == np.argmax(b)
        assert abs(int(a.max()) - int(b.max())) <= 0.2 * a.max()


def test_counts_never_exceed_the_shorter_list(taught):
    stored = _descriptors(taught)
    for matcher in (PairwiseMatcher(exact=True), IndexedMatcher()):
        matcher.fit(stored)
        few = stored[0][:5]
        assert (matcher.match_counts(few) <= 5).all()
        assert matcher.match_counts(stored[0])[0] <= len(stored[0])


def test_nothing_perceived_or_nothing_stored_matches_nothing(taught):
    empty = np.zeros((0, 128), np.uint8)
    for matcher in (PairwiseMatcher(), IndexedMatcher()):
        assert matcher.fit(_descriptors(taught)).match_counts(empty).tolist() == [0] * 6
        assert matcher.fit([]).match_counts(_descriptors(taught)[0]).tolist() == []
        assert matcher.fit([empty]).match_counts(_descriptors(taught)[0]).tolist() == [0]


def test_an_unfitted_matcher_is_an_error():
    for matcher in (PairwiseMatcher(), IndexedMatcher()):
        with pytest.raises(PerceptionError, match="not been fitted"):
            matcher.match_counts(np.zeros((3, 128), np.uint8))


def test_best_matches_are_the_closest_ratio_test_survivors(taught, probes):
    model = taught["cup"].representative.features.descriptors
    perceived = probes["cup"].views[0].features.descriptors
    best = best_matches(perceived, model, count=20)
    assert len(best) == 20 and len(set(best.tolist())) == 20
    distances = np.linalg.norm(
        perceived[:, None, :].astype(float) - model[None, :, :].astype(float), axis=2
    )
    nearest = distances.min(axis=1)
    assert nearest[best].max() <= np.median(nearest)
    assert len(best_matches(perceived[:0], model, 20)) == 0


def test_the_ratio_test_per_instance_from_one_neighbour_list():
    owners = np.array([[0, 1, 0, 2], [1, 1, 2, -1], [2, 0, 1, 0]])
    squared = np.array(
        [[1.0, 2.0, 9.0, 9.5], [1.0, 1.2, 9.0, np.inf], [4.0, 4.1, 4.2, 4.3]], np.float32
    )
    matched = sorted(_ratio_matches(owners, squared, 0.75).tolist())
    # Squared distances, so the test is d1 < 0.5625 * d2.
    # Row 0: instance 0 (1 against its runner-up 9) and 1 (2 against the bound 9.5) pass; 2 fails.
    # Row 1: instance 1 fails (1.0 against 1.2); 2 has only the bound of the farthest neighbour
    # found (9.0, the missing one does not count) and fails.
    # Row 2: every distance is alike, nothing passes.
    assert matched == [0, 1]


def test_instances_added_later_are_matched_like_fitted_ones(taught, probes):
    stored = _descriptors(taught)
    whole = IndexedMatcher().fit(stored)
    grown = IndexedMatcher(rebuild_fraction=0.5).fit(stored[:4]).partial_fit(stored[4:5])
    assert grown.main_count_ == 4  # the new instance went into the recent index
    grown.partial_fit(stored[5:])
    for position, probe in enumerate(probes.values()):
        descriptors = probe.views[0].features.descriptors
        a, b = whole.match_counts(descriptors), grown.match_counts(descriptors)
        assert int(np.argmax(b)) == int(np.argmax(a)) == position
        assert abs(int(a[position]) - int(b[position])) <= 0.1 * a[position]


def test_a_large_recent_index_is_folded_into_the_main_one(taught):
    stored = _descriptors(taught)
    matcher = IndexedMatcher(rebuild_fraction=0.25).fit(stored[:2])
    matcher.partial_fit(stored[2:4])  # as many descriptors again as the main index: rebuild
    assert matcher.main_count_ == 4 and matcher.recent_ is None
    pairwise = PairwiseMatcher().partial_fit(stored[:2]).partial_fit(stored[2:4])
    assert len(pairwise.instances_) == 4
