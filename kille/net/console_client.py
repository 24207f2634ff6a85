"""The tutor's side of the dialogue node: say an utterance, get the turn's replies."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Mapping
from typing import Any

from kille.agent.agent import Turn
from kille.errors import KilleError
from kille.net.session import Publisher, Received, Session
from kille.net.topics import (
    DIALOGUE_EVENT,
    DIALOGUE_HEAR,
    DIALOGUE_HEAR_NBEST,
    DIALOGUE_HEAR_WORD,
    DIALOGUE_TURN,
    SCENE_CHANGED,
    STRING,
)
from kille.net.wire import GID_SIZE
from kille.parser.incremental import words_of

NO_GID = bytes(GID_SIZE).hex()
"""The gid of a message that came without an attachment."""
RECHECK_S = 0.2
"""Seconds between looks at whether the subscriptions a message went to are still there."""


class ConsoleClient:
    """Publishes utterances on ``/kille/hear`` (word by word on ``/kille/hear/word``, n-best lists
    on ``/kille/hear/nbest``; events on ``/kille/dialogue/event``) and waits for their turns on
    ``/kille/dialogue/turn``. Turns are matched to what this client sent by their ``reply_to``,
    so several consoles (and other ROS 2 nodes) may talk to one dialogue node at once.

    Args:
        session: Where the topics live.
        timeout: Seconds :meth:`say` waits for the turn.
    """

    def __init__(self, session: Session, timeout: float = 30.0) -> None:
        self.session = session
        self.timeout = timeout
        self.turns: list[dict[str, Any]] = []
        self._arrived = threading.Condition()
        session.subscribe(DIALOGUE_TURN.name, STRING, self._on_turn, DIALOGUE_TURN.qos)
        self._hear = session.publisher(DIALOGUE_HEAR.name, STRING, DIALOGUE_HEAR.qos)
        self._words = session.publisher(DIALOGUE_HEAR_WORD.name, STRING, DIALOGUE_HEAR_WORD.qos)
        self._nbest = session.publisher(DIALOGUE_HEAR_NBEST.name, STRING, DIALOGUE_HEAR_NBEST.qos)
        self._events = session.publisher(DIALOGUE_EVENT.name, STRING, DIALOGUE_EVENT.qos)

    def say(self, text: str) -> list[str]:
        """Say ``text``; the replies of its turn.

        Raises:
            KilleError: No turn came back within the timeout (no dialogue node running?).
        """
        return list(self.turn(text).replies)

    def turn(self, text: str) -> Turn:
        """Say ``text``; its whole turn (utterance, act, replies)."""
        return self._exchange(self._hear, [text])

    def turn_by_words(self, text: str) -> Turn:
        """Say ``text`` one word per message, as an incremental recogniser would; its turn."""
        return self._exchange(self._words, [*words_of(text), ""])

    def turn_nbest(self, hypotheses: Mapping[str, float]) -> Turn:
        """Send a recogniser's n-best list ``{text: probability}``; its turn."""
        return self._exchange(self._nbest, [json.dumps(dict(hypotheses))])

    def notice_scene_change(self) -> Turn:
        """Tell the agent the scene changed; its own turn (perhaps without a reply)."""
        return self._exchange(self._events, [SCENE_CHANGED])

    def _exchange(self, publisher: Publisher, messages: list[str]) -> Turn:
        """Publish ``messages`` and wait for the one turn they make; sent again if every
        subscription they were sent to has gone meanwhile (a dialogue node killed and restarted
        at that moment: DDS matches the new one a little later).

        Raises:
            KilleError: Nobody listens, no turn in time, or the dialogue node could not take
                the input (its message).
        """
        if not publisher.wait_for_subscribers(self.timeout):
            raise KilleError(f"nobody listens on {publisher.topic}: is a dialogue node running?")
        deadline = time.monotonic() + self.timeout
        with self._arrived:
            start = len(self.turns)
            readers, wanted = self._send(publisher, messages)
            while (document := self._answer(start, wanted)) is None:
                left = deadline - time.monotonic()
                if left <= 0:
                    raise KilleError(
                        f"no reply on {DIALOGUE_TURN.name} within {self.timeout:g} s:"
                        " is a dialogue node running and connected?"
                    )
                self._arrived.wait(min(RECHECK_S, left))
                if _gone(readers, publisher.subscriber_gids()):
                    readers, wanted = self._send(publisher, messages)
        if "error" in document:
            raise KilleError(f"the dialogue node could not take it: {document['error']}")
        replies = tuple(str(reply) for reply in document.get("replies", []))
        user, act = document.get("user"), document.get("act")
        return Turn(None if user is None else str(user), None if act is None else str(act), replies)

    def _send(
        self, publisher: Publisher, messages: list[str]
    ) -> tuple[frozenset[bytes] | None, dict[str, Any]]:
        """Publish ``messages``; the subscriptions known before, and the ``reply_to`` of the
        turn they make."""
        readers = publisher.subscriber_gids()
        sequence = 0
        for text in messages:
            sequence = publisher.put(self.session.wire.types[STRING](data=text))
        return readers, {"gid": publisher.gid.hex(), "sequence": sequence}

    def _answer(self, start: int, wanted: dict[str, Any]) -> dict[str, Any] | None:
        """The first turn since ``start`` in reply to ``wanted``. A turn that does not know its
        message's publisher (a zero gid: a sender whose transport did not report it) answers
        the message of its sequence number; one that knows neither (no attachment: bridge
        style) is taken in order."""
        for document in self.turns[start:]:
            reply_to = document.get("reply_to")
            if reply_to == wanted or not isinstance(reply_to, dict):
                return document
            if reply_to.get("gid") == NO_GID and reply_to.get("sequence") in (
                0,
                wanted["sequence"],
            ):
                return document
        return None

    def _on_turn(self, received: Received) -> None:
        try:
            turn = json.loads(received.message.data)
        except json.JSONDecodeError:
            return
        if isinstance(turn, dict):
            with self._arrived:
                self.turns.append(turn)
                self._arrived.notify_all()


def _gone(readers: frozenset[bytes] | None, now: frozenset[bytes] | None) -> bool:
    """Whether every subscription in ``readers`` has left, and another one is there now."""
    if not readers or not now:
        return False
    return readers.isdisjoint(now)
