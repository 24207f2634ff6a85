import numpy as np
import pytest
from perception_frames import Patch, frame_with

from kille.perception.depth_band import DepthBandSegmenter
from kille.perception.features import DESCRIPTOR_SIZE, SiftExtractor, empty_features


def _focus_features(frame, extractor=None):
    segment = DepthBandSegmenter().focus(frame)
    return segment, (extractor or SiftExtractor()).extract(frame, segment)


def test_sift_describes_a_textured_object_compactly():
    frame = frame_with([Patch(260, 180, 120, 110, 0.85, seed=1)])
    segment, features = _focus_features(frame)
    assert len(features) > 50
    assert features.descriptors.dtype == np.uint8
    assert features.descriptors.shape == (len(features), DESCRIPTOR_SIZE)
    assert features.nbytes == len(features) * (DESCRIPTOR_SIZE + 4 * (2 + 3 + 1))


def test_keypoints_lie_on_the_object_and_carry_its_depth():
    frame = frame_with([Patch(260, 180, 120, 110, 0.85, seed=1)])
    segment, features = _focus_features(frame)
    u, v = features.pixels[:, 0], features.pixels[:, 1]
    assert (u >= 259).all() and (u <= 381).all() and (v >= 179).all() and (v <= 291).all()
    assert features.points[:, 2] == pytest.approx(np.full(len(features), 0.85), abs=1e-4)
    expected_x = (u - 319.5) * 0.85 / 525.0
    assert features.points[:, 0] == pytest.approx(expected_x, abs=1e-4)


def test_the_background_does_not_contribute_keypoints():
    clutter = Patch(100, 100, 150, 150, 2.0, seed=5)  # textured background beside the object
    frame = frame_with([Patch(300, 200, 100, 100, 0.85, seed=1), clutter])
    _, features = _focus_features(frame)
    assert (features.pixels[:, 0] > 290).all()


def test_max_features_keeps_the_strongest():
    frame = frame_with([Patch(260, 180, 120, 110, 0.85, seed=1)])
    _, every = _focus_features(frame)
    _, few = _focus_features(frame, SiftExtractor(max_features=20))
    assert len(few) == 20 < len(every)
    assert few.responses.min() >= np.sort(every.responses)[-25]


def test_a_smooth_object_has_no_features_and_no_keypoint_centroid():
    frame = frame_with([Patch(260, 180, 120, 110, 0.85, seed=1)])
    frame.rgb[:] = 0  # no texture and no contrast with the blacked-out background
    _, features = _focus_features(frame)
    assert len(features) == 0
    assert features.strongest_centroid() is None
    assert len(empty_features()) == 0


def test_the_location_is_the_centroid_of_the_twenty_strongest_keypoints():
    frame = frame_with([Patch(260, 180, 120, 110, 0.85, seed=1)])
    _, features = _focus_features(frame)
    strongest = np.argsort(-features.responses)[:20]
    assert features.strongest_centroid() == pytest.approx(
        tuple(features.points[strongest].mean(axis=0)), abs=1e-6
    )
