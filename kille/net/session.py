"""Publish and subscribe typed messages: over Zenoh between processes, or inside one process.

Both implementations sit behind :class:`Session`, so a node never knows which it has:

>>> with InProcessSession(InProcessBus(), node="demo") as session:  # doctest: +SKIP
...     say = session.publisher("/kille/say", "std_msgs/msg/String")
...     session.subscribe("/kille/say", "std_msgs/msg/String", lambda received: print(received))
...     say.put(session.wire.types["std_msgs/msg/String"](data="hello"))

Sensor streams use :data:`~kille.net.wire.SENSOR_QOS` (best effort, congestion control DROP: a
slow subscriber loses frames instead of stalling the camera); commands and results use
:data:`~kille.net.wire.COMMAND_QOS` (reliable). A transient-local QoS keeps the last ``depth``
samples for late joiners (a Zenoh publication cache).
"""

from __future__ import annotations

import itertools
import sys
import threading
import time
from abc import ABC, abstractmethod
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from types import TracebackType
from typing import Any, Self

import zenoh
import zenoh.ext

from kille.errors import WireError
from kille.net.allocator import keep_freed_buffers
from kille.net.config import NetConfig
from kille.net.wire import (
    COMMAND_QOS,
    GID_SIZE,
    Attachment,
    EntityInfo,
    QoS,
    WireFormat,
    publisher_gid,
)


@dataclass(frozen=True)
class Received:
    """One message as a subscriber gets it.

    Attributes:
        message: The typed message.
        sequence: The publisher's sequence number (0 when the sample carried no attachment).
        timestamp_ns: The publisher's clock when it sent the message (0 when unknown).
        gid: The publisher's 16-byte gid (zeros when unknown).
    """

    message: Any
    sequence: int
    timestamp_ns: int
    gid: bytes = bytes(GID_SIZE)


Callback = Callable[[Received], None]
_IN_PROCESS_PUBLISHERS = itertools.count(1)


class Publisher(ABC):
    """Sends messages of one type on one topic."""

    def __init__(self, topic: str, msgtype: str) -> None:
        self.topic = topic
        self.msgtype = msgtype
        self._sequence = 0
        self._sequence_lock = threading.Lock()

    def put(self, message: Any) -> int:
        """Send ``message`` (an instance of the publisher's message type); any thread may.
        Returns the message's sequence number."""
        with self._sequence_lock:
            self._sequence += 1
            attachment = Attachment(self._sequence, time.time_ns(), self.gid)
        self._send(message, attachment)
        return attachment.sequence

    def wait_for_subscribers(self, timeout: float) -> bool:
        """Wait until someone subscribes to the topic (messages sent before are lost); whether
        someone did within ``timeout`` seconds."""
        deadline = time.monotonic() + timeout
        while not self.has_subscribers():
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.01)
        return True

    @abstractmethod
    def has_subscribers(self) -> bool:
        """Whether a subscriber matches the topic now."""

    def subscriber_gids(self) -> frozenset[bytes] | None:
        """The gids of the topic's subscriptions known now, dead ones included until the
        transport notices; None where the transport cannot tell them (Zenoh and in process:
        there a message reaches the subscriptions alive when it is sent)."""
        return None

    @property
    @abstractmethod
    def gid(self) -> bytes:
        """The publisher's 16-byte gid (in every sample's attachment)."""

    @abstractmethod
    def _send(self, message: Any, attachment: Attachment) -> None: ...


class Subscription(ABC):
    """A subscription that can be ended before its session closes."""

    @abstractmethod
    def undeclare(self) -> None:
        """Stop delivering to the callback (again: nothing happens)."""


class Session(ABC):
    """A node's connection to the others.

    Args:
        wire: How messages are named and encoded.
        node: The node's name (liveliness tokens, error messages).
    """

    def __init__(self, wire: WireFormat, node: str) -> None:
        self.wire = wire
        self.node = node

    @abstractmethod
    def publisher(self, topic: str, msgtype: str, qos: QoS = COMMAND_QOS) -> Publisher:
        """A publisher of ``msgtype`` on ``topic``."""

    @abstractmethod
    def subscribe(
        self, topic: str, msgtype: str, callback: Callback, qos: QoS = COMMAND_QOS
    ) -> Subscription:
        """Call ``callback`` with every message on ``topic`` (from another thread for Zenoh)
        until the session closes or the subscription is undeclared."""

    @abstractmethod
    def close(self) -> None:
        """Leave the network; publishers and subscriptions stop."""

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()


def _deliver(callback: Callback, received: Received, topic: str) -> None:
    """Run a subscriber's callback; a failure is reported and the subscription lives on."""
    try:
        callback(received)
    except Exception as error:  # a node's bug must not kill the transport thread
        print(f"kille: {topic}: subscriber failed: {error!r}", file=sys.stderr, flush=True)


class InProcessBus:
    """The shared medium of in-process sessions: subscriptions by topic."""

    def __init__(self) -> None:
        self._subscribers: dict[str, list[tuple[str, Callback]]] = defaultdict(list)
        self._latched: dict[str, list[bytes]] = defaultdict(list)
        self._lock = threading.Lock()

    def add(self, topic: str, msgtype: str, callback: Callback) -> list[bytes]:
        """Register a subscriber; returns the latched payloads it should get first."""
        with self._lock:
            self._subscribers[topic].append((msgtype, callback))
            return list(self._latched[topic])

    def remove(self, topic: str, callback: Callback) -> None:
        """Unregister a subscriber (one not registered: nothing happens)."""
        with self._lock:
            self._subscribers[topic] = [s for s in self._subscribers[topic] if s[1] is not callback]

    def subscribers(self, topic: str) -> list[tuple[str, Callback]]:
        """The subscriptions of ``topic`` (message type and callback)."""
        with self._lock:
            return list(self._subscribers[topic])

    def send(self, topic: str, payload: bytes, qos: QoS) -> list[tuple[str, Callback]]:
        """Record ``payload`` (transient-local topics) and return who should receive it."""
        with self._lock:
            if qos.transient_local:
                self._latched[topic] = [*self._latched[topic], payload][-qos.depth :]
            return list(self._subscribers[topic])


class InProcessSession(Session):
    """Sessions of one process sharing an :class:`InProcessBus`; delivery is synchronous.

    Messages still travel as CDR bytes, so what works here fits the wire.
    """

    def __init__(self, bus: InProcessBus, node: str, wire: WireFormat | None = None) -> None:
        super().__init__(wire or WireFormat(), node)
        self._bus = bus
        self._closed = False

    def publisher(self, topic: str, msgtype: str, qos: QoS = COMMAND_QOS) -> Publisher:
        """A publisher that hands messages to the bus's subscribers at once."""
        self.wire.message_class(msgtype)
        return _InProcessPublisher(self, topic, msgtype, qos)

    def subscribe(
        self, topic: str, msgtype: str, callback: Callback, qos: QoS = COMMAND_QOS
    ) -> Subscription:
        """Subscribe; a transient-local topic first replays what it holds."""
        guarded = self._guarded(callback)
        for payload in self._bus.add(topic, msgtype, guarded):
            _deliver(callback, Received(self.wire.deserialize(payload, msgtype), 0, 0), topic)
        return _InProcessSubscription(self._bus, topic, guarded)

    def close(self) -> None:
        """Stop delivering to this session's subscribers."""
        self._closed = True

    def _guarded(self, callback: Callback) -> Callback:
        def guarded(received: Received) -> None:
            if not self._closed:
                callback(received)

        return guarded

    def _has_subscribers(self, topic: str, msgtype: str) -> bool:
        return any(wanted == msgtype for wanted, _ in self._bus.subscribers(topic))

    def _send(
        self, topic: str, msgtype: str, qos: QoS, message: Any, attachment: Attachment
    ) -> None:
        if self._closed:
            raise WireError(f"session of node {self.node!r} is closed")
        payload = self.wire.serialize(message, msgtype)
        for wanted, callback in self._bus.send(topic, payload, qos):
            if wanted != msgtype:
                continue
            received = Received(
                self.wire.deserialize(payload, msgtype),
                attachment.sequence,
                attachment.timestamp_ns,
                attachment.gid,
            )
            _deliver(callback, received, topic)


class _InProcessSubscription(Subscription):
    def __init__(self, bus: InProcessBus, topic: str, callback: Callback) -> None:
        self._bus = bus
        self._topic = topic
        self._callback = callback

    def undeclare(self) -> None:
        """Leave the bus."""
        self._bus.remove(self._topic, self._callback)


class _InProcessPublisher(Publisher):
    def __init__(self, session: InProcessSession, topic: str, msgtype: str, qos: QoS) -> None:
        super().__init__(topic, msgtype)
        self._session = session
        self._qos = qos
        self._gid_bytes = publisher_gid(f"{session.node}/{topic}/{next(_IN_PROCESS_PUBLISHERS)}")

    def has_subscribers(self) -> bool:
        """Whether the bus has a subscriber of the topic and type."""
        return self._session._has_subscribers(self.topic, self.msgtype)

    @property
    def gid(self) -> bytes:
        """A gid made up for the publisher (unique in the process)."""
        return self._gid_bytes

    def _send(self, message: Any, attachment: Attachment) -> None:
        self._session._send(self.topic, self.msgtype, self._qos, message, attachment)


SAMPLE_MISS_HEARTBEAT_S = 0.5
"""rmw_zenoh's period of the sporadic heartbeat of a reliable transient-local publisher."""


@dataclass(frozen=True)
class AdvancedQoS:
    """The Zenoh AdvancedPublisher / AdvancedSubscriber options rmw_zenoh derives from a QoS
    (its ``rmw_publisher_data.cpp`` and ``rmw_subscription_data.cpp``).

    Attributes:
        cache_depth: Transient local: the publisher caches this many samples (0: no cache, a
            plain publisher) and can be detected through liveliness.
        history_depth: Transient local: the subscriber asks every publisher it detects, late
            ones included, for this many samples (0: a plain subscriber) and can be detected.
        heartbeat_s: Reliable and transient local: the publisher's sporadic heartbeat period
            (sent when samples were published since the last), so subscribers detect missed
            samples (``None``: no heartbeat).
        recovery: Reliable and transient local: the subscriber follows the heartbeats and
            fetches the samples it missed from the publisher's cache.
    """

    cache_depth: int = 0
    history_depth: int = 0
    heartbeat_s: float | None = None
    recovery: bool = False

    @classmethod
    def of(cls, qos: QoS) -> AdvancedQoS:
        """rmw_zenoh's options for ``qos``."""
        if not qos.transient_local:
            return cls()
        if not qos.reliable:
            return cls(qos.depth, qos.depth)
        return cls(qos.depth, qos.depth, SAMPLE_MISS_HEARTBEAT_S, True)

    def publisher_options(self) -> dict[str, Any]:
        """Keyword arguments of ``zenoh.ext.declare_advanced_publisher``."""
        options: dict[str, Any] = {
            "cache": zenoh.ext.CacheConfig(self.cache_depth),
            "publisher_detection": True,
        }
        if self.heartbeat_s is not None:
            options["sample_miss_detection"] = zenoh.ext.MissDetectionConfig(
                heartbeat=None, sporadic_heartbeat=self.heartbeat_s
            )
        return options

    def subscriber_options(self) -> dict[str, Any]:
        """Keyword arguments of ``zenoh.ext.declare_advanced_subscriber``."""
        history = zenoh.ext.HistoryConfig(
            detect_late_publishers=True, max_samples=self.history_depth
        )
        options: dict[str, Any] = {"history": history, "subscriber_detection": True}
        if self.recovery:
            options["recovery"] = zenoh.ext.RecoveryConfig(periodic_queries=None, heartbeat=True)
        return options


class ZenohSession(Session):
    """A Zenoh session speaking rmw_zenoh's layout, announcing its node and entities.

    Args:
        config: Endpoints, shared memory, and the wire format.
        node: The node's name.
        namespace: The node's ROS namespace (empty for none).
    """

    def __init__(self, config: NetConfig, node: str, namespace: str = "") -> None:
        super().__init__(config.wire, node)
        self.config = config
        self.namespace = namespace
        keep_freed_buffers()
        self._session = zenoh.open(zenoh_config(config))
        self.zid = str(self._session.zid())
        self._entity_ids = itertools.count(1)
        self._keep: list[Any] = []
        self._keep_lock = threading.Lock()
        self._declare_token(config.wire.node_token(self.zid, 0, node, namespace))

    def publisher(self, topic: str, msgtype: str, qos: QoS = COMMAND_QOS) -> Publisher:
        """A publisher; congestion control DROP on every QoS, as rmw_zenoh does, and with a
        transient-local QoS a cache of ``depth`` samples (:class:`AdvancedQoS`)."""
        token_key, _ = self._announce(topic, msgtype, qos, publisher=True)
        key = self.wire.key(topic, msgtype)
        options: dict[str, Any] = {
            "congestion_control": zenoh.CongestionControl.DROP,
            "express": not qos.reliable,
            "reliability": zenoh.Reliability.RELIABLE
            if qos.reliable
            else zenoh.Reliability.BEST_EFFORT,
        }
        advanced = AdvancedQoS.of(qos)
        if advanced.cache_depth:
            declared: Any = zenoh.ext.declare_advanced_publisher(
                self._session, key, **advanced.publisher_options(), **options
            )
        else:
            declared = self._session.declare_publisher(key, **options)
        self._hold(declared)
        return _ZenohPublisher(declared, topic, msgtype, self.wire, token_key)

    def subscribe(
        self, topic: str, msgtype: str, callback: Callback, qos: QoS = COMMAND_QOS
    ) -> Subscription:
        """Subscribe; with a transient-local QoS, history is asked of every publisher found
        (late joiners included), and with a reliable one missed samples are recovered."""
        _, token = self._announce(topic, msgtype, qos, publisher=False)
        key = self.wire.key(topic, msgtype)
        handler = self._handler(topic, msgtype, callback)
        advanced = AdvancedQoS.of(qos)
        if advanced.history_depth:
            declared: Any = zenoh.ext.declare_advanced_subscriber(
                self._session, key, handler, **advanced.subscriber_options()
            )
        else:
            declared = self._session.declare_subscriber(key, handler)
        self._hold(declared)
        return _ZenohSubscription(self, declared, token)

    def close(self) -> None:
        """Undeclare everything and close the Zenoh session."""
        with self._keep_lock:
            self._keep.clear()
        if not self._session.is_closed():
            self._session.close()

    def _handler(
        self, topic: str, msgtype: str, callback: Callback
    ) -> Callable[[zenoh.Sample], None]:
        def handle(sample: zenoh.Sample) -> None:
            try:
                received = self._decode(sample, msgtype)
            except WireError as error:
                print(f"kille: {topic}: dropped a sample: {error}", file=sys.stderr, flush=True)
                return
            _deliver(callback, received, topic)

        return handle

    def _decode(self, sample: zenoh.Sample, msgtype: str) -> Received:
        message = self.wire.deserialize(sample.payload.to_bytes(), msgtype)
        attachment = sample.attachment
        if attachment is None:
            return Received(message, 0, 0)
        header = Attachment.decode(attachment.to_bytes())
        return Received(message, header.sequence, header.timestamp_ns, header.gid)

    def _announce(self, topic: str, msgtype: str, qos: QoS, *, publisher: bool) -> tuple[str, Any]:
        """Declare the entity's liveliness token; returns its key and the token."""
        entity = EntityInfo(
            self.zid,
            0,
            next(self._entity_ids),
            self.node,
            topic,
            msgtype,
            qos,
            publisher,
            self.namespace,
        )
        key = self.wire.entity_token(entity)
        return key, self._declare_token(key)

    def _declare_token(self, key: str) -> Any:
        return self._hold(self._session.liveliness().declare_token(key))

    def _hold(self, declared: Any) -> Any:
        """Keep a Zenoh entity alive until it is forgotten or the session closes."""
        with self._keep_lock:
            self._keep.append(declared)
        return declared

    def _forget(self, *declared: Any) -> None:
        """Undeclare Zenoh entities of this session (ones already gone: nothing happens)."""
        for entity in declared:
            with self._keep_lock:
                held = any(kept is entity for kept in self._keep)
                self._keep = [kept for kept in self._keep if kept is not entity]
            if held and not self._session.is_closed():
                entity.undeclare()


class _ZenohSubscription(Subscription):
    def __init__(self, session: ZenohSession, declared: Any, token: Any) -> None:
        self._session = session
        self._declared = declared
        self._token = token

    def undeclare(self) -> None:
        """Undeclare the Zenoh subscriber and its liveliness token."""
        self._session._forget(self._declared, self._token)


class _ZenohPublisher(Publisher):
    def __init__(
        self, declared: Any, topic: str, msgtype: str, wire: WireFormat, token: str
    ) -> None:
        super().__init__(topic, msgtype)
        self._declared = declared
        self._wire = wire
        self._gid_bytes = publisher_gid(token)

    def has_subscribers(self) -> bool:
        """Whether Zenoh knows a subscriber matching the key (always True for a publication
        cache, which cannot tell: late joiners get its samples anyway)."""
        status = getattr(self._declared, "matching_status", None)
        return True if status is None else bool(status.matching)

    @property
    def gid(self) -> bytes:
        """The hash of the publisher's liveliness token."""
        return self._gid_bytes

    def _send(self, message: Any, attachment: Attachment) -> None:
        payload = self._wire.serialize_buffer(message, self.msgtype)
        self._declared.put(payload, attachment=attachment.encode())


def open_session(config: NetConfig, node: str) -> Session:
    """The session ``config.transport`` names: Zenoh, or rclpy (imported only then)."""
    if config.transport == "ros2":
        from kille.net.ros2_session import Ros2Session

        return Ros2Session(config.wire, node)
    return ZenohSession(config, node)


def zenoh_config(config: NetConfig) -> zenoh.Config:
    """A Zenoh configuration from kille's settings (starting from Zenoh's defaults)."""
    zconfig = zenoh.Config()
    for path, value in config.zenoh_json().items():
        zconfig.insert_json5(path, value)
    return zconfig
