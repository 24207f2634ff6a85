"""An object seen on either side of a nearer one is one segment; two objects behind it stay two.
The side face of a tall box seen edge-on stays with the box (slivers)."""

from __future__ import annotations

from collections import Counter
from typing import Any

import pytest
import yaml

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.perception.seeded_segmentation import SeededSegmenter
from kille.perception.tabletop import TabletopSegmenter
from kille.perception.tracking import Tracker
from kille.perception.visual_search import ground_truth_label
from tests.conftest import box

PINK = [235, 140, 175]
LIGHTS = [  # (intensity, ambient, direction, temperature): the light of each frame
    (0.8, 0.4, (0.3, 0.2, 1.0), 5000.0),
    (0.4, 0.6, (-0.7, 0.5, 1.0), 3000.0),
    (1.0, 0.25, (0.7, -0.6, 1.0), 7500.0),
    (0.6, 0.3, (-0.2, -0.8, 1.0), 4000.0),
]


def _cylinder(name: str, x: float, y: float) -> dict[str, Any]:
    """A tall grey cylinder standing nearer to the camera than what is behind it."""
    return {
        "id": name,
        "category": "thing",
        "shape": "cylinder",
        "size": [0.07, 0.07, 0.2],
        "colour": [128, 128, 128],
        "texture": {"style": "plain"},
        "place": {"x": x, "y": y},
    }


def _frames(objects: list[dict[str, Any]]) -> list[Any]:
    document = {"version": 1, "seed": 5, "objects": objects}
    with SyntheticBackend(parse_scene(yaml.safe_dump(document))).open() as backend:
        frames = []
        for intensity, ambient, direction, temperature in LIGHTS:
            backend.relight(intensity, direction, ambient, temperature)
            frames.append(backend.read())
        return frames


def _names(frame: Any) -> Counter[str | None]:
    """How many segments each scene object is reported as."""
    segments = TabletopSegmenter(min_points=40).segment(frame)
    return Counter(ground_truth_label(frame, segment) for segment in segments)


def test_a_box_behind_a_tall_cylinder_is_one_segment_with_one_id_in_every_frame() -> None:
    behind = box("box", [0.24, 0.11, 0.08], PINK, 0.0, 1.65)
    frames = _frames([_cylinder("cylinder", 0.0, 1.25), behind])
    segmenter, tracker = SeededSegmenter(TabletopSegmenter(min_points=40)), Tracker()
    ids = set()
    for frame in frames:
        segments = list(segmenter.segments(segmenter.prepare(frame)))
        names = [ground_truth_label(frame, segment) for segment in segments]
        assert sorted(names) == ["box", "cylinder"]
        tracks = tracker.update(segments)
        ids.add(tracks[names.index("box")].id)
    assert len(ids) == 1


@pytest.mark.parametrize("label", [2, 4])
def test_a_labelled_box_turned_behind_the_cylinder_shows_two_faces_and_stays_one(label) -> None:
    turned = box("box", [0.22, 0.11, 0.08], [40, 160, 60], -0.02, 1.65)
    turned["place"]["yaw"] = 40.0
    turned["texture"] = {"style": "label", "seed": label}  # the print mostly on the shaded side
    for frame in _frames([_cylinder("cylinder", 0.0, 1.25), turned]):
        assert _names(frame) == {"box": 1, "cylinder": 1}


def test_two_boxes_of_other_colours_meeting_behind_the_cylinder_stay_two() -> None:
    red = box("red", [0.1, 0.08, 0.08], [200, 35, 35], -0.06, 1.65)
    blue = box("blue", [0.1, 0.08, 0.08], [40, 70, 175], 0.06, 1.65)  # 2 cm apart, hidden
    for frame in _frames([_cylinder("cylinder", 0.0, 1.25), red, blue]):
        assert _names(frame) == {"red": 1, "blue": 1, "cylinder": 1}


def test_two_boxes_behind_one_cylinder_with_table_between_them_stay_two() -> None:
    left = box("left", [0.08, 0.08, 0.08], PINK, -0.11, 1.65)
    right = box("right", [0.08, 0.08, 0.08], PINK, 0.11, 1.65)
    for frame in _frames([_cylinder("cylinder", 0.0, 1.25), left, right]):
        assert _names(frame) == {"left": 1, "right": 1, "cylinder": 1}


def test_two_boxes_at_different_depths_behind_one_cylinder_stay_two() -> None:
    near = box("near", [0.1, 0.08, 0.08], PINK, -0.06, 1.55)
    far = box("far", [0.1, 0.08, 0.08], PINK, 0.06, 1.8)
    for frame in _frames([_cylinder("cylinder", 0.0, 1.25), near, far]):
        assert _names(frame) == {"near": 1, "far": 1, "cylinder": 1}


def test_the_side_face_of_a_tall_box_seen_edge_on_stays_with_it() -> None:
    tall = box("tall", [0.066, 0.066, 0.237], [40, 70, 175], 0.0, 1.37)
    tall["place"]["yaw"] = 76.0  # its right side face seen at a grazing angle: a strip apart
    behind = {"id": "behind", "category": "thing", "shape": "cylinder", "size": [0.05, 0.05, 0.196],
              "colour": [235, 125, 30], "texture": {"style": "plain"},
              "place": {"x": -0.041, "y": 1.611}}  # fmt: skip
    for frame in _frames([tall, behind]):  # the strip of the cylinder behind is not joined
        assert _names(frame) == {"tall": 1, "behind": 1}


def test_the_side_face_of_a_narrow_box_a_depth_step_beyond_the_bridge_stays_with_it() -> None:
    tall = box("tall", [0.055, 0.055, 0.241], [128, 128, 128], 0.024, 1.37)
    tall["place"]["yaw"] = 75.9  # the strip's gaps 2.0, 2.5 or 3.0 cm: depth steps of 5 mm
    for frame in _frames([tall]):
        assert _names(frame) == {"tall": 1}
