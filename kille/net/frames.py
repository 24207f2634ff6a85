"""RGB-D frames as ROS 2 messages and back: ``sensor_msgs/Image`` colour (``rgb8``) and depth,
and ``sensor_msgs/CameraInfo`` for the intrinsics.

Depth goes out as ``32FC1`` (metres, NaN for no reading; the default) or ``16UC1`` (millimetres, 0
for no reading: what a Kinect measures and what ROS camera drivers publish raw, half the bytes).
Colour in ``bgr8`` and depth in ``mono16`` are read as well, so frames from a ROS 2 camera driver
can feed kille's perception.
"""

from __future__ import annotations

import threading
from collections import Counter
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from kille.errors import WireError
from kille.frame import Intrinsics, RGBDFrame
from kille.net.choices import DEPTH_ENCODINGS
from kille.net.topics import CAMERA_INFO, IMAGE
from kille.net.wire import WireFormat

NS_PER_SECOND = 1_000_000_000


@dataclass(frozen=True)
class FrameMessages:
    """One frame as the three messages the camera publishes (same stamp and frame id)."""

    rgb: Any
    depth: Any
    camera_info: Any


def header(wire: WireFormat, stamp_ns: int, frame_id: str) -> Any:
    """A ``std_msgs/Header`` with ``stamp_ns`` nanoseconds since the epoch."""
    time_class = wire.types["builtin_interfaces/msg/Time"]
    stamp = time_class(sec=stamp_ns // NS_PER_SECOND, nanosec=stamp_ns % NS_PER_SECOND)
    return wire.types["std_msgs/msg/Header"](stamp=stamp, frame_id=frame_id)


def stamp_ns(message: Any) -> int:
    """A message header's stamp in nanoseconds."""
    stamp = message.header.stamp
    return int(stamp.sec) * NS_PER_SECOND + int(stamp.nanosec)


def frame_stamp(frame: RGBDFrame) -> int:
    """The camera stamp (ns) of a frame read from messages, the same in every process that
    received them and equal to the images' header stamp."""
    return frame.stamp_ns if frame.stamp_ns is not None else round(frame.timestamp * NS_PER_SECOND)


def frame_to_messages(
    wire: WireFormat,
    frame: RGBDFrame,
    stamp: int,
    frame_id: str = "kille_camera",
    depth_encoding: str = DEPTH_ENCODINGS[0],
) -> FrameMessages:
    """The colour, depth and camera-info messages of ``frame``, stamped ``stamp`` ns.

    Raises:
        WireError: An unknown depth encoding.
    """
    height, width = frame.shape
    image = wire.types[IMAGE]
    rgb = image(
        header=header(wire, stamp, frame_id),
        height=height,
        width=width,
        encoding="rgb8",
        is_bigendian=0,
        step=width * 3,
        data=np.ascontiguousarray(frame.rgb).reshape(-1),
    )
    pixels = depth_pixels(frame.depth, depth_encoding)
    depth = image(
        header=header(wire, stamp, frame_id),
        height=height,
        width=width,
        encoding=depth_encoding,
        is_bigendian=0,
        step=width * pixels.itemsize,
        data=pixels.view(np.uint8).reshape(-1),
    )
    return FrameMessages(rgb, depth, camera_info(wire, frame, stamp, frame_id))


def depth_pixels(metres: NDArray[np.float32], encoding: str) -> NDArray[np.generic]:
    """Depth in metres (NaN for no reading) as the pixels of ``encoding``, little-endian."""
    if encoding == "32FC1":
        return np.ascontiguousarray(metres, dtype="<f4")
    if encoding == "16UC1":
        millimetres = np.multiply(metres, 1000.0, dtype=np.float32)
        no_reading = ~np.isfinite(millimetres)
        np.rint(millimetres, out=millimetres)
        np.clip(millimetres, 0, np.iinfo(np.uint16).max, out=millimetres)
        millimetres[no_reading] = 0.0
        return millimetres.astype("<u2")
    raise WireError(f"depth encoding {encoding!r} is not one of {', '.join(DEPTH_ENCODINGS)}")


def camera_info(wire: WireFormat, frame: RGBDFrame, stamp: int, frame_id: str) -> Any:
    """A ``sensor_msgs/CameraInfo`` of a distortion-free pinhole camera with the frame's
    intrinsics."""
    height, width = frame.shape
    k = frame.intrinsics
    matrix = np.array([k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0])
    projection = np.array([k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0])
    roi = wire.types["sensor_msgs/msg/RegionOfInterest"](
        x_offset=0, y_offset=0, height=0, width=0, do_rectify=False
    )
    return wire.types[CAMERA_INFO](
        header=header(wire, stamp, frame_id),
        height=height,
        width=width,
        distortion_model="plumb_bob",
        d=np.zeros(5),
        k=matrix,
        r=np.eye(3).reshape(-1),
        p=projection,
        binning_x=0,
        binning_y=0,
        roi=roi,
    )


def messages_to_frame(messages: FrameMessages) -> RGBDFrame:
    """The frame the three messages describe; its timestamp is the stamp in seconds.

    Raises:
        WireError: An unsupported encoding, or sizes that do not fit together.
    """
    rgb = _colour(messages.rgb)
    depth = _depth(messages.depth)
    if depth.shape != rgb.shape[:2]:
        raise WireError(f"colour is {rgb.shape[:2]} and depth {depth.shape}: not one frame")
    k = messages.camera_info.k
    intrinsics = Intrinsics(float(k[0]), float(k[4]), float(k[2]), float(k[5]))
    stamp = stamp_ns(messages.rgb)
    return RGBDFrame(rgb, depth, intrinsics, stamp / NS_PER_SECOND, stamp_ns=stamp)


def _rows(image: Any, channels: int, itemsize: int) -> NDArray[np.uint8]:
    """The image's bytes as rows × (width · channels · itemsize), row padding removed."""
    row = image.width * channels * itemsize
    if image.step < row or len(image.data) < image.step * image.height:
        raise WireError(
            f"{image.encoding} image of {image.width}×{image.height} has step {image.step}"
            f" and {len(image.data)} bytes"
        )
    data = np.asarray(image.data, dtype=np.uint8)[: image.step * image.height]
    return data.reshape(image.height, image.step)[:, :row]


def _colour(image: Any) -> NDArray[np.uint8]:
    if image.encoding not in ("rgb8", "bgr8"):
        raise WireError(f"colour encoding {image.encoding!r} is not rgb8 or bgr8")
    pixels = _rows(image, 3, 1).reshape(image.height, image.width, 3)
    return np.ascontiguousarray(pixels if image.encoding == "rgb8" else pixels[:, :, ::-1])


def _depth(image: Any) -> NDArray[np.float32]:
    order = ">" if image.is_bigendian else "<"
    if image.encoding == "32FC1":
        raw = np.ascontiguousarray(_rows(image, 1, 4)).view(f"{order}f4")
        metres = raw.astype(np.float32).reshape(image.height, image.width)
        metres[~(metres > 0)] = np.nan
        return metres
    if image.encoding in ("16UC1", "mono16"):
        raw = np.ascontiguousarray(_rows(image, 1, 2)).view(f"{order}u2")
        millimetres = raw.reshape(image.height, image.width).astype(np.float32)
        return np.where(millimetres > 0, millimetres / 1000.0, np.nan).astype(np.float32)
    raise WireError(f"depth encoding {image.encoding!r} is not 32FC1, 16UC1 or mono16")


PENDING_STAMPS = 8
"""Stamps with incomplete colour/depth/info triples kept while waiting for the rest."""


PART_NAMES = {"rgb": "colour", "depth": "depth", "camera_info": "camera-info"}
"""What a frame's parts are called in messages to the user."""


class FramePairer:
    """Joins colour, depth and camera-info messages of one stamp into a frame, and counts what
    arrived (:attr:`counts`: messages by part, ``whole`` frames, ``incomplete`` stamps given up
    with a part missing), so that a camera whose large messages are lost on the way can be told
    from one that sends nothing."""

    def __init__(self) -> None:
        self._parts: dict[int, dict[str, Any]] = {}
        self._lock = threading.Lock()
        self.counts: Counter[str] = Counter(dict.fromkeys([*PART_NAMES, "whole", "incomplete"], 0))

    def add(self, part: str, message: Any) -> RGBDFrame | None:
        """Add ``message`` as ``part`` (``rgb``, ``depth`` or ``camera_info``); returns the
        frame once its three parts are in."""
        stamp = stamp_ns(message)
        with self._lock:
            self.counts[part] += 1
            parts = self._parts.setdefault(stamp, {})
            parts[part] = message
            if len(parts) < 3:
                self._drop_oldest()
                return None
            del self._parts[stamp]
            self.counts["whole"] += 1
        return messages_to_frame(FrameMessages(parts["rgb"], parts["depth"], parts["camera_info"]))

    def _drop_oldest(self) -> None:
        while len(self._parts) > PENDING_STAMPS:
            del self._parts[min(self._parts)]
            self.counts["incomplete"] += 1


def describe_arrivals(counts: Counter[str]) -> str:
    """The messages of ``counts`` (of :class:`FramePairer`, or a difference of two) in words."""
    colour, depth, info = (f"{counts[part]} {name}" for part, name in PART_NAMES.items())
    return f"{colour}, {depth} and {info} messages"
