"""Golden values of the wire format: keys, hashes, attachment, CDR header, liveliness tokens."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from kille.errors import WireError
from kille.net.wire import (
    ATTACHMENT_SIZE,
    COMMAND_QOS,
    SENSOR_QOS,
    Attachment,
    EntityInfo,
    QoS,
    WireFormat,
    dds_type_name,
    mangle,
    publisher_gid,
)

STRING_HASH = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
IMAGE_HASH = "RIHS01_d31d41a9a4c4bc8eae9be757b0beed306564f7526c88ea6a4588fb9582527d47"
DETECTIONS_HASH = "RIHS01_793f5eab9595ac1c0da07873cc859db42eae51f0ee76056db8562515d830e018"
JAZZY = WireFormat()
HUMBLE = WireFormat(distro="humble")


def test_string_key_on_jazzy() -> None:
    assert JAZZY.key("/kille/chatter", "std_msgs/msg/String") == (
        f"0/kille/chatter/std_msgs::msg::dds_::String_/{STRING_HASH}"
    )


def test_image_key_on_jazzy() -> None:
    assert JAZZY.key("/kille/camera/rgb", "sensor_msgs/msg/Image") == (
        f"0/kille/camera/rgb/sensor_msgs::msg::dds_::Image_/{IMAGE_HASH}"
    )


def test_humble_keys_carry_no_hash() -> None:
    assert HUMBLE.key("/kille/chatter", "std_msgs/msg/String") == (
        "0/kille/chatter/std_msgs::msg::dds_::String_/TypeHashNotSupported"
    )
    assert HUMBLE.key("/kille/camera/rgb", "sensor_msgs/msg/Image") == (
        "0/kille/camera/rgb/sensor_msgs::msg::dds_::Image_/TypeHashNotSupported"
    )


def test_domain_id_leads_the_key() -> None:
    key = WireFormat(domain_id=42).key("kille/say", "std_msgs/msg/String")
    assert key.startswith("42/kille/say/std_msgs::msg::dds_::String_/RIHS01_")


def test_vision_msgs_are_registered_with_their_hash() -> None:
    assert JAZZY.type_hash("vision_msgs/msg/Detection3DArray") == DETECTIONS_HASH


@pytest.mark.parametrize(
    ("namespace", "expected"), [("", "kille/chatter"), ("/robot1", "robot1/kille/chatter")]
)
def test_bridge_style_keys(namespace: str, expected: str) -> None:
    wire = WireFormat(key_style="ros2dds", bridge_namespace=namespace)
    assert wire.key("/kille/chatter", "std_msgs/msg/String") == expected


def test_attachment_layout() -> None:
    gid = bytes(range(16))
    data = Attachment(7, 1_700_000_000_123_456_789, gid).encode()
    assert len(data) == ATTACHMENT_SIZE == 33
    assert data[:8] == (7).to_bytes(8, "little")
    assert data[8:16] == (1_700_000_000_123_456_789).to_bytes(8, "little")
    assert data[16] == 16
    assert data[17:] == gid
    assert data == struct.pack("<qqB16s", 7, 1_700_000_000_123_456_789, 16, gid)
    assert Attachment.decode(data) == Attachment(7, 1_700_000_000_123_456_789, gid)


def test_attachment_errors() -> None:
    with pytest.raises(WireError, match="33 bytes"):
        Attachment.decode(bytes(32))
    with pytest.raises(WireError, match="gid length"):
        Attachment.decode(struct.pack("<qqB16s", 1, 2, 8, bytes(16)))
    with pytest.raises(WireError, match="16 bytes"):
        Attachment(1, 2, b"short").encode()


LABELS_TOKEN = (
    "@ros2_lv/0/e31e8f2b7a0d4c1f9a6b2c3d4e5f6a7b/0/3/MP/%/%/kille_perception"
    "/%kille%perception%labels/std_msgs::msg::dds_::String_/" + STRING_HASH + "/:1:,1:,:,:,,"
)


@pytest.mark.parametrize(
    ("token", "gid"),
    [
        # XXH3-128 of the empty input is 0x99aa06d3014798d8_6001c324468d497f (xxHash's
        # reference value): low 64 bits little endian, then the high 64.
        ("", "7f498d4624c30160d8984701d306aa99"),
        # These two were computed by rmw_zenoh's own simplified_xxhash3.cpp, compiled with a
        # main() that copies low64 then high64 into the gid as liveliness_utils.cpp does.
        (LABELS_TOKEN, "77af370b021b669b49946c64f1f05c2f"),
        ("x" * 300, "5435c87d60b4d1a57abcd72aea375212"),
    ],
)
def test_gid_is_rmw_zenohs_xxh3_of_the_token(token: str, gid: str) -> None:
    assert publisher_gid(token).hex() == gid


def test_gid_is_stable_per_token() -> None:
    assert publisher_gid("a") == publisher_gid("a") != publisher_gid("b")
    assert len(publisher_gid("a")) == 16


def test_cdr_payload_has_the_little_endian_header() -> None:
    message = JAZZY.types["std_msgs/msg/String"](data="hi")
    payload = JAZZY.serialize(message, "std_msgs/msg/String")
    assert payload == b"\x00\x01\x00\x00\x03\x00\x00\x00hi\x00"
    assert JAZZY.deserialize(payload, "std_msgs/msg/String").data == "hi"


def test_bad_payload_is_a_wire_error() -> None:
    with pytest.raises(WireError, match="not a CDR sensor_msgs/msg/Image"):
        JAZZY.deserialize(b"\x00\x01\x00\x00\x01", "sensor_msgs/msg/Image")


def test_unknown_type_distro_and_style() -> None:
    with pytest.raises(WireError, match="unknown message type"):
        JAZZY.key("/a", "nope_msgs/msg/Nope")
    with pytest.raises(WireError, match="unknown ROS 2 distro"):
        WireFormat(distro="noetic")
    with pytest.raises(WireError, match="unknown key style"):
        WireFormat(key_style="dds")  # type: ignore[arg-type]
    with pytest.raises(WireError, match="not a ROS name"):
        JAZZY.key("/", "std_msgs/msg/String")


@pytest.mark.parametrize(
    ("qos", "expected"),
    [
        (COMMAND_QOS, "::,10:,:,:,,"),
        (SENSOR_QOS, "2::,5:,:,:,,"),
        (QoS(reliable=True, depth=1, transient_local=True), ":1:,1:,:,:,,"),
        (QoS(reliable=True, depth=42), "::,:,:,:,,"),
    ],
)
def test_qos_strings(qos: QoS, expected: str) -> None:
    assert qos.token_string() == expected


def test_node_token() -> None:
    assert JAZZY.node_token("ab12", 0, "kille_camera") == "@ros2_lv/0/ab12/0/0/NN/%/%/kille_camera"
    assert HUMBLE.node_token("ab12", 3, "cam", "/robot") == "@ros2_lv/0/ab12/3/3/NN/%/%robot/cam"


def test_publisher_and_subscriber_tokens() -> None:
    entity = EntityInfo(
        "ab12",
        0,
        4,
        "kille_dialogue",
        "/kille/say",
        "std_msgs/msg/String",
        COMMAND_QOS,
        publisher=True,
    )
    assert JAZZY.entity_token(entity) == (
        "@ros2_lv/0/ab12/0/4/MP/%/%/kille_dialogue/%kille%say/std_msgs::msg::dds_::String_/"
        f"{STRING_HASH}/::,10:,:,:,,"
    )
    subscriber = EntityInfo(
        "ab12",
        0,
        5,
        "kille_perception",
        "/kille/camera/rgb",
        "sensor_msgs/msg/Image",
        SENSOR_QOS,
        publisher=False,
    )
    assert HUMBLE.entity_token(subscriber) == (
        "@ros2_lv/0/ab12/0/5/MS/%/%/kille_perception/%kille%camera%rgb/"
        "sensor_msgs::msg::dds_::Image_/TypeHashNotSupported/2::,5:,:,:,,"
    )


def test_names() -> None:
    assert mangle("/kille/say") == "%kille%say"
    assert mangle("") == "%"
    assert dds_type_name("vision_msgs/msg/Detection3DArray") == (
        "vision_msgs::msg::dds_::Detection3DArray_"
    )
    with pytest.raises(WireError, match="pkg/msg/Name"):
        dds_type_name("String")


def test_detections_round_trip_through_cdr() -> None:
    types = JAZZY.types
    point = types["geometry_msgs/msg/Point"](x=0.1, y=0.2, z=0.9)
    pose = types["geometry_msgs/msg/Pose"](
        position=point,
        orientation=types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
    )
    hypothesis = types["vision_msgs/msg/ObjectHypothesisWithPose"](
        hypothesis=types["vision_msgs/msg/ObjectHypothesis"](class_id="cup", score=0.9),
        pose=types["geometry_msgs/msg/PoseWithCovariance"](pose=pose, covariance=np.zeros(36)),
    )
    stamp = types["builtin_interfaces/msg/Time"](sec=1, nanosec=2)
    header = types["std_msgs/msg/Header"](stamp=stamp, frame_id="cam")
    box = types["vision_msgs/msg/BoundingBox3D"](
        center=pose, size=types["geometry_msgs/msg/Vector3"](x=0.1, y=0.1, z=0.1)
    )
    detection = types["vision_msgs/msg/Detection3D"](
        header=header, results=[hypothesis], bbox=box, id="0"
    )
    array = types["vision_msgs/msg/Detection3DArray"](header=header, detections=[detection])
    msgtype = "vision_msgs/msg/Detection3DArray"
    back = JAZZY.deserialize(JAZZY.serialize(array, msgtype), msgtype)
    assert back.detections[0].results[0].hypothesis.class_id == "cup"
    assert back.detections[0].bbox.center.position.z == pytest.approx(0.9)
