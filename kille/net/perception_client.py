"""Requests to the perception node from another process: send a command, wait for its result."""

from __future__ import annotations

import itertools
import json
import os
import threading
from typing import Any

from kille.errors import PerceptionError
from kille.net.perception_commands import PerceptionCommand
from kille.net.session import Received, Session
from kille.net.topics import PERCEPTION_COMMAND, PERCEPTION_RESULT, STRING

RESULT_TIMEOUT = 10.0
"""Seconds a request waits for its result."""


class PerceptionClient:
    """Sends commands on ``/kille/perception/command`` and matches results by id.

    Args:
        session: Where the topics live.
        timeout: Seconds :meth:`request` waits for a result.
    """

    def __init__(self, session: Session, timeout: float = RESULT_TIMEOUT) -> None:
        self.session = session
        self.timeout = timeout
        self._prefix = f"{session.node}-{os.getpid()}"
        self._numbers = itertools.count(1)
        self._results: dict[str, dict[str, Any]] = {}
        self._arrived = threading.Condition()
        session.subscribe(PERCEPTION_RESULT.name, STRING, self._on_result, PERCEPTION_RESULT.qos)
        self._commands = session.publisher(PERCEPTION_COMMAND.name, STRING, PERCEPTION_COMMAND.qos)

    def request(self, name: str, **arguments: str) -> dict[str, Any]:
        """Run a command on the perception node; its result (``ok`` true or false).

        Raises:
            PerceptionError: No result within the timeout (perception not running?).
        """
        if not self._commands.wait_for_subscribers(self.timeout):
            raise PerceptionError(f"nobody listens on {PERCEPTION_COMMAND.name}: no perception")
        command = PerceptionCommand(name, arguments, f"{self._prefix}-{next(self._numbers)}")
        self._commands.put(self.session.wire.types[STRING](data=command.to_json()))
        with self._arrived:
            arrived = self._arrived.wait_for(lambda: command.id in self._results, self.timeout)
            if not arrived:
                raise PerceptionError(
                    f"no result from perception for {name!r} within {self.timeout:g} s"
                )
            return self._results.pop(command.id)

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
