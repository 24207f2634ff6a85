"""The page on the distributed processes (the in-process bus stands in for Zenoh): its own agent
on a camera node's frames, or watching and talking to a dialogue node."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("zenoh")
pytest.importorskip("starlette")

from kille.backends.registry import open_backend  # noqa: E402
from kille.net.camera_node import CameraNode  # noqa: E402
from kille.net.console_client import ConsoleClient  # noqa: E402
from kille.net.dialogue_node import DialogueNode  # noqa: E402
from kille.net.perception_node import PerceptionNode  # noqa: E402
from kille.net.session import InProcessBus, InProcessSession  # noqa: E402
from kille.web.app import create_app  # noqa: E402
from kille.web.remote import CAMERA_NODE, RemoteDialogue, camera_node_opener  # noqa: E402
from kille.web.session import open_session  # noqa: E402


def test_the_agent_reads_a_camera_node_and_answers() -> None:
    bus = InProcessBus()
    stop = threading.Event()
    with open_backend("synthetic:tabletop") as backend:
        node = CameraNode(InProcessSession(bus, "kille_camera"), backend, rate=20)
        publishing = threading.Thread(target=node.run, args=(stop,), daemon=True)
        publishing.start()
        opener = camera_node_opener(InProcessSession(bus, "kille_web"), open_backend)
        session = open_session(CAMERA_NODE, opener, scans=1, fps=5)
        try:
            frame = session.camera.read()
            assert frame.shape == (480, 640) and session.latest is not None
            assert "scene-control" not in session.camera.capabilities
            turn = session.submit(lambda: session.say("Do you see the red object on the right?"))
            assert turn.result(timeout=60)["replies"] == ["Yes, I see the red object on the right."]
            overlay = session.submit(session.look).result(timeout=60)
            assert len([s for s in overlay["segments"] if s["kind"] == "table"]) >= 8
            state = session.submit(session.state).result(timeout=60)
            assert state["backend"] == CAMERA_NODE and not state["scene"]["controllable"]
        finally:
            stop.set()
            publishing.join(timeout=10)
            session.close()


@pytest.fixture
def nodes(tmp_path: Path) -> Iterator[InProcessBus]:
    """Camera, perception and dialogue nodes on one in-process bus (Zenoh's stand-in)."""
    bus = InProcessBus()
    stop = threading.Event()
    perception = PerceptionNode(InProcessSession(bus, "perception"), tmp_path, scans=2).start()
    with open_backend("synthetic:tabletop") as backend:
        camera = CameraNode(InProcessSession(bus, "camera"), backend, rate=20)
        publishing = threading.Thread(target=camera.run, args=(stop,), daemon=True)
        publishing.start()
        dialogue = DialogueNode(InProcessSession(bus, "dialogue")).start()
        try:
            yield bus
        finally:
            dialogue.stop()
            stop.set()
            publishing.join(timeout=10)
            perception.stop()


def receive_until(socket: Any, wanted: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
    for _ in range(500):
        message = socket.receive()
        if message.get("text") is not None and wanted(data := json.loads(message["text"])):
            return data
    raise AssertionError("no such message")


def receive_both(
    socket: Any, first: Callable[[dict[str, Any]], bool], second: Callable[[dict[str, Any]], bool]
) -> tuple[dict[str, Any], dict[str, Any]]:
    """The first message of each of two kinds, whichever order they come in."""
    found: dict[int, dict[str, Any]] = {}
    for _ in range(500):
        message = socket.receive()
        if message.get("text") is None:
            continue
        data = json.loads(message["text"])
        for index, wanted in enumerate((first, second)):
            if index not in found and wanted(data):
                found[index] = data
        if len(found) == 2:
            return found[0], found[1]
    raise AssertionError(f"no such messages (found {sorted(found)})")


def test_the_page_watches_and_talks_to_a_dialogue_node(nodes: InProcessBus) -> None:
    pytest.importorskip("httpx2")
    from starlette.testclient import TestClient

    session = RemoteDialogue(InProcessSession(nodes, "kille_web"), fps=5)
    console = ConsoleClient(InProcessSession(nodes, "console"), timeout=60)
    with TestClient(create_app(session)) as client, client.websocket_connect("/ws") as socket:
        assert receive_until(socket, lambda m: m["type"] == "state")["scene"] == {
            "controllable": False,
            "objects": [],
            "focus": None,
        }
        say = {"type": "say", "text": "Do you see the red object on the right?", "id": 3}
        socket.send_text(json.dumps(say))
        turn = receive_until(socket, lambda m: m["type"] == "turn")
        assert turn["request"] == 3
        assert turn["replies"] == ["Yes, I see the red object on the right."]
        assert turn["act"] == "AskSee(def,[red,right],object)" and turn["act_probability"] == 1.0
        assert "action" in turn and "action_probability" in turn
        # the node's state comes on a topic of its own: before or after the request's "done"
        state, done = receive_both(
            socket,
            lambda m: m["type"] == "state" and bool(m["variables"]),
            lambda m: m["type"] == "done",
        )
        assert "a_u" in {v["name"] for v in state["variables"]}
        assert done["request"] == 3
        # a console's turn reaches the page too
        assert console.say("Where are the objects?")
        heard = receive_until(socket, lambda m: m["type"] == "turn")
        assert heard["user"] == "Where are the objects?" and heard["request"] is None
        # an n-best list in the console's syntax goes to the n-best topic
        nbest = "do you see a red object (0.7) ; do you see a boat (0.2)"
        socket.send_text(json.dumps({"type": "say", "text": nbest, "id": 4}))
        turn = receive_until(socket, lambda m: m["type"] == "turn" and m["request"] == 4)
        assert turn["user"] == "do you see a red object"
        assert turn["replies"] == ["Yes, I see 2 red objects."]
        assert turn["nbest"] == [["do you see a red object", 0.7], ["do you see a boat", 0.2]]
        # what the page cannot do here is an error to it, and it goes on
        socket.send_text(json.dumps({"type": "save", "id": 5}))
        error = receive_until(socket, lambda m: m["type"] == "error")
        assert error["request"] == 5 and "--memory" in error["message"]
        dialogue = client.get("/api/state").json()["dialogue"]
        assert [line["text"] for line in dialogue if line["speaker"] == "user"] == [
            "Do you see the red object on the right?",
            "Where are the objects?",
            "do you see a red object",
        ]
        frames = client.get("/camera.jpg")
        assert frames.status_code == 200 and frames.content[:3] == b"\xff\xd8\xff"


def test_a_dialogue_nodes_early_feedback_shows_as_the_words_are_typed(
    nodes: InProcessBus,
) -> None:
    pytest.importorskip("httpx2")
    from starlette.testclient import TestClient

    session = RemoteDialogue(InProcessSession(nodes, "kille_web"), fps=5)
    console = ConsoleClient(InProcessSession(nodes, "console"), timeout=60)
    with TestClient(create_app(session)) as client, client.websocket_connect("/ws") as socket:
        receive_until(socket, lambda m: m["type"] == "state")
        # the words go to the node as they are typed: nothing purple is in view
        socket.send_text(json.dumps({"type": "typing", "text": "do you see the purp"}))
        socket.send_text(json.dumps({"type": "typing", "text": "do you see the purple "}))
        feedback = receive_until(socket, lambda m: m["type"] == "feedback")
        assert feedback["text"] == "I do not see any purple object."
        assert feedback["heard"] == "do you see the purple" and feedback["act"] == "early"
        # typed again: the changed words are taken back, and the utterance ends at the node
        socket.send_text(json.dumps({"type": "typing", "text": "do you see the red obj"}))
        say = {"type": "say", "text": "Do you see the red object on the right?", "id": 7}
        socket.send_text(json.dumps(say))
        turn = receive_until(socket, lambda m: m["type"] == "turn")
        assert turn["request"] == 7 and turn["user"] == "do you see the red object on the right"
        assert turn["replies"] == ["Yes, I see the red object on the right."]
        dialogue = client.get("/api/state").json()["dialogue"]
        assert [(line["speaker"], line["act"]) for line in dialogue[:2]] == [
            ("kille", "early"),
            ("user", "AskSee(def,[red,right],object)"),
        ]
        # someone else speaks while words are typed here: the node ends them first, and the
        # page's utterance then goes whole
        socket.send_text(json.dumps({"type": "typing", "text": "where are the"}))
        deadline = time.monotonic() + 30
        while session._sent != ["where", "are", "the"] and time.monotonic() < deadline:
            time.sleep(0.01)  # sent (the in-process bus queues them at the node at once)
        assert console.say("Hello.")
        socket.send_text(json.dumps({"type": "say", "text": "Where are the objects?", "id": 8}))
        turn = receive_until(socket, lambda m: m["type"] == "turn" and m["request"] == 8)
        assert turn["user"] == "Where are the objects?" and turn["replies"]
        dialogue = client.get("/api/state").json()["dialogue"]
        users = [line["text"] for line in dialogue if line["speaker"] == "user"]
        assert users[-3:] == ["where are the", "Hello.", "Where are the objects?"]
