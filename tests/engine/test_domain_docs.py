"""Every YAML example of docs/domain-format.md is a complete domain that loads."""

import re
from pathlib import Path

import pytest

from kille.engine.readers.loader import load_domain

DOC = Path(__file__).resolve().parents[2] / "docs" / "domain-format.md"
_BLOCK = re.compile(r"^```yaml\n(.*?)^```", re.DOTALL | re.MULTILINE)
_FILE_NAME = re.compile(r"^# file: (\S+)\n")


def yaml_blocks() -> list[str]:
    """The ```yaml blocks of the document, in order."""
    return _BLOCK.findall(DOC.read_text(encoding="utf-8"))


def _write_named_blocks(directory: Path) -> None:
    for block in yaml_blocks():
        named = _FILE_NAME.match(block)
        if named:
            (directory / named.group(1)).write_text(block, encoding="utf-8")


def test_the_document_has_examples() -> None:
    assert len(yaml_blocks()) >= 6


@pytest.mark.parametrize("index", range(len(yaml_blocks())))
def test_example_loads(index: int, tmp_path: Path) -> None:
    _write_named_blocks(tmp_path)
    block = yaml_blocks()[index]
    named = _FILE_NAME.match(block)
    path = tmp_path / (named.group(1) if named else f"example{index}.yaml")
    path.write_text(block, encoding="utf-8")
    domain = load_domain(path)
    assert domain.models or domain.initial_state or domain.settings


def test_first_example_merges_its_import(tmp_path: Path) -> None:
    _write_named_blocks(tmp_path)
    main = tmp_path / "main.yaml"
    main.write_text(yaml_blocks()[1], encoding="utf-8")
    domain = load_domain(main)
    assert [model.id for model in domain.models] == ["understanding", "intent", "decision"]
    assert domain.settings["horizon"] == 2
