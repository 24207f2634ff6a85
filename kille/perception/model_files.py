"""Saving and loading what perception learned: JSON and NumPy arrays, versioned, atomic.

A memory directory holds:

- ``objects.json``: format name, version, the name and SHA-256 of the array file, and one entry
  per stored instance (label, number of keypoints), in learning order.
- ``objects-<hash>.npz``: the arrays of every instance, concatenated (``descriptors`` uint8
  M×128, ``pixels`` float32 M×2, ``points`` float32 M×3, ``responses`` float32 M, ``colours``
  float32 N×B). Its name changes with its content, so the JSON always names a complete file.
- ``relations.json``: format name, version and the taught relation examples (the classifier is
  refitted on load; no model object is ever serialised).

Every file is written to a temporary file in the same directory and moved into place with
``os.replace``. Loading never writes; a file that is corrupt, inconsistent or of an unknown version
raises :class:`~kille.errors.ModelFileError` naming it. See ``docs/model-format.md``.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import tempfile
import zipfile
from pathlib import Path
from types import UnionType
from typing import Any

import numpy as np
from numpy.typing import NDArray

from kille.errors import ModelFileError
from kille.perception.features import DESCRIPTOR_SIZE, ObjectFeatures
from kille.perception.memory import ObjectMemory, StoredInstance
from kille.perception.relations import RelationExample, RelationModel

MEMORY_FILE = "objects.json"
RELATIONS_FILE = "relations.json"
MEMORY_FORMAT = "kille-object-memory"
RELATIONS_FORMAT = "kille-relations"
VERSION = 1
_ARRAYS = ("descriptors", "pixels", "points", "responses", "colours")


def save_memory(memory: ObjectMemory, directory: str | Path) -> Path:
    """Write the memory's instances into ``directory`` (created if missing).

    Returns:
        The path of the JSON index.
    """
    folder = _ensure_directory(directory)
    data = _instance_arrays(memory.instances_)
    digest = hashlib.sha256(data).hexdigest()
    array_name = f"objects-{digest[:16]}.npz"
    _write_atomically(folder / array_name, data)
    index = {
        "format": MEMORY_FORMAT,
        "version": VERSION,
        "arrays": array_name,
        "sha256": digest,
        "instances": [_entry(i) for i in memory.instances_],
    }
    path = folder / MEMORY_FILE
    _write_atomically(path, (json.dumps(index, indent=2) + "\n").encode("utf-8"))
    _remove_stale_arrays(folder, keep=array_name)
    return path


def _entry(instance: StoredInstance) -> dict[str, Any]:
    entry: dict[str, Any] = {"label": instance.label, "keypoints": len(instance.features)}
    if instance.size is not None:
        entry["size"] = [float(v) for v in instance.size]
    return entry


def load_memory(directory: str | Path, memory: ObjectMemory | None = None) -> ObjectMemory:
    """Fill ``memory`` (a new default one if None) from ``directory``; no file: an empty memory.

    Raises:
        ModelFileError: A file is corrupt, inconsistent or of an unknown version.
    """
    memory = memory if memory is not None else ObjectMemory()
    path = Path(directory) / MEMORY_FILE
    if not path.exists():
        return memory
    index = _read_json(path, MEMORY_FORMAT)
    entries = _field(index, "instances", list, path)
    array_path = path.parent / _field(index, "arrays", str, path)
    arrays = _read_arrays(array_path, _field(index, "sha256", str, path))
    for instance in _instances(entries, arrays, path, array_path):
        memory.add(instance)
    return memory


def save_relations(model: RelationModel, directory: str | Path) -> Path:
    """Write the relation examples into ``directory`` (created if missing); returns the path."""
    folder = _ensure_directory(directory)
    document = {
        "format": RELATIONS_FORMAT,
        "version": VERSION,
        "examples": [
            {"description": e.description, "offset": list(e.offset)} for e in model.examples_
        ],
    }
    path = folder / RELATIONS_FILE
    _write_atomically(path, (json.dumps(document, indent=2) + "\n").encode("utf-8"))
    return path


def load_relations(directory: str | Path, model: RelationModel | None = None) -> RelationModel:
    """Refit ``model`` (a new default one if None) on the examples saved in ``directory``.

    Raises:
        ModelFileError: The file is corrupt or of an unknown version.
    """
    model = model if model is not None else RelationModel()
    path = Path(directory) / RELATIONS_FILE
    if not path.exists():
        return model
    document = _read_json(path, RELATIONS_FORMAT)
    examples = [_example(entry, path) for entry in _field(document, "examples", list, path)]
    return model.fit(examples)


# -- writing ------------------------------------------------------------------------------


def _ensure_directory(directory: str | Path) -> Path:
    folder = Path(directory)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ModelFileError(f"cannot create the memory directory: {error}", path=folder) from error
    return folder


def _write_atomically(path: Path, data: bytes) -> None:
    """Write ``data`` to a temporary file beside ``path``, then move it into place."""
    try:
        handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except OSError as error:
        raise ModelFileError(f"cannot write: {error}", path=path) from error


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


def _remove_stale_arrays(folder: Path, keep: str) -> None:
    for stale in folder.glob("objects-*.npz"):
        if stale.name != keep:
            stale.unlink(missing_ok=True)


# -- reading ------------------------------------------------------------------------------


def _read_json(path: Path, expected_format: str) -> dict[str, Any]:
    """A JSON object of the expected format and a known version."""
    try:
        document = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise ModelFileError(f"cannot read: {error}", path=path) from error
    except json.JSONDecodeError as error:
        raise ModelFileError(
            f"not valid JSON: {error.msg}", path=path, line=error.lineno, column=error.colno
        ) from error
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


def _read_arrays(path: Path, digest: str) -> dict[str, NDArray[Any]]:
    """The arrays of the .npz file, checked against the digest the JSON records."""
    try:
        data = path.read_bytes()
    except OSError as error:
        raise ModelFileError(f"cannot read the array file: {error}", path=path) from error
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
        instances.append(StoredInstance(entry["label"], features, colour, _size(entry, path)))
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
