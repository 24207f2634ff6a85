"""Segmented objects as ``vision_msgs/Detection3DArray``: a 3-D box per object, camera frame."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from kille.backends.frame import RGBDFrame
from kille.net.frames import header
from kille.net.topics import DETECTIONS
from kille.net.wire import WireFormat
from kille.perception.segment import SegmentedObject


def detections_message(
    wire: WireFormat,
    frame: RGBDFrame,
    segments: Sequence[SegmentedObject],
    stamp: int,
    frame_id: str,
) -> Any:
    """One Detection3DArray for the objects segmented in ``frame`` (stamped like the frame).

    Each detection's box is centred on the object's centroid and spans its points; the
    detection id is the segment's index; no class hypotheses are attached (recognition answers
    commands, see :mod:`kille.net.perception_commands`).
    """
    detections = [_detection(wire, frame, segment, stamp, frame_id) for segment in segments]
    return wire.types[DETECTIONS](header=header(wire, stamp, frame_id), detections=detections)


def _detection(
    wire: WireFormat, frame: RGBDFrame, segment: SegmentedObject, stamp: int, frame_id: str
) -> Any:
    types = wire.types
    centre = types["geometry_msgs/msg/Point"](*segment.centroid)
    orientation = types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)
    size = types["geometry_msgs/msg/Vector3"](*_extent(frame, segment))
    box = types["vision_msgs/msg/BoundingBox3D"](
        center=types["geometry_msgs/msg/Pose"](position=centre, orientation=orientation),
        size=size,
    )
    return types["vision_msgs/msg/Detection3D"](
        header=header(wire, stamp, frame_id), results=[], bbox=box, id=str(segment.id)
    )


def _extent(frame: RGBDFrame, segment: SegmentedObject) -> tuple[float, float, float]:
    """Width, height and depth of the object's points, in metres."""
    top, left = segment.box.y, segment.box.x
    rows, columns = np.nonzero(segment.mask[segment.box.slices()])
    rows, columns = rows + top, columns + left
    z = frame.depth[rows, columns].astype(np.float64)
    x = (columns - frame.intrinsics.cx) * z / frame.intrinsics.fx
    y = (rows - frame.intrinsics.cy) * z / frame.intrinsics.fy
    return (float(np.ptp(x)), float(np.ptp(y)), float(np.ptp(z)))
