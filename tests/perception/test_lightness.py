"""White, grey and black told apart under light of any colour, strength and direction: face
normals for the shading fit, an anchor of a share of the view, saturated points ranked
brightest."""

from __future__ import annotations

import numpy as np
import pytest

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.perception.illumination import SATURATED, Illumination, face_normals, surface_normals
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


def test_face_normals_are_undefined_across_a_crease() -> None:
    """Two faces meeting at a right angle: no face normal on the crease itself."""
    normals = np.zeros((9, 10, 3), dtype=np.float32)
    normals[:, :5] = (1.0, 0.0, 0.0)
    normals[:, 5:] = (0.0, 0.0, -1.0)
    faces = face_normals(normals)
    assert np.isnan(faces[4, 4]).all() and np.isnan(faces[4, 5]).all()
    np.testing.assert_allclose(faces[4, 2], (1.0, 0.0, 0.0), atol=1e-6)
    np.testing.assert_allclose(faces[4, 8], (0.0, 0.0, -1.0), atol=1e-6)


def test_a_saturated_point_ranks_above_every_measured_reflectance() -> None:
    light = Illumination(strength=1.0, anchor=200.0)
    rgb = np.asarray([[255, 255, 255], [255, 200, 180], [120, 120, 120]], dtype=np.uint8)
    normals = np.zeros((3, 3), dtype=np.float32)
    reflectance = light.reflectance(rgb, normals)
    assert reflectance[0] == SATURATED
    assert reflectance[2] < reflectance[1] < SATURATED  # red alone clipped: still measured
