"""Real human speech nobody here recorded: Debian's pocketsphinx-testdata recordings through
recognition (the stock model: they are not kille's language) and the parser; WER reported."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from kille.parser.incremental import IncrementalParser
from kille.parser.lexicon import Lexicon
from kille.speech.audio import read_wav
from kille.speech.lexicon_recogniser import LexiconRecogniser
from kille.speech.scoring import word_error_rate

DATA = Path("/usr/share/pocketsphinx/test/data")


def recordings() -> list[tuple[np.ndarray, str]]:
    """Three of the cards recordings and "go forward ten meters" (short ones, to stay quick;
    benchmarks/speech.py reads them all)."""
    items = []
    for line in (DATA / "cards" / "cards.transcription").read_text().splitlines()[:3]:
        found = re.match(r"<s>(.*)</s>\s*\((\w+)\)", line)
        assert found is not None
        items.append((read_wav(DATA / "cards" / f"{found.group(2)}.wav"), found.group(1).strip()))
    raw = np.frombuffer((DATA / "goforward.raw").read_bytes(), np.int16)
    return [*items, (raw, "go forward ten meters")]


@pytest.mark.slow
def test_human_recordings_through_recognition_and_parse(capsys: pytest.CaptureFixture[str]) -> None:
    recogniser = LexiconRecogniser(stock=True).recogniser(Lexicon.default())
    pairs, acts = [], []
    for samples, reference in recordings():
        recognition = recogniser.recognise_whole(samples)
        pairs.append((reference, recognition.text))
        acts.append(IncrementalParser().parse(recognition.text)[-1][1][-1].act)
    wer = word_error_rate(pairs)
    with capsys.disabled():
        print(f"\npocketsphinx-testdata ({len(pairs)} recordings): WER {wer:.1%} (stock model)")
    assert wer <= 0.2, pairs
    assert pairs[-1][1] == "go forward ten meters"
    # Not kille's language: parsed, but never taken for a lesson or a question about the table.
    assert len(acts) == len(pairs)
    assert not any(str(act).startswith(("Teach", "AskIs", "AskSee", "AskWhat")) for act in acts)
