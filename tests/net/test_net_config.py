"""Distributed-mode settings: safe defaults, YAML files, flags over files, clear errors."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from kille.errors import NetConfigError
from kille.net.config import NetConfig, load_net_config
from kille.net.session import zenoh_config
from kille.net.wire import WireFormat


def test_safe_defaults() -> None:
    config = NetConfig()
    settings = config.zenoh_json()
    assert json.loads(settings["listen/endpoints"]) == ["tcp/127.0.0.1:0"]
    assert json.loads(settings["connect/endpoints"]) == []
    assert settings["scouting/multicast/enabled"] == "false"
    assert json.loads(settings["connect/retry"])["period_max_ms"] == 1000
    assert settings["transport/shared_memory/enabled"] == "true"


def test_zenoh_accepts_the_configuration() -> None:
    config = zenoh_config(NetConfig(shared_memory=False, connect=("tcp/127.0.0.1:7447",)))
    assert json.loads(config.get_json("transport/shared_memory/enabled")) is False
    assert json.loads(config.get_json("scouting/multicast/enabled")) is False
    assert json.loads(config.get_json("connect"))["retry"]["period_max_ms"] == 1000


def test_yaml_file_then_flags(tmp_path: Path) -> None:
    path = tmp_path / "net.yaml"
    path.write_text(
        "connect: tcp/10.0.0.5:7447\ndomain_id: 3\ndistro: humble\nshared_memory: false\n"
    )
    config = load_net_config(path, {"mode": "peer"}, domain_id=None, distro="jazzy")
    assert config.connect == ("tcp/10.0.0.5:7447",)
    assert config.wire.domain_id == 3
    assert config.wire.distro == "jazzy"
    assert config.shared_memory is False


def test_defaults_sit_below_the_file(tmp_path: Path) -> None:
    path = tmp_path / "router.yaml"
    path.write_text("listen: [tcp/127.0.0.1:9000]\n")
    config = load_net_config(path, {"mode": "router", "listen": ["tcp/127.0.0.1:7447"]})
    assert config.listen == ("tcp/127.0.0.1:9000",)
    assert config.mode == "router"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("colour: red\n", "unknown setting"),
        ("domain_id: zero\n", "domain_id must be of type int"),
        ("distro: noetic\n", "unknown ROS 2 distro"),
        ("connect: [1, 2]\n", "connect must be an endpoint"),
        ("mode: client\n", "a client needs"),
        ("- a\n", "must be a mapping"),
        ("a: [\n", "not valid YAML"),
    ],
)
def test_bad_files_name_the_file(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(NetConfigError, match=message) as caught:
        load_net_config(path)
    assert caught.value.path == str(path)
    assert str(path) in str(caught.value)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(NetConfigError, match="cannot read"):
        load_net_config(tmp_path / "none.yaml")


def test_ros_environment_gives_domain_and_distro_defaults(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", "42")
    monkeypatch.setenv("ROS_DISTRO", "kilted")
    config = load_net_config()
    assert (config.wire.domain_id, config.wire.distro) == (42, "kilted")
    path = tmp_path / "net.yaml"
    path.write_text("domain_id: 3\n")
    assert load_net_config(path, distro="humble").wire == WireFormat(domain_id=3, distro="humble")
    monkeypatch.setenv("ROS_DISTRO", "noetic")  # not one kille speaks: its default
    assert load_net_config().wire.distro == "jazzy"


def test_transport_setting(tmp_path: Path) -> None:
    path = tmp_path / "net.yaml"
    path.write_text("transport: ros2\n")
    assert load_net_config(path).transport == "ros2"
    assert load_net_config().transport == "zenoh"
    path.write_text("transport: dds\n")
    with pytest.raises(NetConfigError, match="unknown transport 'dds'"):
        load_net_config(path)


def test_a_bare_config_honours_the_ros_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", "42")
    monkeypatch.setenv("ROS_DISTRO", "kilted")
    assert NetConfig().wire == WireFormat(domain_id=42, distro="kilted")
    monkeypatch.setenv("ROS_DOMAIN_ID", " ")  # empty: unset, as ROS 2 reads it
    monkeypatch.delenv("ROS_DISTRO")
    assert NetConfig().wire == WireFormat()
    monkeypatch.delenv("ROS_DOMAIN_ID")
    assert NetConfig().wire.domain_id == 0


@pytest.mark.parametrize("value", ["abc", "-1", "233", "4.5", "0x10"])
def test_an_invalid_ros_domain_id_is_refused(monkeypatch: pytest.MonkeyPatch, value: str) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", value)
    message = rf"ROS_DOMAIN_ID must be a whole number in 0\.\.232, got '{re.escape(value)}'"
    with pytest.raises(NetConfigError, match=message):
        NetConfig()
    with pytest.raises(NetConfigError, match=message):
        load_net_config()
    assert load_net_config(domain_id=7).wire.domain_id == 7  # the flag wins: not read
