"""Shared observations of hand-built textured objects (computed once per test session)."""

from __future__ import annotations

import pytest
from perception_frames import observe

from kille.perception.observation import Observation

CATEGORIES = {"cup": 1, "book": 2, "car": 3, "shoe": 4, "apple": 5, "bear": 6}


@pytest.fixture(scope="session")
def taught() -> dict[str, Observation]:
    """One teaching observation per category."""
    return {label: observe(seed) for label, seed in CATEGORIES.items()}


@pytest.fixture(scope="session")
def probes() -> dict[str, Observation]:
    """A later, moved, noisier observation of each category's object."""
    return {
        label: observe(seed, shift=(25, 12), noise=6.0, first_seed=100)
        for label, seed in CATEGORIES.items()
    }
