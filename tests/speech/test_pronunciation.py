"""Pronunciations from the CMU dictionary, espeak-ng's phonemes for invented words."""

from __future__ import annotations

import pytest

from kille.errors import SpeechError
from kille.speech.pronunciation import Pronouncer
from kille.speech.recogniser import pronounce

MODEL_PHONES = set(
    "AA AE AH AO AW AY B CH D DH EH ER EY F G HH IH IY JH K L M N NG OW OY P R S SH T TH UH UW"
    " V W Y Z ZH".split()
)


@pytest.fixture(scope="module")
def pronouncer() -> Pronouncer:
    return Pronouncer()


def test_dictionary_words(pronouncer: Pronouncer) -> None:
    assert pronouncer.pronounce("cup") == ("K AH P",)
    assert "T AH M EY T OW" in pronouncer.pronounce("Tomato")  # variants kept, case ignored


@pytest.mark.parametrize(
    "word", ["zorp", "blicket", "gazzer", "wug", "fendle", "plimbo", "quorbel"]
)
def test_invented_words_get_phones_of_the_model(pronouncer: Pronouncer, word: str) -> None:
    assert not pronouncer.known(word)
    (phones,) = pronouncer.pronounce(word)
    assert phones.split() and set(phones.split()) <= MODEL_PHONES
    assert phones.split()[0][0] == word[0].upper() or word[0] in "gq"  # it starts as spelt


def test_hyphenated_words_join_their_parts(pronouncer: Pronouncer) -> None:
    assert pronounce(pronouncer, "shoe-box") == ("SH UW B AA K S",)


def test_without_espeak_an_unknown_word_is_a_clear_error() -> None:
    pronouncer = Pronouncer(espeak=None)
    with pytest.raises(SpeechError, match="cannot pronounce 'zorp'.*recogniser will not hear it"):
        pronouncer.pronounce("zorp")
