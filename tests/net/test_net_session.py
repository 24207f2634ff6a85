"""Sessions: the same publish/subscribe behaviour over Zenoh (loopback) and in process."""

from __future__ import annotations

import platform
import socket
import threading
from collections.abc import Iterator
from typing import Any

import pytest
import zenoh

from kille.net.allocator import keep_freed_buffers
from kille.net.config import NetConfig
from kille.net.session import (
    AdvancedQoS,
    InProcessBus,
    InProcessSession,
    Received,
    Session,
    ZenohSession,
    zenoh_config,
)
from kille.net.wire import EntityInfo, QoS, WireFormat, publisher_gid

STRING = "std_msgs/msg/String"
LATCHED = QoS(reliable=True, depth=1, transient_local=True)


def free_endpoint() -> str:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{probe.getsockname()[1]}"


class Inbox:
    """Collects messages and waits for them."""

    def __init__(self) -> None:
        self.items: list[Received] = []
        self._arrived = threading.Condition()

    def __call__(self, received: Received) -> None:
        with self._arrived:
            self.items.append(received)
            self._arrived.notify_all()

    def wait_for(self, count: int, timeout: float = 10.0) -> list[str]:
        with self._arrived:
            assert self._arrived.wait_for(lambda: len(self.items) >= count, timeout=timeout)
        return [item.message.data for item in self.items]

    def has_any(self, timeout: float) -> bool:
        return self.has_more(0, timeout)

    def has_more(self, count: int, timeout: float) -> bool:
        with self._arrived:
            return self._arrived.wait_for(lambda: len(self.items) > count, timeout=timeout)


def string(session: Session, text: str) -> Any:
    return session.wire.types[STRING](data=text)


@pytest.fixture
def zenoh_pair() -> Iterator[tuple[Session, Session, str]]:
    endpoint = free_endpoint()
    first = ZenohSession(NetConfig(listen=(endpoint,), shared_memory=False), "first")
    second = ZenohSession(NetConfig(connect=(endpoint,), shared_memory=False), "second")
    try:
        yield first, second, endpoint
    finally:
        second.close()
        first.close()


def publish_until_heard(publisher: Any, session: Session, inbox: Inbox, text: str) -> None:
    """Zenoh declarations take a moment to spread: repeat the first message until it arrives."""
    for _ in range(100):
        publisher.put(string(session, text))
        if inbox.has_any(timeout=0.1):
            return
    raise AssertionError("nothing arrived")


def test_zenoh_delivers_typed_messages_with_attachment(
    zenoh_pair: tuple[Session, Session, str],
) -> None:
    first, second, _ = zenoh_pair
    inbox = Inbox()
    second.subscribe("/kille/say", STRING, inbox)
    say = first.publisher("/kille/say", STRING)
    publish_until_heard(say, first, inbox, "hello")
    say.put(string(first, "again"))
    texts = inbox.wait_for(2)
    assert texts[-1] == "again"
    last = inbox.items[-1]
    assert last.sequence == say._sequence and last.timestamp_ns > 0 and last.gid == say.gid


def test_zenoh_late_joiner_gets_the_latched_sample(
    zenoh_pair: tuple[Session, Session, str],
) -> None:
    first, _, endpoint = zenoh_pair
    labels = first.publisher("/kille/perception/labels", STRING, LATCHED)
    labels.put(string(first, "old"))
    labels.put(string(first, "cup"))
    with ZenohSession(NetConfig(connect=(endpoint,), shared_memory=False), "late") as late:
        inbox = Inbox()
        late.subscribe("/kille/perception/labels", STRING, inbox, LATCHED)
        assert inbox.wait_for(1) == ["cup"]


@pytest.mark.parametrize(
    ("qos", "expected"),
    [
        # rmw_zenoh: volatile → a publisher and a subscriber without options.
        (QoS(reliable=True, depth=10), AdvancedQoS()),
        (QoS(reliable=False, depth=5), AdvancedQoS()),
        # transient local → a cache of `depth`, publisher and subscriber detection, history
        # of `depth` from every publisher detected (late ones too).
        (QoS(reliable=False, depth=3, transient_local=True), AdvancedQoS(3, 3)),
        # reliable + transient local → also the sporadic heartbeat (500 ms) and recovery.
        (QoS(reliable=True, depth=1, transient_local=True), AdvancedQoS(1, 1, 0.5, True)),
    ],
)
def test_advanced_options_follow_rmw_zenoh(qos: QoS, expected: AdvancedQoS) -> None:
    assert AdvancedQoS.of(qos) == expected


def test_zenoh_publisher_gid_is_the_hash_of_its_token(
    zenoh_pair: tuple[Session, Session, str],
) -> None:
    first, _, _ = zenoh_pair
    say = first.publisher("/kille/say", STRING)
    assert isinstance(first, ZenohSession)
    entity = EntityInfo(first.zid, 0, 1, "first", "/kille/say", STRING, QoS(), True)
    token = first.wire.entity_token(entity)
    assert say.gid == publisher_gid(token)


def test_reliable_transient_local_subscriber_recovers_samples_missed_while_cut_off() -> None:
    endpoint = free_endpoint()
    router_config = zenoh_config(NetConfig(mode="router", listen=(endpoint,), shared_memory=False))
    client = NetConfig(mode="client", connect=(endpoint,), listen=(), shared_memory=False)
    qos = QoS(reliable=True, depth=10, transient_local=True)
    router = zenoh.open(router_config)
    with ZenohSession(client, "writer") as writer, ZenohSession(client, "reader") as reader:
        inbox = Inbox()
        reader.subscribe("/kille/log", STRING, inbox, qos)
        log = writer.publisher("/kille/log", STRING, qos)
        publish_until_heard(log, writer, inbox, "before")
        router.close()  # both are clients: nothing reaches the reader now
        log.put(string(writer, "missed 1"))
        log.put(string(writer, "missed 2"))
        router = zenoh.open(router_config)
        try:
            texts = inbox.wait_for(3, timeout=15.0)
        finally:
            router.close()
    assert texts.count("missed 1") == texts.count("missed 2") == 1
    assert texts[-2:] == ["missed 1", "missed 2"]


def test_bridge_style_has_no_attachment() -> None:
    endpoint = free_endpoint()
    wire = WireFormat(key_style="ros2dds")
    config = NetConfig(listen=(endpoint,), shared_memory=False, wire=wire)
    with ZenohSession(config, "bridge") as session:
        inbox = Inbox()
        session.subscribe("/kille/say", STRING, inbox)
        say = session.publisher("/kille/say", STRING)
        publish_until_heard(say, session, inbox, "hi")
    assert inbox.items[0].message.data == "hi"


def test_in_process_delivery_and_latching() -> None:
    bus = InProcessBus()
    talker, listener = InProcessSession(bus, "talker"), InProcessSession(bus, "listener")
    inbox = Inbox()
    listener.subscribe("/kille/say", STRING, inbox)
    talker.publisher("/kille/say", STRING).put(string(talker, "hello"))
    assert inbox.wait_for(1) == ["hello"]
    assert inbox.items[0].sequence == 1
    other = talker.publisher("/kille/say", STRING)
    assert other.put(string(talker, "again")) == 1
    assert inbox.wait_for(2) and inbox.items[1].gid == other.gid != inbox.items[0].gid
    latched = talker.publisher("/kille/labels", STRING, LATCHED)
    latched.put(string(talker, "a"))
    latched.put(string(talker, "b"))
    late = Inbox()
    listener.subscribe("/kille/labels", STRING, late, LATCHED)
    assert late.wait_for(1) == ["b"]


def test_a_failing_subscriber_does_not_stop_delivery(capsys: pytest.CaptureFixture[str]) -> None:
    bus = InProcessBus()
    session = InProcessSession(bus, "node")

    def broken(received: Received) -> None:
        raise RuntimeError("bug")

    inbox = Inbox()
    session.subscribe("/t", STRING, broken)
    session.subscribe("/t", STRING, inbox)
    session.publisher("/t", STRING).put(string(session, "x"))
    assert inbox.wait_for(1) == ["x"]
    assert "subscriber failed" in capsys.readouterr().err


def test_zenoh_publisher_knows_when_someone_listens(
    zenoh_pair: tuple[Session, Session, str],
) -> None:
    first, second, _ = zenoh_pair
    say = first.publisher("/kille/say", STRING)
    assert not say.has_subscribers()
    assert not say.wait_for_subscribers(0.05)
    second.subscribe("/kille/say", STRING, Inbox())
    assert say.wait_for_subscribers(10)


def test_in_process_undeclared_subscription_gets_nothing() -> None:
    bus = InProcessBus()
    talker, listener = InProcessSession(bus, "talker"), InProcessSession(bus, "listener")
    kept, ended = Inbox(), Inbox()
    listener.subscribe("/kille/say", STRING, kept)
    subscription = listener.subscribe("/kille/say", STRING, ended)
    say = talker.publisher("/kille/say", STRING)
    say.put(string(talker, "one"))
    subscription.undeclare()
    subscription.undeclare()
    say.put(string(talker, "two"))
    assert kept.wait_for(2) == ["one", "two"]
    assert [item.message.data for item in ended.items] == ["one"]


def test_zenoh_undeclared_subscription_leaves_the_publisher_alone(
    zenoh_pair: tuple[Session, Session, str],
) -> None:
    first, second, _ = zenoh_pair
    inbox = Inbox()
    subscription = second.subscribe("/kille/say", STRING, inbox)
    say = first.publisher("/kille/say", STRING)
    publish_until_heard(say, first, inbox, "hello")
    subscription.undeclare()
    for _ in range(100):
        if not say.has_subscribers():
            break
        threading.Event().wait(0.05)
    assert not say.has_subscribers()
    heard = len(inbox.items)
    say.put(string(first, "unheard"))
    assert not inbox.has_more(heard, timeout=0.3)


def test_freed_frame_buffers_stay_in_the_process() -> None:
    if platform.libc_ver()[0] != "glibc":
        assert keep_freed_buffers() is False
        return
    assert keep_freed_buffers() is True
    assert keep_freed_buffers() is True  # again: the same settings
