"""The dialogue node: the agent's engine, parser and rules, with perception in another process.

Utterances arrive whole as ``std_msgs/String`` on ``/kille/hear``; each reply goes out on
``/kille/say``, and the turn (utterance, act, replies) as JSON on ``/kille/dialogue/turn``.
``scene-changed`` on ``/kille/dialogue/event`` lets the agent look and speak on its own (a turn
without an utterance). The
agent is kille's own :class:`~kille.agent.Agent`: its visual searches read frames from the camera
topics (:class:`~kille.net.network_camera.NetworkCamera`) and its perception actions run on the
perception node (:class:`~kille.net.remote_actions.RemoteActions`). The nouns perception knows
(its transient-local labels topic) join the lexicon, so a restarted dialogue process that kept no
disk of its own still understands every object it was taught.
"""

from __future__ import annotations

import json
import queue
import sys
import threading
from pathlib import Path

from kille.agent import LEXICON_FILE, RULES, Agent, Turn
from kille.errors import KilleError, ModelFileError
from kille.net.network_camera import NetworkCamera
from kille.net.perception_client import PerceptionClient
from kille.net.remote_actions import RemoteActions
from kille.net.session import Publisher, Received, Session
from kille.net.topics import (
    DIALOGUE_EVENT,
    DIALOGUE_HEAR,
    DIALOGUE_SAY,
    DIALOGUE_TURN,
    PERCEPTION_LABELS,
    SCENE_CHANGED,
    STRING,
)
from kille.parser.lexicon import Lexicon


class DialogueNode:
    """The agent behind topics.

    Args:
        session: Where the topics live.
        rules: The dialogue domain.
        memory: A folder the lexicon is loaded from and saved to after every turn, or None.
    """

    def __init__(
        self, session: Session, rules: str | Path = RULES, memory: Path | None = None
    ) -> None:
        self.session = session
        self.memory = memory
        if memory is not None:
            _make_directory(memory)
        self.camera = NetworkCamera(session).open()
        self.agent = Agent(self.camera, rules, memory=None)
        if memory is not None and (memory / LEXICON_FILE).exists():
            self.agent.parser.lexicon = Lexicon.load(memory / LEXICON_FILE)
        # The agent attaches its own PerceptionActions; the remote stand-in takes its place, so
        # the engine runs its modules in the same order as in process.
        remote = RemoteActions(PerceptionClient(session), self.agent.actions.actions)
        modules = self.agent.system.modules
        modules[modules.index(self.agent.actions)] = remote
        self._utterances: queue.Queue[tuple[str, str] | None] = queue.Queue()
        self._lock = threading.Lock()
        self._taught: queue.Queue[str] = queue.Queue()
        self._worker = threading.Thread(target=self._serve, name="dialogue", daemon=True)
        self._say: Publisher | None = None
        self._turns: Publisher | None = None

    def start(self) -> DialogueNode:
        """Declare the topics and start answering; returns self."""
        self._say = self.session.publisher(DIALOGUE_SAY.name, STRING, DIALOGUE_SAY.qos)
        self._turns = self.session.publisher(DIALOGUE_TURN.name, STRING, DIALOGUE_TURN.qos)
        self.session.subscribe(
            PERCEPTION_LABELS.name, STRING, self._on_labels, PERCEPTION_LABELS.qos
        )
        self.session.subscribe(DIALOGUE_HEAR.name, STRING, self._on_utterance, DIALOGUE_HEAR.qos)
        self.session.subscribe(DIALOGUE_EVENT.name, STRING, self._on_event, DIALOGUE_EVENT.qos)
        self._worker.start()
        return self

    def stop(self) -> None:
        """Stop answering (the session is the caller's to close)."""
        self._utterances.put(None)
        self._worker.join(timeout=10)
        self.camera.close()

    def answer(self, text: str) -> Turn:
        """One turn: the agent hears ``text``; the replies and the turn are published."""
        with self._lock:
            self._learn_nouns()
            turn = self.agent.say(text)
            if self.memory is not None:
                self.agent.parser.lexicon.save(self.memory / LEXICON_FILE)
        self._publish(turn)
        return turn

    def notice_scene_change(self) -> Turn:
        """The scene changed: the agent's own turn (perhaps silent) is published."""
        with self._lock:
            self._learn_nouns()
            turn = self.agent.notice_scene_change()
        self._publish(turn)
        return turn

    def _publish(self, turn: Turn) -> None:
        assert self._say is not None and self._turns is not None
        for reply in turn.replies:
            self._say.put(self.session.wire.types[STRING](data=reply))
        document = {"user": turn.user, "act": turn.act, "replies": list(turn.replies)}
        self._turns.put(self.session.wire.types[STRING](data=json.dumps(document)))

    def _on_utterance(self, received: Received) -> None:
        self._utterances.put(("say", str(received.message.data)))

    def _on_event(self, received: Received) -> None:
        if received.message.data == SCENE_CHANGED:
            self._utterances.put(("scene", ""))

    def _on_labels(self, received: Received) -> None:
        try:
            labels = json.loads(received.message.data).get("labels", [])
        except (json.JSONDecodeError, AttributeError):
            return
        for label in labels:
            if isinstance(label, str) and label.strip():
                self._taught.put(label)
        if self._lock.acquire(blocking=False):
            try:
                self._learn_nouns()
            finally:
                self._lock.release()

    def _learn_nouns(self) -> None:
        """Teach the lexicon the labels perception announced (never waits for a turn: a turn
        may be waiting for perception, whose announcement arrives first)."""
        while not self._taught.empty():
            self.agent.parser.lexicon.add_noun(self._taught.get())

    def _serve(self) -> None:
        while True:
            item = self._utterances.get()
            if item is None:
                return
            kind, text = item
            try:
                self.answer(text) if kind == "say" else self.notice_scene_change()
            except (KilleError, OSError) as error:
                print(f"kille: dialogue: {text!r} failed: {error}", file=sys.stderr, flush=True)


def _make_directory(directory: Path) -> None:
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ModelFileError(
            f"cannot create the memory directory: {error}", path=directory
        ) from None
