"""The replay backend: frames of a recording, once or in a loop, as fast as asked or at a rate."""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

from kille.backends.base import FINITE, LOOP, RATE, Backend
from kille.errors import EndOfStream, RecordingError
from kille.frame import RGBDFrame


class Recording(ABC):
    """A recording on disk: an index of colour/depth pairs and a way to decode them.

    Args:
        path: The recording's folder or file.
    """

    def __init__(self, path: Path) -> None:
        self.path = path

    @abstractmethod
    def scan(self) -> int:
        """Read the recording's index and pair colour with depth; returns the number of frames.

        Raises:
            RecordingError: The recording is missing or its index is malformed (names the file).
        """

    @abstractmethod
    def frames(self) -> Iterator[RGBDFrame]:
        """Decode the frames in order, from the first (call :meth:`scan` first).

        Raises:
            RecordingError: A frame file is missing or corrupt (names the file).
        """


class ReplayBackend(Backend):
    """Plays a :class:`Recording`.

    Args:
        recording: What to play.
        loop: Start again at the first frame after the last one; timestamps keep increasing.
        rate: Frames per second to deliver at (sleeping between reads); None = as fast as read.
    """

    def __init__(
        self, recording: Recording, *, loop: bool = False, rate: float | None = None
    ) -> None:
        super().__init__()
        if rate is not None and rate <= 0:
            raise RecordingError(f"replay rate must be positive, got {rate}", path=recording.path)
        self.recording = recording
        self.loop = loop
        self.rate = rate
        self.capabilities = frozenset({LOOP, RATE} | (set() if loop else {FINITE}))
        self.frame_count = 0
        self._frames: Iterator[RGBDFrame] = iter(())
        self._offset = 0.0
        self._first: float | None = None
        self._last = 0.0
        self._passes = 0
        self._due: float | None = None

    def _connect(self) -> None:
        self.frame_count = self.recording.scan()
        if self.frame_count == 0:
            raise RecordingError(
                "the recording has no colour/depth pairs", path=self.recording.path
            )
        self._frames = self.recording.frames()
        self._offset, self._first, self._passes, self._due = 0.0, None, 0, None

    def _release(self) -> None:
        self._frames = iter(())

    def read(self) -> RGBDFrame:
        """The next frame of the recording.

        Raises:
            EndOfStream: The recording is over and ``loop`` is off.
            RecordingError: A frame cannot be decoded.
        """
        self._require_open()
        frame = next(self._frames, None)
        if frame is None:
            if not self.loop:
                raise EndOfStream("end of the recording", path=self.recording.path)
            self._passes += 1
            self._offset = self._passes * self._duration()
            self._frames = self.recording.frames()
            frame = next(self._frames)
        if self._passes == 0:
            self._first = frame.timestamp if self._first is None else self._first
            self._last = frame.timestamp
        self._pace()
        return replace(frame, timestamp=frame.timestamp + self._offset) if self._passes else frame

    def _duration(self) -> float:
        """Time from the first frame to the first frame of the next pass."""
        first = self._first if self._first is not None else 0.0
        period = (self._last - first) / (self.frame_count - 1) if self.frame_count > 1 else 1 / 30
        return self._last - first + period

    def _pace(self) -> None:
        if self.rate is None:
            return
        now = time.monotonic()
        if self._due is not None and self._due > now:
            time.sleep(self._due - now)
            now = self._due
        self._due = now + 1.0 / self.rate
