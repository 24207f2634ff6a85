"""``kille parse``: text and JSON output."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from kille.commands import parse as parse_command
from kille.parser.lexicon import Lexicon


def run(argv: list[str]) -> int:
    root = argparse.ArgumentParser(prog="kille")
    parse_command.register(root.add_subparsers())
    args = root.parse_args(argv)
    return int(args.handler(args))


def test_text_output_lists_events_per_word(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["parse", "Do you see the red object?"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[3].split() == ["the", "open", "e1", "'the'", "referential:", "object"]
    assert lines[4].split() == ["red", "modify", "e1:", "colour=red"]
    assert "complete: AskSee(def,[red],object)" in lines[6]
    assert lines[7].split() == ["reading", "1:", "AskSee(def,[red],object)"]


def test_json_output(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["parse", "--json", "Put the book on the table on the shelf."]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["act"] == "Instruct(put,def,[],book,on(def,[on(def,[],shelf)],table))"
    assert len(document["readings"]) == 2
    assert [w["word"] for w in document["words"]][:3] == ["put", "the", "book"]
    relation = document["words"][5]["events"][1]
    assert relation == {
        "type": "RelationAttached",
        "position": 4,
        "entity": "e1",
        "relation": "on",
        "landmark": "e2",
    }


def test_lexicon_options_teach_and_save(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    saved = tmp_path / "lexicon.yaml"
    assert run(["parse", "--json", "--save-lexicon", str(saved), "This is a teapot."]) == 0
    assert json.loads(capsys.readouterr().out)["new_nouns"] == ["teapot"]
    assert Lexicon.load(saved).knows_noun("teapot")
    assert run(["parse", "--json", "--lexicon", str(saved), "Is there a teapot?"]) == 0
    assert json.loads(capsys.readouterr().out)["new_nouns"] == []
