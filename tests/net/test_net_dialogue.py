"""The dialogue node over the in-process session: the agent's turns with perception in another
node, replies on /kille/say, nouns from perception's labels in the lexicon."""

from __future__ import annotations

import itertools
import json
import re
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from kille.agent.actions import Action, PerceptionActions
from kille.backends.base import FunctionBackend
from kille.errors import BackendError, CommandError, KilleError
from kille.frame import RGBDFrame
from kille.net.camera_node import CameraNode
from kille.net.console_client import ConsoleClient
from kille.net.dialogue_node import DialogueNode
from kille.net.frames import frame_to_messages
from kille.net.network_camera import NetworkCamera
from kille.net.perception_commands import decode_facts, encode_facts
from kille.net.perception_node import PerceptionNode
from kille.net.remote_actions import RemoteActions
from kille.net.session import InProcessBus, InProcessSession
from kille.net.topics import (
    CAMERA_INFO_TOPIC,
    CAMERA_RGB,
    DIALOGUE_FEEDBACK,
    DIALOGUE_SAY,
    DIALOGUE_TURN,
    PERCEPTION_LABELS,
    ROBOT_COMMAND,
    STRING,
)


class Streaming:
    """A camera node publishing in a thread while a test runs."""

    def __init__(self, camera: CameraNode) -> None:
        self.stop = threading.Event()
        self.thread = threading.Thread(target=camera.run, args=(self.stop,), daemon=True)


@pytest.fixture
def world(cup_frames: list[RGBDFrame], tmp_path: Path) -> Iterator[tuple[InProcessBus, Path]]:
    bus = InProcessBus()
    memory = tmp_path / "perception"
    perception = PerceptionNode(InProcessSession(bus, "perception"), memory, scans=3).start()
    with FunctionBackend.from_frames(cup_frames, loop=True) as backend:
        streaming = Streaming(CameraNode(InProcessSession(bus, "camera"), backend, rate=30))
        streaming.thread.start()
        try:
            yield bus, memory
        finally:
            streaming.stop.set()
            streaming.thread.join()
            perception.stop()


@pytest.fixture
def dialogue(world: tuple[InProcessBus, Path]) -> Iterator[DialogueNode]:
    """A dialogue node answering on the world's bus."""
    node = DialogueNode(InProcessSession(world[0], "dialogue")).start()
    try:
        yield node
    finally:
        node.stop()


def test_teach_and_ask_through_the_nodes(world: tuple[InProcessBus, Path], tmp_path: Path) -> None:
    bus, memory = world
    said: list[str] = []
    InProcessSession(bus, "listener").subscribe(
        DIALOGUE_SAY.name, STRING, lambda received: said.append(received.message.data)
    )
    dialogue = DialogueNode(InProcessSession(bus, "dialogue"), memory=tmp_path / "dialogue")
    dialogue.start()
    console = ConsoleClient(InProcessSession(bus, "console"), timeout=30)
    try:
        assert console.say("This is a cup.") == ["OK, I learned a cup."]
        assert "a cup" in console.say("What is this?")[0]
    finally:
        dialogue.stop()
    assert said[0] == "OK, I learned a cup."
    assert (memory / "objects.json").exists()
    assert (tmp_path / "dialogue" / "lexicon.yaml").exists()


def test_perception_labels_join_the_lexicon(tmp_path: Path) -> None:
    bus = InProcessBus()
    labels = InProcessSession(bus, "perception").publisher(
        PERCEPTION_LABELS.name, STRING, PERCEPTION_LABELS.qos
    )
    labels.put(labels_message(["teddy bear"]))
    dialogue = DialogueNode(InProcessSession(bus, "dialogue")).start()
    try:
        assert dialogue.agent.parser.lexicon.knows_noun("teddy bear")
    finally:
        dialogue.stop()


def labels_message(labels: list[str]) -> object:
    session = InProcessSession(InProcessBus(), "maker")
    return session.wire.types[STRING](data=json.dumps({"labels": labels}))


def test_no_perception_is_a_failed_percept() -> None:
    dialogue = DialogueNode(InProcessSession(InProcessBus(), "dialogue"))
    modules = dialogue.agent.system.modules
    remote = next(module for module in modules if isinstance(module, RemoteActions))
    assert not any(isinstance(module, PerceptionActions) for module in modules)
    remote.client.timeout = 0.2
    assert remote.run(Action("Learn", ("cup",)), "Learn(cup)") == {"percept": "Failed(Learn)"}


def test_facts_round_trip_through_json() -> None:
    facts = {
        "percept": "Recognised(cup)",
        "focus_label": {"cup": 0.75, "book": 0.25},
        "visible": frozenset({"cup", "book"}),
        "focus_second": None,
        "instances": 2.0,
    }
    assert decode_facts(json.loads(json.dumps(encode_facts(facts)))) == facts
    with pytest.raises(CommandError, match="no JSON form"):
        encode_facts({"x": object()})
    with pytest.raises(CommandError, match="cannot read"):
        decode_facts({"x": [1]})


def test_network_camera_takes_frames_only_while_read(cup_frames: list[RGBDFrame]) -> None:
    bus = InProcessBus()
    probe = InProcessSession(bus, "probe").publisher(CAMERA_RGB.name, CAMERA_RGB.msgtype)
    with FunctionBackend.from_frames(cup_frames[:1], loop=True) as backend:
        streaming = Streaming(CameraNode(InProcessSession(bus, "camera"), backend, rate=50))
        streaming.thread.start()
        try:
            with NetworkCamera(InProcessSession(bus, "dialogue"), linger=0.2) as camera:
                assert not camera.subscribed and not probe.has_subscribers()
                first, second = camera.read(), camera.read()
                assert camera.subscribed and probe.has_subscribers()
                assert second.timestamp > first.timestamp
                np.testing.assert_array_equal(first.rgb, cup_frames[0].rgb)
                deadline = time.monotonic() + 5
                while camera.subscribed and time.monotonic() < deadline:
                    time.sleep(0.02)
                assert not camera.subscribed and not probe.has_subscribers()
                assert camera.read().timestamp > second.timestamp
            assert not probe.has_subscribers()
        finally:
            streaming.stop.set()
            streaming.thread.join()


def test_network_camera_without_a_camera_says_so() -> None:
    with NetworkCamera(InProcessSession(InProcessBus(), "dialogue"), timeout=0.1) as camera:
        with pytest.raises(BackendError, match="is a camera node running"):
            camera.read()
        assert camera.subscribed


def test_network_camera_whose_frames_arrive_incomplete_says_so(cup_frames: list[RGBDFrame]) -> None:
    """Colour and camera info arrive, depth never (large messages lost on the way): the read
    says what arrived instead of asking whether a camera runs."""
    bus = InProcessBus()
    session = InProcessSession(bus, "camera")
    rgb, info = (
        session.publisher(t.name, t.msgtype, t.qos) for t in (CAMERA_RGB, CAMERA_INFO_TOPIC)
    )
    done = threading.Event()

    def publish() -> None:
        for stamp in itertools.count(1):
            if done.is_set():
                return
            messages = frame_to_messages(session.wire, cup_frames[0], stamp)
            rgb.put(messages.rgb)
            info.put(messages.camera_info)
            time.sleep(0.01)

    publisher = threading.Thread(target=publish)
    publisher.start()
    try:
        with NetworkCamera(InProcessSession(bus, "dialogue"), timeout=1.0) as camera:
            with pytest.raises(BackendError, match="no whole camera frame within 1 s") as raised:
                camera.read()
    finally:
        done.set()
        publisher.join()
    assert re.search(
        r"though [1-9]\d* colour, 0 depth and [1-9]\d* camera-info messages arrived",
        str(raised.value),
    )
    assert "Camera drivers" in str(raised.value)


def test_words_one_by_one_make_the_same_turn_as_the_whole_utterance(
    world: tuple[InProcessBus, Path], dialogue: DialogueNode
) -> None:
    bus, _ = world
    console = ConsoleClient(InProcessSession(bus, "console"), timeout=30)
    taught = console.turn_by_words("This is a cup.")
    assert taught.user == "this is a cup" and taught.replies == ("OK, I learned a cup.",)
    asked = console.turn_by_words("What is this?")
    assert asked.act == console.turn("What is this?").act
    assert "a cup" in asked.replies[0]


def test_an_utterance_left_unfinished_is_answered_before_the_next(
    world: tuple[InProcessBus, Path], dialogue: DialogueNode
) -> None:
    bus, _ = world
    for word in ("this", "is", "a", "cup"):
        assert dialogue.hear(word) is None
    turns: list[str] = []
    InProcessSession(bus, "listener").subscribe(
        DIALOGUE_TURN.name, STRING, lambda received: turns.append(received.message.data)
    )
    dialogue.answer("What is this?")
    first, second = (json.loads(turn) for turn in turns)
    assert first["user"] == "this is a cup" and first["replies"] == ["OK, I learned a cup."]
    assert second["user"] == "What is this?"


def test_n_best_lists_and_their_errors(
    world: tuple[InProcessBus, Path], dialogue: DialogueNode
) -> None:
    bus, _ = world
    console = ConsoleClient(InProcessSession(bus, "console"), timeout=30)
    turn = console.turn_nbest({"This is a box.": 0.35, "This is a cup.": 0.45})
    assert turn.replies == ("OK, I learned a cup.",)
    with pytest.raises(KilleError, match="add up to at most 1"):
        console.turn_nbest({"This is a cup.": 0.9, "This is a cap.": 0.9})
    with pytest.raises(KilleError, match="n-best list is a JSON object"):
        console._exchange(console._nbest, ['["This is a cup."]'])
    with pytest.raises(KilleError, match="must be JSON"):
        console._exchange(console._nbest, ["{not json"])
    assert "a cup" in console.say("What is this?")[0]


def test_two_consoles_at_once_each_get_their_own_turns(
    world: tuple[InProcessBus, Path], dialogue: DialogueNode
) -> None:
    bus, _ = world
    first = ConsoleClient(InProcessSession(bus, "first"), timeout=30)
    second = ConsoleClient(InProcessSession(bus, "second"), timeout=30)
    answers: dict[str, str] = {}

    def ask(console: ConsoleClient, text: str) -> None:
        answers[text] = console.turn(text).user or ""

    first.say("This is a cup.")
    threads = [
        threading.Thread(target=ask, args=(console, text))
        for console, text in ((first, "What is this?"), (second, "Hello."))
    ]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert answers == {"What is this?": "What is this?", "Hello.": "Hello."}
    assert len({turn["reply_to"]["gid"] for turn in first.turns}) == 2


def test_instructions_are_published_and_early_feedback_is_said(
    world: tuple[InProcessBus, Path], dialogue: DialogueNode
) -> None:
    bus, _ = world
    commands: list[dict[str, str | None]] = []
    said: list[str] = []
    listener = InProcessSession(bus, "listener")
    listener.subscribe(
        ROBOT_COMMAND.name, STRING, lambda r: commands.append(json.loads(r.message.data))
    )
    listener.subscribe(DIALOGUE_SAY.name, STRING, lambda r: said.append(r.message.data))
    early: list[dict[str, object]] = []
    listener.subscribe(
        DIALOGUE_FEEDBACK.name, STRING, lambda r: early.append(json.loads(r.message.data))
    )
    turn = dialogue.answer("Pick up the biggest object.")
    assert turn.replies == ("I am picking up the biggest object.",)
    (command,) = commands
    assert command["verb"] == "pickup" and command["target"] and command["relation"] is None
    for word in ("do", "you", "see", "the", "purple"):
        dialogue.hear(word)
    assert said[-1] == "I do not see any purple object."
    (feedback,) = early  # the early reply alone, with the words heard so far
    assert feedback == {"text": said[-1], "heard": "do you see the purple"}
    dialogue.hear("<revoke>")
    dialogue.hear("object")
    turn_heard = dialogue.hear("")
    assert turn_heard is not None and turn_heard.user == "do you see the object"
    assert said[-1].startswith("Which object:")
