"""Small recordings that the replay tests write themselves."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from kille.frame import Intrinsics, RGBDFrame


def gradient_frame(index: int, timestamp: float, height: int = 24, width: int = 32) -> RGBDFrame:
    """A small frame whose colour encodes ``index`` and whose depth ramps from 0.8 m to ~1.5 m."""
    rgb = np.zeros((height, width, 3), dtype=np.uint8)
    rgb[..., 0] = index * 10
    rgb[..., 1] = np.arange(width, dtype=np.uint8)[None, :] * 4
    rgb[..., 2] = 200
    depth = np.linspace(0.8, 1.5, height * width, dtype=np.float32).reshape(height, width)
    depth[0, 0] = np.nan
    return RGBDFrame(rgb, depth, Intrinsics(50.0, 50.0, 15.5, 11.5), timestamp)


def write_bag(
    path: Path,
    frames: list[RGBDFrame],
    *,
    ros1: bool = False,
    colour_topic: str = "/camera/rgb/image_color",
    depth_topic: str = "/camera/depth_registered/image_raw",
    depth_encoding: str = "16UC1",
) -> None:
    """Write frames as a ROS 1 or ROS 2 bag with colour, depth and camera-info topics."""
    from rosbags.rosbag1 import Writer as Writer1
    from rosbags.rosbag2 import Writer as Writer2
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
    serialise = store.serialize_ros1 if ros1 else store.serialize_cdr
    writer: Any = Writer1(path) if ros1 else Writer2(path, version=9)
    image, info = "sensor_msgs/msg/Image", "sensor_msgs/msg/CameraInfo"
    with writer:
        colour = writer.add_connection(colour_topic, image, typestore=store)
        depth = writer.add_connection(depth_topic, image, typestore=store)
        camera = writer.add_connection("/camera/rgb/camera_info", info, typestore=store)
        for frame in frames:
            stamp = int(frame.timestamp * 1e9)
            messages = [
                (colour, _colour_message(store, frame, ros1), image),
                (depth, _depth_message(store, frame, ros1, depth_encoding), image),
                (camera, _info_message(store, frame, ros1), info),
            ]
            for connection, message, kind in messages:
                writer.write(connection, stamp, serialise(message, kind))


def _header(store: Any, frame: RGBDFrame, ros1: bool) -> Any:
    types = store.types
    seconds = int(frame.timestamp)
    stamp = types["builtin_interfaces/msg/Time"](
        sec=seconds, nanosec=int(round((frame.timestamp - seconds) * 1e9))
    )
    header = types["std_msgs/msg/Header"]
    return (
        header(seq=0, stamp=stamp, frame_id="camera")
        if ros1
        else header(stamp=stamp, frame_id="camera")
    )


def _image(store: Any, frame: RGBDFrame, ros1: bool, encoding: str, data: np.ndarray) -> Any:
    height, width = frame.shape
    raw = np.ascontiguousarray(data).view(np.uint8).reshape(-1)
    return store.types["sensor_msgs/msg/Image"](
        header=_header(store, frame, ros1),
        height=height,
        width=width,
        encoding=encoding,
        is_bigendian=0,
        step=raw.size // height,
        data=raw,
    )


def _colour_message(store: Any, frame: RGBDFrame, ros1: bool) -> Any:
    return _image(store, frame, ros1, "bgr8", frame.rgb[:, :, ::-1])


def _depth_message(store: Any, frame: RGBDFrame, ros1: bool, encoding: str) -> Any:
    if encoding == "32FC1":
        return _image(store, frame, ros1, encoding, frame.depth.astype("<f4"))
    millimetres = np.nan_to_num(frame.depth * 1000.0, nan=0.0)
    return _image(store, frame, ros1, encoding, np.round(millimetres).astype("<u2"))


def _info_message(store: Any, frame: RGBDFrame, ros1: bool) -> Any:
    k = frame.intrinsics
    matrix = np.array([k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1], dtype=np.float64)
    names = ("D", "K", "R", "P") if ros1 else ("d", "k", "r", "p")
    values = (np.zeros(5), matrix, np.eye(3).reshape(-1), np.zeros(12))
    roi = store.types["sensor_msgs/msg/RegionOfInterest"](
        x_offset=0, y_offset=0, height=0, width=0, do_rectify=False
    )
    return store.types["sensor_msgs/msg/CameraInfo"](
        header=_header(store, frame, ros1),
        height=frame.shape[0],
        width=frame.shape[1],
        distortion_model="plumb_bob",
        binning_x=0,
        binning_y=0,
        roi=roi,
        **dict(zip(names, values, strict=True)),
    )
