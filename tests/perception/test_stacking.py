"""Stacked objects parted at the top face of the lower one; single and two-coloured objects kept."""

from __future__ import annotations

from typing import Any

import numpy as np
import yaml

from kille.agent.instructions import Instruction, carry_out
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.perception.stacking import face_height, stacked_parts
from kille.perception.tabletop import TabletopSegmenter
from tests.conftest import SCENES, box


def _side_and_top(rng: np.random.Generator, top: float, count: int) -> list[float]:
    """Heights of a box's points: its side face spread evenly, its top face at the top."""
    side = rng.uniform(0.005, top, count).tolist()
    return side + rng.normal(top, 0.001, count // 4).tolist()


def test_a_single_object_has_no_face_inside_its_height_profile() -> None:
    rng = np.random.default_rng(1)
    for top in (0.05, 0.1, 0.25):
        heights = np.asarray(_side_and_top(rng, top, 400))
        assert face_height(heights, 40) is None


def test_the_top_face_of_the_lower_object_parts_the_stack() -> None:
    rng = np.random.default_rng(2)
    lower = _side_and_top(rng, 0.05, 300)
    upper = (0.05 + np.asarray(_side_and_top(rng, 0.06, 200))).tolist()
    heights = np.asarray(lower + upper)
    cut = face_height(heights, 40)
    assert cut is not None and 0.05 < cut < 0.065
    parts = stacked_parts(np.arange(len(heights)), heights, 40)
    assert len(parts) == 2
    assert np.max(heights[parts[0]]) <= cut < np.min(heights[parts[1]])


def test_too_few_points_on_either_side_keep_the_cluster_whole() -> None:
    rng = np.random.default_rng(3)
    heights = np.asarray(_side_and_top(rng, 0.05, 300) + [0.07] * 10)
    assert len(stacked_parts(np.arange(len(heights)), heights, 40)) == 1


def _scene(objects: list[dict[str, Any]]) -> SyntheticBackend:
    document = {"version": 1, "seed": 5, "objects": objects}
    return SyntheticBackend(parse_scene(yaml.safe_dump(document))).open()


def _count(backend: SyntheticBackend) -> int:
    return len(list(TabletopSegmenter(min_points=40).segment(backend.read())))


def test_a_box_put_on_another_is_two_segments_on_a_rendered_table() -> None:
    with _scene(SCENES["three-boxes"]["objects"]) as backend:
        assert _count(backend) == 3
        carry_out(backend, Instruction("put", "red-1", "on", "blue-1"))
        assert _count(backend) == 3  # was 2: the stack one segment
        segments = list(TabletopSegmenter(min_points=40).segment(backend.read()))
        heights = sorted(s.centroid[1] for s in segments)  # camera y points down
        assert heights[0] < heights[1] < heights[2]


def test_a_two_coloured_box_stays_one_segment() -> None:
    labelled = box("label-1", [0.08, 0.08, 0.2], [200, 30, 30], 0.0, 1.4)
    labelled["texture"] = {"style": "print", "seed": 3,
                           "palette": [[200, 30, 30], [40, 70, 170], [240, 240, 230]]}  # fmt: skip
    with _scene([labelled]) as backend:
        assert _count(backend) == 1


def test_an_object_half_hidden_behind_a_tall_one_is_not_parted_at_its_top() -> None:
    """Above the front object's top the back one shows more points per height band than below
    it: no face, one segment (a generated scene's purple cylinder came back twice)."""
    rng = np.random.default_rng(4)
    hidden = rng.uniform(0.005, 0.16, 120).tolist()  # behind the front object: little in view
    shown = rng.uniform(0.16, 0.24, 400).tolist() + rng.normal(0.24, 0.001, 60).tolist()
    heights = np.asarray(hidden + shown)
    assert face_height(heights, 30) is None
    front = {"id": "front", "category": "thing", "shape": "box", "size": [0.05, 0.05, 0.2],
             "colour": [40, 40, 170], "place": {"x": -0.02, "y": 1.3}}  # fmt: skip
    back = {"id": "back", "category": "thing", "shape": "cylinder", "size": [0.065, 0.065, 0.24],
            "colour": [125, 55, 150], "place": {"x": 0.005, "y": 1.6}}  # fmt: skip
    with _scene([front, back]) as backend:
        frame = backend.read()
        segments = list(TabletopSegmenter(min_points=30, cluster_radius=0.012).segment(frame))
    masks = frame.ground_truth["masks"]
    assert isinstance(masks, dict)
    labels = [max(masks, key=lambda name: int((masks[name] & s.mask).sum())) for s in segments]
    assert sorted(labels) == ["back", "front"]
