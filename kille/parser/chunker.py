"""Left-to-right chunking of lexical units into incremental events.

The chunker follows the noun phrases as they grow: a determiner opens an entity, an adjective
constrains it, the head noun replaces its placeholder, a preposition relates it to the next entity
(or, before a location word, constrains it). Each PP goes to the nearest entity before it, the
reading :mod:`kille.parser.semantics` lists first. The one place it waits is a determiner right
after a preposition: only the next word tells a landmark ("on the box") from a location ("on the
left").
"""

from __future__ import annotations

from dataclasses import dataclass

from kille.parser.events import (
    EntityOpened,
    EventRevoked,
    HeadNoun,
    Increment,
    ModifierAttached,
    RelationAttached,
)
from kille.parser.logical_form import Constraint
from kille.parser.units import LexicalUnit

DETERMINER_CATEGORIES = frozenset({"DET", "DEM", "POSS"})


@dataclass
class _OpenPhrase:
    entity: str
    phase: str  # "determiner", "modifier" or "head"
    nouns: list[str]
    plural: bool


class Chunker:
    """Turns lexical units into events, one unit at a time."""

    def __init__(self) -> None:
        self._count = 0
        self._phrase: _OpenPhrase | None = None
        self._latest: str | None = None
        self._previous: str | None = None
        self._preposition: LexicalUnit | None = None
        self._held: LexicalUnit | None = None
        self._modifier: ModifierAttached | None = None

    @property
    def expects_plural(self) -> bool:
        """True inside a noun phrase whose determiner is plural ("these ...", "all ...")."""
        return self._phrase is not None and self._phrase.plural

    def feed(self, unit: LexicalUnit) -> list[Increment]:
        """The events this unit causes."""
        events: list[Increment] = []
        if self._held is not None:
            events += self._resolve_held(unit)
            if unit.category == "LOC":
                self._previous = unit.category
                return events
        elif self._preposition is not None and unit.category == "LOC":
            events += self._locate(unit)
            self._previous = unit.category
            return events
        events += self._dispatch(unit)
        self._previous = unit.category
        return events

    def flush(self) -> list[Increment]:
        """Events still held back when the utterance ends."""
        if self._held is None:
            return []
        held, self._held = self._held, None
        return self._open_landmark(held)

    def _dispatch(self, unit: LexicalUnit) -> list[Increment]:
        category = unit.category
        if category in DETERMINER_CATEGORIES:
            return self._determiner(unit)
        if category == "ADJ":
            return self._adjective(unit)
        if category == "NOUN":
            return self._noun(unit)
        if category == "PREP":
            self._preposition = unit
            self._phrase = None
            return []
        if category == "LOC":
            return self._locate(unit)
        if category == "OR":
            return []  # the next adjective joins the last one
        if category == "SUPERLATIVE" and self._phrase is not None:
            return []  # "the biggest red cup": one phrase; the grounder picks the extreme
        self._phrase = None
        return []

    def _determiner(self, unit: LexicalUnit) -> list[Increment]:
        if self._previous == "DET" and unit.category == "DET" and self._phrase is not None:
            return []  # "all the": one determiner of two words
        if self._preposition is not None:
            self._held = unit
            return []
        return self._open(unit, unit.text)

    def _adjective(self, unit: LexicalUnit) -> list[Increment]:
        if self._previous == "OR" and self._modifier is not None:
            return self._alternative(unit, self._modifier)
        events: list[Increment] = []
        constraint = Constraint(str(unit.entry.kind), unit.entry.lemma)
        if self._phrase is None and self._previous == "COP" and self._latest is not None:
            self._modifier = ModifierAttached(unit.position, self._latest, constraint)
            return [self._modifier]  # "the cup is red"
        if self._phrase is None or self._phrase.phase == "head":
            events += self._open_bare(unit)
        assert self._phrase is not None
        self._phrase.phase = "modifier"
        self._modifier = ModifierAttached(unit.position, self._phrase.entity, constraint)
        events.append(self._modifier)
        return events

    def _alternative(self, unit: LexicalUnit, last: ModifierAttached) -> list[Increment]:
        """ "red or blue": the last modifier is revoked and comes back with an alternative."""
        words = last.constraint.words
        if unit.entry.lemma in words:
            return []
        joined = Constraint(last.constraint.kind, words[0], (*words[1:], unit.entry.lemma))
        self._modifier = ModifierAttached(last.position, last.entity, joined)
        return [EventRevoked(unit.position, last), self._modifier]

    def _noun(self, unit: LexicalUnit) -> list[Increment]:
        events: list[Increment] = []
        compound = self._phrase is not None and self._phrase.phase == "head"
        if self._phrase is None or (self._phrase.phase == "head" and self._previous != "NOUN"):
            events += self._open_bare(unit)
            compound = False
        assert self._phrase is not None
        if not compound:
            self._phrase.nouns = []
        self._phrase.nouns.append(unit.entry.lemma)
        self._phrase.phase = "head"
        noun = " ".join(self._phrase.nouns)
        events.append(HeadNoun(unit.position, self._phrase.entity, noun, unit.new_word))
        return events

    def _locate(self, unit: LexicalUnit) -> list[Increment]:
        self._preposition = None
        self._phrase = None
        if self._latest is None:
            return []
        constraint = Constraint("location", unit.entry.lemma)
        return [ModifierAttached(unit.position, self._latest, constraint)]

    def _resolve_held(self, unit: LexicalUnit) -> list[Increment]:
        held, self._held = self._held, None
        assert held is not None
        if unit.category == "LOC":
            return self._locate(unit)
        return self._open_landmark(held)

    def _open_landmark(self, determiner: LexicalUnit) -> list[Increment]:
        return self._open(determiner, determiner.text)

    def _open_bare(self, unit: LexicalUnit) -> list[Increment]:
        return self._open(unit, None)

    def _open(self, unit: LexicalUnit, determiner: str | None) -> list[Increment]:
        """Open a new entity; after a preposition, relate the nearest entity before it to it."""
        trajector, preposition = self._latest, self._preposition
        self._count += 1
        entity = f"e{self._count}"
        is_determiner = determiner is not None
        quantifier = str(unit.entry.kind) if is_determiner else "existential"
        number = unit.entry.number if is_determiner else None
        self._phrase = _OpenPhrase(entity, "determiner", [], number == "plural")
        self._latest = entity
        self._preposition = None
        events: list[Increment] = [
            EntityOpened(unit.position, entity, quantifier, number, determiner)
        ]
        if preposition is not None and trajector is not None:
            relation = preposition.entry.lemma
            events.append(RelationAttached(unit.position, trajector, relation, entity))
        return events
