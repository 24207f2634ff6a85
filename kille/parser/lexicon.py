"""The lexicon: every word the parser knows, its category and meaning; it grows as nouns are taught.

The packaged ``lexicon.yaml`` is the default. A lexicon can be saved to and loaded from YAML, so the
nouns a tutor taught survive a session (docs/parser.md describes the format).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from kille.errors import ParseError
from kille.files import write_atomically
from kille.parser.grammar import TERMINALS
from kille.yaml_reader import YamlMap, load_yaml

LEXICON_VERSION = 1
PACKAGED_LEXICON = "kille/parser/lexicon.yaml"
PACKAGED = "packaged"
"""The value of ``extends`` in a lexicon that adds nouns to the packaged one."""
RETIRED_CATEGORIES = {"PLEASE": "FILLER"}
"""Categories earlier versions of kille wrote into lexicons, and what they are read as now."""
OPEN_CLASS = frozenset({"NOUN", "ADJ"})
"""Categories whose words a tutor may be teaching or inventing: never typo targets."""
# Lookup order: a form in several sections tries function words first ("can you" before "a can").
CATEGORY_SECTIONS = (
    "function_words",
    "determiners",
    "demonstratives",
    "possessives",
    "adjectives",
    "locations",
    "prepositions",
    "nouns",
)


@dataclass(frozen=True)
class LexicalEntry:
    """One reading of a (possibly multi-word) form.

    Attributes:
        form: The words as written, lower case, single spaces ("to the left of").
        category: The grammar terminal (DET, ADJ, NOUN, PREP …).
        lemma: The canonical value (``left_of``, ``centre``, the singular of a noun, ``pickup``).
        kind: The adjective's dimension (colour, height …) or the determiner's quantifier.
        number: singular, plural, or None when the form does not say.
    """

    form: str
    category: str
    lemma: str
    kind: str | None = None
    number: str | None = None


def plural_of(noun: str) -> str:
    """A regular English plural, of the last word for multi-word nouns (teddy bears, boxes)."""
    if noun.endswith(("s", "x", "z", "ch", "sh")):
        return noun + "es"
    if noun.endswith("y") and len(noun) > 1 and noun[-2] not in "aeiou":
        return noun[:-1] + "ies"
    return noun + "s"


def singular_guess(word: str) -> str:
    """The likely singular of an unknown plural word ("zorps" → "zorp", "boxes" → "box")."""
    if word.endswith("ies") and len(word) > 3:
        return word[:-3] + "y"
    if word.endswith(("ses", "xes", "zes", "ches", "shes")):
        return word[:-2]
    if word.endswith("s") and not word.endswith("ss") and len(word) > 1:
        return word[:-1]
    return word


class Lexicon:
    """Word forms → lexical entries, with longest-match lookup of multi-word forms.

    Args:
        data: The parsed YAML document (see :meth:`load`).
        source: Where the data came from, named in error messages.
    """

    def __init__(self, data: Mapping[str, Any], source: str = "<lexicon>") -> None:
        self.source = source
        self.extends_packaged = source == PACKAGED_LEXICON or "extends" in data
        """True when the lexicon is the packaged one with nouns added: it is saved as those
        nouns alone, and read back over the packaged lexicon of the kille that reads it."""
        self._data = _validated(_extended(data, source), source)
        self._entries: dict[str, list[LexicalEntry]] = {}
        self._prefixes: set[str] = set()
        self._nouns: dict[str, str] = {}
        self._closed: dict[str, set[str]] = {}
        self._words: set[str] = set()
        self._closed_view: dict[str, frozenset[str]] | None = None
        for entry in _entries_of(self._data, source):
            self._index(entry)
        for entry in self._partial_prepositions():
            self._index(entry)

    def _partial_prepositions(self) -> list[LexicalEntry]:
        """A preposition "... of" without its "of", before "or": "to the left (or to the right of
        the book)". Only stems whose first word is no form of its own ("to"), so that "on the
        left" stays "on" + "the left"."""
        stems = []
        for form, entries in self._entries.items():
            stem = form.removesuffix(" of")
            if stem == form or self.lookup(stem) or self.lookup(stem.split(" ")[0]):
                continue
            prepositions = [e for e in entries if e.category == "PREP"]
            stems += [LexicalEntry(stem, "PARTIAL", e.lemma) for e in prepositions]
        return stems

    @classmethod
    def default(cls) -> Lexicon:
        """A fresh copy of the lexicon shipped with kille (its YAML is read once per process)."""
        return cls(_packaged_data(), PACKAGED_LEXICON)

    @classmethod
    def load(cls, path: str | Path) -> Lexicon:
        """Read a lexicon YAML file.

        Raises:
            ParseError: The file cannot be read or is not a valid lexicon; the message names it.
        """
        try:
            text = Path(path).read_text("utf-8")
        except OSError as error:
            raise ParseError(f"cannot read lexicon: {error.strerror}", path=path) from error
        return cls.parse(text, str(path))

    @classmethod
    def parse(cls, text: str, source: str) -> Lexicon:
        """A lexicon from the YAML ``text`` of the file ``source`` (named in errors).

        Raises:
            ParseError: The text is not a valid lexicon.
        """
        return cls(_parse_yaml(text, source), source)

    def dump(self) -> str:
        """The lexicon, learned nouns included, as YAML text: the nouns added to the packaged
        lexicon alone when it :attr:`extends_packaged` (so a newer kille reads them over its own
        words), else every section."""
        nouns = list(self._nouns.items())
        if self.extends_packaged:
            packaged = _packaged_data().get("nouns") or {}
            document: dict[str, Any] = {"version": LEXICON_VERSION, "extends": PACKAGED}
            nouns = [(noun, plural) for noun, plural in nouns if noun not in packaged]
        else:
            document = dict(self._data)
        document["nouns"] = {noun: _noun_spec(noun, plural) for noun, plural in nouns}
        return yaml.safe_dump(document, sort_keys=False, allow_unicode=True)

    def save(self, path: str | Path) -> None:
        """Write the lexicon as YAML, whole (a temporary file and a rename).

        Raises:
            ParseError: The file cannot be written.
        """
        try:
            write_atomically(path, self.dump())
        except OSError as error:
            raise ParseError(f"cannot write lexicon: {error.strerror}", path=path) from error

    def lookup(self, form: str) -> tuple[LexicalEntry, ...]:
        """Every entry of a form (lower case, single spaces); empty when the form is unknown."""
        return tuple(self._entries.get(form, ()))

    def is_prefix(self, form: str) -> bool:
        """True when ``form`` begins a longer multi-word form ("to the" begins "to the left of")."""
        return form in self._prefixes

    def knows_word(self, word: str) -> bool:
        """True when ``word`` is a form or a word of a multi-word form ("front" of "in front
        of")."""
        return word in self._words

    def closed_class(self) -> dict[str, frozenset[str]]:
        """Every word of a closed-class form (not a noun or an adjective) → the categories of the
        forms it begins (empty for a word only inside forms): what typos are corrected to. The
        mapping is shared: read it, do not change it."""
        if self._closed_view is None:
            self._closed_view = {word: frozenset(c) for word, c in self._closed.items()}
        return self._closed_view

    def knows_noun(self, noun: str) -> bool:
        """True when ``noun`` (singular) is a noun of this lexicon."""
        return noun in self._nouns

    def entries(self) -> tuple[LexicalEntry, ...]:
        """Every entry of every form (a speech recogniser's vocabulary is built from them)."""
        return tuple(entry for group in self._entries.values() for entry in group)

    @property
    def nouns(self) -> tuple[str, ...]:
        """The nouns, packaged and learned, in the order they were added."""
        return tuple(self._nouns)

    def add_noun(self, noun: str, plural: str | None = None) -> bool:
        """Learn a noun (and its plural); return False when it was already known."""
        noun = " ".join(noun.lower().split())
        if noun in self._nouns:
            return False
        self._index(LexicalEntry(noun, "NOUN", noun, number="singular"))
        self._index(LexicalEntry(plural or plural_of(noun), "NOUN", noun, number="plural"))
        return True

    def _index(self, entry: LexicalEntry) -> None:
        if entry.category not in TERMINALS:
            raise ParseError(
                f"{entry.form!r} has unknown category {entry.category}", path=self.source
            )
        if entry.category == "NOUN" and entry.number == "plural":
            self._nouns[entry.lemma] = entry.form
        self._entries.setdefault(entry.form, []).append(entry)
        words = entry.form.split(" ")
        self._words.update(words)
        if entry.category not in OPEN_CLASS:
            self._closed_view = None
            self._closed.setdefault(words[0], set()).add(entry.category)
            for word in words[1:]:
                self._closed.setdefault(word, set())
        for length in range(1, len(words)):
            self._prefixes.add(" ".join(words[:length]))


@cache
def _packaged_data() -> Mapping[str, Any]:
    text = resources.files("kille.parser").joinpath("lexicon.yaml").read_text("utf-8")
    return _parse_yaml(text, PACKAGED_LEXICON)


def _noun_spec(noun: str, plural: str) -> dict[str, str]:
    return {"plural": plural} if plural != plural_of(noun) else {}


def _parse_yaml(text: str, source: str) -> Mapping[str, Any]:
    data = load_yaml(text, source, ParseError)
    if not isinstance(data, YamlMap):
        raise ParseError("a lexicon must be a YAML mapping", path=source, line=1)
    return data


def _line(data: Mapping[str, Any], key: str) -> int | None:
    """The line of ``key`` in a lexicon read from YAML (None for data built in Python)."""
    return data.line_of(key) if isinstance(data, YamlMap) else None


def _extended(data: Mapping[str, Any], source: str) -> Mapping[str, Any]:
    """A lexicon that ``extends: packaged``: the packaged sections, its nouns added."""
    if "extends" not in data:
        return data
    if data["extends"] != PACKAGED or set(data) - {"version", "extends", "nouns"}:
        raise ParseError(
            f"a lexicon that extends another is 'extends: {PACKAGED}' with nouns only",
            path=source,
            line=_line(data, "extends"),
        )
    packaged = _packaged_data()
    nouns = {**(packaged.get("nouns") or {}), **(data.get("nouns") or {})}
    return {**packaged, "version": data.get("version"), "nouns": nouns}


def _validated(data: Mapping[str, Any], source: str) -> dict[str, Any]:
    version = data.get("version")
    if version != LEXICON_VERSION:
        raise ParseError(
            f"unknown lexicon version {version!r} (this kille reads version {LEXICON_VERSION})",
            path=source,
            line=_line(data, "version"),
        )
    unknown = sorted(set(data) - set(CATEGORY_SECTIONS) - {"version"})
    if unknown:
        raise ParseError(
            f"unknown lexicon section(s): {', '.join(unknown)}",
            path=source,
            line=_line(data, unknown[0]),
        )
    return dict(data)


def _entries_of(data: Mapping[str, Any], source: str) -> Iterable[LexicalEntry]:
    for section in CATEGORY_SECTIONS:
        body = data.get(section) or {}
        try:
            yield from _SECTION_READERS[section](body)
        except (AttributeError, TypeError, ValueError) as error:
            raise ParseError(f"section '{section}' is malformed: {error}", path=source) from error


def _form(word: object) -> str:
    if not isinstance(word, str) or not word.strip():
        raise ValueError(f"{word!r} is not a word")
    return " ".join(word.lower().split())


def _determiners(body: Mapping[str, Mapping[str, str]]) -> Iterable[LexicalEntry]:
    for word, spec in body.items():
        quantifier = spec["quantifier"]
        if quantifier not in ("existential", "referential", "universal"):
            raise ValueError(f"determiner {word!r} has unknown quantifier {quantifier!r}")
        yield LexicalEntry(_form(word), "DET", _form(word), quantifier, spec.get("number"))


def _demonstratives(body: Mapping[str, Mapping[str, str]]) -> Iterable[LexicalEntry]:
    for word, spec in body.items():
        yield LexicalEntry(_form(word), "DEM", _form(word), "demonstrative", spec.get("number"))


def _possessives(body: list[str]) -> Iterable[LexicalEntry]:
    for word in body:
        yield LexicalEntry(_form(word), "POSS", _form(word), "referential", "singular")


def _adjectives(body: Mapping[str, list[str]]) -> Iterable[LexicalEntry]:
    for kind, words in body.items():
        for word in words:
            yield LexicalEntry(_form(word), "ADJ", _form(word), str(kind))


def _locations(body: Mapping[str, str]) -> Iterable[LexicalEntry]:
    for word, value in body.items():
        yield LexicalEntry(_form(word), "LOC", _form(value), "location")


def _prepositions(body: Mapping[str, str]) -> Iterable[LexicalEntry]:
    for words, relation in body.items():
        yield LexicalEntry(_form(words), "PREP", _form(relation))


def _nouns(body: Mapping[str, Mapping[str, str] | None]) -> Iterable[LexicalEntry]:
    for word, spec in body.items():
        noun = _form(word)
        plural = (spec or {}).get("plural")
        yield LexicalEntry(noun, "NOUN", noun, number="singular")
        yield LexicalEntry(
            _form(plural) if plural else plural_of(noun), "NOUN", noun, number="plural"
        )


def _function_words(body: Mapping[str, list[str] | Mapping[str, str]]) -> Iterable[LexicalEntry]:
    for category, words in body.items():
        pairs = words.items() if isinstance(words, Mapping) else ((w, w) for w in words)
        category = RETIRED_CATEGORIES.get(str(category), str(category))
        for word, lemma in pairs:
            yield LexicalEntry(_form(word), category, _form(lemma))


_SECTION_READERS: dict[str, Callable[[Any], Iterable[LexicalEntry]]] = {
    "determiners": _determiners,
    "demonstratives": _demonstratives,
    "possessives": _possessives,
    "adjectives": _adjectives,
    "locations": _locations,
    "prepositions": _prepositions,
    "nouns": _nouns,
    "function_words": _function_words,
}
