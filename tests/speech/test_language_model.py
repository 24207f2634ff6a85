"""kille's language model: every word of the lexicon, taught nouns included, as ARPA text."""

from __future__ import annotations

import re

import pytest

from kille.errors import SpeechError
from kille.parser.lexicon import Lexicon
from kille.speech.language_model import arpa_model, normalise, sentences, vocabulary_of


def unigrams(arpa: str) -> set[str]:
    section = arpa.split("\\1-grams:")[1].split("\\2-grams:")[0]
    return {line.split()[1] for line in section.strip().splitlines()}


def test_the_model_holds_the_lexicon() -> None:
    vocabulary = vocabulary_of(Lexicon.default())
    lines = sentences(vocabulary)
    words = unigrams(arpa_model(lines))
    assert vocabulary.words() <= words
    assert {"what", "is", "this", "forget", "said", "correct", "yes", "no", "pick", "up"} <= words
    assert "True" not in words and "False" not in words
    assert all(re.fullmatch(r"[a-z' -]+", line) for line in lines)


def test_a_taught_noun_enters_every_noun_template() -> None:
    lexicon = Lexicon.default()
    lexicon.add_noun("zorp")
    lines = sentences(vocabulary_of(lexicon))
    assert "this is a zorp" in lines and "where is the zorp" in lines
    assert any("zorps" in line for line in lines)
    assert "zorp" in unigrams(arpa_model(lines))


def test_sentences_are_reproducible_and_extra_ones_kept() -> None:
    vocabulary = vocabulary_of(Lexicon.default())
    assert sentences(vocabulary, seed=1) == sentences(vocabulary, seed=1)
    assert "hello robot" in sentences(vocabulary, ["Hello, robot!"])


def test_normalise_reads_as_the_recogniser_writes() -> None:
    assert normalise("What's this? It's a Shoe-Box.") == "what is this it is a shoe-box"


def test_no_sentences_no_model() -> None:
    with pytest.raises(SpeechError, match="at least one sentence"):
        arpa_model(["", "  "])
