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
from importlib import resources
from typing import Any

import rclpy
from rclpy.context import Context
from rclpy.exceptions import InvalidHandle
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from kille.errors import WireError
from kille.net.allocator import keep_freed_buffers
from kille.net.rcl_take import SerializedTaker, supported
from kille.net.session import Callback, Publisher, Received, Session, Subscription, _deliver
from kille.net.wire import COMMAND_QOS, GID_SIZE, Attachment, QoS, WireFormat

DISCOVERY_RANGE = "ROS_AUTOMATIC_DISCOVERY_RANGE"
PROFILE_VARIABLES = ("FASTDDS_DEFAULT_PROFILES_FILE", "FASTRTPS_DEFAULT_PROFILES_FILE")
FAST_DDS = ("", "rmw_fastrtps_cpp")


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
        profile = resources.files("kille.net") / "fastdds_large_data.xml"
        os.environ["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(profile)  # what Fast DDS 2.x reads


def _gid(data: Any) -> bytes:
    """A gid of rclpy's (the graph's ``endpoint_gid``, a message's ``publisher_gid``) in
    :data:`~kille.net.wire.GID_SIZE` bytes."""
    return bytes(data)[:GID_SIZE].ljust(GID_SIZE, b"\0")


class Ros2Session(Session):
    """An rclpy node of its own context, its callbacks run one at a time by a background
    executor thread (callbacks must not wait for other messages).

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
        # One thread takes every message and runs its callback, in order (kille's callbacks
        # only hand messages on): rclpy's multi-threaded executor, with a pool of threads
        # fighting for the interpreter, lost a third of 30 Hz frames and delayed the rest.
        self._taker = SerializedTaker() if supported() else None
        self._executor = _Executor(self._taker, self._context)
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
        return subscription

    def close(self) -> None:
        """Stop the executor, destroy the node, shut the context down."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
        self._executor.shutdown(timeout_sec=2.0)
        self._spinner.join(timeout=2.0)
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
                self._node.destroy_subscription(subscription)


class _Executor(SingleThreadedExecutor):  # type: ignore[misc]  # rclpy is untyped here
    """rclpy's single-threaded executor, taking raw subscriptions' messages through rcl's
    serialized take (:class:`~kille.net.rcl_take.SerializedTaker`): the message info then
    carries the publisher's gid on Jazzy too (its rclpy leaves it out). Without a taker (an
    rclpy older than Iron's) rclpy's own take, without the gid."""

    def __init__(self, taker: SerializedTaker | None, context: Context) -> None:
        super().__init__(context=context)
        self._taker = taker

    def _take_subscription(self, sub: Any) -> Any:
        if not sub.raw or self._taker is None:
            return super()._take_subscription(sub)
        try:
            with sub.handle:
                taken = self._taker.take(sub.handle)
        except InvalidHandle:  # destroyed from another thread meanwhile
            return None
        except WireError as error:  # reported; the executor goes on
            print(f"kille: {sub.topic_name}: {error}", file=sys.stderr, flush=True)
            return None
        if taken is None:
            return None
        callback = sub.callback

        async def execute() -> None:
            callback(*taken)

        return execute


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
        payload = self._session.wire.serialize(message, self.msgtype)
        self._declared.publish(payload)
