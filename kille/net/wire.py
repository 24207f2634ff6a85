"""kille's wire format: rmw_zenoh key expressions, attachments, liveliness tokens and CDR payloads.

This is the only module that knows how a message looks on the wire. Everything else publishes and
receives typed messages (instances of the classes of :attr:`WireFormat.types`, which are rosbags'
generated dataclasses), so a ROS 2 node on rmw_zenoh sees kille's topics as ROS topics.

- Key (style ``rmw_zenoh``): ``<domain>/<topic>/<pkg>::msg::dds_::<Name>_/<type hash>``, the hash
  ``RIHS01_…`` on Jazzy and later and ``TypeHashNotSupported`` on Humble.
- Key (style ``ros2dds``, zenoh-bridge-ros2dds): the ROS name without its leading slash, behind the
  bridge's namespace when one is set.
- Attachment (rmw_zenoh drops samples without it): ``struct.pack("<qqB16s", sequence,
  source_timestamp_ns, 16, gid)``, 33 bytes.
- Payload: CDR, little endian, with its 4-byte header ``00 01 00 00``.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import xxhash
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from kille.errors import WireError
from kille.net.choices import DISTRO_NAMES, KEY_STYLES, KeyStyle

DISTROS: dict[str, Stores] = dict(
    zip(
        DISTRO_NAMES,
        (Stores.ROS2_HUMBLE, Stores.ROS2_JAZZY, Stores.ROS2_KILTED, Stores.LATEST),
        strict=True,
    )
)
"""The ROS 2 distributions kille can speak to, and the rosbags type store of each."""

HASHLESS_DISTROS = frozenset({"humble"})
"""Distributions whose rmw_zenoh puts ``TypeHashNotSupported`` in place of the type hash."""

TYPE_HASH_NOT_SUPPORTED = "TypeHashNotSupported"
ATTACHMENT_FORMAT = "<qqB16s"
ATTACHMENT_SIZE = struct.calcsize(ATTACHMENT_FORMAT)
GID_SIZE = 16
LIVELINESS_PREFIX = "@ros2_lv"
EMPTY_NAME = "%"
DEFAULT_QOS_DEPTH = 42
"""The history depth rmw_zenoh's QoS strings leave out (its default)."""

VISION_MSGS: dict[str, str] = {
    "vision_msgs/msg/ObjectHypothesis": "string class_id\nfloat64 score\n",
    "vision_msgs/msg/ObjectHypothesisWithPose": (
        "ObjectHypothesis hypothesis\ngeometry_msgs/PoseWithCovariance pose\n"
    ),
    "vision_msgs/msg/BoundingBox3D": "geometry_msgs/Pose center\ngeometry_msgs/Vector3 size\n",
    "vision_msgs/msg/Detection3D": (
        "std_msgs/Header header\nObjectHypothesisWithPose[] results\nBoundingBox3D bbox\n"
        "string id\n"
    ),
    "vision_msgs/msg/Detection3DArray": "std_msgs/Header header\nDetection3D[] detections\n",
}
"""vision_msgs 4.x definitions of Detection3DArray and its parts (not in rosbags' type stores)."""


@dataclass(frozen=True)
class QoS:
    """The QoS of one publisher or subscriber, as far as kille uses it.

    Attributes:
        reliable: RELIABLE (commands, results) or BEST_EFFORT (sensor streams).
        depth: KEEP_LAST history depth.
        transient_local: Late joiners get the last ``depth`` samples (a publication cache).
    """

    reliable: bool = True
    depth: int = 10
    transient_local: bool = False

    def token_string(self) -> str:
        """rmw_zenoh's QoS part of a liveliness token, relative to its defaults.

        Example:
            >>> QoS(reliable=False, depth=5).token_string()
            '2::,5:,:,:,,'
        """
        reliability = "" if self.reliable else "2"
        durability = "1" if self.transient_local else ""
        depth = "" if self.depth == DEFAULT_QOS_DEPTH else str(self.depth)
        return f"{reliability}:{durability}:,{depth}:,:,:,,"


SENSOR_QOS = QoS(reliable=False, depth=5)
"""Sensor streams: best effort, newest first (published with congestion control DROP)."""
COMMAND_QOS = QoS(reliable=True, depth=10)
"""Commands and results: reliable."""


@dataclass(frozen=True)
class Attachment:
    """What rmw_zenoh attaches to every sample.

    Attributes:
        sequence: The publisher's sequence number (from 1).
        timestamp_ns: Source time in nanoseconds since the Unix epoch.
        gid: 16 bytes naming the publisher.
    """

    sequence: int
    timestamp_ns: int
    gid: bytes

    def encode(self) -> bytes:
        """The 33 bytes on the wire."""
        if len(self.gid) != GID_SIZE:
            raise WireError(f"a publisher gid has {GID_SIZE} bytes, got {len(self.gid)}")
        return struct.pack(ATTACHMENT_FORMAT, self.sequence, self.timestamp_ns, GID_SIZE, self.gid)

    @classmethod
    def decode(cls, data: bytes) -> Attachment:
        """Read an attachment.

        Raises:
            WireError: Not 33 bytes, or the gid length byte is not 16.
        """
        if len(data) != ATTACHMENT_SIZE:
            raise WireError(f"an attachment has {ATTACHMENT_SIZE} bytes, got {len(data)}")
        sequence, timestamp_ns, gid_size, gid = struct.unpack(ATTACHMENT_FORMAT, data)
        if gid_size != GID_SIZE:
            raise WireError(f"attachment gid length is {gid_size}, expected {GID_SIZE}")
        return cls(sequence, timestamp_ns, gid)


def publisher_gid(token: str) -> bytes:
    """The publisher's 16-byte gid as rmw_zenoh computes it from its liveliness token ``token``:
    XXH3-128 of the token, the low 64 bits then the high 64, each little endian."""
    return xxhash.xxh3_128_intdigest(token.encode()).to_bytes(GID_SIZE, "little")


def mangle(name: str) -> str:
    """A ROS name as one key chunk: ``/`` becomes ``%``; an empty name is ``%``."""
    return name.replace("/", "%") if name else EMPTY_NAME


def dds_type_name(msgtype: str) -> str:
    """``std_msgs/msg/String`` → ``std_msgs::msg::dds_::String_``."""
    package, kind, name = _split_type(msgtype)
    return f"{package}::{kind}::dds_::{name}_"


def _split_type(msgtype: str) -> tuple[str, str, str]:
    parts = msgtype.split("/")
    if len(parts) != 3 or not all(parts):
        raise WireError(f"message type {msgtype!r} is not of the form pkg/msg/Name")
    return parts[0], parts[1], parts[2]


def _topic_chunk(topic: str) -> str:
    name = topic.strip("/")
    if not name or "//" in name:
        raise WireError(f"topic {topic!r} is not a ROS name")
    return name


MAX_DOMAIN_ID = 232
"""The highest ROS domain id (DDS's port arithmetic leaves no room above it)."""


@dataclass(frozen=True)
class WireFormat:
    """How kille's messages are named and encoded for one ROS 2 world.

    Args:
        domain_id: ``ROS_DOMAIN_ID`` (0 to 232).
        distro: ``humble``, ``jazzy``, ``kilted`` or ``rolling``.
        key_style: ``rmw_zenoh`` (default) or ``ros2dds`` (zenoh-bridge-ros2dds).
        bridge_namespace: With ``ros2dds``, the bridge's namespace in front of every key.

    Example:
        >>> wire = WireFormat()
        >>> wire.key("/kille/say", "std_msgs/msg/String")  # doctest: +ELLIPSIS
        '0/kille/say/std_msgs::msg::dds_::String_/RIHS01_df66...'
    """

    domain_id: int = 0
    distro: str = "jazzy"
    key_style: KeyStyle = "rmw_zenoh"
    bridge_namespace: str = ""

    def __post_init__(self) -> None:
        if self.distro not in DISTROS:
            raise WireError(f"unknown ROS 2 distro {self.distro!r}; known: {', '.join(DISTROS)}")
        if self.key_style not in KEY_STYLES:
            raise WireError(f"unknown key style {self.key_style!r}; known: {', '.join(KEY_STYLES)}")
        if not 0 <= self.domain_id <= MAX_DOMAIN_ID:
            raise WireError(f"ROS domain id must be in 0..{MAX_DOMAIN_ID}, got {self.domain_id}")

    @cached_property
    def typestore(self) -> Typestore:
        """rosbags' type store of the distro, with the vision_msgs types registered."""
        store = get_typestore(DISTROS[self.distro])
        types: dict[str, Any] = {}
        for name, definition in VISION_MSGS.items():
            types.update(get_types_from_msg(definition, name))
        store.register(types)
        return store

    @property
    def types(self) -> Any:
        """The message classes by type name, e.g. ``types["std_msgs/msg/String"](data="hi")``."""
        return self.typestore.types

    def message_class(self, msgtype: str) -> Any:
        """The class of ``msgtype``.

        Raises:
            WireError: The type store does not know the type.
        """
        try:
            return self.typestore.types[msgtype]
        except KeyError:
            raise WireError(f"unknown message type {msgtype!r} on {self.distro}") from None

    def type_hash(self, msgtype: str) -> str:
        """The type hash rmw_zenoh puts in keys and tokens for ``msgtype`` on this distro."""
        self.message_class(msgtype)
        if self.distro in HASHLESS_DISTROS:
            return TYPE_HASH_NOT_SUPPORTED
        return str(self.typestore.hash_rihs01(msgtype))

    def key(self, topic: str, msgtype: str) -> str:
        """The key expression of ``topic`` carrying ``msgtype``."""
        name = _topic_chunk(topic)
        if self.key_style == "ros2dds":
            prefix = self.bridge_namespace.strip("/")
            return f"{prefix}/{name}" if prefix else name
        return f"{self.domain_id}/{name}/{dds_type_name(msgtype)}/{self.type_hash(msgtype)}"

    def node_token(self, zid: str, node_id: int, node: str, namespace: str = "") -> str:
        """The liveliness token announcing a node (``ros2 node list``)."""
        return (
            f"{LIVELINESS_PREFIX}/{self.domain_id}/{zid}/{node_id}/{node_id}/NN/{EMPTY_NAME}/"
            f"{mangle(namespace)}/{node}"
        )

    def entity_token(self, entity: EntityInfo) -> str:
        """The liveliness token announcing a publisher or subscriber (``ros2 topic info``)."""
        kind = "MP" if entity.publisher else "MS"
        return (
            f"{LIVELINESS_PREFIX}/{self.domain_id}/{entity.zid}/{entity.node_id}/{entity.entity_id}"
            f"/{kind}/{EMPTY_NAME}/{mangle(entity.namespace)}/{entity.node}"
            f"/{mangle(entity.topic)}/{dds_type_name(entity.msgtype)}"
            f"/{self.type_hash(entity.msgtype)}/{entity.qos.token_string()}"
        )

    def serialize(self, message: Any, msgtype: str) -> bytes:
        """``message`` as CDR bytes with the 4-byte header."""
        return bytes(self.serialize_buffer(message, msgtype))

    def serialize_buffer(self, message: Any, msgtype: str) -> bytearray:
        """The CDR bytes of :meth:`serialize` in the buffer they were written to, not copied
        (a 2 MB frame's copy into a fresh ``bytes`` cost more than writing it)."""
        self.message_class(msgtype)
        try:
            view = self.typestore.serialize_cdr(message, msgtype)
        except (AttributeError, TypeError, ValueError, struct.error) as error:
            raise WireError(f"cannot serialise a {msgtype}: {error}") from error
        buffer = view.obj
        if isinstance(buffer, bytearray) and view.nbytes == len(buffer):
            return buffer
        return bytearray(view)

    def deserialize(self, data: bytes, msgtype: str) -> Any:
        """A typed message from CDR bytes.

        Raises:
            WireError: The bytes are not a CDR ``msgtype``.
        """
        self.message_class(msgtype)
        try:
            return self.typestore.deserialize_cdr(data, msgtype)
        except Exception as error:  # rosbags raises plain errors of several kinds on bad bytes
            raise WireError(f"payload is not a CDR {msgtype}: {error}") from error


@dataclass(frozen=True)
class EntityInfo:
    """What a publisher's or subscriber's liveliness token names.

    Attributes:
        zid: The Zenoh session id (hex).
        node_id: The node's number within the session.
        entity_id: The entity's number within the session.
        node: The node's name.
        topic: The ROS topic name, e.g. ``/kille/say``.
        msgtype: The message type, e.g. ``std_msgs/msg/String``.
        qos: The entity's QoS.
        publisher: A publisher (``MP``) or a subscriber (``MS``).
        namespace: The node's namespace (empty for none).
    """

    zid: str
    node_id: int
    entity_id: int
    node: str
    topic: str
    msgtype: str
    qos: QoS
    publisher: bool
    namespace: str = ""
