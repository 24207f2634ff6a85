"""The speech node over the in-process session: words, revokes and n-best lists reach the
dialogue node; replies on /kille/say are spoken; taught labels join its language model."""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from net_helpers import streaming_camera

from kille.backends.registry import open_backend
from kille.net.dialogue_node import DialogueNode
from kille.net.perception_node import PerceptionNode
from kille.net.session import InProcessBus, InProcessSession
from kille.net.speech_node import SpeechNode
from kille.net.topics import (
    DIALOGUE_HEAR_NBEST,
    DIALOGUE_HEAR_WORD,
    DIALOGUE_TURN,
    PERCEPTION_LABELS,
    REVOKE_WORD,
    STRING,
)
from kille.speech.synthesis import cached_speech


def wait_for(condition: Callable[[], bool], timeout: float = 30) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.02)


def turns_on(bus: InProcessBus) -> list[dict[str, object]]:
    turns: list[dict[str, object]] = []
    InProcessSession(bus, "watcher").subscribe(
        DIALOGUE_TURN.name, STRING, lambda r: turns.append(json.loads(r.message.data))
    )
    return turns


@pytest.fixture
def bus(tmp_path: Path) -> Iterator[InProcessBus]:
    """A bus with a camera streaming a cup and a perception node."""
    bus = InProcessBus()
    with open_backend("synthetic:small") as backend:
        backend.show("cup-1")  # type: ignore[attr-defined]
        frames = [backend.read() for _ in range(2)]
    perception = PerceptionNode(InProcessSession(bus, "perception"), tmp_path, scans=2).start()
    with streaming_camera(bus, frames):
        try:
            yield bus
        finally:
            perception.stop()


def test_spoken_utterance_through_speech_and_dialogue_nodes(bus: InProcessBus) -> None:
    turns = turns_on(bus)
    said: list[str] = []
    dialogue = DialogueNode(InProcessSession(bus, "dialogue")).start()
    speech = SpeechNode(InProcessSession(bus, "speech"), speak=said.append).start()
    try:
        recognition = speech.hear(cached_speech("festival:kal_diphone", "This is a cup."))
        assert recognition.text == "this is a cup"
        wait_for(lambda: bool(turns) and bool(said))
        assert turns[0]["act"] == "Teach(cup)" and turns[0]["user"] == "this is a cup"
        assert said == turns[0]["replies"] == ["OK, I learned a cup."]
        assert speech.replies.get(timeout=1) == said[0]
    finally:
        speech.stop()
        dialogue.stop()


def test_the_speech_node_waits_for_a_dialogue_node_to_listen() -> None:
    bus = InProcessBus()
    speech = SpeechNode(InProcessSession(bus, "speech")).start()
    try:
        assert not speech.wait_for_dialogue(0.05)  # nobody subscribed: words would be lost
        dialogue = DialogueNode(InProcessSession(bus, "dialogue")).start()
        try:
            assert speech.wait_for_dialogue(5.0)
        finally:
            dialogue.stop()
    finally:
        speech.stop()


def test_revokes_and_nbest_on_the_wire(bus: InProcessBus) -> None:
    turns = turns_on(bus)
    dialogue = DialogueNode(InProcessSession(bus, "dialogue")).start()
    client = InProcessSession(bus, "recogniser")
    words = client.publisher(DIALOGUE_HEAR_WORD.name, STRING, DIALOGUE_HEAR_WORD.qos)
    nbest = client.publisher(DIALOGUE_HEAR_NBEST.name, STRING, DIALOGUE_HEAR_NBEST.qos)
    message = client.wire.types[STRING]
    try:
        for word in ("forget", "a", "box", REVOKE_WORD, "book"):
            words.put(message(data=word))
        nbest.put(message(data=json.dumps({"forget a book": 0.7, "forget a box": 0.2})))
        wait_for(lambda: bool(turns))
        assert turns[0]["user"] == "forget a book"
        assert turns[0]["act"] == "Forget(book)"
        a_u = dialogue.agent.system.query("a_u")
        assert a_u.prob("Forget(box)") == pytest.approx(0.2, abs=0.01)
        assert len(turns) == 1  # the n-best list ended the word-by-word utterance
    finally:
        dialogue.stop()


def test_taught_labels_join_the_language_model() -> None:
    bus = InProcessBus()
    labels = InProcessSession(bus, "perception").publisher(
        PERCEPTION_LABELS.name, STRING, PERCEPTION_LABELS.qos
    )
    speech = SpeechNode(InProcessSession(bus, "speech")).start()
    try:
        message = InProcessSession(bus, "maker").wire.types[STRING]
        labels.put(message(data=json.dumps({"labels": ["zorp"]})))
        wait_for(lambda: speech.lexicon.knows_noun("zorp"))
        assert speech.hear(cached_speech("festival:kal_diphone", "This is a zorp.")).text == (
            "this is a zorp"
        )
    finally:
        speech.stop()
