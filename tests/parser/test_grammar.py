"""The packaged grammar: LALR without conflicts, terminals matching the lexicon."""

from __future__ import annotations

import logging

import pytest
from lark import Lark, logger

from kille.parser.grammar import TERMINALS, declared_terminals, grammar_text, lalr_parser
from kille.parser.lexicon import Lexicon


def test_grammar_builds_without_conflicts(caplog: pytest.LogCaptureFixture) -> None:
    logger.setLevel(logging.DEBUG)
    try:
        with caplog.at_level(logging.DEBUG, logger="lark"):
            Lark(grammar_text(), parser="lalr", lexer="basic", debug=True)
    finally:
        logger.setLevel(logging.WARNING)
    assert not [r for r in caplog.records if "conflict" in r.getMessage().lower()]


def test_every_lexicon_category_is_a_terminal() -> None:
    lexicon = Lexicon.default()
    categories = {
        entry.category
        for form in ["the", "red", "left", "on", "cup", "is", "pick up", "your"]
        for entry in lexicon.lookup(form)
    }
    assert categories <= TERMINALS


def test_declared_terminals_are_read_from_the_source() -> None:
    assert declared_terminals("%declare A B\n%declare C\nstart: A") == {"A", "B", "C"}
    assert {"DET", "NOUN", "PREP", "LOC"} <= TERMINALS


def test_parser_is_built_once() -> None:
    assert lalr_parser() is lalr_parser()
