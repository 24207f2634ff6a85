from __future__ import annotations

import numpy as np

from kille.backends.kinect_depth import (
    NO_READING,
    metres_to_raw,
    millimetres_to_metres,
    raw_to_metres,
)


def test_raw_values_survive_a_round_trip_over_the_usable_range() -> None:
    raw = np.arange(0, 1058, dtype=np.uint16)
    metres = raw_to_metres(raw)
    assert np.all(np.diff(metres) > 0)
    assert 0.3 < metres[0] < 0.32 and metres[-1] > 5.0
    assert np.array_equal(metres_to_raw(metres), raw)


def test_values_past_the_formula_and_no_reading_are_nan() -> None:
    assert np.isnan(raw_to_metres(np.array([1058, 1500, NO_READING, 4095], dtype=np.uint16))).all()
    assert metres_to_raw(np.array([np.nan, 20.0, 0.1], dtype=np.float32)).tolist() == [2047] * 3


def test_millimetres_with_zero_as_no_reading() -> None:
    metres = millimetres_to_metres(np.array([0, 850, 1000], dtype=np.uint16))
    assert np.isnan(metres[0])
    assert np.allclose(metres[1:], [0.85, 1.0])
