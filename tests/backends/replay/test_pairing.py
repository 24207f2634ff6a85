from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from kille.backends.replay.pairing import pair_by_time

times = st.lists(st.floats(0, 10, allow_nan=False), max_size=40)


@given(times, times)
def test_pairs_are_close_unique_and_in_colour_order(
    colour: list[float], depth: list[float]
) -> None:
    pairs = pair_by_time(colour, depth, 0.02)
    assert [c for c, _ in pairs] == sorted({c for c, _ in pairs})
    assert len({d for _, d in pairs}) == len(pairs)
    assert all(abs(colour[c] - depth[d]) <= 0.02 for c, d in pairs)


def test_the_closest_candidate_wins() -> None:
    # colour 1.000 and 1.015 both want depth 1.010; 1.015 is closer and takes it
    assert pair_by_time([1.000, 1.015], [1.010, 0.990]) == [(0, 1), (1, 0)]
    assert pair_by_time([1.0], []) == []
    assert pair_by_time([1.0], [1.5]) == []
