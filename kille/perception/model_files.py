"""Saving and loading what perception learned: JSON and NumPy arrays, versioned, atomic.

A memory directory holds:

- ``objects.json``: format name, version, the name and SHA-256 of the array file, and one entry
  per stored instance (label, number of keypoints), in learning order.
- ``objects-<hash>.npz``: the arrays of every instance, concatenated (``descriptors`` uint8
  M×128, ``pixels`` float32 M×2, ``points`` float32 M×3, ``responses`` float32 M, ``colours``
  float32 N×B). Its name changes with its content, so the JSON always names a complete file.
- ``relations.json``: format name, version and the taught relation examples (the classifier is
  refitted on load; no model object is ever serialised).

Files are written and read through :class:`~kille.memory_folder.MemoryFolder`: whole, and checked
against the folder's ``manifest.json``. Loading never writes; a file that is damaged, corrupt,
inconsistent or of an unknown version raises :class:`~kille.errors.ModelFileError` naming it. See
``docs/model-format.md``.
"""

from __future__ import annotations

import hashlib
import io
import json
import zipfile
from pathlib import Path
from types import UnionType
from typing import Any

import numpy as np
from numpy.typing import NDArray

from kille.errors import ModelFileError
from kille.memory_folder import MemoryFolder, as_folder
from kille.perception.features import DESCRIPTOR_SIZE, ObjectFeatures
from kille.perception.memory import ObjectMemory, StoredInstance
from kille.perception.relations import RelationExample, RelationModel
from kille.perception.shape import SHAPE_SIZE

MEMORY_FILE = "objects.json"
RELATIONS_FILE = "relations.json"
MEMORY_FORMAT = "kille-object-memory"
RELATIONS_FORMAT = "kille-relations"
VERSION = 1
_ARRAYS = ("descriptors", "pixels", "points", "responses", "colours")


def save_memory(memory: ObjectMemory, directory: str | Path | MemoryFolder) -> Path:
    """Write the memory's instances into ``directory`` (created if missing).

    Returns:
        The path of the JSON index.
    """
    folder = as_folder(directory)
    folder.write(memory_files(memory), remove=stale_arrays(folder, memory_files(memory)))
    return folder.directory / MEMORY_FILE


def memory_files(memory: ObjectMemory) -> dict[str, bytes]:
    """The files that store ``memory``: name → bytes, the arrays first, then their index."""
    data = _instance_arrays(memory.instances_)
    digest = hashlib.sha256(data).hexdigest()
    array_name = f"objects-{digest[:16]}.npz"
    index = {
        "format": MEMORY_FORMAT,
        "version": VERSION,
        "arrays": array_name,
        "sha256": digest,
        "instances": [_entry(i) for i in memory.instances_],
    }
    return {array_name: data, MEMORY_FILE: _json_bytes(index)}


def _entry(instance: StoredInstance) -> dict[str, Any]:
    entry: dict[str, Any] = {"label": instance.label, "keypoints": len(instance.features)}
    if instance.size is not None:
        entry["size"] = [float(v) for v in instance.size]
    if instance.shape is not None:
        entry["shape"] = [float(v) for v in instance.shape]
    return entry


def stale_arrays(folder: MemoryFolder, files: dict[str, bytes]) -> list[str]:
    """The array files of ``folder`` that ``files`` supersede."""
    return [n for n in folder.names() if n.startswith("objects-") and n not in files]


def load_memory(
    directory: str | Path | MemoryFolder, memory: ObjectMemory | None = None
) -> ObjectMemory:
    """Fill ``memory`` (a new default one if None) from ``directory``; no file: an empty memory.

    Raises:
        ModelFileError: A file is damaged, corrupt, inconsistent or of an unknown version.
    """
    memory = memory if memory is not None else ObjectMemory()
    folder = as_folder(directory)
    path = folder.directory / MEMORY_FILE
    index = _read_json(folder, MEMORY_FILE, MEMORY_FORMAT)
    if index is None:
        return memory
    entries = _field(index, "instances", list, path)
    array_name = _field(index, "arrays", str, path)
    if "/" in array_name or not array_name.startswith("objects-"):
        raise ModelFileError(f"field 'arrays' names no array file: {array_name!r}", path=path)
    array_path = folder.directory / array_name
    arrays = _read_arrays(folder, array_name, _field(index, "sha256", str, path))
    if arrays is None:  # salvaging: the index is of no use without its arrays
        folder.skipped.append(path)
        return memory
    for instance in _instances(entries, arrays, path, array_path):
        memory.add(instance)
    return memory


def save_relations(model: RelationModel, directory: str | Path | MemoryFolder) -> Path:
    """Write the relation examples into ``directory`` (created if missing); returns the path."""
    folder = as_folder(directory)
    folder.write(relation_files(model))
    return folder.directory / RELATIONS_FILE


def relation_files(model: RelationModel) -> dict[str, bytes]:
    """The file that stores the relation examples: name → bytes."""
    document = {
        "format": RELATIONS_FORMAT,
        "version": VERSION,
        "examples": [
            {"description": e.description, "offset": list(e.offset)} for e in model.examples_
        ],
    }
    return {RELATIONS_FILE: _json_bytes(document)}


def load_relations(
    directory: str | Path | MemoryFolder, model: RelationModel | None = None
) -> RelationModel:
    """Refit ``model`` (a new default one if None) on the examples saved in ``directory``.

    Raises:
        ModelFileError: The file is damaged, corrupt or of an unknown version.
    """
    model = model if model is not None else RelationModel()
    folder = as_folder(directory)
    document = _read_json(folder, RELATIONS_FILE, RELATIONS_FORMAT)
    if document is None:
        return model
    path = folder.directory / RELATIONS_FILE
    examples = [_example(entry, path) for entry in _field(document, "examples", list, path)]
    return model.fit(examples)


# -- writing ------------------------------------------------------------------------------


def _json_bytes(document: dict[str, Any]) -> bytes:
    return (json.dumps(document, indent=2) + "\n").encode("utf-8")


def _instance_arrays(instances: list[StoredInstance]) -> bytes:
    """The instances' arrays as the bytes of one .npz file."""
    buffer = io.BytesIO()
    features = [i.features for i in instances]
    np.savez(
        buffer,
        descriptors=_stack([f.descriptors for f in features], (0, DESCRIPTOR_SIZE), np.uint8),
        pixels=_stack([f.pixels for f in features], (0, 2), np.float32),
        points=_stack([f.points for f in features], (0, 3), np.float32),
        responses=_stack([f.responses for f in features], (0,), np.float32),
        colours=_stack([i.colour[None, :] for i in instances], (0, 0), np.float32),
    )
    return buffer.getvalue()


def _stack(parts: list[NDArray[Any]], empty: tuple[int, ...], dtype: type) -> NDArray[Any]:
    return np.concatenate(parts).astype(dtype) if parts else np.zeros(empty, dtype)


# -- reading ------------------------------------------------------------------------------


def _read_json(folder: MemoryFolder, name: str, expected_format: str) -> dict[str, Any] | None:
    """A JSON object of the expected format and a known version; None when the file is absent."""
    path = folder.directory / name
    data = folder.read(name)
    if data is None:
        return None
    try:
        document = json.loads(data.decode("utf-8"))
    except UnicodeDecodeError as error:
        raise ModelFileError(f"cannot read: {error}", path=path) from error
    except json.JSONDecodeError as error:
        raise ModelFileError(
            f"not valid JSON: {error.msg}", path=path, line=error.lineno, column=error.colno
        ) from error
    except RecursionError as error:
        raise ModelFileError("not a memory file: nested too deeply", path=path) from error
    if not isinstance(document, dict) or document.get("format") != expected_format:
        raise ModelFileError(f"not a {expected_format} file (no matching 'format')", path=path)
    version = document.get("version")
    if version != VERSION:
        raise ModelFileError(
            f"unknown {expected_format} version {version!r} (this kille reads version {VERSION})",
            path=path,
        )
    return document


def _field(document: dict[str, Any], name: str, kind: type, path: Path) -> Any:
    value = document.get(name)
    if not isinstance(value, kind):
        raise ModelFileError(f"field {name!r} must be a {kind.__name__}", path=path)
    return value


def _read_arrays(folder: MemoryFolder, name: str, digest: str) -> dict[str, NDArray[Any]] | None:
    """The arrays of the .npz file, checked against the digest the JSON records; None when
    salvaging skipped them."""
    path = folder.directory / name
    data = folder.read(name)
    if data is None:
        if path in folder.skipped:
            return None
        raise ModelFileError("cannot read the array file: it is missing", path=path)
    if hashlib.sha256(data).hexdigest() != digest:
        raise ModelFileError("the array file does not match its recorded SHA-256", path=path)
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as archive:
            return {name: archive[name] for name in _ARRAYS}
    except (KeyError, ValueError, OSError, zipfile.BadZipFile) as error:
        raise ModelFileError(f"corrupt array file: {error}", path=path) from error


def _instances(
    entries: list[Any], arrays: dict[str, NDArray[Any]], path: Path, array_path: Path
) -> list[StoredInstance]:
    """Cut the concatenated arrays back into instances, checking every size."""
    counts = [_keypoint_count(entry, path) for entry in entries]
    _check_shapes(arrays, sum(counts), len(entries), array_path)
    starts = np.concatenate([[0], np.cumsum(counts)]).astype(int)
    instances = []
    for n, entry in enumerate(entries):
        rows = slice(starts[n], starts[n + 1])
        features = ObjectFeatures(
            pixels=arrays["pixels"][rows],
            points=arrays["points"][rows],
            responses=arrays["responses"][rows],
            descriptors=arrays["descriptors"][rows],
        )
        colour = arrays["colours"][n]
        size, shape = _size(entry, path), _shape(entry, path)
        instances.append(StoredInstance(entry["label"], features, colour, size, shape))
    return instances


def _size(entry: dict[str, Any], path: Path) -> tuple[float, float] | None:
    """The instance's width and height, or None for entries saved without one."""
    if "size" not in entry:
        return None
    size = entry["size"]
    if not (
        isinstance(size, list)
        and len(size) == 2
        and all(_is_number(v, int | float) and np.isfinite(v) and v > 0 for v in size)
    ):
        raise ModelFileError(
            f"bad instance entry {entry!r}: 'size' must be two positive numbers", path=path
        )
    return (float(size[0]), float(size[1]))


def _shape(entry: dict[str, Any], path: Path) -> NDArray[np.float32] | None:
    """The instance's shape descriptor, or None for entries saved without one."""
    if "shape" not in entry:
        return None
    shape = entry["shape"]
    if not (
        isinstance(shape, list)
        and len(shape) == SHAPE_SIZE
        and all(_is_number(v, int | float) and np.isfinite(v) for v in shape)
    ):
        raise ModelFileError(
            f"bad instance entry {entry!r}: 'shape' must be {SHAPE_SIZE} finite numbers",
            path=path,
        )
    return np.asarray(shape, dtype=np.float32)


def _keypoint_count(entry: Any, path: Path) -> int:
    if not (
        isinstance(entry, dict)
        and isinstance(entry.get("label"), str)
        and entry["label"].strip()
        and _is_number(entry.get("keypoints"), int)
        and entry["keypoints"] >= 0
    ):
        raise ModelFileError(
            f"bad instance entry {entry!r}: needs 'label' and 'keypoints'", path=path
        )
    return int(entry["keypoints"])


def _check_shapes(
    arrays: dict[str, NDArray[Any]], keypoints: int, instances: int, path: Path
) -> None:
    expected = {
        "descriptors": ((keypoints, DESCRIPTOR_SIZE), np.uint8),
        "pixels": ((keypoints, 2), np.float32),
        "points": ((keypoints, 3), np.float32),
        "responses": ((keypoints,), np.float32),
    }
    for name, (shape, dtype) in expected.items():
        if arrays[name].shape != shape or arrays[name].dtype != dtype:
            raise ModelFileError(
                f"array {name!r} is {arrays[name].dtype} {arrays[name].shape},"
                f" expected {np.dtype(dtype)} {shape}",
                path=path,
            )
    colours = arrays["colours"]
    if colours.ndim != 2 or colours.shape[0] != instances or colours.dtype != np.float32:
        raise ModelFileError(
            f"array 'colours' is {colours.shape}, expected {instances} rows", path=path
        )


def _is_number(value: Any, kind: type | UnionType) -> bool:
    """A JSON number of the kind (``true`` and ``false`` are not numbers here)."""
    return isinstance(value, kind) and not isinstance(value, bool)


def _example(entry: Any, path: Path) -> RelationExample:
    offset = entry.get("offset") if isinstance(entry, dict) else None
    if not (
        isinstance(entry, dict)
        and isinstance(entry.get("description"), str)
        and entry["description"].strip()
        and isinstance(offset, list)
        and len(offset) == 3
        and all(_is_number(v, int | float) and np.isfinite(v) for v in offset)
    ):
        raise ModelFileError(
            f"bad relation example {entry!r}: needs 'description' and a 3-number 'offset'",
            path=path,
        )
    return RelationExample(
        entry["description"], (float(offset[0]), float(offset[1]), float(offset[2]))
    )
