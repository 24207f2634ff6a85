"""Comparing domains read from different files: the same domain, wherever it was written.

Two domains are the same when :func:`comparable` gives equal results: every :class:`Location`
is dropped, and so are the file path and the list of imported files (a converted domain has its
imports merged in).
"""

from __future__ import annotations

from dataclasses import fields, is_dataclass, replace
from typing import TypeVar

from kille.engine.domain import NOWHERE, Domain, Location

T = TypeVar("T")


def comparable(domain: Domain) -> Domain:
    """The domain without locations, path and imports."""
    stripped = _strip(domain)
    return replace(stripped, path=None, imports=())


def same_domain(first: Domain, second: Domain) -> bool:
    """Whether two domains declare the same thing (see :func:`comparable`)."""
    return comparable(first) == comparable(second)


def _strip(item: T) -> T:
    if isinstance(item, Location):
        return NOWHERE  # type: ignore[return-value]
    if isinstance(item, tuple):
        return tuple(_strip(element) for element in item)  # type: ignore[return-value]
    if is_dataclass(item) and not isinstance(item, type):
        changes = {f.name: _strip(getattr(item, f.name)) for f in fields(item)}
        return replace(item, **changes)
    return item
