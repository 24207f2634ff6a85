"""Objects as ``vision_msgs/Detection3DArray``: a 3-D box per object, camera frame.

Two kinds: the objects segmented in every frame (no class hypotheses: recognising every frame would
cost more than a frame lasts), and each recognition perception makes, with every known label as a
hypothesis scored as the memory scores it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from kille.net.frames import NS_PER_SECOND, header
from kille.net.topics import DETECTIONS
from kille.net.wire import WireFormat
from kille.perception.memory import Recognition
from kille.perception.observation import Observation
from kille.perception.segment import SegmentedObject


def detections_message(
    wire: WireFormat, segments: Sequence[SegmentedObject], stamp: int, frame_id: str
) -> Any:
    """One Detection3DArray for the objects segmented in a frame (stamped like the frame).

    Each detection's box is centred on the object's centroid and spans its points; the
    detection id is the segment's index; no class hypotheses are attached.
    """
    detections = [_detection(wire, segment, stamp, frame_id) for segment in segments]
    return wire.types[DETECTIONS](header=header(wire, stamp, frame_id), detections=detections)


def recognition_message(
    wire: WireFormat, observation: Observation, recognition: Recognition, frame_id: str
) -> Any:
    """A Detection3DArray of one detection: the recognised object's box (of the observation's
    representative view, stamped with its frame) and a hypothesis per known label, best first,
    placed where the matched keypoints are."""
    view = observation.representative
    stamp = round(view.timestamp * NS_PER_SECOND)
    position = _pose(wire, recognition.location)
    types = wire.types
    hypotheses = [
        types["vision_msgs/msg/ObjectHypothesisWithPose"](
            hypothesis=types["vision_msgs/msg/ObjectHypothesis"](class_id=label, score=score),
            pose=types["geometry_msgs/msg/PoseWithCovariance"](
                pose=position, covariance=np.zeros(36)
            ),
        )
        for label, score in recognition.ranking
    ]
    detection = _detection(wire, view.segment, stamp, frame_id, hypotheses)
    return types[DETECTIONS](header=header(wire, stamp, frame_id), detections=[detection])


def _detection(
    wire: WireFormat,
    segment: SegmentedObject,
    stamp: int,
    frame_id: str,
    hypotheses: Sequence[Any] = (),
) -> Any:
    types = wire.types
    box = types["vision_msgs/msg/BoundingBox3D"](
        center=_pose(wire, segment.centroid),
        size=types["geometry_msgs/msg/Vector3"](*segment.extent),
    )
    return types["vision_msgs/msg/Detection3D"](
        header=header(wire, stamp, frame_id),
        results=list(hypotheses),
        bbox=box,
        id=str(segment.id),
    )


def _pose(wire: WireFormat, position: tuple[float, float, float]) -> Any:
    """A ``geometry_msgs/Pose`` at ``position``, unrotated."""
    types = wire.types
    return types["geometry_msgs/msg/Pose"](
        position=types["geometry_msgs/msg/Point"](*position),
        orientation=types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
    )
