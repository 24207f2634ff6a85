"""The one YAML reader: located data, missing and repeated keys, syntax errors, file:line."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from kille.errors import NetConfigError, ParseError, RecordingError, SceneError
from kille.frame import KINECT_V1
from kille.yaml_reader import YamlList, YamlMap, compose_yaml, load_yaml, load_yaml_file

TEXT = "name: demo\nparts:\n  - id: a\n    size: 3\n  - id: b\n"


def test_located_data_knows_its_lines() -> None:
    data = load_yaml(TEXT, "demo.yaml")
    assert data == {"name": "demo", "parts": [{"id": "a", "size": 3}, {"id": "b"}]}
    assert isinstance(data, YamlMap) and isinstance(data["parts"], YamlList)
    assert (data.line_of("name"), data.line_of("parts"), data["parts"].line) == (1, 2, 3)
    assert [part.line for part in data["parts"]] == [3, 5]
    assert yaml.safe_dump(data, sort_keys=False) == yaml.safe_dump(
        {"name": "demo", "parts": [{"id": "a", "size": 3}, {"id": "b"}]}, sort_keys=False
    )


def test_a_missing_key_is_an_error_of_the_reader_s_class_at_its_mapping() -> None:
    data = load_yaml(TEXT, "demo.yaml", SceneError)
    with pytest.raises(SceneError, match=r"^demo\.yaml:5: .*needs the key 'size'"):
        data["parts"][1]["size"]
    assert data["parts"][1].get("size") is None


@pytest.mark.parametrize(
    ("text", "message", "line"),
    [("a: 1\nb: 2\na: 3\n", "'a' is given twice", 3), ("a: [1,\n", "not valid YAML", 2)],
)
def test_bad_documents_name_file_and_line(text: str, message: str, line: int) -> None:
    with pytest.raises(ParseError, match=message) as caught:
        load_yaml(text, "x.yaml", ParseError)
    assert (caught.value.path, caught.value.line) == ("x.yaml", line)


def test_tags_build_no_python_objects() -> None:
    with pytest.raises(NetConfigError, match="not valid YAML"):
        load_yaml("a: !!python/object/apply:os.system [echo hi]\n", "x.yaml", NetConfigError)


def test_composing_and_files(tmp_path: Path) -> None:
    assert compose_yaml(TEXT, "demo.yaml").start_mark.line == 0
    with pytest.raises(SceneError, match="empty scene"):
        compose_yaml("# nothing\n", "s.yaml", SceneError, empty="empty scene")
    with pytest.raises(RecordingError, match="cannot read the file"):
        load_yaml_file(tmp_path / "absent.yaml", RecordingError)


def test_every_reader_of_a_kille_file_reports_the_line(tmp_path: Path) -> None:
    from kille.backends.replay.intrinsics_file import INTRINSICS_FILE, read_intrinsics
    from kille.parser.lexicon import Lexicon

    (tmp_path / INTRINSICS_FILE).write_text("fx: 1\nfy: [2]\n")
    with pytest.raises(RecordingError) as recording:
        read_intrinsics(tmp_path)
    assert recording.value.line == 1
    lexicon = tmp_path / "lexicon.yaml"
    lexicon.write_text("version: 1\nverbs: {}\n")
    with pytest.raises(ParseError, match="unknown lexicon section") as parse:
        Lexicon.load(lexicon)
    assert parse.value.line == 2
    assert read_intrinsics(tmp_path / "nowhere") == KINECT_V1
