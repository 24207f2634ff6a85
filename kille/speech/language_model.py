"""kille's own language model: a trigram model of what a tutor says, for the recogniser.

The sentences are the templates of ``utterances.yaml`` filled from the lexicon's words (every
noun, adjective, location and preposition appears), plus any sentences the caller adds (e.g. a
scenario's utterances). The model is estimated with PocketSphinx's own ARPA builder
(:class:`pocketsphinx.lm.ArpaBoLM`, a back-off trigram model with a fixed discount mass) and is
rebuilt when the lexicon gains a noun.
"""

from __future__ import annotations

import io
import random
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources

import yaml

from kille.errors import SpeechError
from kille.parser.lexicon import Lexicon

_SLOT = re.compile(r"\{(\w+)\}")
SAMPLES_PER_TEMPLATE = 12
"""Fillings drawn at random for each template (on top of one per noun for noun templates)."""
DISCOUNT_MASS = 0.1
"""The probability mass the back-off model keeps for unseen n-grams."""


@dataclass(frozen=True)
class Vocabulary:
    """The word classes the templates' slots are filled from.

    Attributes:
        nouns: Singular nouns ("cup", "teddy bear") with their plurals.
        adjectives: Adjectives by dimension (colour, height, size, orientation).
        locations: Location words ("left", "centre").
        relations: Prepositions ("to the left of", "next to").
    """

    nouns: Mapping[str, str]
    adjectives: Mapping[str, Sequence[str]]
    locations: Sequence[str]
    relations: Sequence[str]

    def words(self) -> set[str]:
        """Every single word of the vocabulary's forms."""
        forms = [*self.nouns, *self.nouns.values(), *self.locations, *self.relations]
        forms += [word for group in self.adjectives.values() for word in group]
        return {word for form in forms for word in form.split()}


def templates() -> tuple[str, ...]:
    """The packaged utterance templates."""
    text = resources.files("kille.speech").joinpath("utterances.yaml").read_text("utf-8")
    data = yaml.safe_load(text)
    return tuple(str(t) for t in data["templates"])


def sentences(vocabulary: Vocabulary, extra: Iterable[str] = (), seed: int = 0) -> list[str]:
    """The training sentences: every template filled, each noun in every noun template."""
    rng = random.Random(seed)
    out = [normalise(text) for text in extra]
    for template in templates():
        slots = _SLOT.findall(template)
        fills = SAMPLES_PER_TEMPLATE if slots else 1
        for _ in range(fills):
            out.append(_fill(template, vocabulary, rng, None))
        if any(slot in ("noun", "nouns", "a_noun") for slot in slots):
            out += [_fill(template, vocabulary, rng, noun) for noun in vocabulary.nouns]
    return [text for text in out if text]


def _fill(template: str, vocabulary: Vocabulary, rng: random.Random, noun: str | None) -> str:
    """The template with its slots filled at random (the first noun slot with ``noun``)."""
    given = [noun] if noun is not None else []

    def choose(match: re.Match[str]) -> str:
        slot = match.group(1)
        if slot in ("noun", "nouns", "a_noun"):
            chosen = given.pop() if given else rng.choice(list(vocabulary.nouns))
            if slot == "nouns":
                return vocabulary.nouns[chosen]
            return f"{article(chosen)} {chosen}" if slot == "a_noun" else chosen
        return rng.choice(_choices(slot, vocabulary))

    return _SLOT.sub(choose, template)


def _choices(slot: str, vocabulary: Vocabulary) -> Sequence[str]:
    if slot == "adjective":
        return [word for group in vocabulary.adjectives.values() for word in group]
    if slot in vocabulary.adjectives:
        return vocabulary.adjectives[slot]
    if slot == "location":
        return vocabulary.locations
    if slot == "relation":
        return vocabulary.relations
    raise SpeechError(f"unknown slot {{{slot}}} in the utterance templates")


def article(noun: str) -> str:
    """'a' or 'an' before a noun, by its first letter."""
    return "an" if noun[:1] in "aeiou" else "a"


def normalise(text: str) -> str:
    """Lower case words without punctuation, as the recogniser writes them."""
    text = text.lower().replace("'s", " is")
    return " ".join(re.findall(r"[a-z]+(?:[-'][a-z]+)*", text))


def arpa_model(lines: Sequence[str]) -> str:
    """A back-off trigram model of the sentences, as ARPA text.

    Raises:
        SpeechError: There are no sentences.
    """
    from pocketsphinx.lm import ArpaBoLM

    if not any(line.strip() for line in lines):
        raise SpeechError("a language model needs at least one sentence")
    model = ArpaBoLM(text="\n".join(lines), add_start=True, discount_mass=DISCOUNT_MASS)
    model.compute()
    stream = io.StringIO()
    model.write(stream)
    return stream.getvalue()


def vocabulary_of(lexicon: Lexicon) -> Vocabulary:
    """The word classes of a parser lexicon (its taught nouns included)."""
    entries = lexicon.entries()
    plurals = {e.lemma: e.form for e in entries if e.category == "NOUN" and e.number == "plural"}
    adjectives: dict[str, list[str]] = {}
    for entry in entries:
        if entry.category == "ADJ":
            adjectives.setdefault(entry.kind or "other", []).append(entry.form)
    return Vocabulary(
        nouns={noun: plurals.get(noun, noun) for noun in lexicon.nouns},
        adjectives=adjectives,
        locations=[e.form for e in entries if e.category == "LOC"],
        relations=[e.form for e in entries if e.category == "PREP"],
    )
