"""Nothing lost when a node restarts under a sender's feet: requests are sent again with the same
id until answered, and carried out once; an utterance whose every subscription has gone is sent
again to the one there now. Over the in-process session, with subscriptions that drop messages
as a DDS reader not yet matched (or already dead) does."""

from __future__ import annotations

import json
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from net_helpers import streaming_camera

from kille.errors import KilleError
from kille.frame import RGBDFrame
from kille.net import console_client, requests
from kille.net.camera_node import CameraNode
from kille.net.console_client import ConsoleClient
from kille.net.perception_client import PerceptionClient
from kille.net.perception_node import PerceptionNode
from kille.net.requests import RecentRequests, Requester
from kille.net.session import InProcessBus, InProcessSession, Publisher, Received
from kille.net.topics import (
    DIALOGUE_HEAR,
    DIALOGUE_TURN,
    PERCEPTION_COMMAND,
    PERCEPTION_RESULT,
    STRING,
)
from kille.net.wire import COMMAND_QOS, QoS


@pytest.fixture(autouse=True)
def quick_resends(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(requests, "RESEND_S", 0.05)
    monkeypatch.setattr(console_client, "RECHECK_S", 0.02)


def string(session: InProcessSession, text: str) -> Any:
    return session.wire.types[STRING](data=text)


def test_a_request_lost_on_the_way_is_sent_again_and_answered() -> None:
    bus = InProcessBus()
    node = InProcessSession(bus, "node")
    results = node.publisher(PERCEPTION_RESULT.name, STRING)
    seen: list[str] = []

    def answer_all_but_the_first(received: Received) -> None:
        seen.append(received.message.data)
        if len(seen) > 1:  # the first went to a subscription not matched yet
            command = json.loads(received.message.data)
            results.put(string(node, json.dumps({"id": command["id"], "ok": True})))

    node.subscribe(PERCEPTION_COMMAND.name, STRING, answer_all_but_the_first)
    requester = Requester(InProcessSession(bus, "client"), PERCEPTION_COMMAND, PERCEPTION_RESULT)
    result = requester.request({"command": "recognise"}, timeout=5.0)
    assert result is not None and result["ok"] is True
    assert len(seen) == 2 and seen[0] == seen[1]  # the same request, the same id


def test_no_answer_at_all_times_out() -> None:
    bus = InProcessBus()
    InProcessSession(bus, "node").subscribe(PERCEPTION_COMMAND.name, STRING, lambda r: None)
    requester = Requester(InProcessSession(bus, "client"), PERCEPTION_COMMAND, PERCEPTION_RESULT)
    assert requester.request({"command": "recognise"}, timeout=0.3) is None


def test_recent_requests_are_carried_out_once() -> None:
    recent = RecentRequests(size=2)
    assert recent.arrived("a") == (True, None)
    assert recent.arrived("a") == (False, None)  # still running
    recent.answered("a", "result a")
    assert recent.arrived("a") == (False, "result a")
    assert recent.arrived("") == (True, None) and recent.arrived("") == (True, None)
    recent.arrived("b")
    recent.arrived("c")  # "a" is forgotten, the oldest of three
    assert recent.arrived("a") == (True, None)


@pytest.fixture
def camera(cup_frames: list[RGBDFrame]) -> Iterator[tuple[InProcessBus, CameraNode]]:
    bus = InProcessBus()
    with streaming_camera(bus, cup_frames) as node:
        yield bus, node


def test_perception_learns_once_from_a_learn_sent_twice(
    camera: tuple[InProcessBus, CameraNode], tmp_path: Path
) -> None:
    bus, _ = camera
    perception = PerceptionNode(InProcessSession(bus, "perception"), tmp_path, scans=3).start()
    tutor = InProcessSession(bus, "tutor")
    results: list[dict[str, Any]] = []
    arrived = threading.Condition()

    def collect(received: Received) -> None:
        with arrived:
            results.append(json.loads(received.message.data))
            arrived.notify_all()

    tutor.subscribe(PERCEPTION_RESULT.name, STRING, collect)
    commands = tutor.publisher(PERCEPTION_COMMAND.name, STRING)
    try:
        learn = json.dumps({"id": "7", "command": "learn", "label": "cup"})
        commands.put(string(tutor, learn))
        commands.put(string(tutor, learn))  # sent again while the first still runs
        with arrived:
            assert arrived.wait_for(lambda: len(results) == 1, timeout=30)
        commands.put(string(tutor, learn))  # and after: its result again, not a second lesson
        with arrived:
            assert arrived.wait_for(lambda: len(results) == 2, timeout=30)
        assert results[0] == results[1] and results[0]["ok"]
        forgot = PerceptionClient(tutor).request("forget", label="cup")
        assert forgot["removed"] == 1
    finally:
        perception.stop()


class Vanishing(InProcessSession):
    """A session whose publishers report the subscriptions a test sets (as the ROS 2 graph
    lists them)."""

    readers: frozenset[bytes] = frozenset({b"old"})

    def publisher(self, topic: str, msgtype: str, qos: QoS = COMMAND_QOS) -> Publisher:
        declared = super().publisher(topic, msgtype, qos)
        declared.subscriber_gids = lambda: self.readers  # type: ignore[method-assign]
        return declared


def test_an_utterance_whose_subscriptions_all_left_is_sent_again() -> None:
    bus = InProcessBus()
    dialogue = InProcessSession(bus, "dialogue")
    turns = dialogue.publisher(DIALOGUE_TURN.name, STRING)
    heard: list[str] = []
    console_session = Vanishing(bus, "console")
    lost: dict[str, frozenset[bytes] | None] = {"then": frozenset({b"new"})}

    def dialogue_restarting(received: Received) -> None:
        heard.append(received.message.data)
        if lost["then"] is not None:  # the dead node's subscription took it
            console_session.readers, lost["then"] = lost["then"], None
            return
        source = {"gid": received.gid.hex(), "sequence": received.sequence}
        turns.put(string(dialogue, json.dumps({"replies": ["hello"], "reply_to": source})))

    dialogue.subscribe(DIALOGUE_HEAR.name, STRING, dialogue_restarting)
    console = ConsoleClient(console_session, timeout=5)
    assert console.say("Hi.") == ["hello"]
    assert heard == ["Hi.", "Hi."]
    heard.clear()
    console_session.readers = frozenset({b"new", b"other"})
    assert console.say("Hi again.") == ["hello"] and heard == ["Hi again."]  # once
    heard.clear()
    lost["then"] = frozenset({b"new"})  # lost, but a subscription it went to is still there
    console.timeout = 0.5
    with pytest.raises(KilleError, match="no reply"):
        console.say("Anyone?")
    assert heard == ["Anyone?"]


def test_an_utterance_is_not_sent_again_while_a_subscription_it_reached_is_there() -> None:
    assert not console_client._gone(frozenset({b"a"}), frozenset({b"a", b"b"}))
    assert not console_client._gone(frozenset({b"a"}), frozenset())  # nobody to send to yet
    assert not console_client._gone(None, frozenset({b"b"}))  # the transport cannot tell
    assert console_client._gone(frozenset({b"a"}), frozenset({b"b"}))


def test_a_turn_without_its_publishers_gid_answers_the_message_of_its_sequence() -> None:
    console = ConsoleClient(InProcessSession(InProcessBus(), "console"))
    wanted = {"gid": "ab" * 16, "sequence": 7}
    console.turns = [
        {"replies": ["another console's"], "reply_to": {"gid": "cd" * 16, "sequence": 7}},
        {
            "replies": ["Jazzy's, for number 6"],
            "reply_to": {"gid": console_client.NO_GID, "sequence": 6},
        },
        {
            "replies": ["Jazzy's, for number 7"],
            "reply_to": {"gid": console_client.NO_GID, "sequence": 7},
        },
    ]
    assert console._answer(0, wanted) == console.turns[2]
    console.turns.append({"replies": ["bridge style"]})
    assert console._answer(3, wanted) == console.turns[3]
    console.turns.append({"replies": ["mine"], "reply_to": wanted})
    assert console._answer(4, wanted) == console.turns[4]
    assert console._answer(5, wanted) is None
