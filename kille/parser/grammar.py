"""The packaged lark grammar (``grammar.lark``): its terminals and its LALR parser."""

from __future__ import annotations

from functools import cache
from importlib import resources

from lark import Lark

GRAMMAR_RESOURCE = "grammar.lark"


def grammar_text() -> str:
    """The grammar's source."""
    return resources.files("kille.parser").joinpath(GRAMMAR_RESOURCE).read_text("utf-8")


def declared_terminals(text: str) -> frozenset[str]:
    """The terminal names a grammar declares with ``%declare`` (the lexical categories)."""
    names: set[str] = set()
    for line in text.splitlines():
        if line.startswith("%declare"):
            names.update(line.split()[1:])
    return frozenset(names)


TERMINALS = declared_terminals(grammar_text())


@cache
def lalr_parser() -> Lark:
    """The LALR parser over lexical categories, built once per process."""
    return Lark(grammar_text(), parser="lalr", lexer="basic")
