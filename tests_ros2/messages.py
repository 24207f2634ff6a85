"""Messages kille sends, made by kille's own code, and a plain form to compare any message by."""

from __future__ import annotations

import array
import importlib
from typing import Any

import numpy as np

from kille.backends.registry import open_backend
from kille.net.frames import FrameMessages, frame_to_messages
from kille.net.wire import WireFormat


def frame_messages(wire: WireFormat, depth_encoding: str) -> FrameMessages:
    """The colour, depth and camera info of a synthetic frame, as the camera node sends them."""
    with open_backend("synthetic:small") as backend:
        frame = backend.read()
    return frame_to_messages(wire, frame, 1_797_000_000_123_456_789, "kille_camera", depth_encoding)


def detections(wire: WireFormat) -> Any:
    """A Detection3DArray with two detections, one with two hypotheses (as perception sends)."""
    types = wire.types
    time = types["builtin_interfaces/msg/Time"](sec=1_797_000_000, nanosec=5)
    head = types["std_msgs/msg/Header"](stamp=time, frame_id="kille_camera")

    def pose(x: float) -> Any:
        return types["geometry_msgs/msg/Pose"](
            position=types["geometry_msgs/msg/Point"](x, -0.1, 0.85),
            orientation=types["geometry_msgs/msg/Quaternion"](0.0, 0.0, 0.0, 1.0),
        )

    def hypothesis(label: str, score: float) -> Any:
        return types["vision_msgs/msg/ObjectHypothesisWithPose"](
            hypothesis=types["vision_msgs/msg/ObjectHypothesis"](class_id=label, score=score),
            pose=types["geometry_msgs/msg/PoseWithCovariance"](
                pose=pose(0.2), covariance=np.arange(36, dtype=np.float64) / 7
            ),
        )

    def detection(index: int, results: list[Any]) -> Any:
        box = types["vision_msgs/msg/BoundingBox3D"](
            center=pose(0.1 * index), size=types["geometry_msgs/msg/Vector3"](0.07, 0.11, 0.05)
        )
        return types["vision_msgs/msg/Detection3D"](
            header=head, results=results, bbox=box, id=str(index)
        )

    found = [detection(0, [hypothesis("cup", 0.875), hypothesis("book", 0.0625)]), detection(1, [])]
    return types["vision_msgs/msg/Detection3DArray"](header=head, detections=found)


def ros_class(msgtype: str) -> Any:
    package, kind, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{package}.{kind}"), name)


def plain(value: Any) -> Any:
    """A message (rosbags' or rclpy's) as dicts, lists, scalars and, for arrays of numbers, their
    bytes in memory (little endian here, as in CDR)."""
    if hasattr(value, "get_fields_and_field_types"):  # rclpy
        return {name: plain(getattr(value, name)) for name in value.get_fields_and_field_types()}
    if hasattr(value, "__dataclass_fields__"):  # rosbags
        names = [name for name in value.__dataclass_fields__ if name != "__msgtype__"]
        return {name: plain(getattr(value, name)) for name in names}
    if isinstance(value, np.ndarray | array.array | bytes):  # numbers: their bytes (NaN too)
        return bytes(value)
    if isinstance(value, list | tuple):
        return [plain(item) for item in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def to_ros(message: Any, msgtype: str) -> Any:
    """rclpy's message of ``msgtype`` with the fields of rosbags' ``message``."""
    ros = ros_class(msgtype)()
    for name, kind in ros.get_fields_and_field_types().items():
        value = getattr(message, name)
        setattr(ros, name, _field(value, kind))
    return ros


ARRAY_CODES = {"uint8": "B", "double": "d", "float": "f", "uint16": "H", "int32": "i"}


def _field(value: Any, kind: str) -> Any:
    base = kind.split("[")[0].split("<")[-1].rstrip(">")
    nested = "/" in base
    if kind.startswith("sequence<") or kind.endswith("]"):
        if nested:
            return [to_ros(item, _msgtype(base)) for item in value]
        if kind.endswith("]"):  # a fixed-size array: numpy
            return np.asarray(value)
        return array.array(ARRAY_CODES[base], np.asarray(value).tobytes())
    if nested:
        return to_ros(value, _msgtype(base))
    return value.item() if isinstance(value, np.generic) else value


def _msgtype(base: str) -> str:
    package, name = base.split("/")
    return f"{package}/msg/{name}"
