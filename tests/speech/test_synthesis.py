"""espeak-ng and festival as processes; voice specs; replies written as WAV files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kille.errors import SpeechError
from kille.speech.audio import RATE, read_wav
from kille.speech.synthesis import Espeak, Festival, WavFolder, cached_speech, voice


def test_voice_specs() -> None:
    assert voice("espeak:en-us") == Espeak("en-us", 175)
    assert voice("espeak:en-us+f3@140") == Espeak("en-us+f3", 140)
    assert voice("festival:kal_diphone") == Festival("kal_diphone")
    for bad in ("espeak:", "espeak:en;rm -rf", "festival:a b", "say:hello", "espeak:en@fast"):
        with pytest.raises(SpeechError, match="bad voice"):
            voice(bad)


@pytest.mark.parametrize("spec", ["espeak:en-us", "espeak:en-us+f3@220", "festival:kal_diphone"])
def test_speech_is_16_khz_and_as_long_as_the_words(spec: str) -> None:
    samples = cached_speech(spec, "This is a cup.")
    assert samples.dtype == np.int16 and 0.5 * RATE < len(samples) < 3 * RATE
    assert np.abs(samples).max() > 1000


def test_a_missing_festival_voice_is_named() -> None:
    with pytest.raises(SpeechError, match="voice 'no_such_voice' installed"):
        Festival("no_such_voice").synthesise("hello")


def test_first_sample_comes_before_the_whole_text_is_spoken() -> None:
    assert 0 < Espeak().first_sample("OK, I learned a cup.") < 5


def test_replies_as_wav_files(tmp_path: Path) -> None:
    folder = WavFolder(tmp_path / "replies", Espeak())
    first, second = folder.speak("OK."), folder.speak("I learned a cup.")
    assert (first.name, second.name) == ("reply-001.wav", "reply-002.wav")
    assert len(read_wav(second)) > len(read_wav(first))
