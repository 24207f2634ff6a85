"""A backend whose frames come from the camera topics: what a remote process reads instead of a
sensor (the dialogue node's visual searches use it)."""

from __future__ import annotations

import threading
from collections.abc import Callable

from kille.backends.base import LIVE, Backend
from kille.backends.frame import RGBDFrame
from kille.errors import BackendError
from kille.net.frames import FramePairer
from kille.net.session import Received, Session
from kille.net.topics import CAMERA_DEPTH, CAMERA_INFO_TOPIC, CAMERA_RGB

FRAME_TIMEOUT = 5.0
"""Seconds :meth:`NetworkCamera.read` waits for a frame before it gives up."""


class NetworkCamera(Backend):
    """Frames published by a camera node.

    Args:
        session: The session the camera topics are subscribed on (when opened).
        timeout: Seconds a read waits for a new frame.
    """

    capabilities = frozenset({LIVE})

    def __init__(self, session: Session, timeout: float = FRAME_TIMEOUT) -> None:
        super().__init__()
        self.session = session
        self.timeout = timeout
        self._pairer = FramePairer()
        self._arrived = threading.Condition()
        self._newest: RGBDFrame | None = None
        self._fresh = False

    def _connect(self) -> None:
        for part, topic in (("rgb", CAMERA_RGB), ("depth", CAMERA_DEPTH)):
            self.session.subscribe(topic.name, topic.msgtype, self._add(part), topic.qos)
        info = CAMERA_INFO_TOPIC
        self.session.subscribe(info.name, info.msgtype, self._add("camera_info"), info.qos)

    def read(self) -> RGBDFrame:
        """The next frame that arrives (one not returned before).

        Raises:
            BackendError: No new frame within the timeout (no camera node running?).
        """
        self._require_open()
        with self._arrived:
            if not self._arrived.wait_for(lambda: self._fresh, timeout=self.timeout):
                raise BackendError(
                    f"no camera frame on {CAMERA_RGB.name} within {self.timeout:g} s:"
                    " is a camera node running and connected?"
                )
            self._fresh = False
            assert self._newest is not None
            return self._newest

    def _add(self, part: str) -> Callable[[Received], None]:
        def add(received: Received) -> None:
            frame = self._pairer.add(part, received.message)
            if frame is None:
                return
            with self._arrived:
                self._newest, self._fresh = frame, True
                self._arrived.notify_all()

        return add
