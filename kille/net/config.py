"""Settings of one distributed-mode process: Zenoh endpoints and the ROS 2 world it speaks to.

Read from flags or from a YAML file (``docs/distributed.md``)::

    transport: zenoh                 # zenoh (default) or ros2 (rclpy, ROS 2's middleware)
    mode: peer                       # peer (default), client or router
    listen: [tcp/127.0.0.1:0]        # default: loopback only, any free port
    connect: [tcp/10.0.0.5:7447]     # default: none; other machines only through these
    shared_memory: true              # between processes on one host (payloads above 3 KB)
    retry_period_max_ms: 1000        # reconnect back-off ceiling
    domain_id: 0                     # default: $ROS_DOMAIN_ID, else 0
    distro: jazzy                    # humble, jazzy, kilted, rolling (default: $ROS_DISTRO)
    key_style: rmw_zenoh             # or ros2dds (zenoh-bridge-ros2dds)
    bridge_namespace: ""             # ros2dds only

Safe defaults: listening on loopback only, multicast scouting off, connections only to the
endpoints the user names.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from kille.errors import KilleError, NetConfigError
from kille.net.choices import DISTRO_NAMES, KEY_STYLES, MODES, TRANSPORTS, Mode, Transport
from kille.net.wire import MAX_DOMAIN_ID, WireFormat
from kille.yaml_reader import YamlMap, load_yaml

LOOPBACK_ANY_PORT = "tcp/127.0.0.1:0"
TX_QUEUE_BATCHES = 16
"""Batches Zenoh queues per link for data samples (its maximum)."""


DOMAIN_VARIABLE = "ROS_DOMAIN_ID"
DISTRO_VARIABLE = "ROS_DISTRO"


def ros_environment() -> dict[str, Any]:
    """The domain id and distro ROS 2's environment gives (:func:`environment_domain_id`,
    :func:`environment_distro`), those it gives.

    Raises:
        NetConfigError: ``ROS_DOMAIN_ID`` is set and not valid.
    """
    settings = {"domain_id": environment_domain_id(), "distro": environment_distro()}
    return {key: value for key, value in settings.items() if value is not None}


def environment_domain_id() -> int | None:
    """``ROS_DOMAIN_ID`` when set and not empty (ROS 2 takes an empty one for unset).

    Raises:
        NetConfigError: It is not a whole number in 0..232.
    """
    domain = os.environ.get(DOMAIN_VARIABLE, "").strip()
    if not domain:
        return None
    if not domain.isdigit() or int(domain) > MAX_DOMAIN_ID:
        raise NetConfigError(
            f"{DOMAIN_VARIABLE} must be a whole number in 0..{MAX_DOMAIN_ID}, got {domain!r}"
        )
    return int(domain)


def environment_distro() -> str | None:
    """``ROS_DISTRO`` when it names a distro kille speaks (another one: None, kille's default)."""
    distro = os.environ.get(DISTRO_VARIABLE)
    return distro if distro in DISTRO_NAMES else None


def _environment_wire() -> WireFormat:
    return WireFormat(**ros_environment())


@dataclass(frozen=True)
class NetConfig:
    """How one process joins the network.

    Attributes:
        transport: ``zenoh`` (default: rmw_zenoh's layout, no ROS needed) or ``ros2`` (rclpy on
            ROS 2's default middleware; the Zenoh settings do not apply).
        mode: ``peer`` (default), ``client`` (needs a router) or ``router``.
        listen: Endpoints to listen on.
        connect: Endpoints to connect to (routers or peers); nothing else is contacted.
        shared_memory: Zenoh shared memory between processes on one host.
        retry_period_max_ms: Ceiling of the reconnect back-off, in milliseconds.
        wire: Domain id, distro and key style of the messages (default: the domain id and
            distro of :func:`ros_environment`).
    """

    transport: Transport = "zenoh"
    mode: Mode = "peer"
    listen: tuple[str, ...] = (LOOPBACK_ANY_PORT,)
    connect: tuple[str, ...] = ()
    shared_memory: bool = True
    retry_period_max_ms: int = 1000
    wire: WireFormat = field(default_factory=_environment_wire)

    def __post_init__(self) -> None:
        if self.transport not in TRANSPORTS:
            raise NetConfigError(
                f"unknown transport {self.transport!r}; known: {', '.join(TRANSPORTS)}"
            )
        if self.mode not in MODES:
            raise NetConfigError(f"unknown mode {self.mode!r}; known: {', '.join(MODES)}")
        if self.retry_period_max_ms < 1:
            raise NetConfigError(
                f"retry_period_max_ms must be positive, got {self.retry_period_max_ms}"
            )
        if self.mode == "client" and not self.connect:
            raise NetConfigError("a client needs at least one endpoint to connect to")

    def zenoh_json(self) -> dict[str, str]:
        """The Zenoh configuration as ``insert_json5`` pairs (path → JSON value)."""
        retry_init = min(self.retry_period_max_ms, 250)
        return {
            "mode": json.dumps(self.mode),
            "listen/endpoints": json.dumps(list(self.listen)),
            "connect/endpoints": json.dumps(list(self.connect)),
            "connect/retry": json.dumps(
                {
                    "period_init_ms": retry_init,
                    "period_max_ms": self.retry_period_max_ms,
                    "period_increase_factor": 2,
                }
            ),
            "scouting/multicast/enabled": "false",
            "timestamping/enabled": "true",
            "transport/shared_memory/enabled": json.dumps(self.shared_memory),
            # A 2 MB frame is 32 batches of 64 KB; Zenoh's default queue of 2 batches makes
            # the publisher wait on the socket batch by batch (4 ms a frame on loopback TCP,
            # 2 ms with 16, the most Zenoh allows).
            "transport/link/tx/queue/size/data": str(TX_QUEUE_BATCHES),
        }


_WIRE_KEYS = ("domain_id", "distro", "key_style", "bridge_namespace")
_LIST_KEYS = ("listen", "connect")


def load_net_config(
    path: Path | None = None, defaults: dict[str, Any] | None = None, **overrides: Any
) -> NetConfig:
    """Settings: ``defaults``, then a YAML file (optional), then ``overrides`` (flags; ``None``
    means unset); a domain id or distro none of them gives comes from :func:`ros_environment`.

    Raises:
        NetConfigError: The file is missing, not YAML, or holds an unknown or ill-typed setting
            (the message names the file); or ``ROS_DOMAIN_ID`` is needed and not valid.
    """
    document = dict(defaults or {})
    document.update(_read_yaml(path) if path is not None else {})
    document.update({key: value for key, value in overrides.items() if value is not None})
    if "domain_id" not in document and (domain := environment_domain_id()) is not None:
        document["domain_id"] = domain
    if "distro" not in document and (distro := environment_distro()) is not None:
        document["distro"] = distro
    try:
        return _config_from(document)
    except NetConfigError as error:
        raise NetConfigError(str(error), path=path) from None


def _read_yaml(path: Path) -> dict[str, Any]:
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise NetConfigError(f"cannot read the settings: {error.strerror}", path=path) from None
    document = load_yaml(text, path, NetConfigError)
    if document is None:
        return {}
    if not isinstance(document, YamlMap):
        raise NetConfigError("the settings must be a mapping", path=path, line=1)
    return dict(document)


def _config_from(document: dict[str, Any]) -> NetConfig:
    known = {f.name for f in fields(NetConfig)} - {"wire"} | set(_WIRE_KEYS)
    unknown = sorted(set(document) - known)
    if unknown:
        raise NetConfigError(f"unknown setting(s) {', '.join(unknown)}; known: {sorted(known)}")
    wire_settings = {key: document.pop(key) for key in _WIRE_KEYS if key in document}
    for key in _LIST_KEYS:
        if key in document:
            document[key] = _endpoints(document[key], key)
    _check_types(document, wire_settings)
    try:
        return NetConfig(wire=WireFormat(**wire_settings), **document)
    except KilleError as error:
        raise NetConfigError(str(error)) from None


def _endpoints(value: Any, key: str) -> tuple[str, ...]:
    items = [value] if isinstance(value, str) else value
    if not isinstance(items, list | tuple) or not all(isinstance(item, str) for item in items):
        raise NetConfigError(f"{key} must be an endpoint or a list of endpoints, got {value!r}")
    return tuple(items)


def _check_types(document: dict[str, Any], wire_settings: dict[str, Any]) -> None:
    expected: dict[str, type | tuple[type, ...]] = {
        "transport": str,
        "mode": str,
        "shared_memory": bool,
        "retry_period_max_ms": int,
        "domain_id": int,
        "distro": str,
        "key_style": str,
        "bridge_namespace": str,
    }
    for key, value in {**document, **wire_settings}.items():
        kind = expected.get(key)
        if kind is None:
            continue
        if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
            raise NetConfigError(f"{key} must be of type {_type_name(kind)}, got {value!r}")
    style = wire_settings.get("key_style")
    if style is not None and style not in KEY_STYLES:
        raise NetConfigError(f"unknown key style {style!r}; known: {', '.join(KEY_STYLES)}")


def _type_name(kind: type | tuple[type, ...]) -> str:
    return kind.__name__ if isinstance(kind, type) else "/".join(k.__name__ for k in kind)
