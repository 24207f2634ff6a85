"""Shared speech fixtures: a recogniser with kille's language model, built once per module."""

from __future__ import annotations

import pytest

from kille.parser.lexicon import Lexicon
from kille.speech.lexicon_recogniser import LexiconRecogniser
from kille.speech.recogniser import SphinxRecogniser


@pytest.fixture(scope="session")
def kille_recogniser() -> SphinxRecogniser:
    """PocketSphinx with kille's language model of the packaged lexicon."""
    return LexiconRecogniser().recogniser(Lexicon.default())


@pytest.fixture(scope="session")
def open_recogniser() -> SphinxRecogniser:
    """kille's language model with WordNet's nouns in the teaching sentences."""
    return LexiconRecogniser(open_nouns=True).recogniser(Lexicon.default())
