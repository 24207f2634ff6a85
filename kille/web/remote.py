"""``kille web --connect``: the page on the distributed processes (``docs/distributed.md``).

Two ways. With the backend spec :data:`CAMERA_NODE` the agent runs in the web process, on the
frames a ``kille node camera`` publishes (:func:`camera_node_opener`). With ``--dialogue``
(:class:`RemoteDialogue`) no agent runs here: the page watches and talks to a ``kille node
dialogue`` — every turn on ``/kille/dialogue/turn`` (whoever spoke: a console, a speech node or
this page), the information state on ``/kille/dialogue/state``, the camera node's frames, what
the agent says before an utterance ends on ``/kille/dialogue/feedback`` — and what is typed goes
word by word to ``/kille/hear/word`` as it is typed (so the node hears it as it would a
recogniser, and may answer early), the utterance ending there (one the node was not hearing as it
was typed, such as one posted to ``/api/message`` or typed while someone else spoke to the node,
goes whole to ``/kille/hear``; an n-best list to ``/kille/hear/nbest``).
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from typing import Any

from kille.agent.agent import MAX_WORDS
from kille.agent.console import NBEST
from kille.backends.base import Backend
from kille.engine.console import parse_nbest
from kille.errors import KilleError
from kille.net.network_camera import NetworkCamera
from kille.net.session import Received, Session
from kille.net.topics import (
    DIALOGUE_FEEDBACK,
    DIALOGUE_HEAR,
    DIALOGUE_HEAR_NBEST,
    DIALOGUE_HEAR_WORD,
    DIALOGUE_STATE,
    DIALOGUE_TURN,
    REVOKE_WORD,
    STRING,
)
from kille.parser.incremental import words_of
from kille.web.camera import SharedCamera
from kille.web.session import DIALOGUE_KEPT, MAX_TEXT, Message, PageSession

CAMERA_NODE = "node:camera"
LISTENER_WAIT = 5.0
"""Seconds an utterance waits for a dialogue node to listen."""
TURN_WAIT = 30.0
"""Seconds an utterance waits for its turn."""


def camera_node_opener(
    session: Session, fallback: Callable[[str], Backend]
) -> Callable[[str], Backend]:
    """An opener for which :data:`CAMERA_NODE` is the camera topics of ``session`` and any
    other spec is opened by ``fallback``."""

    def opener(spec: str) -> Backend:
        if spec != CAMERA_NODE:
            return fallback(spec)
        return NetworkCamera(session).open()

    return opener


class RemoteDialogue(PageSession):
    """The page's view of a dialogue node in another process.

    Args:
        network: The session the topics live on.
        fps: The rate the frame pump keeps the stream at.
        turn_wait: Seconds an utterance waits for its turn.
    """

    def __init__(self, network: Session, fps: float = 15.0, turn_wait: float = TURN_WAIT) -> None:
        camera = SharedCamera(NetworkCamera(network).open())
        super().__init__(camera, lambda spec: NetworkCamera(network).open(), fps)
        self.network = network
        self.backend_spec = "dialogue node (frames: camera node)"
        self.turn_wait = turn_wait
        self._variables: list[Message] = []
        self._arrived = threading.Condition()
        self._waiting: dict[tuple[str, int], Message | None] = {}
        """What this page said, by (publisher gid, sequence): None until its turn arrives."""
        self._requests: dict[tuple[str, int], tuple[object, float, Any]] = {}
        self._hear = network.publisher(DIALOGUE_HEAR.name, STRING, DIALOGUE_HEAR.qos)
        self._nbest = network.publisher(DIALOGUE_HEAR_NBEST.name, STRING, DIALOGUE_HEAR_NBEST.qos)
        self._word = network.publisher(DIALOGUE_HEAR_WORD.name, STRING, DIALOGUE_HEAR_WORD.qos)
        self._sent: list[str] = []
        """The words typed here that the node is hearing (on the worker's thread)."""
        self._words_ended = threading.Event()
        """Set when the node ended those words itself (someone else spoke meanwhile)."""
        network.subscribe(DIALOGUE_TURN.name, STRING, self._on_turn, DIALOGUE_TURN.qos)
        network.subscribe(DIALOGUE_STATE.name, STRING, self._on_state, DIALOGUE_STATE.qos)
        network.subscribe(
            DIALOGUE_FEEDBACK.name, STRING, self._on_feedback, DIALOGUE_FEEDBACK.qos
        )

    def _follow(self, text: str) -> None:
        """The words typed so far go to the node as from a recogniser: those changed since are
        taken back (``<revoke>``), the new ones sent (nothing while no node listens)."""
        if self._word.has_subscribers():
            self._send_words(words_of(text)[:MAX_WORDS])

    def _send_words(self, words: list[str]) -> None:
        """Bring the words the node hears from this page to ``words``."""
        if self._words_ended.is_set():
            self._words_ended.clear()
            self._sent = []
        kept = 0
        for sent, word in zip(self._sent, words, strict=False):
            if sent != word:
                break
            kept += 1
        for message in [REVOKE_WORD] * (len(self._sent) - kept) + words[kept:]:
            self._word.put(self.network.wire.types[STRING](data=message))
        self._sent = list(words)

    def say(self, text: str, request: object = None) -> Message:
        """Send ``text`` to the dialogue node (an n-best list, in the console's syntax, to its
        n-best topic) and wait for its turn, which every page was sent on arrival. While the node
        hears the words typed, the utterance ends there: the words changed since are taken
        back, the rest sent, then the empty word (the turn's utterance is the words as heard);
        an n-best list takes them all back first.

        Raises:
            KilleError: Too long, a bad n-best list, no dialogue node listening, no turn in
                time, or the node could not take it (its message).
        """
        if len(text) > MAX_TEXT:
            raise KilleError(
                f"an utterance of {len(text)} characters is too long (at most {MAX_TEXT})"
            )
        with self._typing_lock:
            self._typing = None  # a typed view still waiting would send its words again
        nbest = parse_nbest(text) if NBEST.search(text) else None
        publisher, data = (self._nbest, json.dumps(nbest)) if nbest else (self._hear, text)
        if self._sent and not self._words_ended.is_set():  # the node is hearing the words typed
            words = [] if nbest else words_of(text)[:MAX_WORDS]
            self._send_words(words)
            if words:
                publisher, data = self._word, ""  # ends the utterance
        self._sent = []
        if not publisher.wait_for_subscribers(LISTENER_WAIT):
            raise KilleError(f"nobody listens on {publisher.topic}: is a dialogue node running?")
        with self._arrived:
            sequence = publisher.put(self.network.wire.types[STRING](data=data))
            key = (publisher.gid.hex(), sequence)
            self._waiting[key] = None
            self._requests[key] = (request, time.perf_counter(), nbest)
            arrived = self._arrived.wait_for(lambda: self._waiting[key] is not None, self.turn_wait)
            message = self._waiting.pop(key)
            self._requests.pop(key, None)
        if not arrived or message is None:
            raise KilleError(
                f"no turn on {DIALOGUE_TURN.name} within {self.turn_wait:g} s: is the dialogue "
                "node running and connected?"
            )
        if message["type"] == "error":
            raise KilleError(message["message"])
        return message

    def scene(self, kind: str, value: object) -> Message:
        raise KilleError("watching a dialogue node, the page cannot change the camera node's scene")

    def switch_backend(self, spec: str) -> Message:
        raise KilleError("watching a dialogue node, the frames are the camera node's")

    def save(self, directory: str | None) -> Message:
        raise KilleError(
            "the dialogue and perception nodes keep what was learned (their --memory folders)"
        )

    def state(self) -> Message:
        """The dialogue so far and the node's latest information state."""
        return {
            "type": "state",
            "dialogue": self.dialogue[-DIALOGUE_KEPT:],
            "variables": self._variables,
            "categories": [],
            "relations": [],
            "scene": self._scene_state(),
            "backend": self.backend_spec,
            "memory": None,
        }

    def _ground(self, text: str, final: bool) -> Message:
        """The searches run in the dialogue node, which does not publish them: none shown."""
        return {"type": "grounding", "text": text, "final": final, "words": [], "searches": []}

    def _on_turn(self, received: Received) -> None:
        """A turn of the dialogue node (anyone's): into the dialogue, to every page."""
        try:
            document = json.loads(received.message.data)
        except json.JSONDecodeError:
            return
        if not isinstance(document, dict):
            return
        with self._arrived:
            key = _reply_key(document)
            ours = key[0] == self._word.gid.hex() and key not in self._waiting
            if ours and "error" not in document:
                self._words_ended.set()  # someone spoke while words were typed here
            request, started, nbest = self._requests.get(key, (None, None, None))
            message = self._message(document, request, started, nbest)
            if message["type"] == "turn":
                self._record(message)
            if message["type"] == "turn" or key not in self._waiting:
                self.emit(message)  # an error of this page's own is its answer alone
            if key in self._waiting:
                self._waiting[key] = message
                self._arrived.notify_all()
        if message["type"] == "turn":
            self.emit(self.state())

    def _on_feedback(self, received: Received) -> None:
        """What the node said before an utterance ended (anyone's): into the dialogue, to every
        page."""
        try:
            document = json.loads(received.message.data)
        except json.JSONDecodeError:
            return
        if not isinstance(document, dict) or not isinstance(document.get("text"), str):
            return
        heard = document.get("heard")
        line = {
            "speaker": "kille",
            "text": document["text"],
            "act": "early",
            "heard": heard if isinstance(heard, str) else "",
        }
        with self._arrived:
            self.dialogue.append(line)
            del self.dialogue[:-DIALOGUE_KEPT]
        self.emit({"type": "feedback"} | line)

    def _on_state(self, received: Received) -> None:
        try:
            document = json.loads(received.message.data)
        except json.JSONDecodeError:
            return
        variables = document.get("variables") if isinstance(document, dict) else None
        if isinstance(variables, list):
            self._variables = [v for v in variables if isinstance(v, dict)]
            self.emit(self.state())

    def _message(
        self, document: dict[str, Any], request: object, started: float | None, nbest: Any
    ) -> Message:
        user = document.get("user")
        if "error" in document:
            return {
                "type": "error",
                "message": f"the dialogue node could not take {user!r}: {document['error']}",
                "request": request,
            }
        return {
            "type": "turn",
            "request": request,
            "user": None if user is None else str(user),
            "act": document.get("act"),
            "act_probability": document.get("act_probability"),
            "action": document.get("action"),
            "action_probability": document.get("action_probability"),
            "replies": [str(reply) for reply in document.get("replies", [])],
            "nbest": None if not nbest else [[text, round(p, 4)] for text, p in nbest.items()],
            "seconds": None if started is None else round(time.perf_counter() - started, 4),
        }

    def _record(self, message: Message) -> None:
        if message["user"] is not None:
            self.dialogue.append(
                {
                    "speaker": "user",
                    "text": message["user"],
                    "act": message["act"],
                    "probability": message["act_probability"],
                    "nbest": message["nbest"],
                }
            )
        for reply in message["replies"]:
            self.dialogue.append(
                {
                    "speaker": "kille",
                    "text": reply,
                    "act": message["action"],
                    "probability": message["action_probability"],
                }
            )
        del self.dialogue[:-DIALOGUE_KEPT]


def _reply_key(document: dict[str, Any]) -> tuple[str, int]:
    reply_to = document.get("reply_to")
    if not isinstance(reply_to, dict):
        return ("", -1)
    gid, sequence = reply_to.get("gid"), reply_to.get("sequence")
    return (str(gid), sequence if isinstance(sequence, int) else -1)
