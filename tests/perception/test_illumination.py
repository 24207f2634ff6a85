"""The light estimated from a rendered frame: its colour temperature, and colour names that do
not change with the light's colour, strength or direction."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from test_lightness import named_colours

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.colour_temperature import light_gains
from kille.errors import KilleError
from kille.perception.illumination import Illumination
from kille.perception.saliency import ColourSaliency, FrameContext, object_colours
from kille.perception.search_config import SearchConfig
from kille.perception.tabletop import TabletopSegmenter
from kille.perception.visual_search import ground_truth_label

OBJECTS = {
    "white": ([238, 238, 232], "box", [0.12, 0.08, 0.07], -0.35, 1.35),
    "grey": ([128, 128, 128], "box", [0.14, 0.1, 0.12], -0.1, 1.55),
    "black": ([32, 32, 34], "cylinder", [0.07, 0.07, 0.2], 0.12, 1.35),
    "red": ([200, 35, 35], "box", [0.09, 0.09, 0.09], 0.35, 1.5),
    "blue": ([40, 70, 175], "cylinder", [0.06, 0.06, 0.15], 0.0, 1.75),
    "yellow": ([232, 205, 50], "box", [0.1, 0.1, 0.05], 0.3, 1.25),
}


def scene_text(kelvin: float, ambient: float, intensity: float, direction: list[float]) -> str:
    objects = "\n".join(
        f"  - {{id: {name}, category: thing, shape: {shape}, size: {size}, colour: {colour},"
        f" place: {{x: {x}, y: {y}, yaw: 20}}}}"
        for name, (colour, shape, size, x, y) in OBJECTS.items()
    )
    return (
        f"version: 1\nlights: {{ambient: {ambient}, intensity: {intensity}, direction: "
        f"{direction}, temperature: {kelvin}}}\ntable: {{colour: [150, 112, 78], texture: "
        f"{{style: wood}}}}\nobjects:\n{objects}\n"
    )


LIGHTS = [
    (2900.0, 0.3, 0.6, [0.4, 0.3, 1.0]),
    (6500.0, 0.25, 1.0, [-0.5, -0.4, 1.0]),
    (8500.0, 0.55, 0.9, [0.1, -0.6, 1.0]),
]


@pytest.mark.parametrize("light", LIGHTS, ids=lambda light: f"{light[0]:.0f}K")
def test_colours_are_named_alike_under_warm_white_and_cool_light(light) -> None:
    config = SearchConfig.default()
    operator = config.operators["red"]()
    assert isinstance(operator, ColourSaliency)
    segmenter = TabletopSegmenter(**config.segmentation)
    with SyntheticBackend(parse_scene(scene_text(*light))) as backend:
        frame = backend.read()
    prepared = segmenter.prepare(frame)
    context = FrameContext(frame, prepared.plane, prepared.stride, prepared.above)
    kelvin = context.illumination.kelvin
    # mired: within a tenth of the range tried (30), the room's wall being itself a warm white
    # (205, 200, 190: neutral under about 5900 K)
    assert abs(1e6 / kelvin - 1e6 / light[0]) < 30
    named = {}
    for segment in segmenter.segments(prepared):
        shares = object_colours(context, segment, operator.model)
        named[ground_truth_label(frame, segment)] = max(shares, key=shares.__getitem__)
    assert named == {name: name for name in OBJECTS}


def test_white_light_has_unit_gains_and_warm_light_is_red() -> None:
    assert np.allclose(light_gains(6500.0), 1.0)
    red, _, blue = light_gains(2700.0)
    assert red > 1.2 and blue < 0.6
    red, _, blue = light_gains(10000.0)
    assert red < 1.0 < blue
    with pytest.raises(KilleError, match="colour temperature"):
        light_gains(500.0)


def test_von_kries_undoes_the_light_s_colour() -> None:
    grey = np.asarray([[128, 128, 128]], dtype=np.float32)
    under_bulb = np.clip(grey * light_gains(3000.0), 0, 255).astype(np.uint8)
    assert under_bulb[0, 0] - under_bulb[0, 2] > 40
    restored = Illumination(kelvin=3000.0).neutral(under_bulb).astype(int)
    assert np.abs(restored - grey).max() <= 1


def test_a_white_clipped_in_red_by_a_warm_light_stays_white() -> None:
    white = np.asarray([[238, 238, 232]], dtype=np.float32)
    under_bulb = np.clip(white * light_gains(2700.0), 0, 255).astype(np.uint8)
    assert under_bulb[0, 0] == 255  # the camera clipped the red channel
    restored = Illumination(kelvin=2700.0).neutral(under_bulb).astype(int)
    assert np.abs(restored - white).max() <= 10


def test_a_warm_light_that_clips_the_wall_in_red_is_still_measured() -> None:
    """No white object in view, a bright warm light: the wall, the brightest neutral surface,
    clips in red on half the frame; its green and blue still tell the light's colour."""
    def thing(name: str, shape: str, size: list[float], colour: list[int], x: float, y: float):
        return {"id": name, "category": "thing", "shape": shape, "size": size, "colour": colour,
                "texture": {"style": "plain"}, "place": {"x": x, "y": y}}  # fmt: skip

    objects = [
        thing("red", "box", [0.05, 0.05, 0.04], [200, 35, 35], -0.35, 1.3),
        thing("orange", "cylinder", [0.056, 0.056, 0.24], [235, 125, 30], 0.05, 1.35),
        thing("black", "cylinder", [0.057, 0.057, 0.2], [32, 32, 34], 0.0, 1.6),
        thing("green", "sphere", [0.07] * 3, [45, 150, 60], -0.15, 1.55),
        thing("brown", "sphere", [0.062] * 3, [120, 80, 45], -0.25, 1.45),
    ]
    lights = {"ambient": 0.6, "intensity": 0.94, "direction": [0.3, -0.5, 1.0], "temperature": 3240}
    document = {"version": 1, "seed": 5, "lights": lights, "objects": objects}
    config = SearchConfig.default()
    segmenter = TabletopSegmenter(**config.segmentation)
    with SyntheticBackend(parse_scene(yaml.safe_dump(document))) as backend:
        frame = backend.read()
    assert np.mean((frame.rgb >= 250).any(axis=-1)) > 0.4  # the wall clipped
    prepared = segmenter.prepare(frame)
    context = FrameContext(frame, prepared.plane, prepared.stride, prepared.above)
    assert abs(1e6 / context.illumination.kelvin - 1e6 / 3240) < 25  # mired


LABELLED = """version: 1
lights: {{ambient: {ambient}, intensity: {intensity}, direction: {direction},
         temperature: {kelvin}}}
table: {{colour: [150, 112, 78], texture: {{style: wood}}}}
objects:
  - {{id: blue, category: thing, shape: box, size: [0.046, 0.046, 0.059], colour: [40, 70, 175],
     place: {{x: -0.148, y: 1.447, yaw: 43.2}}}}
  - {{id: black, category: thing, shape: box, size: [0.24, 0.141, 0.065], colour: [32, 32, 34],
     texture: {{style: label, seed: 2, palette: [[32, 32, 34], [32, 32, 34], [32, 32, 34],
     [200, 35, 35], [240, 240, 235]]}}, place: {{x: 0.316, y: 1.307, yaw: 31.3}}}}
  - {{id: yellow, category: thing, shape: box, size: [0.042, 0.042, 0.054],
     colour: [232, 205, 50], place: {{x: 0.216, y: 1.61, yaw: 56.0}}}}
  - {{id: tall grey, category: thing, shape: cylinder, size: [0.057, 0.057, 0.209],
     colour: [128, 128, 128], texture: {{style: label, seed: 4, palette: [[128, 128, 128],
     [128, 128, 128], [128, 128, 128], [232, 205, 50], [240, 240, 235]]}},
     place: {{x: 0.16, y: 1.779, yaw: 0}}}}
  - {{id: short grey, category: thing, shape: cylinder, size: [0.054, 0.054, 0.068],
     colour: [128, 128, 128], texture: {{style: label, seed: 5, palette: [[128, 128, 128],
     [128, 128, 128], [128, 128, 128], [232, 205, 50], [240, 240, 235]]}},
     place: {{x: 0.493, y: 1.527, yaw: 0}}}}
"""
"""A big black box with a red and white label beside small plain objects and two grey cans with
a yellow and white label (a scene of the grounding benchmark's paper experiment)."""

LABELLED_LIGHTS = [
    (5210.0, 0.25, 1.02, [0.01, 0.6, 1.0]),  # from behind: the fronts in ambient light only
    (6820.0, 0.27, 0.80, [0.75, -0.46, 1.0]),
    (3670.0, 0.21, 0.46, [-0.16, -0.57, 1.0]),
]


@pytest.mark.parametrize("light", LABELLED_LIGHTS, ids=lambda light: f"{light[0]:.0f}K")
def test_the_light_is_found_beside_a_big_printed_box_and_grey_cans_stay_grey(light) -> None:
    """Every part of the scene weighs alike in the shading fit, so the big printed box (whose
    print varies far more than the light does) does not pull the light's direction; with the
    direction right, the frame's white is right, and the grey cans (a white band on them) are
    grey."""
    kelvin, ambient, intensity, direction = light
    text = LABELLED.format(ambient=ambient, intensity=intensity, direction=direction, kelvin=kelvin)
    with SyntheticBackend(parse_scene(text)) as backend:
        frame = backend.read()
    prepared = TabletopSegmenter(**SearchConfig.default().segmentation).prepare(frame)
    context = FrameContext(frame, prepared.plane, prepared.stride, prepared.above)
    up = np.asarray(prepared.plane.normal)
    across = np.asarray([1.0, 0.0, 0.0]) - up[0] * up
    across /= np.linalg.norm(across)
    ahead = np.cross(up, across)
    truth = direction[0] * across + direction[1] * ahead + direction[2] * up
    truth /= np.linalg.norm(truth)
    estimated = np.asarray(context.illumination.direction)
    assert np.degrees(np.arccos(np.clip(truth @ estimated, -1.0, 1.0))) < 25.0
    named = named_colours(text)
    assert named["tall grey"] == named["short grey"] == "grey"
