"""docs/parser.md: the act table examples parse to the acts it shows; its YAML loads."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from parser_helpers import act_of

from kille.parser.incremental import IncrementalParser
from kille.parser.lexicon import Lexicon

DOC = Path(__file__).resolve().parents[2] / "docs" / "parser.md"


def act_table() -> list[tuple[str, str]]:
    text = DOC.read_text("utf-8")
    section = text.split("## Dialogue acts", 1)[1].split("\n## ", 1)[0]
    rows = []
    for line in section.splitlines():
        cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[3].startswith("`") and cells[0] != "act":
            rows += [(said, cells[3].strip("`")) for said in cells[2].split(" / ")]
    return rows


def test_act_table_is_found() -> None:
    assert len(act_table()) >= 20


@pytest.mark.parametrize(("example", "canonical"), act_table())
def test_act_table_examples_parse(parser: IncrementalParser, example: str, canonical: str) -> None:
    assert act_of(parser, example) == canonical


def test_yaml_examples_load_as_a_lexicon(tmp_path: Path) -> None:
    blocks = re.findall(r"```yaml\n(.*?)```", DOC.read_text("utf-8"), re.S)
    assert blocks
    for number, block in enumerate(blocks):
        path = tmp_path / f"lexicon{number}.yaml"
        path.write_text(block)
        yaml.safe_load(block)
        lexicon = Lexicon.load(path)
        assert lexicon.knows_noun("teddy bear")
        (left_of,) = lexicon.lookup("to the left of")
        assert left_of.lemma == "left_of"
