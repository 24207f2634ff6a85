"""ROS 1 and ROS 2 bags with ``sensor_msgs/Image`` colour and depth topics (via ``rosbags``).

Colour encodings rgb8, bgr8, rgba8, bgra8 and mono8; depth encodings 16UC1 / mono16 (millimetres,
0 = no reading) and 32FC1 (metres, NaN or 0 = no reading). Colour and depth are paired by the
messages' header stamps within 20 ms. Intrinsics come from a ``sensor_msgs/CameraInfo`` topic
next to the colour topic when there is one.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from kille.backends.replay.backend import Recording
from kille.backends.replay.pairing import TUM_MAX_DIFFERENCE, pair_by_time
from kille.errors import BackendError, RecordingError
from kille.frame import KINECT_V1, Intrinsics, RGBDFrame

IMAGE = "sensor_msgs/msg/Image"
CAMERA_INFO = "sensor_msgs/msg/CameraInfo"
_COLOUR = {"rgb8": (3, None), "bgr8": (3, [2, 1, 0]), "rgba8": (4, None), "bgra8": (4, [2, 1, 0])}


def _any_reader() -> Any:
    try:
        from rosbags.highlevel import AnyReader
    except ImportError:
        raise BackendError(
            "replaying ROS bags needs the rosbags library: pip install 'kille[bags]'"
        ) from None
    return AnyReader


class RosBag(Recording):
    """A ROS 1 bag file or ROS 2 bag folder.

    Args:
        path: The ``.bag`` file (ROS 1) or the bag folder (ROS 2).
        colour_topic: The colour image topic; found by name when None.
        depth_topic: The depth image topic; found by name when None.
        max_difference: Largest colour/depth stamp difference that still pairs (seconds).
    """

    def __init__(
        self,
        path: Path,
        colour_topic: str | None = None,
        depth_topic: str | None = None,
        max_difference: float = TUM_MAX_DIFFERENCE,
    ) -> None:
        super().__init__(path)
        self.colour_topic = colour_topic
        self.depth_topic = depth_topic
        self.max_difference = max_difference
        self._pairs: list[tuple[int, int]] = []
        self._intrinsics = KINECT_V1

    def _reader(self) -> Any:
        try:
            return _any_reader()([self.path])
        except BackendError:
            raise
        except Exception as error:  # rosbags raises several unrelated types for bad bags
            raise RecordingError(f"cannot open the bag: {error}", path=self.path) from None

    def scan(self) -> int:
        """Choose the topics, read every image's stamp and pair colour with depth."""
        with self._open() as reader:
            colour, depth = self._topics(reader)
            self.colour_topic, self.depth_topic = colour, depth
            stamps: dict[str, list[float]] = {colour: [], depth: []}
            for connection, message in self._messages(reader, {colour, depth}):
                stamps[connection.topic].append(_stamp(message))
            self._intrinsics = self._camera_info(reader, colour)
        self._pairs = pair_by_time(stamps[colour], stamps[depth], self.max_difference)
        return len(self._pairs)

    def frames(self) -> Iterator[RGBDFrame]:
        """Decode the paired messages in colour order."""
        colour_topic, depth_topic = str(self.colour_topic), str(self.depth_topic)
        wanted_colour = {c: k for k, (c, _) in enumerate(self._pairs)}
        wanted_depth = {d: k for k, (_, d) in enumerate(self._pairs)}
        pending: dict[int, dict[str, Any]] = {}
        counts = {colour_topic: 0, depth_topic: 0}
        next_pair = 0
        with self._open() as reader:
            for connection, message in self._messages(reader, {colour_topic, depth_topic}):
                topic = connection.topic
                number = counts[topic]
                counts[topic] += 1
                wanted = wanted_colour if topic == colour_topic else wanted_depth
                if number not in wanted:
                    continue
                pending.setdefault(wanted[number], {})[topic] = message
                while next_pair in pending and len(pending[next_pair]) == 2:
                    parts = pending.pop(next_pair)
                    yield self._frame(parts[colour_topic], parts[depth_topic])
                    next_pair += 1

    def _open(self) -> Any:
        reader = self._reader()
        try:
            reader.open()
        except Exception as error:  # bad or truncated bags
            raise RecordingError(f"cannot read the bag: {error}", path=self.path) from None
        return _Closing(reader)

    def _messages(self, reader: Any, topics: set[str]) -> Iterator[tuple[Any, Any]]:
        connections = [c for c in reader.connections if c.topic in topics]
        try:
            for connection, _, raw in reader.messages(connections=connections):
                yield connection, reader.deserialize(raw, connection.msgtype)
        except RecordingError:
            raise
        except Exception as error:  # corrupt chunks, undecodable messages
            raise RecordingError(f"corrupt message in the bag: {error}", path=self.path) from None

    def _topics(self, reader: Any) -> tuple[str, str]:
        images = sorted({c.topic for c in reader.connections if c.msgtype == IMAGE})
        colour = self.colour_topic or _only([t for t in images if "depth" not in t.lower()])
        depth = self.depth_topic or _only([t for t in images if "depth" in t.lower()])
        for role, topic in (("colour", colour), ("depth", depth)):
            if topic is None or topic not in images:
                listed = ", ".join(images) or "none"
                raise RecordingError(
                    f"cannot tell the {role} image topic; image topics: {listed}"
                    " (choose with ?colour=TOPIC&depth=TOPIC)",
                    path=self.path,
                )
        return str(colour), str(depth)

    def _camera_info(self, reader: Any, colour_topic: str) -> Intrinsics:
        infos = sorted(c.topic for c in reader.connections if c.msgtype == CAMERA_INFO)
        if not infos:
            return KINECT_V1
        namespace = colour_topic.rsplit("/", 1)[0]
        topic = next((t for t in infos if t.rsplit("/", 1)[0] == namespace), infos[0])
        for _, message in self._messages(reader, {topic}):
            k = getattr(message, "k", None)
            k = getattr(message, "K", None) if k is None else k
            if k is not None and float(k[0]) > 0:
                return Intrinsics(float(k[0]), float(k[4]), float(k[2]), float(k[5]))
        return KINECT_V1

    def _frame(self, colour: Any, depth: Any) -> RGBDFrame:
        rgb = decode_colour(colour, self.path)
        metres = decode_depth(depth, self.path)
        if metres.shape != rgb.shape[:2]:
            raise RecordingError(
                f"colour {rgb.shape[1]}x{rgb.shape[0]} and depth {metres.shape[1]}x"
                f"{metres.shape[0]} images differ in size at stamp {_stamp(colour):.6f}",
                path=self.path,
            )
        return RGBDFrame(rgb, metres, self._intrinsics, _stamp(colour))


class _Closing:
    def __init__(self, reader: Any) -> None:
        self.reader = reader

    def __enter__(self) -> Any:
        return self.reader

    def __exit__(self, *exc: object) -> None:
        self.reader.close()


def _only(topics: list[str]) -> str | None:
    return topics[0] if len(topics) == 1 else None


def _stamp(message: Any) -> float:
    stamp = message.header.stamp
    return float(stamp.sec) + float(stamp.nanosec) * 1e-9


def _rows(message: Any, bytes_per_pixel: int, path: Path) -> NDArray[np.uint8]:
    data = np.asarray(message.data, dtype=np.uint8)
    height, width, step = int(message.height), int(message.width), int(message.step)
    if step < width * bytes_per_pixel or data.size < height * step:
        raise RecordingError(
            f"image message at stamp {_stamp(message):.6f} has {data.size} bytes,"
            f" expected {height} rows of {step}",
            path=path,
        )
    return data[: height * step].reshape(height, step)[:, : width * bytes_per_pixel]


def decode_colour(message: Any, path: Path) -> NDArray[np.uint8]:
    """A ``sensor_msgs/Image`` colour message as RGB uint8 H×W×3."""
    encoding = str(message.encoding).lower()
    if encoding == "mono8":
        grey = _rows(message, 1, path)
        return np.repeat(grey[:, :, None], 3, axis=2)
    if encoding not in _COLOUR:
        raise RecordingError(f"unsupported colour encoding {message.encoding!r}", path=path)
    channels, order = _COLOUR[encoding]
    pixels = _rows(message, channels, path).reshape(
        int(message.height), int(message.width), channels
    )
    pixels = pixels[:, :, :3] if order is None else pixels[:, :, order]
    return np.ascontiguousarray(pixels, dtype=np.uint8)


def decode_depth(message: Any, path: Path) -> NDArray[np.float32]:
    """A ``sensor_msgs/Image`` depth message in metres, NaN where there is no reading."""
    encoding = str(message.encoding).upper()
    shape = (int(message.height), int(message.width))
    order = ">" if message.is_bigendian else "<"
    if encoding in ("16UC1", "MONO16"):
        raw = _rows(message, 2, path).copy().view(f"{order}u2").reshape(shape)
        depth = raw.astype(np.float32) / np.float32(1000.0)
    elif encoding == "32FC1":
        depth = _rows(message, 4, path).copy().view(f"{order}f4").reshape(shape).astype(np.float32)
    else:
        raise RecordingError(f"unsupported depth encoding {message.encoding!r}", path=path)
    depth[~np.isfinite(depth) | (depth <= 0)] = np.nan
    return depth
