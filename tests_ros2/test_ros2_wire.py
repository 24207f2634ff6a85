"""kille's wire format against ROS 2's own packages (the wheels of ``ROS_DISTRO``, Jazzy or
Kilted; vision_msgs built with rosidl's generators): CDR bytes both ways with rclpy's serializer,
type hashes against the shipped type descriptions."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Any

import pytest
from rclpy.serialization import deserialize_message, serialize_message

from kille.net.topics import CAMERA_INFO, DETECTIONS, IMAGE, STRING
from kille.net.wire import WireFormat

from .messages import detections, frame_messages, plain, ros_class, to_ros
from .padding import padding_offsets

WIRE = WireFormat(distro=os.environ["ROS_DISTRO"])  # jazzy unless .ci/run says kilted
SHARE = Path(sys.prefix) / "share"
NESTED = [
    "std_msgs/msg/Header",
    "builtin_interfaces/msg/Time",
    "sensor_msgs/msg/RegionOfInterest",
    "geometry_msgs/msg/Pose",
    "geometry_msgs/msg/PoseWithCovariance",
    "geometry_msgs/msg/Point",
    "geometry_msgs/msg/Quaternion",
    "geometry_msgs/msg/Vector3",
    "vision_msgs/msg/ObjectHypothesis",
    "vision_msgs/msg/ObjectHypothesisWithPose",
    "vision_msgs/msg/BoundingBox3D",
    "vision_msgs/msg/Detection3D",
]


def kille_messages() -> list[tuple[str, str, Any]]:
    """Every message type kille publishes or reads, in every encoding it uses."""
    messages = [("string", STRING, WIRE.types[STRING](data='{"labels": ["cup", "tea mug"]}'))]
    for encoding in ("32FC1", "16UC1"):
        frame = frame_messages(WIRE, encoding)
        messages.append((f"depth {encoding}", IMAGE, frame.depth))
    messages.append(("colour rgb8", IMAGE, frame.rgb))
    messages.append(("camera info", CAMERA_INFO, frame.camera_info))
    messages.append(("detections", DETECTIONS, detections(WIRE)))
    return messages


CASES = kille_messages()


@pytest.mark.parametrize(("what", "msgtype", "message"), CASES, ids=[c[0] for c in CASES])
def test_kille_cdr_equals_rclpys_but_padding(what: str, msgtype: str, message: Any) -> None:
    ours = WIRE.serialize(message, msgtype)
    theirs = bytes(serialize_message(to_ros(message, msgtype)))
    assert len(ours) == len(theirs)
    padding = padding_offsets(WIRE, ours, msgtype)
    differ = {index for index, (a, b) in enumerate(zip(ours, theirs, strict=True)) if a != b}
    assert differ <= padding  # Fast CDR leaves padding bytes as its buffer had them
    assert not any(ours[index] for index in padding)  # kille's are zeros


@pytest.mark.parametrize(("what", "msgtype", "message"), CASES, ids=[c[0] for c in CASES])
def test_cdr_reads_both_ways(what: str, msgtype: str, message: Any) -> None:
    ours = WIRE.serialize(message, msgtype)
    read_by_rclpy = deserialize_message(ours, ros_class(msgtype))
    assert plain(read_by_rclpy) == plain(message)
    theirs = bytes(serialize_message(to_ros(message, msgtype)))
    assert plain(WIRE.deserialize(theirs, msgtype)) == plain(message)


def shipped_hash(msgtype: str) -> str:
    """The RIHS01 hash in the type description the package installed (for vision_msgs: the one
    rosidl's generator wrote when .ci/build_vision_msgs.py built it)."""
    package, kind, name = msgtype.split("/")
    description = json.loads((SHARE / package / kind / f"{name}.json").read_text())
    (entry,) = [e for e in description["type_hashes"] if e["type_name"] == msgtype]
    return str(entry["hash_string"])


@pytest.mark.parametrize("msgtype", [STRING, IMAGE, CAMERA_INFO, DETECTIONS, *NESTED])
def test_type_hashes_equal_the_shipped_descriptions(msgtype: str) -> None:
    assert WIRE.type_hash(msgtype) == shipped_hash(msgtype)


def test_keys_name_the_types_as_ros_does() -> None:
    """The key's type part is the DDS type name Fast DDS registers for the type (rmw_zenoh uses
    the same), and its hash is what rclpy's graph reports for a publisher of it."""
    import rclpy
    from rclpy.context import Context

    context = Context()
    rclpy.init(context=context)
    try:
        node = rclpy.create_node("kille_key_check", context=context)
        node.create_publisher(ros_class(DETECTIONS), "/kille/perception/detections", 1)
        (info,) = node.get_publishers_info_by_topic("/kille/perception/detections")
        assert str(info.topic_type_hash) == WIRE.type_hash(DETECTIONS)
        assert WIRE.key("/kille/perception/detections", DETECTIONS).split("/")[-2] == (
            "vision_msgs::msg::dds_::Detection3DArray_"
        )
        node.destroy_node()
    finally:
        context.shutdown()
