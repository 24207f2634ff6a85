"""Seams: one surface cut apart by the sensor's depth steps is one segment again; the outline
between a near and a far object is no seam."""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest
import yaml
from numpy.typing import NDArray

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.evaluation.grounding_scenes import generate_scene
from kille.kinect_depth import depth_step
from kille.perception.seams import continued_seams, seam_pairs
from kille.perception.search_config import SearchConfig
from kille.perception.tabletop import TabletopSegmenter
from kille.perception.visual_search import ground_truth_label

RADIUS = 0.012
PITCH = 2 / 525.0
"""Grid spacing per metre of depth (every second pixel of a 525 px focal length)."""


def _grid(depths: NDArray[np.floating]) -> tuple[NDArray[np.intp], NDArray[np.floating]]:
    """The index grid and points of an H×W grid of depths (NaN: no point), quantised."""
    rows, columns = np.indices(depths.shape)
    depth = np.round(depths / depth_step(depths)) * depth_step(depths)
    points = np.stack([columns * PITCH * depth, rows * PITCH * depth, depth], axis=-1)
    usable = np.isfinite(depths)
    index = np.full(depths.shape, -1, dtype=np.intp)
    index[usable] = np.arange(np.count_nonzero(usable))
    return index, points[usable]


def _oblique(rows: int = 4, columns: int = 10) -> NDArray[np.floating]:
    """A face turned from the camera: 1.2 cm farther at each column, at 1.7 m."""
    return np.tile(1.7 + 0.012 * np.arange(columns), (rows, 1))


def test_the_depth_step_grows_with_the_square_of_the_distance() -> None:
    assert depth_step(np.asarray(1.75)) == pytest.approx(0.0088, abs=0.0002)
    assert depth_step(np.asarray(2.5)) / depth_step(np.asarray(1.25)) == pytest.approx(4.0)


def test_the_steps_of_a_quantised_oblique_face_are_continued_seams() -> None:
    index, points = _grid(_oblique())
    across, down = continued_seams(index, points, RADIUS)
    steps = np.linalg.norm(np.diff(points.reshape(4, 10, 3), axis=1), axis=-1)
    long = steps > RADIUS
    assert np.count_nonzero(long) >= 10
    assert across[long].all()
    assert not down.any()  # its columns are within the radius: nothing to continue


def test_the_outline_of_a_near_object_before_a_far_one_is_no_continued_seam() -> None:
    depths = np.full((4, 10), 1.30)
    depths[:, 5:] = 1.33
    index, points = _grid(depths)
    across, _ = continued_seams(index, points, RADIUS)
    assert not across.any()


def test_a_gap_without_points_is_no_seam() -> None:
    depths = _oblique()
    depths[:, 5] = np.nan
    index, points = _grid(depths)
    across, _ = continued_seams(index, points, RADIUS)
    assert not across[:, 4:6].any()


def _halves(depths: NDArray[np.floating], cut: int) -> list[NDArray[np.intp]]:
    """The points left and right of column ``cut``, as two clusters."""
    columns = np.nonzero(np.isfinite(depths))[1]
    return [np.flatnonzero(columns < cut), np.flatnonzero(columns >= cut)]


def test_the_pieces_of_an_oblique_face_are_paired() -> None:
    depths = _oblique()
    index, points = _grid(depths)
    seams = continued_seams(index, points, RADIUS)
    assert seam_pairs(_halves(depths, 5), index >= 0, seams) == [(0, 1)]


def test_a_near_and_a_far_object_are_not_paired() -> None:
    depths = np.full((4, 10), 1.30)
    depths[:, 5:] = 1.33
    index, points = _grid(depths)
    seams = continued_seams(index, points, RADIUS)
    assert seam_pairs(_halves(depths, 5), index >= 0, seams) == []


def test_pieces_meeting_on_too_few_seams_are_not_paired() -> None:
    depths = _oblique(rows=2)
    index, points = _grid(depths)
    seams = continued_seams(index, points, RADIUS)
    assert seam_pairs(_halves(depths, 5), index >= 0, seams) == []


def test_pieces_meeting_mostly_on_short_steps_are_not_paired() -> None:
    depths = _oblique(rows=8)
    depths[2:, :] = 1.7  # only the top two rows turn away
    index, points = _grid(depths)
    seams = continued_seams(index, points, RADIUS)
    assert seam_pairs(_halves(depths, 5), index >= 0, seams) == []


@pytest.mark.parametrize(
    ("seed", "count"),
    [(1730494654, 5), (871921837, None)],
    ids=["grounding seed 3, paper-5", "grounding seed 1253043120, s33"],
)
def test_each_object_of_a_generated_scene_is_one_segment(seed: int, count: int | None) -> None:
    scene = generate_scene(seed, count=count)
    with SyntheticBackend(parse_scene(yaml.safe_dump(scene.document))) as backend:
        frame = backend.read()
    segmenter = TabletopSegmenter(**SearchConfig.default().segmentation)
    names = Counter(ground_truth_label(frame, segment) for segment in segmenter.segment(frame))
    assert names == Counter(item.id for item in scene.objects)
