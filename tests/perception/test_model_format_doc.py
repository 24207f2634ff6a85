"""docs/model-format.md shows the files as they are: its JSON examples are checked here."""

from __future__ import annotations

import json
import re
from pathlib import Path

from kille.memory_folder import MemoryFolder
from kille.perception.memory import ObjectMemory
from kille.perception.model_files import (
    MEMORY_FILE,
    RELATIONS_FILE,
    load_relations,
    save_memory,
)

DOC = Path(__file__).resolve().parents[2] / "docs" / "model-format.md"


def _json_examples() -> list[dict]:
    return [json.loads(block) for block in re.findall(r"```json\n(.*?)```", DOC.read_text(), re.S)]


def test_the_documented_index_has_the_fields_save_writes(tmp_path, taught):
    documented = next(e for e in _json_examples() if e["format"] == "kille-object-memory")
    memory = ObjectMemory()
    memory.learn(taught["cup"], "cup")
    save_memory(memory, tmp_path)
    written = json.loads((tmp_path / MEMORY_FILE).read_text())
    assert set(documented) == set(written)
    assert set(documented["instances"][0]) == set(written["instances"][0])
    assert documented["version"] == written["version"]


def test_the_documented_relations_file_loads(tmp_path):
    documented = next(e for e in _json_examples() if e["format"] == "kille-relations")
    MemoryFolder(tmp_path).write({RELATIONS_FILE: json.dumps(documented).encode()})
    model = load_relations(tmp_path)
    assert [e.description for e in model.examples_] == ["to the left of", "behind"]
    assert set(model.describe((0.2, 0.0, 1.0), (0.0, 0.0, 1.0))) == {"to the left of", "behind"}


def test_the_documented_manifest_has_the_fields_a_save_writes(tmp_path, taught):
    documented = next(e for e in _json_examples() if e["format"] == "kille-memory-manifest")
    memory = ObjectMemory()
    memory.learn(taught["cup"], "cup")
    save_memory(memory, tmp_path)
    written = json.loads((tmp_path / "manifest.json").read_text())
    assert set(documented) == set(written) and documented["version"] == written["version"]
    assert set(written["files"]) == {p.name for p in tmp_path.iterdir()} - {"manifest.json"}
