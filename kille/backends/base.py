"""The backend protocol: one required method, a context manager, capabilities as strings.

A backend is configured by ``__init__``, connects in :meth:`Backend.open` (or ``__enter__``), hands
out frames with :meth:`Backend.read` and releases what it holds in :meth:`Backend.close` (or
``__exit__``). What else a backend can do it says in :attr:`Backend.capabilities`, never through
type checks: a caller that wants to move objects asks for ``"scene-control"`` first.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator
from types import TracebackType
from typing import Self

from kille.errors import BackendError, EndOfStream
from kille.frame import RGBDFrame

SCENE_CONTROL = "scene-control"
"""The backend has methods that change the scene (``show``, ``place``, ``rotate``...)."""
GROUND_TRUTH = "ground-truth"
"""Frames carry ids, masks and poses of the objects in ``frame.ground_truth``."""
LOOP = "loop"
"""The backend can start again at the first frame when it reaches the end."""
RATE = "rate"
"""The backend can pace its frames to a given number of frames per second."""
FINITE = "finite"
"""The stream can end: :meth:`Backend.read` then raises :class:`EndOfStream`."""
LIVE = "live"
"""Frames come from a sensor as they happen."""


class Backend(ABC):
    """Base class of every sensor source.

    Subclasses implement :meth:`read` and, when they hold resources, :meth:`_connect` and
    :meth:`_release`. Opening twice is harmless, so ``with open_backend(spec) as backend:`` works on
    a backend that is already open.
    """

    capabilities: frozenset[str] = frozenset()
    """What the backend can do beyond :meth:`read` (see the constants of this module)."""

    def __init__(self) -> None:
        self._is_open = False

    @property
    def is_open(self) -> bool:
        """Whether :meth:`open` has been called and :meth:`close` has not."""
        return self._is_open

    def open(self) -> Self:
        """Connect to the source; returns the backend itself."""
        if not self._is_open:
            self._connect()
            self._is_open = True
        return self

    def close(self) -> None:
        """Release the source; closing a closed backend does nothing."""
        if self._is_open:
            self._is_open = False
            self._release()

    def __enter__(self) -> Self:
        return self.open()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()

    def __iter__(self) -> Iterator[RGBDFrame]:
        """Frames until the source ends (forever for endless sources)."""
        while True:
            try:
                yield self.read()
            except EndOfStream:
                return

    @abstractmethod
    def read(self) -> RGBDFrame:
        """The next frame.

        Raises:
            EndOfStream: A finite source has no more frames.
            BackendError: The source cannot deliver a frame (not open, device lost, bad file).
        """

    def _connect(self) -> None:  # noqa: B027 - optional hook, most backends hold nothing
        """Acquire resources (files, devices); called once by :meth:`open`."""

    def _release(self) -> None:  # noqa: B027 - optional hook
        """Free what :meth:`_connect` acquired; called once by :meth:`close`."""

    def _require_open(self) -> None:
        if not self._is_open:
            raise BackendError(f"{type(self).__name__} is not open: use open() or a with block")


class FunctionBackend(Backend):
    """A backend built from a plain function: the test double for other packages.

    Args:
        produce: Called once per :meth:`read`; returns the next frame, or raises
            :class:`EndOfStream` when there are no more.
        capabilities: What the double claims to be able to do.

    Example:
        >>> backend = FunctionBackend(lambda: frame)  # doctest: +SKIP
    """

    def __init__(
        self, produce: Callable[[], RGBDFrame], capabilities: frozenset[str] = frozenset()
    ) -> None:
        super().__init__()
        self._produce = produce
        self.capabilities = capabilities

    @classmethod
    def from_frames(cls, frames: list[RGBDFrame], *, loop: bool = False) -> FunctionBackend:
        """A double that plays a list of frames once (or forever with ``loop``)."""
        if not frames:
            raise BackendError("a frame-list backend needs at least one frame")
        position = 0

        def produce() -> RGBDFrame:
            nonlocal position
            if position >= len(frames):
                if not loop:
                    raise EndOfStream("no more frames")
                position = 0
            position += 1
            return frames[position - 1]

        return cls(produce, frozenset({LOOP}) if loop else frozenset({FINITE}))

    def read(self) -> RGBDFrame:
        """The function's next frame."""
        self._require_open()
        return self._produce()
