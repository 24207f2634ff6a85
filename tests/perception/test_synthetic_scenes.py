"""Perception on the synthetic backend's bundled scenes, checked against their ground truth."""

from __future__ import annotations

import numpy as np
import pytest

from kille.backends.registry import open_backend
from kille.perception.memory import ObjectMemory
from kille.perception.observation import Observer
from kille.perception.perceiver import Perception
from kille.perception.tabletop import TabletopSegmenter


def _presented(backend, object_id, scans=2, rotate=0.0):
    backend.show(object_id)
    if rotate:
        backend.rotate(object_id, rotate)
    backend.jitter()
    return [backend.read() for _ in range(scans)]


def _assert_on_object(location, frame, object_id):
    """The location projects into the object's box and lies within its depth range."""
    mask = frame.ground_truth["masks"][object_id]
    rows, columns = np.nonzero(mask)
    (u, v), depths = frame.project(np.asarray(location))[0], frame.depth[mask]
    assert columns.min() - 3 <= u <= columns.max() + 3 and rows.min() - 3 <= v <= rows.max() + 3
    assert np.nanmin(depths) - 0.02 <= location[2] <= np.nanmax(depths) + 0.02


def _iou(a, b):
    return np.count_nonzero(a & b) / np.count_nonzero(a | b)


def test_the_depth_band_cuts_out_the_presented_object():
    with open_backend("synthetic:small") as backend:
        for object_id in ("book-1", "cup-2", "apple-1"):
            frame = _presented(backend, object_id, scans=1)[0]
            focus = Observer().focus_segment(frame)
            truth = frame.ground_truth["masks"][object_id]
            assert _iou(focus.mask, truth) > 0.85
            assert 0.7 <= focus.mean_depth <= 1.0


def test_the_ten_categories_are_learned_and_recognised_again():
    with open_backend("synthetic:tabletop") as backend:
        ids = [o.id for o in backend.scene.objects if o.id.endswith("-1")]
        categories = {o.id: o.category for o in backend.scene.objects}
        perception = Perception()
        for object_id in ids:
            perception.observe(_presented(backend, object_id))
            perception.learn(categories[object_id])
        assert len(perception.memory.labels) == 10
        for object_id in ids:
            recognition = perception.recognise(
                perception.observe(_presented(backend, object_id, rotate=15.0))
            )
            assert recognition.label == categories[object_id]
            _assert_on_object(recognition.location, backend.read(), object_id)


@pytest.mark.parametrize("matcher", ["indexed", "pairwise"])
def test_indexed_and_pairwise_memories_agree_on_a_scene(matcher):
    with open_backend("synthetic:small") as backend:
        memory = ObjectMemory(matcher=matcher)
        observer = Observer()
        for object_id in ("cup-1", "book-1", "apple-1"):
            memory.learn(observer.observe(_presented(backend, object_id)), object_id)
        for object_id in ("cup-1", "book-1", "apple-1"):
            probe = observer.observe(_presented(backend, object_id, rotate=10.0))
            assert memory.recognise(probe).label == object_id


def test_objects_on_the_table_are_segmented_where_they_stand():
    with open_backend("synthetic:small") as backend:
        frame = backend.read()
        objects = list(TabletopSegmenter().segment(frame))
        centres = frame.ground_truth["centres"]
        assert len(objects) == len(centres) == 2
        for object_id, centre in centres.items():
            nearest = min(objects, key=lambda o: np.linalg.norm(np.subtract(o.centroid, centre)))
            assert np.linalg.norm(np.subtract(nearest.centroid, centre)) < 0.06
            assert _iou(nearest.mask, frame.ground_truth["masks"][object_id]) > 0.7


@pytest.mark.parametrize("salient", ["cup-1", "book-1"])
def test_the_most_salient_object_on_the_table_comes_first(salient):
    with open_backend("synthetic:small") as backend:
        frame = backend.read()
        saliency = frame.ground_truth["masks"][salient].astype(float)
        first = next(TabletopSegmenter().segment(frame, saliency=saliency))
        assert _iou(first.mask, frame.ground_truth["masks"][salient]) > 0.7


def test_spatial_relations_taught_by_moving_the_book_around_the_cup():
    placements = {
        "to the left of": [(-0.05, 1.35), (-0.1, 1.4)],
        "to the right of": [(0.5, 1.35), (0.55, 1.3)],
        "behind": [(0.25, 1.75), (0.2, 1.8)],
    }
    with open_backend("synthetic:small") as backend:
        backend.place("cup-1", 0.25, 1.4)
        perception = Perception(observer=Observer(TabletopSegmenter()))
        for description, places in placements.items():
            for x, y in places:
                backend.place("book-1", x, y)
                book, cup = _book_and_cup(perception, backend)
                perception.learn_relation(description, book, cup)
        for (x, y), expected in [((0.0, 1.45), "to the left of"), ((0.22, 1.78), "behind")]:
            backend.place("book-1", x, y)
            book, cup = _book_and_cup(perception, backend)
            assert next(iter(perception.describe_relation(book, cup))) == expected


def _book_and_cup(perception, backend):
    frame = backend.read()
    observations = perception.observe_all([frame])
    centres = frame.ground_truth["centres"]

    def nearest(object_id):
        return min(
            observations,
            key=lambda o: np.linalg.norm(
                np.subtract(o.views[0].segment.centroid, centres[object_id])
            ),
        )

    return nearest("book-1"), nearest("cup-1")
