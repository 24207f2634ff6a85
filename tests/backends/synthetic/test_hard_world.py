"""The hard world (scene ``tabletop-hard``): each condition it adds has its measurable effect."""

from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np
import pytest

from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.photos import photo_texture
from kille.backends.synthetic.renderer import Renderer
from kille.backends.synthetic.scene import Scene, TablePlace
from kille.backends.synthetic.scene_reader import load_scene, parse_scene
from kille.errors import SceneError
from kille.evaluation.tutor import CATEGORIES, evaluation_scene, instance_id
from kille.frame import RGBDFrame


@pytest.fixture(scope="module")
def hard() -> Scene:
    return load_scene("tabletop-hard")


def _frame(scene: Scene, object_id: str = "cup-1", hand: str | None = None) -> RGBDFrame:
    with SyntheticBackend(scene) as backend:
        backend.show(object_id)
        backend.hold(hand)
        return backend.read()


def _mask(frame: RGBDFrame, object_id: str) -> np.ndarray:
    masks = frame.ground_truth["masks"]
    return masks[object_id]


def test_every_category_has_four_instances_of_different_photographs(hard: Scene) -> None:
    for category in CATEGORIES:
        instances = [hard.object(instance_id(category, n)) for n in range(1, 5)]
        assert all(o.texture.style == "photo" for o in instances)
        assert len({(o.texture.image, o.texture.crop) for o in instances}) == 4
    cup, paint = hard.object("cup-1"), hard.object("paint-can-1")
    assert (cup.shape, cup.size) == (paint.shape, paint.size)  # one shape, different print
    cap, banana = hard.object("cap-1"), hard.object("banana-1")
    assert np.abs(np.subtract(cap.colour, banana.colour)).max() <= 10  # look-alikes in colour


def test_a_photo_texture_is_the_photograph_and_grey_ones_take_the_colour(hard: Scene) -> None:
    cup = hard.object("cup-1")
    texture = photo_texture(cup.texture.image, cup.texture.crop, cup.colour, 64)
    assert texture.std() > 20 and np.ptp(texture.mean(axis=(0, 1))) > 20  # a colour photograph
    tinted = photo_texture("skimage:camera", (0.0, 0.0, 1.0), (200, 30, 30), 64)
    red, green, blue = tinted.reshape(-1, 3).mean(axis=0)
    assert red > 3 * green and red > 3 * blue


def test_a_missing_photo_or_a_crop_off_the_image_names_the_place() -> None:
    lines = (
        "objects:\n  - {id: a, category: a, shape: box, size: [0.1, 0.1, 0.1], colour: [1, 2, 3],"
    )
    with pytest.raises(SceneError, match=r"3:37: objects\[0\]\.texture\.image: .*mate-backgrounds"):
        parse_scene(lines + "\n     texture: {style: photo, image: 'mate:nature/None'}}\n")
    with pytest.raises(SceneError, match=r"leaves the image"):
        crop = "image: 'skimage:coffee', crop: [0.9, 0, 1]"
        parse_scene(lines + f"\n     texture: {{style: photo, {crop}}}}}\n")


def test_the_hand_holds_the_object_and_hides_part_of_it(hard: Scene) -> None:
    alone, held = _frame(hard), _frame(hard, hand="hand-2")
    assert "hand-2" in held.ground_truth["ids"]
    covered = _mask(alone, "cup-1") & ~_mask(held, "cup-1")
    assert 0.1 < covered.sum() / _mask(alone, "cup-1").sum() < 0.6  # partly occluded
    assert (covered & _mask(held, "hand-2")).sum() == covered.sum()  # by the hand's fingers
    skin = held.rgb[_mask(held, "hand-2")].mean(axis=0)
    assert skin[0] > skin[2]  # a skin tone
    depth = held.depth[_mask(held, "hand-2")]
    assert np.nanmedian(depth) == pytest.approx(
        np.nanmedian(held.depth[_mask(held, "cup-1")]), abs=0.08
    )


def test_motion_blur_smears_the_held_object(hard: Scene) -> None:
    sharp_scene = replace(hard, sensor=replace(hard.sensor, motion_blur=0.0))
    sharp, blurred = _frame(sharp_scene), _frame(hard)
    mask = cv2.erode(_mask(sharp, "cup-1").astype(np.uint8), np.ones((7, 7), np.uint8)) > 0

    def detail(frame: RGBDFrame) -> float:
        grey = cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2GRAY).astype(np.float64)
        return float(cv2.Laplacian(grey, cv2.CV_64F)[mask].var())

    assert detail(blurred) < 0.8 * detail(sharp)


def test_exposure_and_white_balance_change_as_the_camera_adapts(hard: Scene) -> None:
    with SyntheticBackend(hard) as backend:
        backend.show("cup-1")
        frames = [backend.read() for _ in range(16)]
    means = [f.rgb[f.ground_truth["masks"]["cup-1"]].mean(axis=0) for f in (frames[0], frames[15])]
    assert np.abs(means[0] - means[1]).max() > 3  # a new exposure after ADAPT_FRAMES frames
    first = frames[0].rgb[frames[0].ground_truth["masks"]["cup-1"]].mean(axis=0)
    again = frames[14].rgb[frames[14].ground_truth["masks"]["cup-1"]].mean(axis=0)
    assert np.abs(first - again).max() < np.abs(means[0] - means[1]).max()


def test_projector_shadows_and_edge_holes_blank_depth_beside_the_object(hard: Scene) -> None:
    plain = replace(hard, sensor=replace(hard.sensor, depth_shadows=False, edge_holes=0))
    without, with_faults = _frame(plain), _frame(hard)
    mask = _mask(without, "cup-1")
    rows = np.flatnonzero(mask.any(axis=1))
    left = int(np.flatnonzero(mask.any(axis=0))[0])
    beside = np.zeros_like(mask)
    beside[rows[0] : rows[-1], left - 12 : left] = True  # the background just left of the cup
    assert np.isnan(with_faults.depth[beside]).mean() > 0.5
    assert np.isnan(without.depth[beside]).mean() < 0.3


def test_highlights_and_cast_shadows_follow_the_light(hard: Scene) -> None:
    matte = replace(hard, lighting=replace(hard.lighting, specular=0.0, shadows=0.0))
    poses = {"apple-1": hard.object("apple-1").resting_pose(TablePlace(0.05, 1.3))}
    shiny = Renderer(hard).render(poses, hard.lighting)
    dull = Renderer(matte).render(poses, matte.lighting)
    on_apple = shiny.labels > 0
    brighter = (shiny.rgb.sum(axis=2) - dull.rgb.sum(axis=2))[on_apple]
    assert (brighter > 60).sum() > 20 and (brighter >= -1e-3).all()  # a highlight, nothing darker
    table = (shiny.labels == 0) & np.isfinite(shiny.depth)
    darker = (dull.rgb.sum(axis=2) - shiny.rgb.sum(axis=2))[table]
    assert (darker > 30).sum() > 60  # the apple's shadow on the table


def test_the_evaluation_scene_keeps_the_clutter_and_waits_with_the_categories() -> None:
    scene = evaluation_scene(0, world="hard")
    with SyntheticBackend(scene) as backend:
        frame = backend.read()
    visible = set(frame.ground_truth["ids"])
    assert {o.id for o in scene.objects if o.category == "clutter"} <= visible
    assert not visible & {o.id for o in scene.objects if o.category in CATEGORIES}
    with pytest.raises(SceneError, match="3 new instances"):
        evaluation_scene(0, extra_instances=1, world="hard")
