"""Bounds on a composed YAML document, checked before anything reads it.

:func:`yaml.compose` shares the node of an anchor among its aliases, so a 600-byte file of nested
aliases stands for a billion nodes (an alias bomb) and ``&r [a, *r]`` for an endless one; readers
that walk the tree would then run out of memory, time or stack. :func:`node_problem` walks the
document as a reader would (aliases expanded) without recursion, and stops at the first node past
the limits; :func:`compose` and :func:`safe_load` are PyYAML's with that check, raising a
:class:`YamlLimitError` (a ``yaml.MarkedYAMLError``, so readers report it as any YAML error, with
its line). This module imports nothing of kille's: every reader of YAML may use it.
"""

from __future__ import annotations

from typing import Any

import yaml

SAFE_LOADER: type[yaml.SafeLoader] = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""The safe loader, libyaml's when PyYAML was built with it (same nodes and marks, faster)."""

MAX_NODES = 200_000
"""Nodes a document may expand to (kille's largest domain has about 5,000)."""
MAX_DEPTH = 100
"""Levels of nesting a document may have."""
MAX_SCALAR = 100_000
"""Characters one value may have."""


def node_problem(
    root: yaml.Node,
    max_nodes: int = MAX_NODES,
    max_depth: int = MAX_DEPTH,
    max_scalar: int = MAX_SCALAR,
) -> tuple[str, yaml.Mark] | None:
    """What makes ``root`` too large or endless, and where; None when it is within the limits."""
    stack: list[tuple[yaml.Node, int, bool]] = [(root, 1, False)]
    open_nodes: set[int] = set()
    visits = 0
    while stack:
        node, depth, leaving = stack.pop()
        if leaving:
            open_nodes.discard(id(node))
            continue
        visits += 1
        if visits > max_nodes:
            problem = f"the document expands to more than {max_nodes:,} nodes (aliases?)"
            return problem, node.start_mark
        if depth > max_depth:
            return f"the document is nested more than {max_depth} levels deep", node.start_mark
        if isinstance(node, yaml.ScalarNode):
            if len(node.value) > max_scalar:
                return f"a value longer than {max_scalar:,} characters", node.start_mark
            continue
        if id(node) in open_nodes:
            return "an alias refers to a node that contains it (a recursive alias)", node.start_mark
        open_nodes.add(id(node))
        stack.append((node, depth, True))
        children = (
            [part for pair in node.value for part in pair]
            if isinstance(node, yaml.MappingNode)
            else list(node.value)
        )
        stack.extend((child, depth + 1, False) for child in reversed(children))
    return None


class YamlLimitError(yaml.MarkedYAMLError):
    """A document past the limits (or nested too deeply for the parser)."""


def compose(text: str, loader: type[yaml.SafeLoader] = SAFE_LOADER) -> yaml.Node | None:
    """The document's root node (None when empty), checked.

    Raises:
        yaml.YAMLError: The text is not YAML, or is past the limits (:class:`YamlLimitError`).
    """
    instance = loader(text)
    try:
        return _checked(_root(instance))
    finally:
        instance.dispose()


def safe_load(text: str, loader: type[yaml.SafeLoader] = SAFE_LOADER) -> Any:
    """``yaml.safe_load``, the document checked before any Python object is built.

    Raises:
        yaml.YAMLError: The text is not YAML, or is past the limits (:class:`YamlLimitError`).
    """
    instance = loader(text)
    try:
        node = _checked(_root(instance))
        return None if node is None else instance.construct_document(node)
    finally:
        instance.dispose()


def _root(instance: yaml.SafeLoader) -> yaml.Node | None:
    try:
        return instance.get_single_node()
    except RecursionError:
        mark = instance.get_mark() if hasattr(instance, "get_mark") else None
        problem = "the document is nested too deeply"
        raise YamlLimitError(problem=problem, problem_mark=mark) from None


def _checked(node: yaml.Node | None) -> yaml.Node | None:
    if node is None:
        return None
    problem = node_problem(node)
    if problem is not None:
        raise YamlLimitError(problem=problem[0], problem_mark=problem[1])
    return node
