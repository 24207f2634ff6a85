"""Fixtures shared by the test packages."""

from __future__ import annotations

import pytest

from kille.backends.registry import open_backend
from kille.frame import RGBDFrame


@pytest.fixture(scope="module")
def cup_frames() -> list[RGBDFrame]:
    """Three frames of the small synthetic scene with the cup shown in the focus area."""
    with open_backend("synthetic:small") as backend:
        backend.show("cup-1")  # type: ignore[attr-defined]
        return [backend.read() for _ in range(3)]
