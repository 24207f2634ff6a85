"""Fixtures shared by the test packages."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from typing import Any

import pytest
import yaml

from kille.agent.agent import Agent
from kille.backends.registry import open_backend
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.frame import RGBDFrame


def box(name: str, size: list[float], colour: list[int], x: float, y: float) -> dict[str, Any]:
    """A plain box of a scene file standing on the table at (x, y)."""
    return {
        "id": name,
        "category": "thing",
        "shape": "box",
        "size": size,
        "colour": colour,
        "texture": {"style": "plain"},
        "place": {"x": x, "y": y},
    }


RED = [200, 30, 30]
SCENES: dict[str, dict[str, Any]] = {
    # a short red box on the left, a tall green one in the middle, a short blue one on the right
    "three-boxes": {
        "version": 1,
        "seed": 5,
        "objects": [
            box("red-1", [0.08, 0.08, 0.06], RED, -0.3, 1.35),
            box("green-1", [0.07, 0.07, 0.25], [40, 160, 60], 0.0, 1.45),
            box("blue-1", [0.1, 0.1, 0.05], [40, 70, 170], 0.3, 1.35),
        ],
    },
    # two red boxes of different size on the left and right, a tall green one in the middle
    "two-red": {
        "version": 1,
        "seed": 5,
        "objects": [
            box("red-1", [0.08, 0.08, 0.06], RED, -0.3, 1.35),
            box("green-1", [0.07, 0.07, 0.25], [40, 160, 60], 0.0, 1.45),
            box("red-2", [0.12, 0.12, 0.1], RED, 0.3, 1.35),
        ],
    },
    # the three-boxes colours in the right half of the image: a red, a green, a red box
    "right-half": {
        "version": 1,
        "seed": 5,
        "objects": [
            box("red-1", [0.08, 0.08, 0.06], RED, 0.12, 1.35),
            box("green-1", [0.07, 0.07, 0.12], [40, 160, 60], 0.25, 1.4),
            box("red-2", [0.1, 0.1, 0.08], RED, 0.38, 1.35),
        ],
    },
}
"""Synthetic table tops the grounding and conversation tests talk about, by name."""


def open_table(name: str) -> SyntheticBackend:
    """An open synthetic backend on one of :data:`SCENES`."""
    return SyntheticBackend(parse_scene(yaml.safe_dump(SCENES[name]))).open()


@pytest.fixture(scope="session")
def three_boxes() -> RGBDFrame:
    """A frame of the ``three-boxes`` table."""
    with open_table("three-boxes") as backend:
        return backend.read()


@pytest.fixture(scope="module")
def table_agent() -> Iterator[Callable[[str], Agent]]:
    """Opens an agent (one scan per observation, told of scene changes) on a named table."""
    backends: list[SyntheticBackend] = []

    def make(name: str, **options: Mapping[str, Any]) -> Agent:
        backends.append(open_table(name))
        return Agent(backends[-1], scans=1, told_of_changes=True, **options).setup()  # type: ignore[arg-type]

    yield make
    for backend in backends:
        backend.close()


@pytest.fixture(scope="module")
def cup_frames() -> list[RGBDFrame]:
    """Three frames of the small synthetic scene with the cup shown in the focus area."""
    with open_backend("synthetic:small") as backend:
        backend.show("cup-1")  # type: ignore[attr-defined]
        return [backend.read() for _ in range(3)]
