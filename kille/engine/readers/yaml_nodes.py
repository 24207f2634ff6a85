"""Typed reading of YAML nodes that keeps their place for error messages.

Domain files are composed into nodes (:func:`yaml.compose` with the safe loader): no Python
object is ever built from a tag. Each node knows its file, line and column and the rule it is in.
Scalars are read as domain-file text: ``true``/``false`` for booleans, numbers in canonical form
(``1.0`` is ``1``), ``None`` for null, strings as written.
"""

from __future__ import annotations

from collections.abc import Collection
from pathlib import Path

import yaml
from yaml.constructor import SafeConstructor

from kille.engine.readers.validation import Where
from kille.engine.values import format_number
from kille.errors import DomainError
from kille.yaml_reader import compose_yaml, read_text

_CORE = "tag:yaml.org,2002:"
_TEXT_TAGS = {_CORE + name for name in ("str", "timestamp", "value", "merge", "binary")}
_CONSTRUCTOR = SafeConstructor()


def compose_file(path: Path) -> YamlNode:
    """The root node of a YAML file.

    Raises:
        DomainError: when the file cannot be read, is not YAML, or is empty.
    """
    return compose_text(read_text(path, DomainError), str(path))


def compose_text(text: str, path: str) -> YamlNode:
    """The root node of a YAML document; ``path`` names it in errors.

    Raises:
        DomainError: when the text is not YAML or holds no document.
    """
    return YamlNode(compose_yaml(text, path, DomainError), path)


def scalar_text(node: yaml.ScalarNode) -> str | None:
    """A scalar node as domain-file text (None for a YAML null).

    Raises:
        ValueError: for a tag kille does not read (``!!python/...`` and the like).
    """
    tag = node.tag
    if tag == _CORE + "null":
        return None
    if tag == _CORE + "bool":
        return "true" if _CONSTRUCTOR.construct_yaml_bool(node) else "false"
    if tag == _CORE + "int":
        return format_number(float(_CONSTRUCTOR.construct_yaml_int(node)))
    if tag == _CORE + "float":
        return format_number(_CONSTRUCTOR.construct_yaml_float(node))
    if tag in _TEXT_TAGS:
        return str(node.value)
    raise ValueError(f"unsupported YAML tag '{tag}'")


class YamlNode:
    """A YAML node with its file and the rule it belongs to.

    Args:
        node: The composed node.
        path: The file it comes from.
        rule: The id of the enclosing rule, if any.
    """

    def __init__(self, node: yaml.Node, path: str, rule: str | None = None) -> None:
        self.node = node
        self.path = path
        self.rule = rule

    @property
    def where(self) -> Where:
        """The node's file, line, column (1-based) and rule."""
        mark = self.node.start_mark
        return Where(self.path, mark.line + 1, mark.column + 1, self.rule)

    def in_rule(self, rule: str) -> YamlNode:
        """The same node, inside ``rule``."""
        return YamlNode(self.node, self.path, rule)

    def error(self, message: str) -> DomainError:
        """A :class:`DomainError` at this node."""
        return self.where.error(message)

    def _wrap(self, node: yaml.Node) -> YamlNode:
        return YamlNode(node, self.path, self.rule)

    @property
    def is_mapping(self) -> bool:
        """Whether the node is a mapping."""
        return isinstance(self.node, yaml.MappingNode)

    @property
    def is_sequence(self) -> bool:
        """Whether the node is a sequence."""
        return isinstance(self.node, yaml.SequenceNode)

    def entries(self, what: str) -> list[tuple[str, YamlNode, YamlNode]]:
        """The (key text, key node, value node) entries of a mapping.

        Raises:
            DomainError: when the node is not a mapping, or a key is not text or repeated.
        """
        if not self.is_mapping:
            raise self.error(f"{what} must be a mapping")
        entries: list[tuple[str, YamlNode, YamlNode]] = []
        seen: set[str] = set()
        for key_node, value_node in self.node.value:
            key = self._wrap(key_node)
            name = key.text(f"a key of {what}")
            if name is None:
                raise key.error(f"a key of {what} cannot be null")
            if name in seen:
                raise key.error(f"key '{name}' appears twice in {what}")
            seen.add(name)
            entries.append((name, key, self._wrap(value_node)))
        return entries

    def mapping(
        self, what: str, allowed: Collection[str], required: Collection[str] = ()
    ) -> dict[str, YamlNode]:
        """A mapping with known keys, by key.

        Raises:
            DomainError: at an unknown key, or at the mapping when a required key is missing.
        """
        found: dict[str, YamlNode] = {}
        for name, key, value in self.entries(what):
            if name not in allowed:
                known = ", ".join(allowed)
                raise key.error(f"unknown key '{name}' in {what} (known: {known})")
            found[name] = value
        for name in required:
            if name not in found:
                raise self.error(f"{what} needs the key '{name}'")
        return found

    def sequence(self, what: str) -> list[YamlNode]:
        """The items of a sequence.

        Raises:
            DomainError: when the node is not a sequence.
        """
        if not self.is_sequence:
            raise self.error(f"{what} must be a list")
        return [self._wrap(item) for item in self.node.value]

    def one_or_many(self) -> list[YamlNode]:
        """The items of a sequence, or the node itself."""
        return self.sequence("") if self.is_sequence else [self]

    def text(self, what: str) -> str | None:
        """The scalar's text (None for null).

        Raises:
            DomainError: when the node is not a scalar or has an unsupported tag.
        """
        if not isinstance(self.node, yaml.ScalarNode):
            raise self.error(f"{what} must be a single value, not a list or mapping")
        try:
            return scalar_text(self.node)
        except ValueError as error:
            raise self.error(str(error)) from None

    def string(self, what: str) -> str:
        """Non-empty scalar text.

        Raises:
            DomainError: when the node is not a scalar, or is null or empty.
        """
        text = self.text(what)
        if text is None or not text.strip():
            raise self.error(f"{what} must not be empty")
        return text.strip()

    def number(self, what: str) -> float:
        """A number.

        Raises:
            DomainError: when the node is not a number.
        """
        tag = self.node.tag
        if tag not in (_CORE + "int", _CORE + "float"):
            raise self.error(f"{what} must be a number")
        return float(self.string(what))

    def integer(self, what: str) -> int:
        """An integer.

        Raises:
            DomainError: when the node is not an integer.
        """
        if self.node.tag != _CORE + "int":
            raise self.error(f"{what} must be an integer")
        return int(float(self.string(what)))

    def boolean(self, what: str) -> bool:
        """A boolean.

        Raises:
            DomainError: when the node is not true or false.
        """
        if self.node.tag != _CORE + "bool":
            raise self.error(f"{what} must be true or false")
        return self.string(what) == "true"
