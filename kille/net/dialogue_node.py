"""The dialogue node: the agent's engine, parser and rules, with perception in another process.

Utterances arrive as ``std_msgs/String``: whole on ``/kille/hear``, word by word on
``/kille/hear/word`` (each word parsed and its searches narrowed as it arrives; an empty message
ends the utterance), or as a recogniser's n-best list on ``/kille/hear/nbest``. Each reply goes
out on ``/kille/say``, and the turn (utterance, act, replies, the probabilities of the act and
of the agent's action) as JSON on ``/kille/dialogue/turn`` (with an ``error`` instead when the
input could not be taken), then the information state on ``/kille/dialogue/state``.
``scene-changed`` on ``/kille/dialogue/event`` lets the agent look and speak on its own (a turn
without an utterance). The agent is kille's own :class:`~kille.agent.agent.Agent`: its visual
searches read frames from the camera topics while it grounds an utterance
(:class:`~kille.net.network_camera.NetworkCamera`) and its perception actions run on the
perception node (:class:`~kille.net.remote_actions.RemoteActions`). The nouns perception knows
(its transient-local labels topic) join the lexicon, so a restarted dialogue process that kept no
disk of its own still understands every object it was taught.
"""

from __future__ import annotations

import json
import queue
import sys
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from kille.agent.actions import ACTIONS
from kille.agent.agent import LEXICON_FILE, RULES, Agent, Turn, read_lexicon
from kille.agent.instructions import Instruction
from kille.engine import summary
from kille.errors import KilleError, ModelFileError
from kille.memory_folder import MemoryFolder
from kille.net.network_camera import NetworkCamera
from kille.net.noun_ranking import RemoteLearnedNouns
from kille.net.perception_client import PerceptionClient
from kille.net.remote_actions import RemoteActions
from kille.net.session import Publisher, Received, Session
from kille.net.topics import (
    DIALOGUE_EVENT,
    DIALOGUE_FEEDBACK,
    DIALOGUE_HEAR,
    DIALOGUE_HEAR_NBEST,
    DIALOGUE_HEAR_WORD,
    DIALOGUE_SAY,
    DIALOGUE_STATE,
    DIALOGUE_TURN,
    PERCEPTION_LABELS,
    REVOKE_WORD,
    ROBOT_COMMAND,
    SCENE_CHANGED,
    STRING,
)
from kille.parser.incremental import words_of


@dataclass(frozen=True)
class Source:
    """Which message a turn answers: its publisher's gid and the message's sequence number
    (the turn's ``reply_to``, so a client waits for the answer to its own message)."""

    gid: bytes
    sequence: int

    @classmethod
    def of(cls, received: Received) -> Source:
        """The source of a received message."""
        return cls(received.gid, received.sequence)

    def as_json(self) -> dict[str, Any]:
        """``{"gid": hex, "sequence": n}``."""
        return {"gid": self.gid.hex(), "sequence": self.sequence}


@dataclass(frozen=True)
class Heard:
    """Input waiting for the dialogue worker.

    Attributes:
        kind: ``say``, ``word``, ``nbest`` or ``scene``.
        text: The message's text.
        source: The message it came in.
    """

    kind: str
    text: str
    source: Source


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
        lexicon = read_lexicon(MemoryFolder(memory)) if memory is not None else None
        self._saved_lexicon = lexicon.dump() if lexicon is not None else ""
        # Perception actions run on the perception node, and it ranks the objects for taught
        # nouns in visual searches (its memory, not ours).
        client = PerceptionClient(session)
        self._labels: frozenset[str] = frozenset()
        self.agent = Agent(
            self.camera,
            rules,
            memory=None,
            lexicon=lexicon,
            actions=RemoteActions(client, ACTIONS),
            nouns=RemoteLearnedNouns(client, lambda: self._labels),
            carrier=self._command,
        ).setup()
        self._utterances: queue.Queue[Heard | None] = queue.Queue()
        self._lock = threading.Lock()
        self._words: list[str] = []
        self._words_source: Source | None = None
        self._taught: queue.Queue[str] = queue.Queue()
        self._worker = threading.Thread(target=self._serve, name="dialogue", daemon=True)
        self._say: Publisher | None = None
        self._turns: Publisher | None = None
        self._commands: Publisher | None = None
        self._state: Publisher | None = None
        self._feedback: Publisher | None = None

    def start(self) -> DialogueNode:
        """Declare the topics and start answering; returns self."""
        self._say = self.session.publisher(DIALOGUE_SAY.name, STRING, DIALOGUE_SAY.qos)
        self._turns = self.session.publisher(DIALOGUE_TURN.name, STRING, DIALOGUE_TURN.qos)
        self._commands = self.session.publisher(ROBOT_COMMAND.name, STRING, ROBOT_COMMAND.qos)
        self._state = self.session.publisher(DIALOGUE_STATE.name, STRING, DIALOGUE_STATE.qos)
        self._feedback = self.session.publisher(
            DIALOGUE_FEEDBACK.name, STRING, DIALOGUE_FEEDBACK.qos
        )
        self.session.subscribe(
            PERCEPTION_LABELS.name, STRING, self._on_labels, PERCEPTION_LABELS.qos
        )
        for topic, kind in (
            (DIALOGUE_HEAR, "say"),
            (DIALOGUE_HEAR_WORD, "word"),
            (DIALOGUE_HEAR_NBEST, "nbest"),
        ):
            self.session.subscribe(topic.name, STRING, self._queue(kind), topic.qos)
        self.session.subscribe(DIALOGUE_EVENT.name, STRING, self._on_event, DIALOGUE_EVENT.qos)
        self._worker.start()
        return self

    def stop(self) -> None:
        """Stop answering (the session is the caller's to close)."""
        self._utterances.put(None)
        self._worker.join(timeout=10)
        self.camera.close()

    def answer(self, text: str, source: Source | None = None) -> Turn:
        """One turn: the agent hears ``text``; the replies and the turn (in reply to ``source``)
        are published."""
        return self._take_turn(lambda: self.agent.say(text), source)

    def answer_nbest(self, hypotheses: Mapping[str, float], source: Source | None = None) -> Turn:
        """One turn from a recogniser's n-best list (see :meth:`kille.agent.agent.Agent.say_nbest`).

        Raises:
            KilleError: The probabilities are negative or add up to more than 1.
        """
        if self._words:
            return self._take_turn(lambda: self._end_words(hypotheses), source, ends_words=True)
        return self._take_turn(lambda: self.agent.say_nbest(hypotheses), source)

    def hear(self, word: str, source: Source | None = None) -> Turn | None:
        """One word of an utterance heard incrementally: parsed and searched for at once. An
        empty word ends the utterance; its turn is published and returned."""
        if not word.strip():
            return self._take_turn(self._end_words, source, ends_words=True)
        with self._lock:
            self._learn_nouns()
            self._words_source = source
            if word.strip() == REVOKE_WORD:
                if self._words:
                    self._words.pop()
                    self.agent.revoke()
                return None
            early: list[str] = []
            for piece in words_of(word):
                self._words.append(piece)
                early += self.agent.hear(piece)
            heard = " ".join(self._words)
        assert self._say is not None and self._feedback is not None
        string = self.session.wire.types[STRING]
        for reply in early:  # "I do not see any purple object." before the utterance ends
            self._say.put(string(data=reply))
            document: dict[str, Any] = {"text": reply, "heard": heard}
            if source is not None:
                document["reply_to"] = source.as_json()
            self._feedback.put(string(data=json.dumps(document)))
        return None

    def _command(self, instruction: Instruction) -> str:
        """An instruction the agent carries out, published for whatever moves things."""
        if self._commands is None:
            return "CannotCarry"
        data = json.dumps(instruction.as_dict())
        self._commands.put(self.session.wire.types[STRING](data=data))
        return f"Carried({instruction.verb})"

    def notice_scene_change(self, source: Source | None = None) -> Turn:
        """The scene changed: the agent's own turn (perhaps silent) is published."""
        return self._take_turn(self.agent.notice_scene_change, source)

    def _take_turn(
        self, take: Callable[[], Turn], source: Source | None, ends_words: bool = False
    ) -> Turn:
        """Run one turn of the agent and publish it; an utterance still being heard word by word
        is ended first (its turn is published before, in reply to its last word)."""
        with self._lock:
            self._learn_nouns()
            if self._words and not ends_words:
                ended = self._end_words()
                self._publish(ended, self._words_source, self._facts(ended))
            turn = take()
            facts = self._facts(turn)
            lexicon_text = self.agent.parser.lexicon.dump()
            if self.memory is not None and lexicon_text != self._saved_lexicon:
                MemoryFolder(self.memory).write({LEXICON_FILE: lexicon_text.encode("utf-8")})
                self._saved_lexicon = lexicon_text
        self._publish(turn, source, facts)
        return turn

    def _end_words(self, nbest: Mapping[str, float] | None = None) -> Turn:
        """End the utterance heard word by word (lock held); with the recogniser's n-best list
        its words are the best hypothesis, with their probability, beside the others."""
        words, self._words = self._words, []
        text = " ".join(words)
        if not nbest:
            return self.agent.end_utterance(text)
        others = {hypothesis: p for hypothesis, p in nbest.items() if hypothesis != text}
        confidence = nbest.get(text, max(0.0, 1.0 - sum(others.values())))
        return self.agent.end_utterance(text, others, confidence)

    def _facts(self, turn: Turn) -> tuple[dict[str, Any], str]:
        """What the turn's document says beside the turn (the act's probability, the agent's
        action and its probability) and the state's JSON text (lock held)."""
        system = self.agent.system
        _, act_p = summary.most_likely(system, "a_u") if turn.act else (None, None)
        action, action_p = summary.most_likely(system, "a_m")
        extra = {"act_probability": act_p, "action": action, "action_probability": action_p}
        return extra, json.dumps({"variables": summary.variables(system)})

    def _publish(
        self, turn: Turn, source: Source | None, facts: tuple[dict[str, Any], str]
    ) -> None:
        assert self._say is not None and self._state is not None
        for reply in turn.replies:
            self._say.put(self.session.wire.types[STRING](data=reply))
        extra, state = facts
        document = {"user": turn.user, "act": turn.act, "replies": list(turn.replies), **extra}
        self._publish_turn(document, source)
        self._state.put(self.session.wire.types[STRING](data=state))

    def _publish_turn(self, document: dict[str, Any], source: Source | None) -> None:
        assert self._turns is not None
        if source is not None:
            document["reply_to"] = source.as_json()
        self._turns.put(self.session.wire.types[STRING](data=json.dumps(document)))

    def _queue(self, kind: str) -> Callable[[Received], None]:
        def queue_input(received: Received) -> None:
            text = str(received.message.data)
            self._utterances.put(Heard(kind, text, Source.of(received)))

        return queue_input

    def _on_event(self, received: Received) -> None:
        if received.message.data == SCENE_CHANGED:
            self._utterances.put(Heard("scene", "", Source.of(received)))

    def _on_labels(self, received: Received) -> None:
        try:
            labels = json.loads(received.message.data).get("labels", [])
        except (json.JSONDecodeError, AttributeError):
            return
        if not isinstance(labels, list):
            return
        known = [label for label in labels if isinstance(label, str) and label.strip()]
        self._labels = frozenset(known)
        for label in known:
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
            try:
                self._do(item)
            except (KilleError, OSError) as error:
                text = item.text
                print(f"kille: dialogue: {text!r} failed: {error}", file=sys.stderr, flush=True)
                document: dict[str, Any] = {
                    "user": text,
                    "act": None,
                    "replies": [],
                    "error": str(error),
                }
                self._publish_turn(document, item.source)

    def _do(self, item: Heard) -> None:
        if item.kind == "say":
            self.answer(item.text, item.source)
        elif item.kind == "word":
            self.hear(item.text, item.source)
        elif item.kind == "nbest":
            self.answer_nbest(nbest_list(item.text), item.source)
        else:
            self.notice_scene_change(item.source)


def nbest_list(text: str) -> dict[str, float]:
    """An n-best list from its JSON text ``{"hypothesis": probability, ...}``.

    Raises:
        KilleError: Not JSON, or not a mapping of texts to numbers.
    """
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        raise KilleError(f"an n-best list must be JSON: {error}") from None
    if not isinstance(document, dict) or not all(
        isinstance(p, int | float) and not isinstance(p, bool) for p in document.values()
    ):
        raise KilleError('an n-best list is a JSON object {"text": probability, ...}')
    return {str(hypothesis): float(p) for hypothesis, p in document.items()}


def _make_directory(directory: Path) -> None:
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ModelFileError(
            f"cannot create the memory directory: {error}", path=directory
        ) from None
