"""Shading on exact normals: the table's plane and the room's, the light's direction and strength
estimated from a scene with a known light, colours relit as if facing it, and orange and brown
named alike under warm, cool and dim light from several directions."""

from __future__ import annotations

import numpy as np
import pytest
from test_lightness import LIGHTS, named_colours, scene_text

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.frame import RGBDFrame
from kille.perception.illumination import ON_TABLE, Illumination, shading_normals
from kille.perception.saliency import FrameContext
from kille.perception.search_config import SearchConfig
from kille.perception.tabletop import TabletopSegmenter

ORANGE, BROWN, WHITE, GREY = [235, 125, 30], [120, 80, 45], [238, 238, 232], [128, 128, 128]
WOOD = [150, 112, 78]


def rendered(light: tuple[float, float, float, list[float]]) -> tuple[RGBDFrame, FrameContext]:
    """White, grey, orange and brown objects under one light, and the frame's context."""
    objects = {"white": WHITE, "orange": ORANGE, "grey": GREY, "brown": BROWN}
    with SyntheticBackend(parse_scene(scene_text(objects, light, WOOD))) as backend:
        frame = backend.read()
    segmenter = TabletopSegmenter(**SearchConfig.default().segmentation)
    prepared = segmenter.prepare(frame)
    return frame, FrameContext(frame, prepared.plane, prepared.stride, prepared.above)


def true_direction(frame: RGBDFrame, direction: list[float]) -> np.ndarray:
    """The light's direction (given in the world) in the camera's frame."""
    to_world = np.asarray(frame.ground_truth["camera_to_world"], dtype=np.float64)[:3, :3]
    world = np.asarray(direction, dtype=np.float64)
    return to_world.T @ (world / np.linalg.norm(world))


def objects_mask(frame: RGBDFrame, stride: int) -> np.ndarray:
    masks = frame.ground_truth["masks"]
    assert isinstance(masks, dict)
    union = np.zeros(frame.shape, dtype=bool)
    for mask in masks.values():
        union |= mask
    return union[::stride, ::stride]


def test_the_table_and_the_room_get_their_planes_exact_normals() -> None:
    frame, context = rendered(LIGHTS["warm"])
    normals = shading_normals(frame, context.stride, context.plane)
    points = frame.points()[:: context.stride, :: context.stride]
    up = np.asarray(context.plane.normal, dtype=np.float32)
    with np.errstate(invalid="ignore"):
        table = np.abs(context.plane.distances(points)) < ON_TABLE
    assert table.sum() > 5000
    assert np.allclose(normals[table], up, atol=1e-6)
    # beyond the table (floor and wall, no object): the floor's normal is the table's, the
    # wall's lies in the table's plane; point normals there are tens of degrees off
    rest = np.isfinite(points).all(axis=-1) & ~table & ~objects_mask(frame, context.stride)
    along = np.abs(normals[rest] @ up)
    on_a_plane = (along > np.cos(np.radians(1.0))) | (along < np.sin(np.radians(1.0)))
    assert on_a_plane.mean() > 0.9


@pytest.mark.parametrize("name", ["warm", "cool", "dim", "from behind"])
def test_the_light_is_estimated_from_a_scene_with_a_known_light(name) -> None:
    light = LIGHTS[name]
    frame, context = rendered(light)
    estimate = context.illumination
    truth = true_direction(frame, light[3])
    angle = np.degrees(np.arccos(np.clip(truth @ np.asarray(estimate.direction), -1.0, 1.0)))
    assert angle < 35.0
    strength = light[2] / light[1]  # directional over ambient
    assert strength / 2.5 <= estimate.strength <= strength * 2.5


def test_relit_colours_do_not_depend_on_how_a_surface_faces_the_light() -> None:
    light = Illumination(direction=(0.0, 0.0, -1.0), strength=3.0, anchor=200.0)
    facing = np.asarray([[0.0, 0.0, -1.0], [1.0, 0.0, 0.0]], dtype=np.float32)  # lit, unlit
    orange = np.asarray([235, 125, 30], dtype=np.float32) / 4.0  # the ambient share
    seen = np.stack([orange * 4.0, orange]).astype(np.uint8)
    relit = light.relit(seen, facing).astype(int)
    assert np.abs(relit[0] - relit[1]).max() <= 2
    assert relit[0, 0] > 240  # as lit as the anchor's white
    bright = light.relit(np.asarray([[250, 135, 32]], dtype=np.uint8), facing[:1])
    assert bright[0, 0] == 255 and 130 < bright[0, 1] < 145  # scaled whole: still orange


@pytest.mark.parametrize("name", ["warm", "cool", "dim", "from behind"])
@pytest.mark.parametrize("table", [WOOD, [40, 36, 34]], ids=["wooden", "dark"])
def test_orange_and_brown_keep_their_names_under_any_light(name, table) -> None:
    """The camera-saturating light of LIGHTS is left out: there the camera clips an orange's
    red channel on its lit faces, which then show yellow whatever is done after."""
    objects = {"orange": ORANGE, "brown": BROWN, "orange-2": ORANGE, "brown-2": BROWN}
    named = named_colours(scene_text(objects, LIGHTS[name], table))
    assert named == {"orange": "orange", "brown": "brown", "orange-2": "orange",
                     "brown-2": "brown"}  # fmt: skip
