"""White, grey and black told apart under light of any colour, strength and direction: face
normals for the shading fit, an anchor of a share of the view, saturated points ranked
brightest."""

from __future__ import annotations

import numpy as np
import pytest

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.perception.illumination import (
    SATURATED,
    Illumination,
    face_normals,
    surface_normals,
    surface_parts,
)
from kille.perception.saliency import ColourSaliency, FrameContext, object_colours
from kille.perception.search_config import SearchConfig
from kille.perception.tabletop import TabletopSegmenter
from kille.perception.visual_search import ground_truth_label

WHITE, GREY, BLACK = [238, 238, 232], [128, 128, 128], [32, 32, 34]


def scene_text(objects: dict[str, list[int]], light: tuple[float, float, float, list[float]],
               table: list[int]) -> str:  # fmt: skip
    """Boxes and cylinders of the given colours in a row on a plain table, under one light."""
    kelvin, ambient, intensity, direction = light
    shapes = [("box", [0.09, 0.08, 0.08]), ("cylinder", [0.07, 0.07, 0.18])]
    lines = []
    for index, (name, colour) in enumerate(objects.items()):
        shape, size = shapes[index % 2]
        x = -0.3 + 0.6 * index / max(len(objects) - 1, 1)
        lines.append(f"  - {{id: {name}, category: thing, shape: {shape}, size: {size}, "
                     f"colour: {colour}, place: {{x: {x:.2f}, y: 1.45, yaw: 25}}}}")  # fmt: skip
    return (
        f"version: 1\nlights: {{ambient: {ambient}, intensity: {intensity}, direction: "
        f"{direction}, temperature: {kelvin}}}\ntable: {{colour: {table}}}\nobjects:\n"
        + "\n".join(lines) + "\n"
    )  # fmt: skip


def named_colours(text: str) -> dict[str, str]:
    """Each object's dominant colour name, as the visual search judges it."""
    config = SearchConfig.default()
    operator = config.operators["white"]()
    assert isinstance(operator, ColourSaliency)
    segmenter = TabletopSegmenter(**config.segmentation)
    with SyntheticBackend(parse_scene(text)) as backend:
        frame = backend.read()
    prepared = segmenter.prepare(frame)
    context = FrameContext(frame, prepared.plane, prepared.stride, prepared.above)
    named = {}
    for segment in segmenter.segments(prepared):
        shares = object_colours(context, segment, operator.model)
        label = ground_truth_label(frame, segment)
        assert label is not None
        named[label] = max(shares, key=shares.__getitem__)
    return named


LIGHTS = {
    "warm": (2700.0, 0.4, 0.7, [0.3, -0.4, 1.0]),
    "cool": (8000.0, 0.4, 0.7, [-0.4, 0.3, 1.0]),
    "dim": (4000.0, 0.2, 0.3, [0.5, 0.5, 1.0]),
    "bright, white saturating": (3000.0, 0.7, 1.1, [-0.2, -0.6, 1.0]),
    "from behind": (6500.0, 0.3, 1.0, [0.2, 0.8, 1.0]),
}


@pytest.mark.parametrize("light", LIGHTS.values(), ids=list(LIGHTS))
@pytest.mark.parametrize("table", [[150, 112, 78], [40, 36, 34]], ids=["wooden", "dark"])
def test_white_grey_and_black_keep_their_names_under_any_light(light, table) -> None:
    objects = {"white": WHITE, "grey": GREY, "black": BLACK, "white-2": WHITE}
    named = named_colours(scene_text(objects, light, table))
    assert named == {"white": "white", "grey": "grey", "black": "black", "white-2": "white"}


@pytest.mark.parametrize("light", [LIGHTS["warm"], LIGHTS["bright, white saturating"]],
                         ids=["warm", "bright"])  # fmt: skip
def test_grey_alone_in_view_is_not_white(light) -> None:
    """No white object to anchor on: the grey box is the brightest object, yet grey."""
    named = named_colours(scene_text({"grey": GREY, "red": [200, 35, 35]}, light, [150, 112, 78]))
    assert named["grey"] == "grey"


def noisy_plane(rng: np.random.Generator) -> np.ndarray:
    """A 40×40 grid of points on a tilted plane 1.5 m away, with 3 mm of depth noise."""
    u, v = np.meshgrid(np.linspace(-0.1, 0.1, 40), np.linspace(-0.1, 0.1, 40))
    z = 1.5 + 0.5 * v + rng.normal(0.0, 0.003, u.shape)
    return np.stack([u * z / 1.5, v * z / 1.5, z], axis=-1).astype(np.float32)


def angles(normals: np.ndarray, truth: np.ndarray) -> np.ndarray:
    finite = np.isfinite(normals).all(axis=-1)
    return np.degrees(np.arccos(np.clip(np.abs(normals[finite] @ truth), 0.0, 1.0)))


def test_face_normals_are_far_less_noisy_than_point_normals() -> None:
    points = noisy_plane(np.random.default_rng(4))
    truth = np.asarray([0.0, 0.5, -1.0]) / np.hypot(0.5, 1.0)
    raw = surface_normals(points)
    faces = face_normals(raw)
    assert np.isfinite(faces).all(axis=-1).mean() > 0.5
    assert np.median(angles(faces, truth)) < 0.6 * np.median(angles(raw, truth))


def test_face_normals_are_undefined_across_a_horizontal_crease() -> None:
    """A top meeting a front at a right angle: no face normal on the crease itself."""
    normals = np.zeros((10, 9, 3), dtype=np.float32)
    normals[:5] = (0.0, -1.0, 0.0)
    normals[5:] = (0.0, 0.0, -1.0)
    faces = face_normals(normals)
    assert np.isnan(faces[4, 4]).all() and np.isnan(faces[5, 4]).all()
    np.testing.assert_allclose(faces[2, 4], (0.0, -1.0, 0.0), atol=1e-6)
    np.testing.assert_allclose(faces[8, 4], (0.0, 0.0, -1.0), atol=1e-6)


def test_an_upright_crease_keeps_each_sides_normal() -> None:
    """Two upright faces meeting at a right angle: each column next to the crease is one face,
    so its normal is that face's (averaged down the column), never their mean."""
    normals = np.zeros((9, 10, 3), dtype=np.float32)
    normals[:, :5] = (1.0, 0.0, 0.0)
    normals[:, 5:] = (0.0, 0.0, -1.0)
    faces = face_normals(normals)
    np.testing.assert_allclose(faces[4, 4], (1.0, 0.0, 0.0), atol=1e-6)
    np.testing.assert_allclose(faces[4, 5], (0.0, 0.0, -1.0), atol=1e-6)


def test_a_curved_upright_surface_gets_face_normals_down_its_columns() -> None:
    """A can's side turns across the view faster than the square neighbourhood agrees: its
    normals are averaged down each column, where they do agree."""
    angles_across = np.radians(np.linspace(-80, 80, 5))
    normals = np.zeros((12, 5, 3), dtype=np.float32)
    normals[..., 0] = np.sin(angles_across)
    normals[..., 2] = -np.cos(angles_across)
    noisy = normals + np.random.default_rng(3).normal(0.0, 0.05, normals.shape).astype(np.float32)
    noisy /= np.linalg.norm(noisy, axis=-1, keepdims=True)
    faces = face_normals(noisy)
    inner = faces[3:-3, 1:-1]
    assert np.isfinite(inner).all()
    error = np.degrees(np.arccos(np.clip((inner * normals[3:-3, 1:-1]).sum(-1), -1, 1)))
    raw = np.degrees(np.arccos(np.clip((noisy * normals).sum(-1)[3:-3, 1:-1], -1, 1)))
    assert np.median(error) < 0.7 * np.median(raw)


def test_an_object_in_front_of_another_is_a_part_of_its_own() -> None:
    """Touching in the image but 20 cm nearer: the shading fit treats it as a surface of its
    own, where one connected region of both would give them one reflectance."""
    depth = np.full((8, 12), 1.5, dtype=np.float32)
    depth[2:6, 6:] = 1.3  # a nearer object overlapping the right of the farther one
    region = np.zeros((8, 12), dtype=bool)
    region[1:7, 1:11] = True
    parts = surface_parts(depth, region)
    assert (parts[~region] == 0).all()
    far, near = parts[1, 2], parts[3, 9]
    assert far > 0 and near > 0 and far != near
    assert (parts[3:5, 8:11] == near).all() and (parts[1:7, 1:5] == far).all()
    same = surface_parts(np.full((8, 12), 1.5, dtype=np.float32), region)
    assert len(np.unique(same[region])) == 1


def test_a_saturated_point_ranks_above_every_measured_reflectance() -> None:
    light = Illumination(strength=1.0, anchor=200.0)
    rgb = np.asarray([[255, 255, 255], [255, 200, 180], [120, 120, 120]], dtype=np.uint8)
    normals = np.zeros((3, 3), dtype=np.float32)
    reflectance = light.reflectance(rgb, normals)
    assert reflectance[0] == SATURATED
    assert reflectance[2] < reflectance[1] < SATURATED  # red alone clipped: still measured
