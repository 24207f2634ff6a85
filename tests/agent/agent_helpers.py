"""A cheap agent for tests: a tiny blank camera that counts the frames it gives."""

from __future__ import annotations

import numpy as np

from kille.agent.agent import Agent
from kille.backends.base import FunctionBackend
from kille.frame import Intrinsics, RGBDFrame


class CountingCamera:
    """Blank 64×48 frames (nothing in view), counted."""

    def __init__(self) -> None:
        self.reads = 0
        self.frame = RGBDFrame(
            np.zeros((48, 64, 3), np.uint8),
            np.full((48, 64), np.nan, np.float32),
            Intrinsics(52.5, 52.5, 31.5, 23.5),
            0.0,
            {},
        )

    def __call__(self) -> RGBDFrame:
        self.reads += 1
        return self.frame


def blank_agent() -> tuple[Agent, CountingCamera]:
    """An agent looking at nothing, and its camera."""
    camera = CountingCamera()
    backend = FunctionBackend(camera).open()
    return Agent(backend, scans=1).setup(), camera
