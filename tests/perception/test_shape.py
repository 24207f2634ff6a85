import json
from dataclasses import replace

import numpy as np
import pytest

from kille.errors import ModelFileError
from kille.frame import KINECT_V1, RGBDFrame
from kille.memory_folder import MANIFEST_FILE, MemoryFolder
from kille.perception.memory import (
    UNKNOWN_FLOOR,
    UNKNOWN_GEOMETRY_FLOOR,
    UNKNOWN_SIZE_FLOOR,
    UNKNOWN_UNLIKE_FLOOR,
    ObjectMemory,
    StoredInstance,
    unknown_floor,
)
from kille.perception.model_files import MEMORY_FILE, load_memory, save_memory
from kille.perception.segment import segment_from_mask
from kille.perception.shape import SHAPE_SIZE, shape_descriptor, shape_similarity

DISTANCE = 0.85  # metres to the object's nearest point, inside the presentation band


def _frame(kind, radius=0.05, rng=None):
    """An object alone before the camera, by analytic depth: a sphere, a vertical cylinder or a
    box's flat front face, each about 2 · radius across."""
    height, width = 480, 640
    k = KINECT_V1
    v, u = np.mgrid[0:height, 0:width].astype(np.float64)
    x, y = (u - k.cx) / k.fx * DISTANCE, (v - k.cy) / k.fy * DISTANCE
    depth = np.full((height, width), np.nan)
    if kind == "sphere":
        inside = x**2 + y**2 < radius**2
        depth[inside] = DISTANCE + radius - np.sqrt(radius**2 - x[inside] ** 2 - y[inside] ** 2)
    elif kind == "cylinder":
        inside = (np.abs(x) < radius) & (np.abs(y) < 1.3 * radius)
        depth[inside] = DISTANCE + radius - np.sqrt(radius**2 - x[inside] ** 2)
    else:
        inside = (np.abs(x) < radius) & (np.abs(y) < 1.3 * radius)
        depth[inside] = DISTANCE
    if rng is not None:  # a Kinect's noise, mixed pixels at the edges and stray readings
        depth[inside] += rng.normal(0.0, 0.0014 * DISTANCE**2, int(inside.sum()))
        rim = inside & ~(np.roll(inside, 2, axis=1) & np.roll(inside, -2, axis=1))
        depth[rim] += rng.uniform(0.05, 0.3, int(rim.sum()))
        stray = inside & (rng.random(inside.shape) < 0.01)
        depth[stray] += rng.uniform(-0.05, 0.3, int(stray.sum()))
    rgb = np.full((height, width, 3), 128, np.uint8)
    frame = RGBDFrame(rgb, depth.astype(np.float32), k)
    return frame, segment_from_mask(frame, inside, 1)


def _descriptor(kind, **options):
    frame, segment = _frame(kind, **options)
    descriptor = shape_descriptor(frame, segment)
    assert descriptor is not None and descriptor.shape == (SHAPE_SIZE,)
    return descriptor


def test_the_bulges_tell_a_sphere_a_cylinder_and_a_flat_face_apart():
    sphere, cylinder, box = (_descriptor(kind) for kind in ("sphere", "cylinder", "box"))
    assert 0.9 < sphere[0] < 1.5 and sphere[1] == pytest.approx(sphere[0], rel=0.05)
    assert cylinder[0] == pytest.approx(sphere[0], rel=0.1) and abs(cylinder[1]) < 0.05
    np.testing.assert_allclose(box[:2], [0.0, 0.0], atol=0.05)
    assert sphere[2] == pytest.approx(np.pi / 4, abs=0.05)  # a disc fills π/4 of its box
    assert box[2] == pytest.approx(1.0, abs=0.05)


def test_the_descriptor_depends_on_the_form_not_the_size_and_survives_sensor_faults():
    rng = np.random.default_rng(3)
    for kind in ("sphere", "cylinder", "box"):
        clean = _descriptor(kind)
        assert shape_similarity(_descriptor(kind, radius=0.07), [clean])[0] > 0.9
        assert shape_similarity(_descriptor(kind, rng=rng), [clean])[0] > 0.5
    sphere, cylinder, box = (_descriptor(kind) for kind in ("sphere", "cylinder", "box"))
    assert max(shape_similarity(box, [sphere, cylinder])) < 0.01
    assert shape_similarity(sphere, [cylinder])[0] < 0.01


def test_too_few_points_give_no_descriptor_and_unknown_shapes_score_nothing():
    frame, _ = _frame("sphere")
    speck = np.zeros(frame.shape, dtype=bool)
    speck[240:246, 320:326] = True
    assert shape_descriptor(frame, segment_from_mask(frame, speck, 1)) is None
    known = _descriptor("box")
    np.testing.assert_array_equal(shape_similarity(None, [known]), [0.0])
    np.testing.assert_array_equal(shape_similarity(known, [None, known]), [0.0, 1.0])


def test_the_unknown_floor_follows_the_geometric_cues_that_agree():
    assert unknown_floor(size_agrees=True, shape_agrees=True) == UNKNOWN_GEOMETRY_FLOOR
    assert unknown_floor(size_agrees=True, shape_agrees=None) == UNKNOWN_SIZE_FLOOR
    assert unknown_floor(size_agrees=True, shape_agrees=False) == UNKNOWN_FLOOR
    assert unknown_floor(size_agrees=False, shape_agrees=True) == UNKNOWN_FLOOR
    assert unknown_floor(size_agrees=False, shape_agrees=None) == UNKNOWN_FLOOR
    assert unknown_floor(size_agrees=False, shape_agrees=False) == UNKNOWN_UNLIKE_FLOOR
    floors = [UNKNOWN_GEOMETRY_FLOOR, UNKNOWN_SIZE_FLOOR, UNKNOWN_FLOOR, UNKNOWN_UNLIKE_FLOOR]
    assert floors == sorted(floors)  # the more cues agree, the less the rest must give


def test_shape_counts_in_recognition_and_in_the_threshold(taught, probes):
    """Taught objects stored with a shape each: the probe of one takes that shape and scores
    higher against it; its threshold's floor is the one for the cues that agree."""
    forms = {
        label: _descriptor(kind) for label, kind in zip(taught, ("sphere", "box") * 3, strict=True)
    }
    memory = ObjectMemory(colour_weight=0.0, size_weight=0.1, shape_weight=0.2)
    for label, observation in taught.items():
        view = observation.representative
        memory.add(StoredInstance(label, view.features, view.colour, view.size, forms[label]))
    for label, probe in probes.items():
        other = forms[next(o for o in taught if not np.allclose(forms[o], forms[label]))]
        own = list(taught).index(label)
        alike, unlike = (
            memory.instance_scores(_shaped(probe, d))[own] for d in (forms[label], other)
        )
        assert alike - unlike == pytest.approx(
            0.2 * (1 - shape_similarity(other, [forms[label]])[0])
        )
        recognition = memory.recognise(_shaped(probe, forms[label]))
        runner_up = recognition.ranking[1][0]
        expected = memory.unknown_threshold(
            recognition.label, runner_up, size_agrees=True, shape_agrees=True
        )
        assert recognition.label == label and recognition.threshold == expected


def _shaped(observation, descriptor):
    views = tuple(replace(view, shape=descriptor) for view in observation.views)
    return type(observation)(views)


def test_model_files_keep_the_shape_and_load_files_saved_without_one(tmp_path, taught):
    memory = ObjectMemory()
    for label, observation in taught.items():
        memory.learn(observation, label)
    memory.add(StoredInstance("ball", *_parts(taught), shape=_descriptor("sphere")))
    save_memory(memory, tmp_path)
    loaded = load_memory(tmp_path)
    for before, after in zip(memory.instances_, loaded.instances_, strict=True):
        assert (before.shape is None) == (after.shape is None)
        if before.shape is not None:
            np.testing.assert_allclose(before.shape, after.shape, rtol=1e-6)
    index_path = tmp_path / MEMORY_FILE
    index = json.loads(index_path.read_text())
    for entry in index["instances"]:  # as a kille before shapes wrote it
        entry.pop("shape", None)
    index_path.write_text(json.dumps(index))
    (tmp_path / MANIFEST_FILE).unlink()
    old = load_memory(MemoryFolder(tmp_path, salvage=True))
    assert [i.shape for i in old.instances_] == [None] * len(memory.instances_)
    assert old.labels == memory.labels


@pytest.mark.parametrize("bad", [[1.0, 2.0], ["a", 0.0, 1.0], [1.0, float("nan"), 0.5], "x"])
def test_a_bad_shape_entry_is_refused_naming_the_file(tmp_path, taught, bad):
    memory = ObjectMemory()
    memory.learn(taught["cup"], "cup")
    save_memory(memory, tmp_path)
    index_path = tmp_path / MEMORY_FILE
    index = json.loads(index_path.read_text())
    index["instances"][0]["shape"] = bad
    index_path.write_text(json.dumps(index))
    (tmp_path / MANIFEST_FILE).unlink()
    with pytest.raises(ModelFileError, match="'shape' must be 3 finite numbers") as raised:
        load_memory(MemoryFolder(tmp_path, salvage=True))
    assert raised.value.path == str(index_path)


def _parts(taught):
    view = next(iter(taught.values())).representative
    return view.features, view.colour, view.size
