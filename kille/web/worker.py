"""One thread that runs the agent's jobs in order, the tutor's before the page's views.

Every job touching the agent runs here, so the agent is never used from two threads. Turns and
scene changes (priority 0) go before views (priority 1: looking at the segments, grounding what
is typed), and a view waiting under a key is replaced by a newer one with the same key, so the
page never makes a turn wait for a stale view. A view already running asks
:attr:`Worker.turn_waiting` between its steps and gives way (:class:`Superseded`) to the
tutor's jobs (submitted with ``interrupts``), so an utterance waits for one step of a view at
most, not for all of it.
"""

from __future__ import annotations

import itertools
import queue
import threading
from collections.abc import Callable
from concurrent.futures import Future
from typing import Any

TURN = 0
VIEW = 1

Job = Callable[[], Any]


class Superseded(Exception):
    """Raised by a view that gave way to a turn (its future gets it; nobody waits for it)."""


class Worker:
    """The agent's thread."""

    def __init__(self, name: str = "kille-web-agent") -> None:
        self._queue: queue.PriorityQueue[tuple[int, int, Job | None, Future[Any], bool]] = (
            queue.PriorityQueue()
        )
        self._order = itertools.count()
        self._keys: dict[str, Future[Any]] = {}
        self._lock = threading.Lock()
        self._busy = 0
        self._turns = 0
        self._running: int | None = None
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()

    @property
    def idle(self) -> bool:
        """Whether no job is waiting or running."""
        return self._busy == 0

    @property
    def in_view(self) -> bool:
        """Whether the running job is a view."""
        return self._running == VIEW

    @property
    def turn_waiting(self) -> bool:
        """Whether the running job is a view and a job submitted with ``interrupts`` (the
        tutor's: an utterance, a scene step) waits for it."""
        return self._running == VIEW and self._turns > 0

    def submit(
        self, job: Job, priority: int = TURN, key: str | None = None, interrupts: bool = False
    ) -> Future[Any]:
        """Run ``job`` after the waiting jobs of its priority and higher; with ``key``, a job
        still waiting under the same key is dropped (its future gets None); with
        ``interrupts``, a running view is asked to give way (:attr:`turn_waiting`)."""
        future: Future[Any] = Future()
        with self._lock:
            if key is not None:
                stale = self._keys.pop(key, None)
                if stale is not None and stale.cancel():
                    self._busy -= 1
                self._keys[key] = future
            self._busy += 1
            self._turns += interrupts
            self._queue.put((priority, next(self._order), job, future, interrupts))
        return future

    def close(self) -> None:
        """Finish the running job, drop the waiting ones, stop."""
        self._queue.put((-1, next(self._order), None, Future(), False))
        self._thread.join(timeout=10)

    def _run(self) -> None:
        while True:
            priority, _, job, future, interrupts = self._queue.get()
            if job is None:
                return
            with self._lock:
                self._turns -= interrupts
                for key, keyed in list(self._keys.items()):
                    if keyed is future:
                        del self._keys[key]
            if not future.set_running_or_notify_cancel():
                continue
            self._running = priority
            try:
                future.set_result(job())
            except BaseException as error:  # handed to whoever waits on the future
                future.set_exception(error)
            finally:
                self._running = None
                with self._lock:
                    self._busy -= 1
