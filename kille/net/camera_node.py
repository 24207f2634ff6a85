"""The camera node: frames from any backend as ROS 2 images, best effort, at a steady rate.

Steps on ``/kille/camera/command``, carried out between two frames, with the outcome on
``/kille/camera/result``: the scene steps of scenario files for a backend that controls its scene
(the synthetic one), ``{"id": "1", "step": "show", "value": "cup-1"}``, and ``backend`` steps
that switch to another source, ``{"step": "backend", "value": "replay:session.bag", "base":
"/home/tutor/scenarios"}`` (relative paths from ``base``, on the camera's machine). A step sent
again with the same id is carried out once (:class:`~kille.net.requests.RecentRequests`).
"""

from __future__ import annotations

import json
import queue
import threading
import time
from pathlib import Path
from typing import Any

from kille.backends.base import SCENE_CONTROL, Backend
from kille.backends.registry import open_backend
from kille.backends.scene_steps import SCENE_STEPS, apply_scene_step
from kille.errors import BackendError, EndOfStream, KilleError
from kille.net.choices import DEPTH_ENCODINGS
from kille.net.frames import frame_to_messages
from kille.net.requests import RecentRequests
from kille.net.session import Received, Session
from kille.net.topics import (
    CAMERA_COMMAND,
    CAMERA_DEPTH,
    CAMERA_INFO_TOPIC,
    CAMERA_RESULT,
    CAMERA_RGB,
    STRING,
)


class CameraNode:
    """Publishes an open backend's frames on the camera topics.

    A backend the node opened itself (a ``backend`` step) is the node's to close
    (:meth:`close`); the first one stays the caller's.

    Args:
        session: Where the topics live.
        backend: An open backend.
        rate: Frames per second (the backend is read no faster; a slow backend sets the pace).
        frame_id: The frame id in the headers.
        depth_encoding: ``32FC1`` (metres, default) or ``16UC1`` (millimetres).
    """

    def __init__(
        self,
        session: Session,
        backend: Backend,
        rate: float = 30.0,
        frame_id: str = "kille_camera",
        depth_encoding: str = DEPTH_ENCODINGS[0],
    ) -> None:
        if rate <= 0:
            raise BackendError(f"the camera rate must be positive, got {rate}")
        if depth_encoding not in DEPTH_ENCODINGS:
            raise BackendError(
                f"unknown depth encoding {depth_encoding!r}; known: {', '.join(DEPTH_ENCODINGS)}"
            )
        self.depth_encoding = depth_encoding
        self.session = session
        self.backend = backend
        self._opened: Backend | None = None
        self.period = 1.0 / rate
        self.frame_id = frame_id
        self.published = 0
        self._publishers = [
            session.publisher(topic.name, topic.msgtype, topic.qos)
            for topic in (CAMERA_RGB, CAMERA_DEPTH, CAMERA_INFO_TOPIC)
        ]
        self._steps: queue.Queue[dict[str, Any]] = queue.Queue()
        self._recent = RecentRequests()
        self._results = session.publisher(CAMERA_RESULT.name, STRING, CAMERA_RESULT.qos)
        session.subscribe(CAMERA_COMMAND.name, STRING, self._on_command, CAMERA_COMMAND.qos)

    def publish_next(self) -> None:
        """Read one frame and publish it, stamped with the wall clock.

        Raises:
            EndOfStream: The backend has no more frames.
        """
        self._apply_scene_steps()
        frame = self.backend.read()
        messages = frame_to_messages(
            self.session.wire, frame, time.time_ns(), self.frame_id, self.depth_encoding
        )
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

    def _on_command(self, received: Received) -> None:
        try:
            command = json.loads(received.message.data)
        except json.JSONDecodeError:
            command = None
        if not isinstance(command, dict):
            self._answer({}, "a scene step is a JSON object")
            return
        new, earlier = self._recent.arrived(str(command.get("id", "")))
        if new:
            self._steps.put(command)
        elif earlier is not None:  # sent again: its result may not have arrived
            self._results.put(self.session.wire.types[STRING](data=earlier))

    def _apply_scene_steps(self) -> None:
        """Carry out the scene steps that arrived since the last frame."""
        while not self._steps.empty():
            command = self._steps.get()
            try:
                self._apply(command)
            except (KilleError, KeyError, TypeError, ValueError) as error:
                self._answer(command, str(error) or type(error).__name__)
            else:
                self._answer(command, None)

    def switch(self, spec: str, base: Path | None = None) -> None:
        """Take frames from the backend ``spec`` from now on; the one replaced is closed if the
        node opened it. A backend that cannot be opened leaves the current one in place.

        Raises:
            KilleError: The backend cannot be opened (the message says why).
        """
        replacement = open_backend(spec, base)
        replaced, self.backend = self._opened, replacement
        self._opened = replacement
        if replaced is not None:
            replaced.close()

    def close(self) -> None:
        """Close the backend the node opened, if any."""
        if self._opened is not None:
            self._opened.close()

    def apply(self, kind: str, value: object, base: Path | None = None) -> None:
        """Carry out a step now: a scene step (``show``, ``place``, ``move``, ``rotate``,
        ``remove``; values as in scenario files) or ``backend`` (a backend spec, relative paths
        from ``base``).

        Raises:
            BackendError: A scene step for a backend that does not control its scene.
            KilleError: An unknown step, object or backend.
        """
        if kind == "backend":
            self.switch(str(value), base)
            return
        if SCENE_CONTROL not in self.backend.capabilities:
            raise BackendError("this camera's backend cannot change its scene")
        if kind not in SCENE_STEPS:
            raise BackendError(f"unknown scene step {kind!r}; known: {', '.join(SCENE_STEPS)}")
        apply_scene_step(self.backend, kind, value)

    def _apply(self, command: dict[str, Any]) -> None:
        base = command.get("base")
        self.apply(
            str(command.get("step")), command.get("value"), None if base is None else Path(base)
        )

    def _answer(self, command: dict[str, Any], error: str | None) -> None:
        command_id = str(command.get("id", ""))
        result: dict[str, Any] = {"id": command_id, "ok": error is None}
        if error is not None:
            result["error"] = error
        text = json.dumps(result)
        self._recent.answered(command_id, text)
        self._results.put(self.session.wire.types[STRING](data=text))
