"""A small synthetic table-top scene for the visual-search tests (rendered once per session)."""

from __future__ import annotations

from functools import cache
from typing import Any

import yaml

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.frame import RGBDFrame


def thing(
    name: str, shape: str, size: list[float], colour: list[int], x: float, y: float
) -> dict[str, Any]:
    """One plainly textured object standing on the table at (x, y)."""
    return {
        "id": name,
        "category": name.split("-")[1],
        "shape": shape,
        "size": size,
        "colour": colour,
        "texture": {"style": "plain", "seed": 1},
        "place": {"x": x, "y": y},
    }


#: Red short box on the left, tall green cylinder in the middle, blue short box on the right,
#: a flat yellow board at the back (its top is a large horizontal surface).
OBJECTS = [
    thing("red-box", "box", [0.08, 0.08, 0.06], [200, 30, 30], -0.3, 1.35),
    thing("green-can", "cylinder", [0.07, 0.07, 0.25], [40, 160, 60], 0.0, 1.45),
    thing("blue-box", "box", [0.1, 0.1, 0.05], [40, 70, 170], 0.3, 1.35),
    thing("yellow-board", "box", [0.24, 0.2, 0.02], [230, 205, 60], 0.05, 1.75),
]


def scene_yaml(objects: list[dict[str, Any]] = OBJECTS, seed: int = 3) -> str:
    """The scene file text (docs/scenes.md format)."""
    return yaml.safe_dump({"version": 1, "seed": seed, "objects": objects}, sort_keys=False)


@cache
def scene_frame(seed: int = 3) -> RGBDFrame:
    """One frame of the test scene."""
    with SyntheticBackend(parse_scene(scene_yaml(seed=seed))) as backend:
        return backend.read()
