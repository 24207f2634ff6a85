from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from kille.backends.base import GROUND_TRUTH, SCENE_CONTROL
from kille.backends.synthetic import SyntheticBackend
from kille.backends.synthetic.scene import bundled_scene_path
from kille.errors import SceneError
from kille.frame import RGBDFrame


@pytest.fixture
def small() -> SyntheticBackend:
    return SyntheticBackend("small").open()


def _in_band(frame: RGBDFrame) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        return (frame.depth >= 0.7) & (frame.depth <= 1.0)


def test_frames_follow_the_frame_contract(small: SyntheticBackend) -> None:
    frame = small.read()
    assert frame.rgb.shape == (480, 640, 3) and frame.rgb.dtype == np.uint8
    assert frame.depth.dtype == np.float32
    assert frame.intrinsics.fx == 525.0
    assert small.read().timestamp == pytest.approx(1 / 30)
    assert {SCENE_CONTROL, GROUND_TRUTH} <= small.capabilities


def test_ground_truth_lists_visible_objects_with_masks_and_poses(small: SyntheticBackend) -> None:
    truth = small.read().ground_truth
    assert truth["ids"] == ("cup-1", "book-1")
    masks = truth["masks"]
    assert isinstance(masks, dict) and masks["cup-1"].sum() > 500
    labels = truth["labels"]
    assert isinstance(labels, np.ndarray)
    assert np.array_equal(labels == 1, masks["cup-1"])
    assert truth["focus"] is None
    assert truth["categories"] == {
        "cup-1": "cup", "cup-2": "cup", "book-1": "book", "apple-1": "apple"
    }  # fmt: skip
    assert set(truth["poses"]) == {"cup-1", "book-1"}  # type: ignore[arg-type]


def test_missing_readings_border_near_range_and_holes(small: SyntheticBackend) -> None:
    frame = small.read()
    assert np.isnan(frame.depth[:, :8]).all()
    valid = frame.depth[np.isfinite(frame.depth)]
    assert valid.min() >= 0.7 and valid.max() <= 3.5
    assert 0.0 < np.isnan(frame.depth[:, 8:]).mean() < 0.2


def test_the_table_and_its_objects_lie_beyond_the_focus_band(small: SyntheticBackend) -> None:
    assert not _in_band(small.read()).any()


def test_show_presents_one_object_in_the_focus_band(small: SyntheticBackend) -> None:
    small.show("cup-2")
    frame = small.read()
    mask = frame.ground_truth["masks"]["cup-2"]  # type: ignore[index]
    band = _in_band(frame)
    assert frame.ground_truth["focus"] == "cup-2"
    assert (band & mask).sum() > 0.9 * mask.sum()
    assert (band & ~mask).sum() < 0.02 * band.sum()
    x, y, z = frame.ground_truth["centres"]["cup-2"]  # type: ignore[index]
    assert 0.7 < z < 1.0 and abs(x) < 0.1


def test_showing_another_object_returns_the_first_to_its_place(small: SyntheticBackend) -> None:
    home = small.pose("cup-1")
    small.show("cup-1")
    assert small.pose("cup-1") != home
    small.show("apple-1")
    assert small.pose("cup-1") == home and small.focused == "apple-1"
    small.show(None)
    assert small.pose("apple-1") is None
    assert "apple-1" not in small.read().ground_truth["ids"]  # type: ignore[operator]


def test_place_move_rotate_and_remove_change_the_table(small: SyntheticBackend) -> None:
    small.place("cup-2", -0.4, 1.3, yaw=90)
    pose = small.pose("cup-2")
    assert pose is not None and pose.position == (-0.4, 1.3, 0.05) and pose.yaw == 90
    small.move("cup-2", 0.1, 0.05)
    small.rotate("cup-2", 45)
    pose = small.pose("cup-2")
    assert pose is not None and pose.position[0] == pytest.approx(-0.3) and pose.yaw == 135
    assert "cup-2" in small.read().ground_truth["ids"]  # type: ignore[operator]
    small.remove("cup-2")
    assert "cup-2" not in small.read().ground_truth["ids"]  # type: ignore[operator]


def test_scene_control_errors_are_scene_errors(small: SyntheticBackend) -> None:
    with pytest.raises(SceneError, match="no object 'mug-9'.*cup-1"):
        small.show("mug-9")
    with pytest.raises(SceneError, match="not on the table"):
        small.place("cup-1", 5.0, 1.3)
    with pytest.raises(SceneError, match="not in the scene"):
        small.rotate("apple-1", 10)


def test_rotating_shows_another_side_of_the_texture(small: SyntheticBackend) -> None:
    small.show("cup-1")
    before = small.read()
    small.rotate("cup-1", 90)
    after = small.read()
    mask = before.ground_truth["masks"]["cup-1"]  # type: ignore[index]
    assert np.array_equal(mask, after.ground_truth["masks"]["cup-1"])  # type: ignore[index]
    difference = np.abs(before.rgb.astype(int) - after.rgb.astype(int)).sum(axis=2)
    assert difference[mask].mean() > 30


def test_relight_changes_brightness(small: SyntheticBackend) -> None:
    bright = small.read().rgb.mean()
    small.relight(intensity=0.1, ambient=0.2)
    assert small.read().rgb.mean() < 0.6 * bright
    with pytest.raises(SceneError):
        small.relight(direction=(0, 0, 0))


def test_a_warm_light_reddens_and_a_cool_one_blues_the_scene(small: SyntheticBackend) -> None:
    red, _, blue = small.read().rgb.reshape(-1, 3).astype(float).mean(axis=0)
    small.relight(temperature=2700)
    warm_red, _, warm_blue = small.read().rgb.reshape(-1, 3).astype(float).mean(axis=0)
    assert warm_red > red + 10 and warm_blue < blue - 20
    small.relight(temperature=10000)
    cool_red, _, cool_blue = small.read().rgb.reshape(-1, 3).astype(float).mean(axis=0)
    assert cool_red < red and cool_blue > blue
    with pytest.raises(SceneError, match="colour temperature"):
        small.relight(temperature=100)


def test_frames_are_deterministic_given_the_seed() -> None:
    first = SyntheticBackend("small", seed=5).open()
    second = SyntheticBackend("small", seed=5).open()
    for backend in (first, second):
        backend.show("book-1")
        backend.jitter(0.01, 5)
    a, b = first.read(), second.read()
    assert np.array_equal(a.rgb, b.rgb)
    assert np.array_equal(a.depth, b.depth, equal_nan=True)
    c = first.read()
    assert not np.array_equal(a.depth, c.depth, equal_nan=True)


def test_a_still_scene_is_cast_once_and_its_frames_still_differ_by_the_sensor() -> None:
    backend = SyntheticBackend("small", seed=3).open()
    backend.show("cup-1")
    first, second = backend.read(), backend.read()
    labels = first.ground_truth["labels"]
    assert second.ground_truth["labels"] is labels  # not cast again
    assert not labels.flags.writeable and not first.ground_truth["masks"]["cup-1"].flags.writeable  # type: ignore[attr-defined,index]
    assert not np.array_equal(first.rgb, second.rgb)  # the noise is every frame's own
    assert not np.array_equal(first.depth, second.depth, equal_nan=True)
    # the same frames as a backend casting each frame anew
    fresh = SyntheticBackend("small", seed=3).open()
    fresh.show("cup-1")
    fresh.read()
    fresh._last = None  # forget the cast: frame 1 cast from nothing
    again = fresh.read()
    assert np.array_equal(again.rgb, second.rgb)
    assert np.array_equal(again.depth, second.depth, equal_nan=True)
    # a change is seen at once: moved, relit, shown
    backend.move("book-1", 0.05, 0.0)
    moved = backend.read()
    assert not np.array_equal(
        moved.ground_truth["masks"]["book-1"], first.ground_truth["masks"]["book-1"]
    )  # type: ignore[index]
    assert moved.ground_truth["poses"]["book-1"] != first.ground_truth["poses"]["book-1"]  # type: ignore[index]
    backend.relight(intensity=0.2)
    assert backend.read().rgb.mean() < moved.rgb.mean() - 5
    backend.show(None)
    shown = backend.read().ground_truth
    assert shown["focus"] is None and shown["labels"] is not labels


def test_jitter_moves_the_presented_object_a_little(small: SyntheticBackend) -> None:
    small.show("book-1")
    small.jitter(0.01, 3)
    centres = [small.read().ground_truth["centres"]["book-1"] for _ in range(3)]  # type: ignore[index]
    spread = np.ptp(np.array(centres), axis=0)
    assert 0 < spread.max() < 0.08


def test_depth_noise_grows_with_distance() -> None:
    backend = SyntheticBackend("small", seed=1).open()
    backend.show("book-1")
    first, second = backend.read(), backend.read()
    difference = np.abs(first.depth - second.depth)
    mask = first.ground_truth["masks"]["book-1"]  # type: ignore[index]
    near = np.nanmean(difference[mask])
    far = np.nanmean(difference[(first.depth > 2.0) & (second.depth > 2.0)])
    assert 0 < near < far


def test_a_focused_textured_object_gives_plenty_of_sift_keypoints(small: SyntheticBackend) -> None:
    small.show("book-1")
    frame = small.read()
    mask = frame.ground_truth["masks"]["book-1"] & _in_band(frame)  # type: ignore[operator]
    grey = cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2GRAY)
    keypoints = cv2.SIFT_create().detect(grey, mask.astype(np.uint8) * 255)
    assert len(keypoints) >= 100


def _descriptors(backend: SyntheticBackend, object_id: str) -> np.ndarray:
    backend.show(object_id)
    frame = backend.read()
    mask = frame.ground_truth["masks"][object_id] & _in_band(frame)  # type: ignore[operator]
    grey = cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2GRAY)
    _, descriptors = cv2.SIFT_create().detectAndCompute(grey, mask.astype(np.uint8) * 255)
    return np.asarray(descriptors)


def _match_score(query: np.ndarray, model: np.ndarray) -> float:
    pairs = cv2.BFMatcher().knnMatch(query, model, k=2)
    good = sum(1 for best, second in pairs if best.distance < 0.75 * second.distance)
    return 2 * good / (len(query) + len(model))


def test_textures_generalise_within_a_category_but_not_across() -> None:
    backend = SyntheticBackend("small").open()
    cup_1, cup_2, book_1 = (_descriptors(backend, i) for i in ("cup-1", "cup-2", "book-1"))
    backend.jitter(0.004, 3)
    backend.rotate("cup-1", 8)
    cup_1_again = _descriptors(backend, "cup-1")
    same, sibling, other = (_match_score(cup_1_again, d) for d in (cup_1, cup_2, book_1))
    assert same > 2 * sibling
    assert sibling > 2 * other


def test_tabletop_stands_one_instance_of_each_category_on_the_table() -> None:
    with SyntheticBackend("tabletop") as backend:
        truth = backend.read().ground_truth
    visible = truth["ids"]
    assert isinstance(visible, tuple) and len(visible) == 10
    categories = truth["categories"]
    assert isinstance(categories, dict)
    assert len({categories[object_id] for object_id in visible}) == 10


def test_max_range_and_border_come_from_the_scene_file(tmp_path: Path) -> None:
    text = bundled_scene_path("small").read_text()
    text = text.replace("max_range: 3.5", "max_range: 2.0").replace(
        "border: [8, 0, 0, 0]", "border: [0, 4, 6, 0]"
    )
    (tmp_path / "near.yaml").write_text(text)
    frame = SyntheticBackend(tmp_path / "near.yaml").open().read()
    assert np.nanmax(frame.depth) <= 2.0
    assert np.isnan(frame.depth[:4]).all() and np.isnan(frame.depth[:, -6:]).all()
    assert not np.isnan(frame.depth[300:400, :8]).all()
