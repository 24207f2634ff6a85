"""Fixtures for the parser tests."""

from __future__ import annotations

import pytest

from kille.parser.incremental import IncrementalParser
from kille.parser.lexicon import Lexicon


@pytest.fixture
def parser() -> IncrementalParser:
    """A parser with a fresh copy of the packaged lexicon."""
    return IncrementalParser(Lexicon.default())
