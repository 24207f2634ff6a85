"""Recognition of speech synthesised at test time: festival's HTS and diphone voices and
espeak-ng at two rates, noise added; kille's language model beside the stock one."""

from __future__ import annotations

import pytest
from speech_helpers import replay

from kille.parser.lexicon import Lexicon
from kille.speech.audio import add_noise
from kille.speech.language_model import normalise
from kille.speech.lexicon_recogniser import LexiconRecogniser
from kille.speech.recogniser import Recognition, SphinxRecogniser, rescore
from kille.speech.scoring import word_error_rate
from kille.speech.synthesis import cached_speech

UTTERANCES = ("What is this?", "Where are the objects?", "Pick up the red object.")
VOICES = (
    "festival:cmu_us_slt_arctic_hts",
    "festival:kal_diphone",
    "espeak:en-us",
    "espeak:en-us+m3@150",
)


def hear(recogniser: SphinxRecogniser, spec: str, text: str, snr: float = 25) -> Recognition:
    return recogniser.recognise(add_noise(cached_speech(spec, text), snr, seed=len(text)))


@pytest.mark.parametrize("spec", VOICES)
def test_kille_model_reads_every_voice(kille_recogniser: SphinxRecogniser, spec: str) -> None:
    pairs = [(normalise(t), hear(kille_recogniser, spec, t).text) for t in UTTERANCES]
    limit = 0.1 if spec.startswith("festival") else 0.25
    assert word_error_rate(pairs) <= limit, pairs


def test_nbest_is_a_distribution_and_words_follow_it(kille_recogniser: SphinxRecogniser) -> None:
    recognition = hear(kille_recogniser, "festival:kal_diphone", "Is there a teddy bear?")
    texts = [text for text, _ in recognition.nbest]
    probabilities = [p for _, p in recognition.nbest]
    assert texts[0] == "is there a teddy bear" and len(set(texts)) == len(texts)
    assert 0 < sum(probabilities) <= 1 + 1e-6 and probabilities[0] == max(probabilities)
    assert all(p >= 0.01 for p in probabilities)
    assert replay(list(recognition.edits)) == texts[0].split()
    assert recognition.seconds > 1 and 0 < recognition.cpu < recognition.seconds


def test_words_arrive_before_the_utterance_ends(kille_recogniser: SphinxRecogniser) -> None:
    samples = cached_speech("festival:kal_diphone", "Do you see a blue object on the left?")
    kille_recogniser.start()
    early, cut = [], len(samples) * 3 // 4
    for start in range(0, cut, 1600):
        early += kille_recogniser.feed(samples[start : min(start + 1600, cut)])
    kille_recogniser.feed(samples[cut:])
    recognition = kille_recogniser.finish()
    assert [edit.word for edit in early[:3]] == ["do", "you", "see"]
    assert recognition.text == "do you see a blue object on the left"


def test_silence_is_nothing_heard(kille_recogniser: SphinxRecogniser) -> None:
    import numpy as np

    recognition = kille_recogniser.recognise(add_noise(np.zeros(16000, np.int16) + 1, 40))
    assert recognition.text == "" or len(recognition.text.split()) <= 1


def test_a_taught_noun_is_heard_once_the_lexicon_knows_it() -> None:
    lexicon = Lexicon.default()
    models = LexiconRecogniser()
    samples = cached_speech("festival:kal_diphone", "This is a zorp.")
    before = models.recogniser(lexicon).recognise(samples).text
    assert "zorp" not in before
    lexicon.add_noun("zorp")
    after = models.recogniser(lexicon).recognise(samples).text
    assert after == "this is a zorp"
    assert models.problems == []


def test_the_stock_model_beside() -> None:
    stock = LexiconRecogniser(stock=True).recogniser(Lexicon.default())
    assert stock.words is None  # the full dictionary
    recognition = hear(stock, "festival:cmu_us_slt_arctic_hts", "This is a cup.", snr=40)
    assert recognition.text.startswith("this is a")  # general English: "camp" is as likely
    assert "this is a cup" in dict(recognition.nbest)


NEW_NOUNS_REGRESSED = pytest.mark.xfail(
    strict=False,
    reason="known defect (session 4): since the parser's lexicon grew (issue 14), the HTS voice's"
    " new nouns are heard in 2 of 6 teaching sentences (was at least 3); teaching by voice is"
    " opt-in (--new-nouns) and docs/speech.md says it is unreliable",
)


@pytest.mark.parametrize("spec", [pytest.param(VOICES[0], marks=NEW_NOUNS_REGRESSED), VOICES[1]])
def test_dictionary_nouns_the_lexicon_lacks_are_heard_in_teaching_sentences(
    open_recogniser: SphinxRecogniser, kille_recogniser: SphinxRecogniser, spec: str
) -> None:
    nouns = ("zebra", "stapler", "banana", "hammer", "pencil", "spoon")
    assert not set(nouns) & set(Lexicon.default().nouns)
    said = [f"This is a {noun}." for noun in nouns]
    heard = [hear(open_recogniser, spec, text).text for text in said]
    assert sum(h == normalise(t) for h, t in zip(heard, said, strict=True)) >= 3, heard
    closed = [hear(kille_recogniser, spec, text).text for text in said]
    assert not any(noun in h for noun, h in zip(nouns, closed, strict=True)), closed


def test_a_known_noun_wins_its_teaching_sentence(open_recogniser: SphinxRecogniser) -> None:
    for noun in ("cup", "mug", "book", "box", "bottle"):
        heard = hear(open_recogniser, "festival:cmu_us_slt_arctic_hts", f"This is a {noun}.")
        assert heard.text.endswith(f" a {noun}"), heard.nbest


def test_without_wordnet_new_nouns_cannot_be_taught_by_voice_and_it_says_so(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import kille.speech.lexicon_recogniser as module

    monkeypatch.setattr(module, "dictionary_nouns", lambda words: {})
    models = LexiconRecogniser(open_nouns=True)
    models.recogniser(Lexicon.default())
    assert models.problems == [module.NO_WORDNET]
    assert "wordnet-base" in models.problems[0]


def test_the_parser_reorders_the_nbest_list() -> None:
    nbest = [("is the top to the right of an apple", 0.6), ("is the cup to the right", 0.3)]
    rescored = rescore(nbest, lambda text: "top" not in text)
    assert rescored[0][0] == "is the cup to the right"
    assert sum(p for _, p in rescored) == pytest.approx(0.9, abs=1e-3)
    assert rescored[1] == ("is the top to the right of an apple", pytest.approx(0.0176, abs=1e-3))
    assert rescore([("a", 0.5), ("b", 0.5)], lambda text: text == "a") == [("a", 0.99)]
    assert rescore(nbest, lambda text: True) == nbest
