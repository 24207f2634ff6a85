"""Helpers of the distributed-mode tests."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager

from kille.backends.base import FunctionBackend
from kille.frame import RGBDFrame
from kille.net.camera_node import CameraNode
from kille.net.session import InProcessBus, InProcessSession


@contextmanager
def streaming_camera(bus: InProcessBus, frames: list[RGBDFrame]) -> Iterator[CameraNode]:
    """A camera node publishing the frames, looped, on the bus (at 30 Hz) while the block runs."""
    with FunctionBackend.from_frames(frames, loop=True) as backend:
        node = CameraNode(InProcessSession(bus, "camera"), backend)
        stop = threading.Event()
        streaming = threading.Thread(target=node.run, args=(stop,), daemon=True)
        streaming.start()
        try:
            yield node
        finally:
            stop.set()
            streaming.join()
