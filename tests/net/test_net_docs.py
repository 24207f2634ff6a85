"""docs/distributed.md: its YAML settings load, its wire example prints what it says."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kille.net.config import load_net_config
from kille.net.wire import WireFormat

DOC = Path(__file__).resolve().parents[2] / "docs" / "distributed.md"


def yaml_blocks() -> list[str]:
    return re.findall(r"```yaml\n(.*?)```", DOC.read_text(encoding="utf-8"), re.DOTALL)


@pytest.mark.parametrize("number", range(len(yaml_blocks())))
def test_documented_settings_load(tmp_path: Path, number: int) -> None:
    path = tmp_path / "settings.yaml"
    path.write_text(yaml_blocks()[number], encoding="utf-8")
    config = load_net_config(path)
    assert config.connect and config.connect[0].startswith("tcp/192.168.1.20:7447")


def test_there_are_settings_examples() -> None:
    assert len(yaml_blocks()) == 2


def test_documented_wire_example() -> None:
    text = DOC.read_text(encoding="utf-8")
    wire = WireFormat(domain_id=0, distro="jazzy")
    key = wire.key("/kille/say", "std_msgs/msg/String")
    assert f"'{key[:50]}" in text
    image_key = wire.key("/kille/camera/rgb", "sensor_msgs/msg/Image")
    assert f"`{image_key}`" in text
    payload = wire.serialize(wire.types["std_msgs/msg/String"](data="hi"), "std_msgs/msg/String")
    assert repr(payload) in text
    assert wire.type_hash("vision_msgs/msg/Detection3DArray") in text
