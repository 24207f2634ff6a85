"""The camera node: frames from any backend as ROS 2 images, best effort, at a steady rate."""

from __future__ import annotations

import threading
import time

from kille.backends.base import Backend, EndOfStream
from kille.errors import PerceptionError
from kille.net.frames import frame_to_messages
from kille.net.session import Session
from kille.net.topics import CAMERA_DEPTH, CAMERA_INFO_TOPIC, CAMERA_RGB


class CameraNode:
    """Publishes an open backend's frames on the camera topics.

    Args:
        session: Where the topics live.
        backend: An open backend.
        rate: Frames per second (the backend is read no faster; a slow backend sets the pace).
        frame_id: The frame id in the headers.
    """

    def __init__(
        self, session: Session, backend: Backend, rate: float = 30.0, frame_id: str = "kille_camera"
    ) -> None:
        if rate <= 0:
            raise PerceptionError(f"the camera rate must be positive, got {rate}")
        self.session = session
        self.backend = backend
        self.period = 1.0 / rate
        self.frame_id = frame_id
        self.published = 0
        self._publishers = [
            session.publisher(topic.name, topic.msgtype, topic.qos)
            for topic in (CAMERA_RGB, CAMERA_DEPTH, CAMERA_INFO_TOPIC)
        ]

    def publish_next(self) -> None:
        """Read one frame and publish it, stamped with the wall clock.

        Raises:
            EndOfStream: The backend has no more frames.
        """
        frame = self.backend.read()
        messages = frame_to_messages(self.session.wire, frame, time.time_ns(), self.frame_id)
        rgb, depth, info = self._publishers
        info.put(messages.camera_info)
        depth.put(messages.depth)
        rgb.put(messages.rgb)
        self.published += 1

    def run(self, stop: threading.Event, frames: int | None = None) -> int:
        """Publish at the rate until ``stop`` is set, ``frames`` were sent or the source ends;
        returns how many frames were published."""
        deadline = time.monotonic()
        while not stop.is_set() and (frames is None or self.published < frames):
            try:
                self.publish_next()
            except EndOfStream:
                break
            deadline += self.period
            delay = deadline - time.monotonic()
            if delay > 0:
                stop.wait(delay)
            else:
                deadline = time.monotonic()
        return self.published
