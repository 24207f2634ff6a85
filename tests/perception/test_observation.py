import pytest
from perception_frames import Patch, frame_with

from kille.errors import PerceptionError
from kille.perception.observation import Observation, Observer

BOOK, MUG = Patch(100, 200, 90, 80, 0.8, seed=2), Patch(400, 200, 90, 80, 0.9, seed=3)


def test_the_object_in_focus_is_observed_in_every_scan():
    frames = [frame_with([BOOK], noise=3, seed=k, shift=(k, 0)) for k in range(3)]
    observation = Observer().observe(frames)
    assert len(observation.views) == 3
    counts = [len(view.features) for view in observation.views]
    assert len(observation.representative.features) == max(counts)
    assert observation.representative is observation.views[counts.index(max(counts))]
    assert observation.location[2] == pytest.approx(0.8, abs=1e-3)


def test_every_object_is_followed_through_the_scans():
    frames = [frame_with([BOOK, MUG], seed=0), frame_with([BOOK, MUG], seed=1, shift=(4, 2))]
    observations = Observer().observe_all(frames)
    assert len(observations) == 2
    assert all(len(o.views) == 2 for o in observations)
    for observation in observations:
        first, second = (view.segment.centroid for view in observation.views)
        assert abs(first[0] - second[0]) < 0.01


def test_an_object_that_leaves_adds_no_view():
    frames = [frame_with([BOOK, MUG], seed=0), frame_with([BOOK], seed=1)]
    by_depth = sorted(Observer().observe_all(frames), key=lambda o: o.location[2])
    assert [len(o.views) for o in by_depth] == [2, 1]


def test_an_object_that_jumps_further_than_the_track_distance_is_not_followed():
    frames = [frame_with([MUG], seed=0), frame_with([MUG], seed=1, shift=(120, 0))]
    (observation,) = Observer(track_distance=0.05).observe_all(frames)
    assert len(observation.views) == 1


def test_a_scan_that_misses_the_object_adds_no_view():
    frames = [frame_with([BOOK], seed=0), frame_with([], seed=1), frame_with([BOOK], seed=2)]
    assert len(Observer().observe(frames).views) == 2


def test_without_frames_or_objects_there_is_nothing_to_observe():
    with pytest.raises(PerceptionError, match="no frames"):
        Observer().observe_all([])
    with pytest.raises(PerceptionError, match="no object in focus"):
        Observer().observe([frame_with([])])
    with pytest.raises(PerceptionError, match="at least one view"):
        Observation(())


def test_in_focus_is_the_segment_observe_looks_at_or_none():
    frame = frame_with([BOOK, MUG], seed=0)
    focus = Observer().in_focus(frame)
    assert focus is not None
    assert focus.pixel_count == Observer().focus_segment(frame).pixel_count
    assert Observer().in_focus(frame_with([], seed=1)) is None
