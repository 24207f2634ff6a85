"""Requests over a pair of topics: a JSON command with an ``id`` out, the result with that id back.

What the perception node's and the camera node's clients share (their results are JSON objects
that repeat the command's ``id``). Ids start with the client's node name, process id and a number
of its own, so any number of clients can share the topics; results for others are ignored.

Delivery is at least once, carried out once: a request unanswered after :data:`RESEND_S` seconds
is sent again with the same id (a node restarted a moment ago may not have been matched yet, or
its result may have gone to a subscriber that is gone), and the node answering remembers recent
ids in :class:`RecentRequests`: a repeated id is answered with the result it already had, or
ignored while its command still runs.
"""

from __future__ import annotations

import itertools
import json
import os
import threading
import time
from collections import OrderedDict
from typing import Any

from kille.net.session import Received, Session
from kille.net.topics import STRING, Topic

RESEND_S = 1.0
"""Seconds a request waits for its result before it is sent again (same id)."""
REMEMBERED = 256
"""Request ids a node answering remembers (with their results)."""
_REQUESTERS = itertools.count(1)


class Requester:
    """Sends commands on ``commands`` and matches the results on ``results`` by id.

    Args:
        session: Where the topics live.
        commands: The topic commands go out on (``std_msgs/String``, JSON).
        results: The topic results come back on.
    """

    def __init__(self, session: Session, commands: Topic, results: Topic) -> None:
        self.session = session
        self._prefix = f"{session.node}-{os.getpid()}-{next(_REQUESTERS)}-"
        self._numbers = itertools.count(1)
        self._waiting: set[str] = set()
        self._results: dict[str, dict[str, Any]] = {}
        self._arrived = threading.Condition()
        session.subscribe(results.name, STRING, self._on_result, results.qos)
        self._commands = session.publisher(commands.name, STRING, commands.qos)

    def has_listener(self, timeout: float) -> bool:
        """Whether someone subscribes to the commands within ``timeout`` seconds."""
        return self._commands.wait_for_subscribers(timeout)

    def request(self, fields: dict[str, Any], timeout: float) -> dict[str, Any] | None:
        """Send ``fields`` with a fresh ``id`` (again every :data:`RESEND_S` seconds while
        unanswered); the result, or None when none came within ``timeout`` seconds."""
        command_id = f"{self._prefix}{next(self._numbers)}"
        message = self.session.wire.types[STRING](data=json.dumps({"id": command_id, **fields}))
        deadline = time.monotonic() + timeout
        with self._arrived:
            self._waiting.add(command_id)
        try:
            while True:
                self._commands.put(message)
                with self._arrived:
                    left = deadline - time.monotonic()
                    if self._arrived.wait_for(
                        lambda: command_id in self._results, max(min(RESEND_S, left), 0.0)
                    ):
                        return self._results.pop(command_id)
                if time.monotonic() >= deadline:
                    return None
        finally:
            with self._arrived:
                self._waiting.discard(command_id)
                self._results.pop(command_id, None)

    def _on_result(self, received: Received) -> None:
        try:
            result = json.loads(received.message.data)
        except json.JSONDecodeError:
            return
        if not isinstance(result, dict):
            return
        with self._arrived:
            if str(result.get("id", "")) in self._waiting:
                self._results[str(result["id"])] = result
                self._arrived.notify_all()


class RecentRequests:
    """The ids of the requests a node took lately, with their results once known: a request
    sent again is carried out once."""

    def __init__(self, size: int = REMEMBERED) -> None:
        self._size = size
        self._results: OrderedDict[str, str | None] = OrderedDict()
        self._lock = threading.Lock()

    def arrived(self, command_id: str) -> tuple[bool, str | None]:
        """Note a request's arrival: whether it is new (an empty id always is) and, for one
        seen before, its result (None while it still runs)."""
        if not command_id:
            return True, None
        with self._lock:
            if command_id in self._results:
                return False, self._results[command_id]
            self._results[command_id] = None
            while len(self._results) > self._size:
                self._results.popitem(last=False)
            return True, None

    def answered(self, command_id: str, result: str) -> None:
        """Remember the result of request ``command_id``."""
        with self._lock:
            if command_id in self._results:
                self._results[command_id] = result
