import json

import numpy as np
import pytest

from kille.errors import ModelFileError
from kille.memory_folder import MANIFEST_FILE, MemoryFolder
from kille.perception.memory import ObjectMemory
from kille.perception.model_files import (
    MEMORY_FILE,
    RELATIONS_FILE,
    load_memory,
    load_relations,
    save_memory,
    save_relations,
)
from kille.perception.relations import RelationModel


@pytest.fixture()
def saved(tmp_path, taught):
    memory = ObjectMemory()
    for label, observation in taught.items():
        memory.learn(observation, label)
    save_memory(memory, tmp_path / "memory")
    return memory, tmp_path / "memory"


def _arrays(directory):
    return sorted(directory.glob("objects-*.npz"))


def test_a_saved_memory_loads_identically(saved, probes):
    memory, directory = saved
    loaded = load_memory(directory)
    assert [i.label for i in loaded.instances_] == [i.label for i in memory.instances_]
    for before, after in zip(memory.instances_, loaded.instances_, strict=True):
        np.testing.assert_array_equal(before.features.descriptors, after.features.descriptors)
        np.testing.assert_array_equal(before.features.points, after.features.points)
        np.testing.assert_array_equal(before.colour, after.colour)
    assert loaded.recognise(probes["bear"]) == memory.recognise(probes["bear"])


def test_the_index_is_plain_versioned_json(saved):
    _, directory = saved
    index = json.loads((directory / MEMORY_FILE).read_text())
    assert index["format"] == "kille-object-memory" and index["version"] == 1
    assert [entry["label"] for entry in index["instances"]] == [
        "cup",
        "book",
        "car",
        "shoe",
        "apple",
        "bear",
    ]
    assert [p.name for p in _arrays(directory)] == [index["arrays"]]
    with np.load(directory / index["arrays"], allow_pickle=False) as archive:
        assert archive["descriptors"].dtype == np.uint8


def test_saving_again_replaces_the_arrays_and_leaves_no_temporary_files(saved):
    memory, directory = saved
    memory.forget("cup")
    save_memory(memory, directory)
    assert len(_arrays(directory)) == 1
    assert not [p for p in directory.iterdir() if p.name.startswith(".")]
    assert "cup" not in load_memory(directory).labels


def test_a_missing_directory_is_an_empty_memory(tmp_path):
    assert load_memory(tmp_path / "nowhere").instances_ == []
    assert load_relations(tmp_path / "nowhere").examples_ == []


def test_an_empty_memory_round_trips(tmp_path):
    save_memory(ObjectMemory(), tmp_path)
    assert load_memory(tmp_path).instances_ == []


def _corrupt(directory, name, mutate):
    path = directory / name
    mutate(path)
    before = path.read_bytes()
    return path, before


def _unverified(directory):
    """The folder without its manifest, read as it is (what ``--salvage`` does with a memory an
    older kille saved), so the files' own checks are reached."""
    (directory / MANIFEST_FILE).unlink(missing_ok=True)
    return MemoryFolder(directory, salvage=True)


@pytest.mark.parametrize(
    ("mutation", "message"),
    [
        (lambda p: p.write_text("{not json"), "not valid JSON"),
        (lambda p: p.write_text('["a list"]'), "not a kille-object-memory file"),
        (
            lambda p: p.write_text(json.dumps({**json.loads(p.read_text()), "version": 99})),
            "unknown kille-object-memory version 99",
        ),
        (
            lambda p: p.write_text(json.dumps({**json.loads(p.read_text()), "instances": {}})),
            "'instances' must be a list",
        ),
        (
            lambda p: p.write_text(
                json.dumps({**json.loads(p.read_text()), "instances": [{"label": "cup"}]})
            ),
            "bad instance entry",
        ),
        (
            lambda p: p.write_text(
                json.dumps(
                    {
                        **json.loads(p.read_text()),
                        "instances": [{"label": "cup", "keypoints": True}],
                    }
                )
            ),
            "bad instance entry",
        ),
        (
            lambda p: p.write_bytes(b"\xff\xfe\x00"),
            "cannot read|not valid JSON",
        ),
    ],
)
def test_a_corrupt_index_is_a_clear_error_and_stays_as_it_was(saved, mutation, message):
    _, directory = saved
    path, before = _corrupt(directory, MEMORY_FILE, mutation)
    with pytest.raises(ModelFileError, match="damaged: its SHA-256") as raised:
        load_memory(directory)
    assert raised.value.path == str(path)
    with pytest.raises(ModelFileError, match=message) as raised:
        load_memory(_unverified(directory))
    assert raised.value.path == str(path)
    assert path.read_bytes() == before


def test_a_damaged_array_file_is_detected(saved):
    _, directory = saved
    (array,) = _arrays(directory)
    data = bytearray(array.read_bytes())
    data[len(data) // 2] ^= 0xFF
    array.write_bytes(bytes(data))
    with pytest.raises(ModelFileError, match="SHA-256") as raised:
        load_memory(directory)
    assert raised.value.path == str(array)


def test_a_missing_array_file_is_detected(saved):
    _, directory = saved
    _arrays(directory)[0].unlink()
    with pytest.raises(ModelFileError, match="cannot read the array file"):
        load_memory(directory)


def test_arrays_that_disagree_with_the_index_are_detected(saved):
    _, directory = saved
    path = directory / MEMORY_FILE
    index = json.loads(path.read_text())
    index["instances"][0]["keypoints"] += 1
    path.write_text(json.dumps(index))
    with pytest.raises(ModelFileError, match="array 'descriptors'"):
        load_memory(_unverified(directory))


def test_relations_round_trip_and_refit(tmp_path):
    model = RelationModel()
    model.learn("to the left of", (0.2, 0.0, 1.0), (0.0, 0.0, 1.0))
    model.learn("to the right of", (-0.2, 0.0, 1.0), (0.0, 0.0, 1.0))
    save_relations(model, tmp_path)
    loaded = load_relations(tmp_path)
    assert loaded.examples_ == model.examples_
    probe = ((0.15, 0.0, 1.0), (0.0, 0.0, 1.0))
    assert loaded.describe(*probe) == pytest.approx(model.describe(*probe))


@pytest.mark.parametrize(
    ("document", "message"),
    [
        ({"format": "kille-relations", "version": 2, "examples": []}, "unknown kille-relations"),
        (
            {"format": "kille-relations", "version": 1, "examples": [{"description": "x"}]},
            "bad relation",
        ),
        (
            {
                "format": "kille-relations",
                "version": 1,
                "examples": [{"description": "x", "offset": [0, "a", 1]}],
            },
            "bad relation",
        ),
    ],
)
def test_a_corrupt_relations_file_is_a_clear_error(tmp_path, document, message):
    path = tmp_path / RELATIONS_FILE
    path.write_text(json.dumps(document))
    before = path.read_bytes()
    with pytest.raises(ModelFileError, match="no manifest.json"):
        load_relations(tmp_path)
    with pytest.raises(ModelFileError, match=message):
        load_relations(MemoryFolder(tmp_path, salvage=True))
    assert path.read_bytes() == before


def test_an_unwritable_place_is_a_model_file_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(ModelFileError, match="cannot create"):
        save_memory(ObjectMemory(), blocker / "memory")
