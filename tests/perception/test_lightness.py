"""White, grey and black told apart by reflectance under light of varied colour and strength,
on a wooden and on a dark table (kille.perception.illumination, kille.perception.colour_names).

Not covered, because the model fails them (session 6's measurements, docs/visual-search.md):
light strong enough to saturate white, and light from behind the objects."""

from __future__ import annotations

import pytest

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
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
}


@pytest.mark.parametrize("light", LIGHTS.values(), ids=list(LIGHTS))
@pytest.mark.parametrize("table", [[150, 112, 78], [40, 36, 34]], ids=["wooden", "dark"])
def test_white_grey_and_black_keep_their_names_under_any_light(light, table) -> None:
    objects = {"white": WHITE, "grey": GREY, "black": BLACK, "white-2": WHITE}
    named = named_colours(scene_text(objects, light, table))
    assert named == {"white": "white", "grey": "grey", "black": "black", "white-2": "white"}


@pytest.mark.parametrize("light", [LIGHTS["warm"], LIGHTS["cool"]], ids=["warm", "cool"])
def test_grey_alone_in_view_is_not_white(light) -> None:
    """No white object to anchor on: the grey box is the brightest object, yet grey."""
    named = named_colours(scene_text({"grey": GREY, "red": [200, 35, 35]}, light, [150, 112, 78]))
    assert named["grey"] == "grey"
