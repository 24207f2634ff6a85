"""kille's own language model: a class-based trigram model of what a tutor says, for the recogniser.

The training text is ``utterances.yaml``: templates with slots ("where is the {noun}") and
sentences a tutor said (the games' and the conversation corpus's training part). Both are read
over word classes: a noun slot, or a noun the lexicon knows in a sentence, becomes the class tag
``[noun]``; likewise ``[nouns]`` (plurals), one tag per adjective kind (``[colour]``,
``[height]`` ...) and ``[location]``. Every member of a class is equally likely in its slot, so
a noun the tutor teaches is as likely as the packaged ones, and teaching one rebuilds only the
classes, not the n-grams. An open class ``[new]`` of the dictionary's nouns (WordNet's, with a
pronunciation) takes the noun slot of the teaching sentences ("this is a [new]"): as likely
there as a known noun, but shared among thousands, so a known noun wins unless the audio says
otherwise, and a noun the lexicon lacks can be taught by voice. The open class's members share
only :data:`NEW_WEIGHT` of the probability a class tag stands for, so one is heard only when
the audio clearly says it.

The n-grams are estimated with PocketSphinx's ARPA builder (:class:`pocketsphinx.lm.ArpaBoLM`, a
back-off trigram model with a fixed discount mass).
"""

from __future__ import annotations

import io
import itertools
import math
import re
import zlib
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources

import yaml

from kille.errors import SpeechError
from kille.parser.lexicon import Lexicon

_SLOT = re.compile(r"\{(\w+)\}")
DISCOUNT_MASS = 0.1
"""The probability mass the back-off model keeps for unseen n-grams."""
NOUN, NOUNS, A_NOUN, LOCATION = "noun", "nouns", "a_noun", "location"
"""Class names: nouns, their plurals, nouns with their article ("an apple"), locations."""
NEW = "a_new"
"""The open class: nouns not yet taught, with their article."""
CLASSED = (
    "COMPARATIVE", "SUPERLATIVE", "SOCIAL", "PICK", "PUT", "SAID", "POSITIVE", "NEGATIVE",
    "YES", "ABILITY",
)  # fmt: skip
"""Lexicon categories (besides nouns, adjectives and locations) whose forms are one class
each: any of them is as likely as the others where one is."""
TEACHING = ("this is", "that is", "it is", "no this is", "no it is", "i said")
"""Openings of the sentences whose noun may be a new one ("this is a [new]")."""
NEW_WEIGHT = 1e-6
"""The probability mass the open class's members share (a closed class's share 1)."""


@dataclass(frozen=True)
class Vocabulary:
    """The word classes the training text is read over.

    Attributes:
        nouns: Singular nouns ("cup", "teddy bear") with their plurals.
        adjectives: Adjectives by kind (colour, height, size, orientation).
        locations: Location words ("left", "centre").
        relations: Prepositions ("to the left of", "next to").
        categories: The forms of the other lexicon categories read as classes
            (:data:`CLASSED`: ``{"superlative": ("tallest", ...), "social": ...}``).
        others: Forms the lexicon gives another category too ("can" is a noun and a verb):
            sentences keep them as words.
    """

    nouns: Mapping[str, str]
    adjectives: Mapping[str, Sequence[str]]
    locations: Sequence[str]
    relations: Sequence[str]
    categories: Mapping[str, Sequence[str]] = field(default_factory=dict)
    others: frozenset[str] = frozenset()

    def words(self) -> set[str]:
        """Every single word of the vocabulary's forms."""
        forms = [*self.nouns, *self.nouns.values(), *self.locations, *self.relations]
        forms += [word for group in self.adjectives.values() for word in group]
        forms += [word for group in self.categories.values() for word in group]
        return {word for form in forms for word in form.split()}

    def classes(self) -> dict[str, tuple[str, ...]]:
        """Class name → its member forms (non-empty classes only)."""
        out = {NOUN: tuple(self.nouns), NOUNS: tuple(dict.fromkeys(self.nouns.values()))}
        out[A_NOUN] = tuple(f"{article(noun)} {noun}" for noun in self.nouns)
        out |= {kind: tuple(words) for kind, words in self.adjectives.items()}
        out[LOCATION] = tuple(self.locations)
        out |= {name: tuple(forms) for name, forms in self.categories.items()}
        return {name: members for name, members in out.items() if members}


@dataclass(frozen=True)
class LanguageModel:
    """Training sentences over words and class tags, and the classes' members.

    Attributes:
        lines: Sentences of words and tags (``"where is the [noun]"``), each pattern once.
        classes: Class name → member forms (``{"noun": ("cup", "teddy bear", ...)}``).
        weights: Class name → the probability mass its members share, when not 1.
        shares: Class name → member → its relative weight, when not all alike.
    """

    lines: tuple[str, ...]
    classes: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    weights: Mapping[str, float] = field(default_factory=dict)
    shares: Mapping[str, Mapping[str, float]] = field(default_factory=dict)

    def words(self) -> set[str]:
        """Every word the model can give: the sentences' words and the members' words."""
        words = {w for line in self.lines for w in line.split() if not is_tag(w)}
        return words | {w for members in self.classes.values() for m in members for w in m.split()}


def tag(name: str) -> str:
    """A class's tag in the training text (``noun`` → ``[noun]``)."""
    return f"[{name}]"


def is_tag(word: str) -> bool:
    """Whether a token is a class tag."""
    return word.startswith("[") and word.endswith("]")


def training_text() -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The packaged templates and sentences (``utterances.yaml``)."""
    text = resources.files("kille.speech").joinpath("utterances.yaml").read_text("utf-8")
    data = yaml.safe_load(text)
    return tuple(str(t) for t in data["templates"]), tuple(str(s) for s in data["sentences"])


def build(
    vocabulary: Vocabulary, extra: Iterable[str] = (), new_nouns: Mapping[str, float] | None = None
) -> LanguageModel:
    """The class-based model of the packaged text and any extra sentences (a scenario's), with
    an open class of ``new_nouns`` (noun → relative weight) in the teaching sentences (nouns
    the lexicon holds left out).

    Raises:
        SpeechError: A template names an unknown slot.
    """
    classes = vocabulary.classes()
    templates_, said = training_text()
    lines: list[str] = []
    for template in templates_:
        lines += expand(normalise_template(template), vocabulary)
    for sentence in [*said, *extra]:
        lines.append(abstract(normalise(sentence), vocabulary))
    lines = [line for line in dict.fromkeys(lines) if line and _classes_known(line, classes)]
    new = {
        f"{article(n)} {n}": w for n, w in (new_nouns or {}).items() if n not in vocabulary.nouns
    }
    if not new:
        return LanguageModel(tuple(lines), classes)
    classes[NEW] = tuple(new)
    lines += _teaching_lines(lines)
    return LanguageModel(tuple(lines), classes, {NEW: NEW_WEIGHT}, {NEW: new})


def _teaching_lines(lines: Sequence[str]) -> list[str]:
    """The teaching sentences ("this is [a_noun]") again with the open class in the noun slot
    (weighted by :data:`NEW_WEIGHT` when the model is written)."""
    openings = [f"{opening} {tag(A_NOUN)}" for opening in TEACHING]
    return [line.replace(tag(A_NOUN), tag(NEW)) for line in lines if line in openings]


def _classes_known(line: str, classes: Mapping[str, object]) -> bool:
    return all(w[1:-1] in classes for w in line.split() if is_tag(w))


def normalise_template(template: str) -> str:
    """A template's words normalised, its slots kept."""
    return " ".join(part if _SLOT.fullmatch(part) else normalise(part) for part in template.split())


def expand(template: str, vocabulary: Vocabulary) -> list[str]:
    """A template's lines over class tags: ``{adjective}`` gives one line per adjective kind,
    ``{relation}`` one per preposition.

    Raises:
        SpeechError: The template names an unknown slot.
    """
    options = [_slot_options(part, vocabulary) for part in template.split()]
    out = []
    for choice in itertools.product(*options):
        out.append(abstract(" ".join(w for w in choice if w), vocabulary))
    return out


def _slot_options(part: str, vocabulary: Vocabulary) -> list[str]:
    found = _SLOT.fullmatch(part)
    if not found:
        return [part]
    slot = found.group(1)
    if slot in (NOUN, NOUNS, A_NOUN, LOCATION) or slot in vocabulary.classes():
        return [tag(slot)]
    if slot == "adjective":
        return [tag(kind) for kind in vocabulary.adjectives]
    if slot == "relation":
        return list(vocabulary.relations)
    if slot in ("colour", "height", "size", "orientation"):
        return [tag(slot)]  # a kind this lexicon lacks: the line is dropped
    raise SpeechError(f"unknown slot {{{slot}}} in the utterance templates")


def abstract(sentence: str, vocabulary: Vocabulary) -> str:
    """A sentence with the nouns and adjectives it names replaced by their class tags (the
    longest form first; a form the lexicon also gives another category is kept)."""
    forms: dict[str, str] = {}
    for noun, plural in vocabulary.nouns.items():
        forms.setdefault(f"{article(noun)} {noun}", tag(A_NOUN))
        forms.setdefault(noun, tag(NOUN))
        forms.setdefault(plural, tag(NOUNS))
    for kind, words in [*vocabulary.adjectives.items(), *vocabulary.categories.items()]:
        for word in words:
            forms.setdefault(word, tag(kind))
    forms = {form: t for form, t in forms.items() if form not in vocabulary.others}
    words, out, i = sentence.split(), [], 0
    longest = max((len(f.split()) for f in forms), default=1)
    while i < len(words):
        for size in range(min(longest, len(words) - i), 0, -1):
            piece = " ".join(words[i : i + size])
            if piece in forms:
                out.append(forms[piece])
                i += size
                break
        else:
            out.append(words[i])
            i += 1
    return " ".join(out)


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


def weighted(arpa: str, weights: Mapping[str, float]) -> str:
    """ARPA text with the probability of each n-gram ending in one of the words multiplied by
    its weight (the model no longer sums to one: a decoder only compares scores)."""
    if not weights:
        return arpa
    out, order = [], 0
    for line in arpa.splitlines():
        header = re.fullmatch(r"\\(\d)-grams:", line.strip())
        fields = line.split()
        if header:
            order = int(header.group(1))
        elif order and len(fields) > order and fields[order] in weights:
            shifted = float(fields[0]) + math.log10(weights[fields[order]])
            line = " ".join([f"{shifted:.4f}", *fields[1:]])
        out.append(line)
    return "\n".join(out) + "\n"


def vocabulary_of(lexicon: Lexicon) -> Vocabulary:
    """The word classes of a parser lexicon (its taught nouns included)."""
    entries = lexicon.entries()
    plurals = {e.lemma: e.form for e in entries if e.category == "NOUN" and e.number == "plural"}
    adjectives: dict[str, list[str]] = {}
    categories: dict[str, list[str]] = {}
    for entry in entries:
        if entry.category == "ADJ":
            adjectives.setdefault(entry.kind or "other", []).append(entry.form)
        elif entry.category in CLASSED:
            categories.setdefault(entry.category.lower(), []).append(entry.form)
    readings: dict[str, set[str]] = {}
    for entry in entries:
        readings.setdefault(entry.form, set()).add(entry.category)
    return Vocabulary(
        nouns={noun: plurals.get(noun, noun) for noun in lexicon.nouns},
        adjectives=adjectives,
        locations=[e.form for e in entries if e.category == "LOC"],
        relations=[e.form for e in entries if e.category == "PREP"],
        categories={name: list(dict.fromkeys(forms)) for name, forms in categories.items()},
        others=frozenset(form for form, found in readings.items() if len(found) > 1),
    )


def held_out(pattern: str) -> bool:
    """Whether a sentence's pattern (:func:`abstract`'s result) is in the part of the corpus
    kept out of ``utterances.yaml``'s sentences, for ``benchmarks/speech.py`` to measure on
    (a third of the patterns, by their CRC-32)."""
    return zlib.crc32(pattern.encode("utf-8")) % 3 == 0
