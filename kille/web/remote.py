"""``kille web --connect``: the agent of the page reads its frames from a camera node.

The backend spec :data:`CAMERA_NODE` stands for the camera topics of the distributed processes
(``docs/distributed.md``): the agent runs in the web process, on the frames a ``kille node
camera`` publishes, perhaps on another machine. Every other spec opens as usual.
"""

from __future__ import annotations

from collections.abc import Callable

from kille.backends.base import Backend

CAMERA_NODE = "node:camera"


def camera_node_opener(
    session: object, fallback: Callable[[str], Backend]
) -> Callable[[str], Backend]:
    """An opener for which :data:`CAMERA_NODE` is the camera topics of ``session`` (a
    :class:`kille.net.session.Session`) and any other spec is opened by ``fallback``."""

    def opener(spec: str) -> Backend:
        if spec != CAMERA_NODE:
            return fallback(spec)
        from kille.net.network_camera import NetworkCamera

        return NetworkCamera(session).open()  # type: ignore[arg-type]

    return opener
