"""Requests over a pair of topics: a JSON command with an ``id`` out, the result with that id back.

What the perception node's and the camera node's clients share (their results are JSON objects
that repeat the command's ``id``). Ids start with the client's node name, process id and a number
of its own, so any number of clients can share the topics; results for others are ignored.
"""

from __future__ import annotations

import itertools
import json
import os
import threading
from typing import Any

from kille.net.session import Received, Session
from kille.net.topics import STRING, Topic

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
        self._results: dict[str, dict[str, Any]] = {}
        self._arrived = threading.Condition()
        session.subscribe(results.name, STRING, self._on_result, results.qos)
        self._commands = session.publisher(commands.name, STRING, commands.qos)

    def has_listener(self, timeout: float) -> bool:
        """Whether someone subscribes to the commands within ``timeout`` seconds."""
        return self._commands.wait_for_subscribers(timeout)

    def request(self, fields: dict[str, Any], timeout: float) -> dict[str, Any] | None:
        """Send ``fields`` with a fresh ``id``; the result, or None when none came within
        ``timeout`` seconds."""
        command_id = f"{self._prefix}{next(self._numbers)}"
        text = json.dumps({"id": command_id, **fields})
        self._commands.put(self.session.wire.types[STRING](data=text))
        with self._arrived:
            if not self._arrived.wait_for(lambda: command_id in self._results, timeout):
                return None
            return self._results.pop(command_id)

    def _on_result(self, received: Received) -> None:
        try:
            result = json.loads(received.message.data)
        except json.JSONDecodeError:
            return
        if not isinstance(result, dict) or not str(result.get("id", "")).startswith(self._prefix):
            return
        with self._arrived:
            self._results[str(result["id"])] = result
            self._arrived.notify_all()
