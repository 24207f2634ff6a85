from __future__ import annotations

import pytest

from kille.backends.base import FINITE, LOOP, FunctionBackend
from kille.errors import BackendError, EndOfStream
from kille.frame import RGBDFrame

from .conftest import make_frame


def test_function_backend_calls_the_function_per_read() -> None:
    calls: list[int] = []

    def produce() -> RGBDFrame:
        calls.append(1)
        return make_frame(len(calls))

    with FunctionBackend(produce, frozenset({"rate"})) as backend:
        assert backend.capabilities == frozenset({"rate"})
        assert backend.read().rgb[0, 0, 0] == 1
        assert backend.read().rgb[0, 0, 0] == 2
    assert not backend.is_open


def test_reading_a_closed_backend_is_a_clear_error() -> None:
    backend = FunctionBackend(make_frame)
    with pytest.raises(BackendError, match="not open"):
        backend.read()


def test_open_is_idempotent_so_an_open_backend_works_in_a_with_block() -> None:
    backend = FunctionBackend(make_frame).open()
    with backend as same:
        assert same is backend and backend.is_open
    assert not backend.is_open
    backend.close()


def test_frame_list_ends_with_end_of_stream(frames: list[RGBDFrame]) -> None:
    with FunctionBackend.from_frames(frames) as backend:
        assert FINITE in backend.capabilities
        assert [f.timestamp for f in backend] == [1.0, 2.0, 3.0]
        with pytest.raises(EndOfStream):
            backend.read()


def test_iteration_yields_every_frame_once(frames: list[RGBDFrame]) -> None:
    with FunctionBackend.from_frames(frames) as backend:
        assert [int(f.rgb[0, 0, 0]) for f in backend] == [10, 20, 30]


def test_looping_frame_list_starts_again(frames: list[RGBDFrame]) -> None:
    with FunctionBackend.from_frames(frames, loop=True) as backend:
        assert LOOP in backend.capabilities
        values = [int(backend.read().rgb[0, 0, 0]) for _ in range(5)]
    assert values == [10, 20, 30, 10, 20]


def test_empty_frame_list_is_rejected() -> None:
    with pytest.raises(BackendError, match="at least one frame"):
        FunctionBackend.from_frames([])
