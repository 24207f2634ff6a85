"""Shared observations of hand-built textured objects (computed once per test session)."""

from __future__ import annotations

import pytest
from perception_frames import Patch, frame_with

from kille.perception.observation import Observation, Observer

CATEGORIES = {"cup": 1, "book": 2, "car": 3, "shoe": 4, "apple": 5, "bear": 6}


def observe(
    seed: int,
    *,
    tint: tuple[int, int, int] = (220, 220, 220),
    shift: tuple[int, int] = (0, 0),
    scans: int = 2,
    noise: float = 4.0,
    first_seed: int = 0,
) -> Observation:
    """Observe one textured patch in the depth band over ``scans`` noisy frames."""
    patch = Patch(260, 180, 120, 110, 0.85, seed, tint)
    frames = [
        frame_with([patch], noise=noise, seed=first_seed + k, shift=(shift[0] + k, shift[1]))
        for k in range(scans)
    ]
    return Observer().observe(frames)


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
