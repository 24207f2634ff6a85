import numpy as np
import pytest
import yaml
from perception_frames import tabletop_frame

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.errors import PerceptionError
from kille.perception.segment import SegmentedObject
from kille.perception.tabletop import TabletopSegmenter

BOXES = [(-0.15, 0.9, 0.12, 0.15, 1), (0.14, 1.0, 0.1, 0.2, 2)]


def test_the_table_is_the_dominant_plane():
    plane = TabletopSegmenter().plane(tabletop_frame(BOXES))
    tilt = np.radians(35.0)
    assert plane.normal == pytest.approx((0.0, -np.cos(tilt), -np.sin(tilt)), abs=1e-3)
    assert plane.offset == pytest.approx(0.6, abs=1e-3)


def test_objects_on_the_table_are_clustered():
    objects = list(TabletopSegmenter().segment(tabletop_frame(BOXES)))
    assert len(objects) == 2
    by_x = sorted(objects, key=lambda o: o.centroid[0])
    assert by_x[0].centroid[0] == pytest.approx(-0.15, abs=0.02)
    assert by_x[1].centroid[0] == pytest.approx(0.14, abs=0.02)
    assert [o.id for o in objects] == [0, 1]
    assert not (objects[0].mask & objects[1].mask).any()


def test_a_saliency_map_decides_which_object_comes_first():
    frame = tabletop_frame(BOXES)
    for salient_half, sign in ((slice(0, 320), -1), (slice(320, 640), 1)):
        saliency = np.zeros(frame.shape)
        saliency[:, salient_half] = 1.0
        first = next(TabletopSegmenter().segment(frame, saliency=saliency))
        assert np.sign(first.centroid[0]) == sign


def test_a_saliency_map_of_the_wrong_shape_is_an_error():
    with pytest.raises(PerceptionError, match="saliency map"):
        list(TabletopSegmenter().segment(tabletop_frame(BOXES), saliency=np.ones((4, 4))))


def test_each_object_of_the_bundled_table_is_one_segment_in_every_frame():
    """The shoe-box's top face seen at a grazing angle stays whole, the book 1 cm beside it
    stays apart, and no object is reported twice (docs/perception.md)."""
    from pathlib import Path

    from kille.backends.registry import open_backend
    from kille.perception.search_config import SearchConfig
    from kille.perception.visual_search import ground_truth_label

    segmenter = TabletopSegmenter(**SearchConfig.default().segmentation)
    with open_backend("synthetic:tabletop", Path.cwd()) as backend:
        for _ in range(5):
            frame = backend.read()
            labels = [ground_truth_label(frame, s) for s in segmenter.segment(frame)]
            assert len(labels) == len(set(labels))
            assert {"shoe-box-1", "book-1"} <= set(labels)
            masks = frame.ground_truth["masks"]
            for segment in segmenter.segment(frame):
                covered = [i for i, m in masks.items() if (m & segment.mask).sum() > 0.2 * m.sum()]
                assert len(covered) <= 1


RED, GREEN, BLUE = [200, 30, 30], [40, 160, 60], [40, 70, 170]


def _box(name: str, size: list[float], colour: list[int], x: float) -> dict[str, object]:
    return {"id": name, "category": "thing", "shape": "box", "size": size, "colour": colour,
            "texture": {"style": "plain"}, "place": {"x": x, "y": 1.35}}  # fmt: skip


def _stacked(top_colour: list[int]) -> list[SegmentedObject]:
    """A box of ``top_colour`` put on a blue box, a green box beside them."""
    objects = [
        _box("red-1", [0.08, 0.08, 0.06], top_colour, -0.3),
        _box("green-1", [0.07, 0.07, 0.25], GREEN, 0.0),
        _box("blue-1", [0.1, 0.1, 0.05], BLUE, 0.3),
    ]
    scene = {"version": 1, "seed": 5, "objects": objects}
    with SyntheticBackend(parse_scene(yaml.safe_dump(scene))).open() as backend:
        red, blue = backend.pose("red-1"), backend.pose("blue-1")
        assert red is not None and blue is not None
        rise = 0.05 / 2 + 0.06 / 2
        backend.move("red-1", *(b - r for b, r in zip(blue.position, red.position, strict=True)))
        backend.move("red-1", 0.0, 0.0, rise)
        frame = backend.read()
    return list(TabletopSegmenter().segment(frame))


def test_an_object_standing_on_another_of_another_colour_is_its_own_segment() -> None:
    objects = _stacked(RED)
    assert len(objects) == 3
    stack = sorted(objects, key=lambda o: o.centroid[0])[1:]  # the green box, then the stack
    lower, upper = sorted(stack, key=lambda o: -o.centroid[1])  # image rows grow downwards
    assert not (lower.mask & upper.mask).any()
    assert upper.mask.sum() > 300 and lower.mask.sum() > 300


def test_a_stack_of_one_colour_stays_one_segment() -> None:
    assert len(_stacked(BLUE)) == 2  # blue on blue: no colour edge to split at
