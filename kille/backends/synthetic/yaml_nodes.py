"""Typed reading of YAML nodes that keeps their place in the file for error messages.

The scene reader walks the node tree of :func:`yaml.compose` (no Python objects are ever built
from tags), so every error names the file, the line and column, and the key involved.
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml

from kille.errors import SceneError
from kille.yaml_reader import compose_yaml

_TRUE = {"true", "yes", "on"}
_FALSE = {"false", "no", "off"}


class NodeReader:
    """A YAML node with the file it came from and its key path (``objects[2].size``).

    Args:
        node: The YAML node.
        path: The file (or a name for text that has none).
        key: The dotted key path of the node in the document.
    """

    def __init__(self, node: yaml.Node, path: str | Path, key: str = "") -> None:
        self.node = node
        self.path = path
        self.key = key

    @classmethod
    def from_text(cls, text: str, path: str | Path) -> NodeReader:
        """Compose a YAML document into nodes.

        Raises:
            SceneError: The text is not YAML or is empty.
        """
        return cls(compose_yaml(text, path, SceneError, empty="the scene file is empty"), path)

    def error(self, message: str) -> SceneError:
        """A SceneError at this node, naming its key."""
        mark = self.node.start_mark
        where = f"{self.key}: " if self.key else ""
        return SceneError(
            where + message, path=self.path, line=mark.line + 1, column=mark.column + 1
        )

    def _child(self, node: yaml.Node, key: str) -> NodeReader:
        return NodeReader(node, self.path, key)

    def mapping(
        self, allowed: set[str], required: frozenset[str] = frozenset()
    ) -> dict[str, NodeReader]:
        """The node as a mapping of known keys.

        Raises:
            SceneError: Not a mapping, an unknown or repeated key, or a required key missing.
        """
        if not isinstance(self.node, yaml.MappingNode):
            raise self.error("expected a mapping")
        entries: dict[str, NodeReader] = {}
        for key_node, value_node in self.node.value:
            name = str(key_node.value)
            key = f"{self.key}.{name}" if self.key else name
            child = self._child(value_node, key)
            if name not in allowed:
                known = ", ".join(sorted(allowed))
                raise self._child(key_node, key).error(f"unknown key (known here: {known})")
            if name in entries:
                raise self._child(key_node, key).error("key given twice")
            entries[name] = child
        missing = sorted(required - entries.keys())
        if missing:
            raise self.error(f"missing required key(s): {', '.join(missing)}")
        return entries

    def sequence(self) -> list[NodeReader]:
        """The node as a list of items."""
        if not isinstance(self.node, yaml.SequenceNode):
            raise self.error("expected a list")
        return [
            self._child(item, f"{self.key}[{index}]") for index, item in enumerate(self.node.value)
        ]

    def _scalar(self, kind: str) -> str:
        if not isinstance(self.node, yaml.ScalarNode):
            raise self.error(f"expected {kind}")
        return str(self.node.value)

    def string(self) -> str:
        """The node as a non-empty string."""
        value = self._scalar("a string").strip()
        if not value:
            raise self.error("expected a non-empty string")
        return value

    def number(self, low: float = -math.inf, high: float = math.inf) -> float:
        """The node as a finite number within ``[low, high]``."""
        text = self._scalar("a number")
        try:
            value = float(text)
        except ValueError:
            raise self.error(f"expected a number, got {text!r}") from None
        if not math.isfinite(value) or not low <= value <= high:
            raise self.error(f"{text} is out of range [{low}, {high}]")
        return value

    def integer(self, low: int = 0, high: int = 2**31 - 1) -> int:
        """The node as an integer within ``[low, high]``."""
        text = self._scalar("an integer")
        try:
            value = int(text)
        except ValueError:
            raise self.error(f"expected an integer, got {text!r}") from None
        if not low <= value <= high:
            raise self.error(f"{value} is out of range [{low}, {high}]")
        return value

    def boolean(self) -> bool:
        """The node as true/false (yes/no, on/off)."""
        text = self._scalar("true or false").lower()
        if text in _TRUE:
            return True
        if text in _FALSE:
            return False
        raise self.error(f"expected true or false, got {text!r}")

    def vector(
        self, length: int, low: float = -math.inf, high: float = math.inf
    ) -> tuple[float, ...]:
        """The node as a list of exactly ``length`` numbers."""
        items = self.sequence()
        if len(items) != length:
            raise self.error(f"expected a list of {length} numbers, got {len(items)}")
        return tuple(item.number(low, high) for item in items)

    def colour(self) -> tuple[int, int, int]:
        """The node as an RGB colour: three integers 0-255."""
        red, green, blue = self.vector(3, 0, 255)
        return (round(red), round(green), round(blue))
