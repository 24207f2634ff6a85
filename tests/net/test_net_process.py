"""A settled node process: the short switch interval, set-up objects out of the collector's way."""

from __future__ import annotations

import gc
import sys
from collections.abc import Iterator

import pytest

from kille.net.process import SWITCH_INTERVAL_S, settle


@pytest.fixture
def restored() -> Iterator[None]:
    interval = sys.getswitchinterval()
    try:
        yield
    finally:
        sys.setswitchinterval(interval)
        gc.unfreeze()


def test_settle_shortens_the_switch_interval_and_freezes_what_exists(restored: None) -> None:
    kept = [object() for _ in range(3)]
    made = [[index] for index in range(100)]  # tracked containers, allocated before settling
    settle()
    assert sys.getswitchinterval() == pytest.approx(SWITCH_INTERVAL_S)
    assert gc.get_freeze_count() >= len(made)
    later = [[]]
    later.append(later)  # a cycle made after settling is still collected
    del later
    assert gc.collect() >= 1
    assert kept
