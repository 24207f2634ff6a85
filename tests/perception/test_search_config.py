"""The visual-search configuration: routing words to processors; bad files."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kille.errors import PerceptionError
from kille.perception.saliency import ColourSaliency, HeightSaliency
from kille.perception.search_config import SearchConfig


def test_packaged_config_routes_each_word() -> None:
    config = SearchConfig.default()
    routes = {
        "red": "colour",
        "grey": "colour",
        "left": "location",
        "centre": "location",
        "tall": "height",
        "horizontal": "orientation",
        "object": "objects",
        "next_to": "relations",
    }
    for word, processor in routes.items():
        assert config.processor_of(word) == processor, word
    assert config.processor_of("sparkly") is None
    assert isinstance(config.operators["red"](), ColourSaliency)
    tall = config.operators["tall"]()
    assert isinstance(tall, HeightSaliency) and tall.full_height == 0.3
    assert config.threshold == 0.5


def test_a_config_file_can_add_a_colour(tmp_path: Path) -> None:
    path = tmp_path / "search.yaml"
    path.write_text(
        "version: 1\nthreshold: 0.6\nprocessors:\n"
        "  colour: {operator: colour, words: {teal: [[0, 128, 128]]}}\n"
        "  objects: {detector: clusters, words: [object]}\n"
    )
    config = SearchConfig.load(path)
    assert set(config.operators) == {"teal"} and config.threshold == 0.6
    assert config.nouns == {"object"}


@pytest.mark.parametrize(
    ("text", "message", "line"),
    [
        ("version: 9\nprocessors: {}\n", "version 1", 1),
        ("version: 1\nprocessors: {x: {operator: smell, words: [nice]}}\n", "unknown operator", 2),
        ("version: 1\nprocessors: {x: {operator: location, words: [up]}}\n", "location", None),
        ("version: 1\nprocessors:\n  x:\n    operator: colour\n", "needs the key 'words'", 4),
        ("version: 1\nversion: 1\n", "'version' is given twice", 2),
        ("version: 1\nprocessors: [\n", "not valid YAML", 3),
    ],
)
def test_bad_configs_name_the_file_and_line(
    tmp_path: Path, text: str, message: str, line: int | None
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(PerceptionError, match=message) as caught:
        SearchConfig.load(path)
    assert caught.value.path == str(path)
    assert caught.value.line == line


def test_the_documented_config_loads() -> None:
    doc = Path(__file__).resolve().parents[2] / "docs" / "visual-search.md"
    blocks = re.findall(r"```yaml\n(.*?)```", doc.read_text("utf-8"), re.S)
    assert blocks
    for block in blocks:
        config = SearchConfig.from_yaml(block, "docs/visual-search.md")
        assert config.processor_of("teal") == "colour"
        assert config.threshold_of("left") == 0.6 and config.threshold_of("red") == 0.5
        assert config.relations.words == {"left_of", "right_of", "next_to", "near", "on"}
        assert config.surfaces == {"table"} and config.operators["gray"]().word == "grey"
