"""A :class:`~kille.net.session.Session` on native ROS 2: rclpy on its default middleware.

With rclpy importable (ROS 2's PyPI wheels, or a sourced ROS 2 installation), kille's nodes run
as rclpy nodes on the RMW ROS 2 picks (``RMW_IMPLEMENTATION``; Fast DDS by default), with the
same topics, types and QoS as over Zenoh, so ``ros2 topic echo /kille/say`` or a camera driver
publishing ``sensor_msgs/Image`` meet them directly. Messages still go through kille's CDR
(rosbags): rclpy publishes the serialized bytes and rcl's serialized take
(:mod:`kille.net.rcl_take`) hands them over with the publisher's gid, so the nodes see the same
typed messages on either transport; rclpy's message classes are only needed for their type
support.

Defaults, each only when the environment does not say otherwise: discovery stays on this host
(``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``, unless it or ``ROS_LOCALHOST_ONLY`` is set), as
the Zenoh transport listens on loopback only; and on Fast DDS, kille's profile
(``fastdds_large_data.xml``: shared memory with 64 MB segments, unless a
``FASTDDS_DEFAULT_PROFILES_FILE`` or ``FASTRTPS_DEFAULT_PROFILES_FILE`` is set), without which
2 MB frames are cut into UDP fragments and most of them lost at 30 Hz.
"""

from __future__ import annotations

import importlib
import os
import sys
import threading
from collections.abc import Callable
from contextlib import ExitStack
from functools import cached_property
from importlib import resources
from pathlib import Path
from typing import Any

import rclpy
from rclpy.context import Context
from rclpy.exceptions import InvalidHandle
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.guard_condition import GuardCondition
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from kille.errors import WireError
from kille.net.allocator import keep_freed_buffers
from kille.net.rcl_take import SerializedTaker, supported
from kille.net.session import Callback, Publisher, Received, Session, Subscription, _deliver
from kille.net.wire import COMMAND_QOS, GID_SIZE, Attachment, QoS, WireFormat

DISCOVERY_RANGE = "ROS_AUTOMATIC_DISCOVERY_RANGE"
PROFILE_VARIABLES = ("FASTDDS_DEFAULT_PROFILES_FILE", "FASTRTPS_DEFAULT_PROFILES_FILE")
FAST_DDS = ("", "rmw_fastrtps_cpp")
FASTDDS_PROFILE = Path(str(resources.files("kille.net") / "fastdds_large_data.xml"))
"""kille's Fast DDS profile (shared memory with 64 MB segments): what its nodes use, and what
a ROS 2 camera driver on Fast DDS should be given (docs/distributed.md, "Camera drivers")."""
STOP_WAIT = 5.0
"""Seconds a closing session waits for each of its threads to stop."""


def ros_qos(qos: QoS) -> QoSProfile:
    """kille's QoS as rclpy's: keep last ``depth``, reliable or best effort, volatile or
    transient local."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=qos.depth,
        reliability=ReliabilityPolicy.RELIABLE if qos.reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL
        if qos.transient_local
        else DurabilityPolicy.VOLATILE,
    )


def ros_message_class(msgtype: str) -> Any:
    """rclpy's class of ``msgtype`` (``std_msgs/msg/String`` → ``std_msgs.msg.String``).

    Raises:
        WireError: The package is not installed for rclpy.
    """
    package, kind, name = msgtype.split("/")
    try:
        return getattr(importlib.import_module(f"{package}.{kind}"), name)
    except (ImportError, AttributeError):
        raise WireError(
            f"rclpy has no {msgtype}: install ROS 2's {package} package"
            + (" (or build it: .ci/build_vision_msgs.py)" if package == "vision_msgs" else "")
        ) from None


def _default_environment() -> None:
    """Localhost discovery and kille's Fast DDS profile, where the environment names neither."""
    if "ROS_LOCALHOST_ONLY" not in os.environ:
        os.environ.setdefault(DISCOVERY_RANGE, "LOCALHOST")
    fast_dds = os.environ.get("RMW_IMPLEMENTATION", "") in FAST_DDS
    if fast_dds and not any(os.environ.get(name) for name in PROFILE_VARIABLES):
        os.environ["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(FASTDDS_PROFILE)  # Fast DDS 2.x's


def _gid(data: Any) -> bytes:
    """A gid of rclpy's (the graph's ``endpoint_gid``, a message's ``publisher_gid``) in
    :data:`~kille.net.wire.GID_SIZE` bytes."""
    return bytes(data)[:GID_SIZE].ljust(GID_SIZE, b"\0")


class Ros2Session(Session):
    """An rclpy node of its own context, its subscription callbacks run one at a time by a
    background thread (:class:`_TakeLoop`; callbacks must not wait for other messages).

    Args:
        wire: The distro's types (``domain_id`` is ``ROS_DOMAIN_ID``; the key style is Zenoh's
            and does not matter here).
        node: The node's name (a ROS name: letters, digits, underscores).
        namespace: The node's namespace (empty for none).
    """

    def __init__(self, wire: WireFormat, node: str, namespace: str = "") -> None:
        super().__init__(wire, node)
        _default_environment()
        keep_freed_buffers()
        self._context = Context()
        rclpy.init(context=self._context, domain_id=wire.domain_id)
        self._node = rclpy.create_node(node, namespace=namespace or None, context=self._context)
        # One thread takes every message of kille's subscriptions and runs its callback, in
        # order (kille's callbacks only hand messages on), on a wait set of their own; rclpy's
        # executor serves the rest of the node (parameter and type description services) on
        # another. rclpy's multi-threaded executor, with a pool of threads fighting for the
        # interpreter, lost a third of 30 Hz frames and delayed the rest.
        self._taker = SerializedTaker() if supported() else None
        self._loop = _TakeLoop(self._taker, self._context, f"rclpy-take-{node}")
        self._executor = _Executor(self._loop, self._context)
        self._executor.add_node(self._node)
        self._lock = threading.Lock()
        self._gids: set[bytes] = set()
        self._closed = False
        self._spinner = threading.Thread(target=self._spin, name=f"rclpy-{node}", daemon=True)
        self._spinner.start()

    @property
    def name(self) -> str:
        """The node's fully qualified name (what ``ros2 node list`` shows)."""
        return str(self._node.get_fully_qualified_name())

    def publisher(self, topic: str, msgtype: str, qos: QoS = COMMAND_QOS) -> Publisher:
        """An rclpy publisher of ``msgtype`` (kille's CDR bytes, published raw)."""
        self.wire.message_class(msgtype)
        with self._lock:
            declared = self._node.create_publisher(ros_message_class(msgtype), topic, ros_qos(qos))
            gid = self._new_gid(topic)
        return _Ros2Publisher(self, declared, topic, msgtype, gid)

    def subscribe(
        self, topic: str, msgtype: str, callback: Callback, qos: QoS = COMMAND_QOS
    ) -> Subscription:
        """An rclpy subscription taking the serialized bytes; ``callback`` gets the publisher's
        sequence number, timestamp and gid (rcl's message info; zeros with an rclpy older than
        Iron's)."""
        self.wire.message_class(msgtype)
        subscription = _Ros2Subscription(self)

        def handle(data: bytes, info: dict[str, Any]) -> None:
            if subscription.declared is None:  # undeclared while this message was taken
                return
            try:
                message = self.wire.deserialize(data, msgtype)
            except WireError as error:
                print(f"kille: {topic}: dropped a sample: {error}", flush=True)
                return
            sequence = info.get("publication_sequence_number") or 0
            gid = _gid(info.get("publisher_gid", {}).get("data", b""))
            received = Received(message, sequence, info.get("source_timestamp") or 0, gid)
            _deliver(callback, received, topic)

        with self._lock:
            subscription.declared = self._node.create_subscription(
                ros_message_class(msgtype), topic, handle, ros_qos(qos), raw=True
            )
            self._loop.add(subscription.declared, handle)
        return subscription

    def close(self) -> None:
        """Stop the executor, destroy the node, shut the context down."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
        stopped = self._loop.stop()
        self._executor.shutdown(timeout_sec=STOP_WAIT)
        self._spinner.join(timeout=STOP_WAIT)
        if not stopped or self._spinner.is_alive():
            # Destroying the node or the take buffer under a thread still inside rcl would
            # crash the process: they are left to its exit.
            print(
                f"kille: {self.name}: rclpy's threads did not stop within {STOP_WAIT:g} s;"
                " the node is left to the process's exit",
                file=sys.stderr,
                flush=True,
            )
            return
        if self._taker is not None:
            self._taker.close()
        self._node.destroy_node()
        if self._context.ok():
            self._context.shutdown()

    def _spin(self) -> None:
        """Run the executor until the session closes. A subscription destroyed from another
        thread while the executor builds its wait set makes rclpy raise InvalidHandle there
        (it killed a dialogue node's executor, whose network camera ends its subscriptions
        between groundings): the executor goes on with the next wait."""
        while True:
            try:
                self._executor.spin()
                return
            except ExternalShutdownException:
                return
            except InvalidHandle:
                continue

    def _new_gid(self, topic: str) -> bytes:
        """The DDS gid of the publisher just created on ``topic`` (the graph's endpoint gid)."""
        name = self._node.get_name()
        for info in self._node.get_publishers_info_by_topic(topic):
            gid = _gid(info.endpoint_gid)
            if info.node_name == name and gid not in self._gids:
                self._gids.add(gid)
                return gid
        raise WireError(f"rclpy did not list the new publisher of {topic}")

    def _subscriber_gids(self, topic: str) -> frozenset[bytes]:
        """The gids of the subscriptions of ``topic`` in the graph (dead processes' included
        until Fast DDS's lease on them runs out)."""
        with self._lock:
            if self._closed:
                return frozenset()
            endpoints = self._node.get_subscriptions_info_by_topic(topic)
        return frozenset(_gid(info.endpoint_gid) for info in endpoints)

    def _destroy(self, subscription: Any) -> None:
        with self._lock:
            if not self._closed:
                self._loop.remove(subscription)
                self._node.destroy_subscription(subscription)


class _Executor(SingleThreadedExecutor):  # type: ignore[misc]  # rclpy is untyped here
    """rclpy's single-threaded executor for everything of the node but what ``loop`` serves
    (kille's subscriptions and their QoS events)."""

    def __init__(self, loop: _TakeLoop, context: Context) -> None:
        super().__init__(context=context)
        self._loop = loop

    def can_execute(self, entity: Any) -> bool:
        return not self._loop.serves(entity) and bool(super().can_execute(entity))


WAIT_NS = 1_000_000_000
"""The longest the take loop waits before it looks whether the context was shut down."""
Taken = tuple[bytes, dict[str, Any]]


class _TakeLoop:
    """Takes the messages of raw rclpy subscriptions on a thread of its own and runs their
    callbacks with the CDR bytes and the message info.

    One rcl wait set serves as long as the subscriptions stay the same (rclpy's executor builds
    a wait set of every entity of the node for each message it takes: about 0.4 ms of Python, the
    interpreter held, per message); a guard condition wakes the loop when they change. Messages
    are taken through rcl's serialized take (:class:`~kille.net.rcl_take.SerializedTaker`: the
    info then carries the publisher's gid on Jazzy too, whose rclpy leaves it out), or without
    a taker (an rclpy older than Iron's) through rclpy's own take, without the gid. One message
    per ready subscription per wake, so a flood on one topic does not starve the others.

    The subscriptions' QoS events (rclpy's handlers: the warning about a publisher of
    incompatible QoS) are waited for in the same wait set: Fast DDS wakes the wait set that
    holds a subscription's events on each of its messages, so rclpy's executor, waiting on the
    events alone, spun once per message for nothing.
    """

    def __init__(self, taker: SerializedTaker | None, context: Context, name: str) -> None:
        self._taker = taker
        self._context = context
        self._guard = GuardCondition(None, None, context=context)
        self._callbacks: dict[Any, Callable[[bytes, dict[str, Any]], None]] = {}
        self._served: set[int] = set()
        self._changes = 0
        self._stopping = False
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()

    def add(self, subscription: Any, callback: Callable[[bytes, dict[str, Any]], None]) -> None:
        """Take ``subscription``'s messages from now on."""
        with self._lock:
            self._callbacks[subscription] = callback
            self._served |= {id(subscription), *map(id, subscription.event_handlers)}
            self._changed()

    def remove(self, subscription: Any) -> None:
        """Take no more of ``subscription``'s messages (its handle is let go before the next
        wait, so destroying it then completes)."""
        with self._lock:
            self._callbacks.pop(subscription, None)
            self._served -= {id(subscription), *map(id, subscription.event_handlers)}
            self._changed()

    def serves(self, entity: Any) -> bool:
        """Whether the loop waits for ``entity`` (a subscription or one of its event handlers)."""
        return id(entity) in self._served

    def stop(self) -> bool:
        """End the loop (a callback running is finished first); whether it ended within
        :data:`STOP_WAIT` seconds (if not, what it waits on is left as it is)."""
        with self._lock:
            self._stopping = True
            self._changed()
        self._thread.join(timeout=STOP_WAIT)
        if self._thread.is_alive():
            return False
        self._guard.destroy()
        return True

    def _changed(self) -> None:
        self._changes += 1
        self._guard.trigger()

    def _run(self) -> None:
        while True:
            with self._lock:
                if self._stopping:
                    return
                callbacks, changes = dict(self._callbacks), self._changes
            try:
                self._serve(callbacks, changes)
            except InvalidHandle:  # a subscription destroyed meanwhile: the next set
                continue
            except Exception:  # rcl fails once the context is shut down from elsewhere
                if self._context.ok():
                    raise
            if not self._context.ok():
                return

    def _serve(self, callbacks: dict[Any, Callable[..., None]], changes: int) -> None:
        """Wait and take on ``callbacks``' subscriptions until they change or the context ends."""
        events = [handler for subscription in callbacks for handler in subscription.event_handlers]
        with ExitStack() as held:
            for subscription in callbacks:
                held.enter_context(subscription.handle)
            for handler in events:
                held.enter_context(handler)
            held.enter_context(self._guard.handle)
            held.enter_context(self._context.handle)
            count = len(callbacks)
            wait_set = _rclpy.WaitSet(count, 1, 0, 0, 0, len(events), self._context.handle)
            while self._changes == changes and self._context.ok():
                wait_set.clear_entities()
                for subscription in callbacks:
                    wait_set.add_subscription(subscription.handle)
                for handler in events:
                    handler.add_to_wait_set(wait_set)
                wait_set.add_guard_condition(self._guard.handle)
                wait_set.wait(WAIT_NS)
                ready = wait_set.get_ready_entities("subscription")
                for subscription, callback in callbacks.items():
                    if subscription.handle.pointer in ready:
                        taken = self._take(subscription)
                        if taken is not None:
                            callback(*taken)
                for handler in events:
                    if handler.is_ready(wait_set):
                        _run_to_end(handler.execute(handler.take_data()))

    def _take(self, subscription: Any) -> Taken | None:
        """The subscription's next message and its info; None when none is waiting (or it
        could not be taken: reported)."""
        if self._taker is None:
            taken: Taken | None = subscription.handle.take_message(subscription.msg_type, True)
            return taken
        try:
            return self._taker.take(subscription.handle)
        except WireError as error:  # reported; the loop goes on
            print(f"kille: {subscription.topic_name}: {error}", file=sys.stderr, flush=True)
            return None


def _run_to_end(coroutine: Any) -> None:
    """Run a coroutine that never awaits (an rclpy event handler's ``execute``)."""
    try:
        coroutine.send(None)
    except StopIteration:
        return
    coroutine.close()


class _Ros2Subscription(Subscription):
    def __init__(self, session: Ros2Session) -> None:
        self._session = session
        self.declared: Any = None

    def undeclare(self) -> None:
        """Stop delivering (at once, also from a callback already taken) and destroy the rclpy
        subscription."""
        declared, self.declared = self.declared, None
        if declared is not None:
            self._session._destroy(declared)


class _Ros2Publisher(Publisher):
    def __init__(
        self, session: Ros2Session, declared: Any, topic: str, msgtype: str, gid: bytes
    ) -> None:
        super().__init__(topic, msgtype)
        self._session = session
        self._declared = declared
        self._gid_bytes = gid
        self._publish_lock = threading.Lock()

    def put(self, message: Any) -> int:
        """Publish ``message``; its sequence number is the one DDS gives it (one per sample
        from 1, in the order of publishing, hence the lock)."""
        with self._publish_lock:
            return super().put(message)

    def has_subscribers(self) -> bool:
        """Whether a subscription is matched (of any process, this one included)."""
        return bool(self._declared.get_subscription_count() > 0)

    def subscriber_gids(self) -> frozenset[bytes]:
        """The gids of the topic's subscriptions as the ROS 2 graph lists them."""
        return self._session._subscriber_gids(self.topic)

    @property
    def gid(self) -> bytes:
        """The publisher's DDS gid, as ``ros2 topic info -v`` lists it."""
        return self._gid_bytes

    def _send(self, message: Any, attachment: Attachment) -> None:
        self._publish_raw(self._session.wire.serialize_buffer(message, self.msgtype))

    @cached_property
    def _publish_raw(self) -> Callable[[bytearray], None]:
        """Publish CDR bytes through rclpy's C++ ``publish_raw``, which takes the buffer as it
        is (rclpy's ``publish`` wants ``bytes``: a copy, 0.15 ms for a 1 MB image); through
        ``publish`` with an rclpy that keeps its C++ publisher elsewhere."""
        declared = self._declared
        native = getattr(getattr(declared, "_Publisher__publisher", None), "publish_raw", None)
        if not callable(native):
            return lambda payload: declared.publish(bytes(payload))

        def publish(payload: bytearray) -> None:
            with declared.handle:
                native(payload)

        return publish
