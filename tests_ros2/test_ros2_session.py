"""kille's rclpy session in one process: the publisher's gid as ROS 2 reports it, and
subscriptions ended from other threads while the executor runs (as the dialogue node's network
camera does around every grounding)."""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Iterator

import pytest

from kille.net import ros2_session
from kille.net.ros2_session import Ros2Session
from kille.net.session import Publisher, Received
from kille.net.wire import COMMAND_QOS, SENSOR_QOS, WireFormat

STRING = "std_msgs/msg/String"
WIRE = WireFormat(domain_id=int(os.environ["ROS_DOMAIN_ID"]), distro=os.environ["ROS_DISTRO"])


@pytest.fixture
def sessions() -> Iterator[tuple[Ros2Session, Ros2Session]]:
    talker, listener = Ros2Session(WIRE, "kille_talker"), Ros2Session(WIRE, "kille_listener")
    try:
        yield talker, listener
    finally:
        talker.close()
        listener.close()


def wait(condition: object, what: str, timeout: float = 10.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():  # type: ignore[operator]
        assert time.monotonic() < deadline, f"no {what}"
        time.sleep(0.01)


def matched(
    sessions: tuple[Ros2Session, Ros2Session], topic: str
) -> tuple[Publisher, list[Received]]:
    """A talker's publisher of ``topic`` matched with the listener's subscription, and what the
    subscription receives."""
    talker, listener = sessions
    got: list[Received] = []
    listener.subscribe(topic, STRING, got.append)
    publisher = talker.publisher(topic, STRING)
    assert publisher.wait_for_subscribers(10)
    return publisher, got


def test_a_message_carries_its_publishers_gid_as_the_graph_lists_it(
    sessions: tuple[Ros2Session, Ros2Session],
) -> None:
    talker, listener = sessions
    publisher, got = matched(sessions, "/kille/test/gid")
    graph = listener._node.get_publishers_info_by_topic
    wait(lambda: graph("/kille/test/gid"), "publisher in the listener's graph")
    assert [bytes(info.endpoint_gid)[:16] for info in graph("/kille/test/gid")] == [publisher.gid]
    sequence = publisher.put(WIRE.types[STRING](data="hello"))
    wait(lambda: got, "message")
    assert got[0].message.data == "hello" and got[0].sequence == sequence
    assert got[0].gid == publisher.gid  # rcl's message info, also where rclpy leaves it out
    assert publisher.subscriber_gids() == frozenset(
        bytes(info.endpoint_gid)[:16]
        for info in talker._node.get_subscriptions_info_by_topic("/kille/test/gid")
    )


def test_a_publisher_sends_the_same_bytes_with_and_without_rclpys_native_publish(
    sessions: tuple[Ros2Session, Ros2Session],
) -> None:
    talker = sessions[0]
    publisher, got = matched(sessions, "/kille/test/raw")
    publisher.put(WIRE.types[STRING](data="native"))
    published: list[bytes] = []

    class WithoutNative:  # an rclpy whose Publisher keeps its C++ publisher elsewhere
        def publish(self, payload: bytes) -> None:
            assert isinstance(payload, bytes)
            published.append(payload)

    fallback = ros2_session._Ros2Publisher(
        talker, WithoutNative(), "/kille/test/raw", STRING, publisher.gid
    )
    fallback.put(WIRE.types[STRING](data="fallback"))
    assert published == [WIRE.serialize(WIRE.types[STRING](data="fallback"), STRING)]
    wait(lambda: got, "message")
    assert [received.message.data for received in got] == ["native"]


def test_subscriptions_ended_from_other_threads_leave_the_executor_running(
    sessions: tuple[Ros2Session, Ros2Session],
) -> None:
    """Subscriptions made and ended from two threads while another process's messages flow: the
    take loop serves a subscription held throughout and one made afterwards, and one ended
    delivers nothing. The message after the churn comes from the listener's own participant,
    whose endpoints Fast DDS matches without discovery traffic: after such churn, Fast DDS's
    endpoint discovery between two participants once stalled for good (session 6, CI, Kilted;
    docs/distributed.md, "Endpoint churn"), which is Fast DDS's and not what this tests."""
    talker, listener = sessions
    held: list[Received] = []
    listener.subscribe("/kille/test/churn", STRING, held.append)
    publisher = talker.publisher("/kille/test/churn", STRING)
    assert publisher.wait_for_subscribers(30)
    stop = threading.Event()

    def publish() -> None:
        while not stop.is_set():
            publisher.put(WIRE.types[STRING](data="x"))
            time.sleep(0.001)

    def churn() -> None:
        for _ in range(50):
            listener.subscribe("/kille/test/churn", STRING, lambda received: None).undeclare()

    publishing = threading.Thread(target=publish, daemon=True)
    publishing.start()
    wait(lambda: held, "message before the churn", timeout=30)
    churning = [threading.Thread(target=churn) for _ in range(2)]
    try:
        for thread in churning:
            thread.start()
        before = len(held)
        for thread in churning:
            thread.join()
        wait(lambda: len(held) > before, "message to the held subscription during the churn", 30)
    finally:
        stop.set()
        publishing.join()
    assert listener._spinner.is_alive(), "the executor died"
    assert listener._loop._thread.is_alive(), "the take loop died"
    late: list[Received] = []
    ended: list[Received] = []
    listener.subscribe("/kille/test/after", STRING, late.append)
    gone = listener.subscribe("/kille/test/after", STRING, ended.append)
    gone.undeclare()
    after = listener.publisher("/kille/test/after", STRING)
    assert after.wait_for_subscribers(30)
    after.put(WIRE.types[STRING](data="still there"))
    wait(lambda: late, "message after the churn", timeout=30)
    assert late[0].message.data == "still there" and not ended


def test_the_take_loop_reports_a_publisher_of_incompatible_qos(
    sessions: tuple[Ros2Session, Ros2Session], capfd: pytest.CaptureFixture[str]
) -> None:
    talker, listener = sessions
    got: list[Received] = []
    listener.subscribe("/kille/test/qos", STRING, got.append, COMMAND_QOS)  # reliable
    talker.publisher("/kille/test/qos", STRING, SENSOR_QOS)  # best effort: never matched
    reported = ""
    deadline = time.monotonic() + 10
    while "offering incompatible QoS" not in reported and time.monotonic() < deadline:
        time.sleep(0.05)
        reported += capfd.readouterr().err
    assert "New publisher discovered on topic '/kille/test/qos', offering incompatible QoS" in (
        reported
    )
    assert not any(map(listener._executor.can_execute, listener._node.subscriptions))


def test_a_session_closed_under_a_callback_that_does_not_return_leaves_the_node_alone(
    monkeypatch: pytest.MonkeyPatch, capfd: pytest.CaptureFixture[str]
) -> None:
    """Closing while the take loop is still inside a callback (or inside rcl: a Fast DDS call
    blocked after a peer was killed) must not destroy what that thread uses: the node and the
    take buffer are left, and the session says so."""
    monkeypatch.setattr(ros2_session, "STOP_WAIT", 0.5)
    talker, listener = Ros2Session(WIRE, "kille_talker"), Ros2Session(WIRE, "kille_listener")
    entered, release = threading.Event(), threading.Event()

    def stuck(received: Received) -> None:
        entered.set()
        release.wait(60)

    try:
        listener.subscribe("/kille/test/stuck", STRING, stuck)
        publisher = talker.publisher("/kille/test/stuck", STRING)
        assert publisher.wait_for_subscribers(30)
        publisher.put(WIRE.types[STRING](data="x"))
        assert entered.wait(30)
        listener.close()
        assert "did not stop within 0.5 s; the node is left" in capfd.readouterr().err
        assert listener._loop._thread.is_alive()
        release.set()
        listener._loop._thread.join(30)
        assert not listener._loop._thread.is_alive()
    finally:
        release.set()
        talker.close()
        listener._loop._thread.join(30)
        listener._node.destroy_node()
        listener._context.shutdown()
