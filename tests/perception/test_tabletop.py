import numpy as np
import pytest
from perception_frames import tabletop_frame

from kille.errors import PerceptionError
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

