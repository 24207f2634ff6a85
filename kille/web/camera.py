"""The agent's camera shared with the page: every frame read is published, and a pump keeps the
stream going at a steady rate when the agent is not reading.

The agent reads through :class:`SharedCamera` (a backend wrapping the real one under a lock), so
the frames of its observations reach the page too; :class:`FramePump` reads a frame whenever
none arrived for one period, so the page follows the camera while turns run and while they do not.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

from kille.backends.base import Backend
from kille.errors import BackendError
from kille.frame import RGBDFrame

FrameListener = Callable[[RGBDFrame], None]


class SharedCamera(Backend):
    """A backend that reads from another under a lock and tells a listener of every frame.

    Args:
        backend: The open backend to read from (replace it with :meth:`replace`).
        listener: Called with every frame read (from the reading thread).
    """

    def __init__(self, backend: Backend, listener: FrameListener | None = None) -> None:
        super().__init__()
        self.lock = threading.RLock()
        """Held while reading or changing the scene: scene steps take it too."""
        self.inner = backend
        self.listener = listener
        self.capabilities = backend.capabilities
        self.last_read = 0.0
        """``time.monotonic()`` when the last frame read began to be read (a pump keeps its
        period from there, whatever a frame takes to read)."""
        self._is_open = True

    def read(self) -> RGBDFrame:
        """The inner backend's next frame (published to the listener)."""
        with self.lock:
            started = time.monotonic()
            frame = self.inner.read()
            self.last_read = started
        if self.listener is not None:
            self.listener(frame)
        return frame

    def replace(self, backend: Backend) -> Backend:
        """Read from ``backend`` from now on; returns the previous backend (still open)."""
        with self.lock:
            old, self.inner = self.inner, backend
            self.capabilities = backend.capabilities
        return old

    def __getattr__(self, name: str) -> Any:
        """The inner backend's other attributes (scene control: ``show``, ``place``, ``pose``
        ...); its methods run under the lock, so a scene never changes during a read."""
        if name.startswith("_") or "inner" not in self.__dict__:
            raise AttributeError(name)
        attribute = getattr(self.inner, name)
        if not callable(attribute):
            return attribute

        def locked(*args: Any, **kwargs: Any) -> Any:
            with self.lock:
                return attribute(*args, **kwargs)

        return locked

    def _release(self) -> None:
        with self.lock:
            self.inner.close()


class FramePump:
    """A thread that reads a frame from the camera whenever no read began for one period.

    Args:
        camera: The shared camera.
        fps: Frames per second to keep the stream at.
        on_error: Called with the message of a backend error (the pump waits a second, then
            tries again: a replaced or reconnected backend delivers again).
    """

    def __init__(
        self, camera: SharedCamera, fps: float, on_error: Callable[[str], None] | None = None
    ) -> None:
        if fps <= 0:
            raise ValueError(f"the frame rate must be positive, not {fps:g}")
        self.camera = camera
        self.period = 1.0 / fps
        self.on_error = on_error
        self.wanted: Callable[[], bool] = lambda: True
        """Whether anyone watches: the pump reads only then (the agent reads what it needs)."""
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="kille-web-pump", daemon=True)

    def start(self) -> None:
        """Start pumping."""
        self._thread.start()

    def stop(self) -> None:
        """Stop and wait for the thread."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=5)

    def _run(self) -> None:
        while not self._stop.is_set():
            wait = self.camera.last_read + self.period - time.monotonic()
            if not self.wanted():
                wait = self.period
            if wait > 0:
                self._stop.wait(wait)
                continue
            try:
                self.camera.read()
            except BackendError as error:
                if self.on_error is not None:
                    self.on_error(str(error))
                self._stop.wait(1.0)
