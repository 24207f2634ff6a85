"""kille's language model: a class-based model of the lexicon's words, taught nouns included."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from kille.errors import SpeechError
from kille.parser.lexicon import Lexicon
from kille.speech.language_model import (
    NEW,
    abstract,
    arpa_model,
    build,
    expand,
    held_out,
    normalise,
    training_text,
    vocabulary_of,
    weighted,
)

CORPUS = Path(__file__).parents[1] / "conversation" / "corpus.yaml"


def unigrams(arpa: str) -> set[str]:
    section = arpa.split("\\1-grams:")[1].split("\\2-grams:")[0]
    return {line.split()[1] for line in section.strip().splitlines()}


def logprobs(arpa: str) -> dict[str, float]:
    """Each n-gram of ARPA text with its log probability."""
    out, order = {}, 0
    for line in arpa.splitlines():
        found = re.fullmatch(r"\\(\d)-grams:", line.strip())
        fields = line.split()
        if found:
            order = int(found.group(1))
        elif order and len(fields) > order:
            out[" ".join(fields[1 : order + 1])] = float(fields[0])
    return out


def test_the_model_holds_every_word_of_the_lexicon_classes() -> None:
    vocabulary = vocabulary_of(Lexicon.default())
    model = build(vocabulary)
    assert vocabulary.words() <= model.words()
    assert {"what", "is", "this", "forget", "said", "correct", "yes", "tallest"} <= model.words()
    words = unigrams(arpa_model(model.lines))
    assert {"[noun]", "[a_noun]", "[colour]", "[superlative]", "[social]"} <= words
    assert "cup" not in words and "teddy" not in words  # nouns are members, not n-grams
    assert all(re.fullmatch(r"[a-z' \[\]_-]+", line) for line in model.lines)


def test_a_taught_noun_joins_the_classes_and_leaves_the_ngrams_alone() -> None:
    lexicon = Lexicon.default()
    before = build(vocabulary_of(lexicon))
    lexicon.add_noun("zorp")
    after = build(vocabulary_of(lexicon))
    assert after.lines == before.lines
    assert "zorp" in after.classes["noun"] and "zorps" in after.classes["nouns"]
    assert "a zorp" in after.classes["a_noun"]


def test_sentences_read_over_classes() -> None:
    vocabulary = vocabulary_of(Lexicon.default())
    assert abstract("this is a cup", vocabulary) == "this is [a_noun]"
    assert abstract("is the teddy bear taller than the red box", vocabulary) == (
        "is the [noun] [comparative] than the [colour] [noun]"
    )
    # "can" is a noun and a verb: kept as a word
    assert abstract("can you see the can", vocabulary) == "can you see the can"
    assert abstract("good evening", vocabulary) == "[social]"


def test_new_nouns_only_take_the_teaching_sentences_at_a_low_weight() -> None:
    model = build(vocabulary_of(Lexicon.default()), new_nouns={"zebra": 1.0, "cup": 1.0})
    assert model.classes[NEW] == ("a zebra",)  # a known noun is not new
    assert model.weights[NEW] < 0.01
    teaching = [line for line in model.lines if f"[{NEW}]" in line]
    assert "this is [a_new]" in teaching and "no it is [a_new]" in teaching
    assert all(line.endswith(f"[{NEW}]") for line in teaching)
    assert not any(line.startswith(("where", "is there")) for line in teaching)


def test_weighted_scales_the_ngrams_ending_in_a_word() -> None:
    arpa = arpa_model(["this is [x]", "this is [y]"])
    scaled = weighted(arpa, {"[x]": 0.01})

    before, after = logprobs(arpa), logprobs(scaled)
    assert after["is [x]"] == pytest.approx(before["is [x]"] - 2, abs=1e-3)
    assert after["this is [x]"] == pytest.approx(before["this is [x]"] - 2, abs=1e-3)
    assert after["is [y]"] == before["is [y]"] and after["[x] </s>"] == before["[x] </s>"]


def test_the_held_out_part_of_the_corpus_is_not_in_the_training_text() -> None:
    vocabulary = vocabulary_of(Lexicon.default())
    _, sentences = training_text()
    trained = {abstract(normalise(s), vocabulary) for s in sentences}
    assert not any(held_out(p) for p in trained)
    said = [u["say"] for u in yaml.safe_load(CORPUS.read_text("utf-8"))["utterances"]]
    held = {p for p in (abstract(normalise(s), vocabulary) for s in said) if held_out(p)}
    assert len(held) >= 15 and not held & trained


def test_normalise_reads_as_the_recogniser_writes() -> None:
    assert normalise("What's this? It's a Shoe-Box.") == "what is this it is a shoe-box"


def test_an_unknown_template_slot_is_an_error() -> None:
    with pytest.raises(SpeechError, match=r"unknown slot \{colours\}"):
        expand("where is the {colours} one", vocabulary_of(Lexicon.default()))


def test_no_sentences_no_model() -> None:
    with pytest.raises(SpeechError, match="at least one sentence"):
        arpa_model(["", "  "])
