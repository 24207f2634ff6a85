"""Requests to the perception node from another process: send a command, wait for its result."""

from __future__ import annotations

from typing import Any

from kille.errors import PerceptionError
from kille.net.requests import Requester
from kille.net.session import Session
from kille.net.topics import PERCEPTION_COMMAND, PERCEPTION_RESULT

RESULT_TIMEOUT = 10.0
"""Seconds a request waits for its result."""


class PerceptionClient:
    """Sends commands on ``/kille/perception/command`` and matches results by id.

    Args:
        session: Where the topics live.
        timeout: Seconds :meth:`request` waits for a result.
    """

    def __init__(self, session: Session, timeout: float = RESULT_TIMEOUT) -> None:
        self.timeout = timeout
        self._requests = Requester(session, PERCEPTION_COMMAND, PERCEPTION_RESULT)

    def request(self, name: str, **arguments: str) -> dict[str, Any]:
        """Run a command on the perception node; its result (``ok`` true or false).

        Raises:
            PerceptionError: No result within the timeout (perception not running?).
        """
        if not self._requests.has_listener(self.timeout):
            raise PerceptionError(f"nobody listens on {PERCEPTION_COMMAND.name}: no perception")
        result = self._requests.request({"command": name, **arguments}, self.timeout)
        if result is None:
            raise PerceptionError(
                f"no result from perception for {name!r} within {self.timeout:g} s"
            )
        return result
