"""Scene steps: the changes a tutor makes to a scene under a backend's control.

Scenario files, the agent's console and the camera node all carry out the same steps (``show``,
``place``, ``move``, ``rotate``, ``remove``) on a backend with the ``scene-control`` capability.
"""

from __future__ import annotations

from typing import Any

from kille.errors import SceneError

SCENE_STEPS = ("show", "place", "move", "rotate", "remove")


def apply_scene_step(backend: Any, kind: str, value: Any) -> None:
    """Carry out one scene step (``kind`` with its value as written in a scenario file).

    Raises:
        SceneError: The object to move to a position is not in the scene.
    """
    if kind == "show":
        backend.show(None if value in (None, "none") else str(value))
    elif kind == "remove":
        backend.remove(str(value))
    elif kind == "place":
        backend.place(str(value["id"]), float(value["x"]), float(value["y"]), value.get("yaw"))
    elif kind == "rotate":
        backend.rotate(str(value["id"]), float(value["degrees"]))
    elif "by" in value:
        backend.move(str(value["id"]), *(float(v) for v in value["by"]))
    else:
        pose = backend.pose(str(value["id"]))
        if pose is None:
            raise SceneError(f"{value['id']!r} is not in the scene: place or show it first")
        delta = (float(t) - p for t, p in zip(value["to"], pose.position, strict=True))
        backend.move(str(value["id"]), *delta)
