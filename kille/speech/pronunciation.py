"""Pronunciations: PocketSphinx's CMU dictionary, and espeak-ng's phonemes for words it lacks.

A word the dictionary does not hold (a noun the tutor invents, "zorp") is given to espeak-ng
(``espeak-ng -q --ipa``), whose IPA phonemes map to the acoustic model's ARPAbet set. A word
neither can pronounce is a :class:`~kille.errors.SpeechError` that says so.
"""

from __future__ import annotations

import functools
import re
import shutil
import subprocess
from pathlib import Path

from kille.errors import SpeechError

IPA_TO_ARPABET = {
    "p": "P", "b": "B", "t": "T", "d": "D", "k": "K", "ɡ": "G", "g": "G", "tʃ": "CH",
    "dʒ": "JH", "f": "F", "v": "V", "θ": "TH", "ð": "DH", "s": "S", "z": "Z", "ʃ": "SH",
    "ʒ": "ZH", "h": "HH", "m": "M", "n": "N", "ŋ": "NG", "l": "L", "ɹ": "R", "r": "R",
    "w": "W", "j": "Y", "ɾ": "D", "ʔ": "T", "x": "HH", "n̩": "AH N", "l̩": "AH L",
    "i": "IY", "ɪ": "IH", "e": "EY", "eɪ": "EY", "ɛ": "EH", "æ": "AE", "a": "AE",
    "ɑ": "AA", "ɒ": "AA", "ɔ": "AO", "o": "OW", "oʊ": "OW", "əʊ": "OW", "ʊ": "UH",
    "u": "UW", "ʌ": "AH", "ə": "AH", "ɐ": "AH", "ᵻ": "IH", "ɚ": "ER", "ɜ": "ER",
    "aɪ": "AY", "aʊ": "AW", "ɔɪ": "OY", "ɛɹ": "EH R", "ɪɹ": "IH R", "ʊɹ": "UH R",
    "oɹ": "AO R", "ɔɹ": "AO R", "ɑɹ": "AA R", "aɪɚ": "AY ER", "aɪə": "AY AH",
    "iə": "IY AH", "ɪə": "IH AH", "ʊə": "UH AH", "eə": "EH AH", "aɪʊ": "AY UH",
}  # fmt: skip
"""espeak-ng's US English phonemes (length and stress marks removed) in the model's ARPAbet."""

REDUCED = {"UH": "AH"}
"""Vowels fluent (and synthesised) speech often reduces: each pronunciation with one gets a
variant with it reduced (festival's HTS voice says "book" nearer B AH K than B UH K, which the
acoustic model otherwise hears as "mug")."""

_MARKS = re.compile("[ˈˌːˑ\u200d\u0361-]")


def cmu_dictionary() -> Path:
    """The pronouncing dictionary shipped with the PocketSphinx wheel."""
    return Path(_model_path()) / "en-us" / "cmudict-en-us.dict"


def _model_path() -> str:
    try:
        import pocketsphinx
    except ImportError:
        raise SpeechError("speech needs PocketSphinx: pip install 'kille[speech]'") from None
    return str(pocketsphinx.get_model_path())


@functools.cache
def _read_dictionary(path: Path) -> dict[str, tuple[str, ...]]:
    """Word → its pronunciations, from a CMU-style dictionary file (read once per process)."""
    entries: dict[str, list[str]] = {}
    with path.open(encoding="utf-8", errors="replace") as stream:
        for line in stream:
            parts = line.split("#", 1)[0].split()
            if len(parts) >= 2:
                word = re.sub(r"\(\d+\)$", "", parts[0]).lower()
                entries.setdefault(word, []).append(" ".join(parts[1:]))
    return {word: tuple(prons) for word, prons in entries.items()}


class Pronouncer:
    """Pronunciations of words, from the CMU dictionary, else from espeak-ng.

    Args:
        dictionary: A CMU-style dictionary file (default: PocketSphinx's).
        espeak: The espeak-ng program for words the dictionary lacks (None: no fallback).
    """

    def __init__(self, dictionary: Path | None = None, espeak: str | None = "espeak-ng") -> None:
        self.entries = _read_dictionary(dictionary or cmu_dictionary())
        self.espeak = shutil.which(espeak) if espeak else None

    def pronounce(self, word: str) -> tuple[str, ...]:
        """The word's pronunciations in ARPAbet ("cup" → ``("K AH P",)``).

        Raises:
            SpeechError: Neither the dictionary nor espeak-ng can pronounce it.
        """
        word = word.lower()
        if word in self.entries:
            return with_variants(self.entries[word])
        if self.espeak is None:
            raise SpeechError(
                f"cannot pronounce {word!r}: it is not in the pronouncing dictionary and"
                " espeak-ng is not installed (the recogniser will not hear it)"
            )
        return with_variants((self._from_espeak(word),))

    def _from_espeak(self, word: str) -> str:
        assert self.espeak is not None
        result = subprocess.run(
            [self.espeak, "-q", "--ipa", "--sep=_", "-v", "en-us", word],
            capture_output=True,
            text=True,
            timeout=10,
            check=False,
        )
        phones = [_MARKS.sub("", p) for p in re.split(r"[_\s]+", result.stdout.strip())]
        try:
            return " ".join(_arpabet(p) for p in phones if p)
        except KeyError as error:
            raise SpeechError(
                f"cannot pronounce {word!r}: espeak-ng gave the phoneme {error.args[0]!r},"
                " which the acoustic model lacks (the recogniser will not hear it)"
            ) from None

    def known(self, word: str) -> bool:
        """Whether the dictionary holds the word (no fallback needed)."""
        return word.lower() in self.entries


def with_variants(pronunciations: tuple[str, ...]) -> tuple[str, ...]:
    """The pronunciations and, after them, their variants with :data:`REDUCED` vowels."""
    reduced = (" ".join(REDUCED.get(p, p) for p in pron.split()) for pron in pronunciations)
    return tuple(dict.fromkeys([*pronunciations, *reduced]))


def _arpabet(phone: str) -> str:
    """One espeak phoneme (marks removed) in ARPAbet; unknown ones split into known parts."""
    if phone in IPA_TO_ARPABET:
        return IPA_TO_ARPABET[phone]
    for size in range(len(phone) - 1, 0, -1):
        if phone[:size] in IPA_TO_ARPABET:
            return f"{IPA_TO_ARPABET[phone[:size]]} {_arpabet(phone[size:])}"
    raise KeyError(phone)
