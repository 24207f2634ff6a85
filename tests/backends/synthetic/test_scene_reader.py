from __future__ import annotations

import re
from pathlib import Path

import pytest

from kille.backends.synthetic import bundled_scenes, load_scene, parse_scene
from kille.errors import SceneError

DOC = Path(__file__).resolve().parents[3] / "docs" / "scenes.md"

MINIMAL = """\
objects:
  - id: cup-1
    category: cup
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    colour: [200, 30, 30]
"""
PAPER_CATEGORIES = (
    "apple", "banana", "teddy bear", "book", "cap", "car", "cup", "paint can", "shoe", "shoe-box"
)  # fmt: skip


def _yaml_blocks(text: str) -> list[str]:
    return re.findall(r"```yaml\n(.*?)```", text, flags=re.DOTALL)


def test_the_documented_example_loads() -> None:
    blocks = _yaml_blocks(DOC.read_text())
    assert blocks
    scene = parse_scene(blocks[0], DOC)
    assert [o.id for o in scene.objects] == ["cup-1", "book-1"]
    assert scene.objects[1].texture.palette[0] == (240, 240, 230)
    assert scene.objects[1].place is None


def test_defaults_fill_everything_but_objects() -> None:
    scene = parse_scene(MINIMAL)
    assert scene.camera.width == 640 and scene.sensor.min_range == 0.7
    assert scene.objects[0].texture.style == "plain"


def test_bundled_scenes_hold_the_ten_categories() -> None:
    assert {"tabletop", "small"} <= set(bundled_scenes())
    scene = load_scene("tabletop")
    categories = {o.category for o in scene.objects}
    assert categories == set(PAPER_CATEGORIES)
    for category in categories:
        instances = [o for o in scene.objects if o.category == category]
        assert len(instances) >= 2
        assert len({o.texture.style for o in instances}) == 1
        assert len({o.texture.seed for o in instances}) == len(instances)


@pytest.mark.parametrize(
    ("replace", "by", "line", "pattern"),
    [
        ("shape: cylinder", "shape: cone", 4, r"objects\[0\]\.shape: unknown shape 'cone'"),
        (
            "size: [0.08, 0.08, 0.1]",
            "size: [0.08, 0.1]",
            5,
            r"objects\[0\]\.size: expected a list of 3",
        ),
        ("colour: [200, 30, 30]", "colour: [200, 30, 300]", 6, r"objects\[0\]\.colour\[2\]: 300"),
        ("category: cup", "kind: cup", 3, r"objects\[0\]\.kind: unknown key"),
        ("category: cup", "category: [cup]", 3, r"objects\[0\]\.category: expected a string"),
    ],
)
def test_errors_name_file_line_and_key(
    tmp_path: Path, replace: str, by: str, line: int, pattern: str
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(MINIMAL.replace(replace, by))
    with pytest.raises(SceneError, match=pattern) as caught:
        load_scene(path)
    assert caught.value.path == str(path)
    assert caught.value.line == line
    assert str(caught.value).startswith(f"{path}:{line}:")


def test_missing_required_key_is_reported_on_its_mapping(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(MINIMAL.replace("    colour: [200, 30, 30]\n", ""))
    with pytest.raises(
        SceneError, match=r"objects\[0\]: missing required key\(s\): colour"
    ) as caught:
        load_scene(path)
    assert caught.value.line == 2


def test_broken_yaml_and_empty_files_are_scene_errors(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("objects: [\n  - id: x\n")
    with pytest.raises(SceneError, match="not valid YAML") as caught:
        load_scene(path)
    assert caught.value.path == str(path) and caught.value.line is not None
    path.write_text("")
    with pytest.raises(SceneError, match="empty"):
        load_scene(path)


def test_semantic_checks() -> None:
    twice = MINIMAL + MINIMAL.split("\n", 1)[1]
    with pytest.raises(SceneError, match="'cup-1' is used twice"):
        parse_scene(twice)
    off_table = MINIMAL + "    place: {x: 3.0, y: 1.5}\n"
    with pytest.raises(SceneError, match="not on the table"):
        parse_scene(off_table)
    with pytest.raises(SceneError, match="unknown scene version"):
        parse_scene("version: 9\n" + MINIMAL)
    with pytest.raises(SceneError, match="unknown texture style 'zebra'"):
        parse_scene(MINIMAL + "    texture: {style: zebra}\n")
    with pytest.raises(SceneError, match="three equal extents"):
        parse_scene(MINIMAL.replace("cylinder", "sphere"))


def test_python_tags_are_never_constructed() -> None:
    text = MINIMAL.replace("category: cup", "category: !!python/object/apply:os.system [echo hi]")
    with pytest.raises(SceneError, match="expected a string"):
        parse_scene(text)
