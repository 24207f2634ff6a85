"""The one YAML reader: every YAML file kille reads, with its file and line in every error.

Two ways to read, both with the safe loader (no Python object is ever built from a tag):

- :func:`compose_yaml` gives the node tree, for readers that walk it node by node (domains,
  scenes, scenarios);
- :func:`load_yaml` gives plain data whose mappings (:class:`YamlMap`) and lists
  (:class:`YamlList`) remember where they stand, so a reader that indexes a mapping with a key it
  lacks gets ``file:line: ... needs the key 'words'`` instead of a bare ``KeyError``, and can name
  the line of any key in its own errors (search config, net config, lexicon, intrinsics).

Errors are of the class the caller names (``DomainError``, ``SceneError``...), so each file
kind keeps its own error type.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from kille.errors import KilleError, yaml_place

SAFE_LOADER: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""The safe loader, libyaml's when PyYAML was built with it (same nodes and marks, faster)."""


def read_text(path: str | Path, error: type[KilleError] = KilleError) -> str:
    """A YAML file's text.

    Raises:
        KilleError: (of class ``error``) when the file cannot be read.
    """
    try:
        return Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as failure:
        raise error(f"cannot read the file: {failure}", path=path) from None


def compose_yaml(
    text: str,
    path: str | Path,
    error: type[KilleError] = KilleError,
    empty: str = "the file holds no YAML document",
) -> yaml.Node:
    """The root node of a YAML document; ``path`` names it in errors.

    Raises:
        KilleError: (of class ``error``) when the text is not YAML, or holds no document
            (with the message ``empty``).
    """
    try:
        node = yaml.compose(text, Loader=SAFE_LOADER)
    except yaml.YAMLError as failure:
        raise _syntax_error(failure, path, error) from None
    if node is None:
        raise error(empty, path=path, line=1, column=1)
    return node


def load_yaml(text: str, path: str | Path, error: type[KilleError] = KilleError) -> Any:
    """The document as plain data; mappings are :class:`YamlMap`, lists :class:`YamlList`.

    An empty document is None. A key given twice in one mapping is an error at its second place.

    Raises:
        KilleError: (of class ``error``) when the text is not YAML or repeats a key.
    """
    place = _Source(str(path), error)

    class Loader(SAFE_LOADER):  # type: ignore[valid-type,misc]
        """The safe loader building located containers for this document."""

    def mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> YamlMap:
        merges = any(key.tag == "tag:yaml.org,2002:merge" for key, _ in node.value)
        loader.flatten_mapping(node)
        located = YamlMap(place, node)
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if key in located and not merges:
                raise place.error(f"the key {key!r} is given twice", key_node)
            located[key] = loader.construct_object(value_node, deep=True)
            located.key_lines[key] = key_node.start_mark.line + 1
        return located

    def sequence(loader: yaml.SafeLoader, node: yaml.SequenceNode) -> YamlList:
        located = YamlList(loader.construct_sequence(node, deep=True))
        located.line, located.column = _position(node)
        return located

    Loader.add_constructor("tag:yaml.org,2002:map", mapping)
    Loader.add_constructor("tag:yaml.org,2002:seq", sequence)
    try:
        return yaml.load(text, Loader=Loader)  # noqa: S506 (a safe loader)
    except yaml.YAMLError as failure:
        raise _syntax_error(failure, path, error) from None


def load_yaml_file(path: str | Path, error: type[KilleError] = KilleError) -> Any:
    """:func:`load_yaml` of a file (its unreadability an error of class ``error`` too)."""
    return load_yaml(read_text(path, error), path, error)


class _Source:
    """The file a document came from and the error class its reader raises."""

    def __init__(self, path: str, error: type[KilleError]) -> None:
        self.path = path
        self.error_class = error

    def error(self, message: str, node: yaml.Node | None = None, line: int | None = None) -> Any:
        if node is not None:
            line, column = _position(node)
            return self.error_class(message, path=self.path, line=line, column=column)
        return self.error_class(message, path=self.path, line=line)


class YamlMap(dict[Any, Any]):
    """A mapping read from YAML that knows its file and line, and the line of each key.

    Indexing it with a key it lacks raises the reader's error class at the mapping's place.
    """

    def __init__(self, source: _Source, node: yaml.Node) -> None:
        super().__init__()
        self.source = source
        self.line, self.column = _position(node)
        self.key_lines: dict[Any, int] = {}

    @property
    def path(self) -> str:
        """The file it was read from."""
        return self.source.path

    def line_of(self, key: Any) -> int:
        """The line of ``key``, or of the mapping when the key is absent."""
        return self.key_lines.get(key, self.line)

    def error(self, message: str, key: Any = None) -> KilleError:
        """The reader's error at ``key`` (or at the mapping)."""
        error: KilleError = self.source.error(message, line=self.line_of(key))
        return error

    def __missing__(self, key: Any) -> Any:
        raise self.error(f"this mapping needs the key {key!r}")


class YamlList(list[Any]):
    """A list read from YAML that knows its line and column."""

    line: int = 0
    column: int = 0


def _position(node: yaml.Node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


def _syntax_error(failure: yaml.YAMLError, path: str | Path, error: type[KilleError]) -> KilleError:
    line, column = yaml_place(failure)
    problem = getattr(failure, "problem", None) or getattr(failure, "context", None)
    return error(f"not valid YAML: {problem or failure}", path=path, line=line, column=column)


for _dumper in {yaml.SafeDumper, getattr(yaml, "CSafeDumper", yaml.SafeDumper)}:
    # Data read here may be written back (a lexicon that learned a noun) as the plain data it is.
    _dumper.add_representer(YamlMap, yaml.representer.SafeRepresenter.represent_dict)
    _dumper.add_representer(YamlList, yaml.representer.SafeRepresenter.represent_list)
