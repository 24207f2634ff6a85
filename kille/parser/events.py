"""The incremental units the parser emits as words arrive (retico's add / revoke / commit).

Every event names the position of the word that caused it (0-based, in the words added so far), so
a unit knows what it is grounded in. Entities are numbered ``e1``, ``e2`` … in the order their
phrases start; the final act's descriptions use the same ids.
"""

from __future__ import annotations

from dataclasses import dataclass

from kille.parser.logical_form import PLACEHOLDER_NOUN, Constraint, DialogueAct


@dataclass(frozen=True)
class EntityOpened:
    """A noun phrase started (at its determiner): a new discourse entity with a placeholder type."""

    position: int
    entity: str
    quantifier: str
    number: str | None
    determiner: str | None
    placeholder: str = PLACEHOLDER_NOUN

    def describe(self) -> str:
        """One line for people."""
        said = f" '{self.determiner}'" if self.determiner else ""
        number = f" {self.number}" if self.number else ""
        return f"open {self.entity}{said} {self.quantifier}{number}: {self.placeholder}"


@dataclass(frozen=True)
class ModifierAttached:
    """An adjective or a location phrase constrains an entity."""

    position: int
    entity: str
    constraint: Constraint

    def describe(self) -> str:
        """One line for people."""
        return f"modify {self.entity}: {self.constraint.kind}={self.constraint.describe()}"


@dataclass(frozen=True)
class HeadNoun:
    """The head noun arrived: ``noun`` replaces the entity's placeholder (or a shorter compound)."""

    position: int
    entity: str
    noun: str
    new_word: bool

    def describe(self) -> str:
        """One line for people."""
        news = " (new word)" if self.new_word else ""
        return f"head {self.entity}: {self.noun}{news}"


@dataclass(frozen=True)
class RelationAttached:
    """A prepositional phrase relates an entity to a landmark entity (``next_to`` e2)."""

    position: int
    entity: str
    relation: str
    landmark: str

    def describe(self) -> str:
        """One line for people."""
        return f"relate {self.entity} {self.relation} {self.landmark}"


@dataclass(frozen=True)
class WordNotUnderstood:
    """An unknown word where no noun can stand, or a known one the grammar cannot take here."""

    position: int
    word: str
    reason: str

    def describe(self) -> str:
        """One line for people."""
        return f"not understood '{self.word}': {self.reason}"


@dataclass(frozen=True)
class UtteranceComplete:
    """The utterance is committed: its dialogue act, and every PP-attachment reading of it.

    Attributes:
        act: The preferred reading (``readings[0]``), or ``NotUnderstood``.
        readings: All readings, the preferred one first (see :mod:`kille.parser.ambiguity`).
        new_nouns: Nouns this utterance taught the lexicon.
    """

    position: int
    act: DialogueAct
    readings: tuple[DialogueAct, ...]
    new_nouns: tuple[str, ...] = ()

    def describe(self) -> str:
        """One line for people."""
        others = len(self.readings) - 1
        extra = f" (+{others} other reading{'s' if others > 1 else ''})" if others > 0 else ""
        return f"complete: {self.act}{extra}"


@dataclass(frozen=True)
class EventRevoked:
    """A revoked word takes back an event it had caused."""

    position: int
    event: WordEvent

    def describe(self) -> str:
        """One line for people."""
        return f"revoke [{self.event.describe()}]"


WordEvent = EntityOpened | ModifierAttached | HeadNoun | RelationAttached | WordNotUnderstood
Increment = WordEvent | EventRevoked
Event = WordEvent | UtteranceComplete | EventRevoked
