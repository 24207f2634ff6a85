"""A lexical unit: one lexicon entry chosen for one or more words of the utterance."""

from __future__ import annotations

from dataclasses import dataclass

from kille.parser.lexicon import LexicalEntry


@dataclass(frozen=True)
class LexicalUnit:
    """What the parser feeds the grammar for a word (or a multi-word form).

    Attributes:
        entry: The lexicon entry the parser chose (its category is the grammar terminal).
        position: The 0-based index of the unit's first word in the utterance.
        text: The words as heard, lower case.
        new_word: True when the lexicon did not know the word and it is read as a new noun.
    """

    entry: LexicalEntry
    position: int
    text: str
    new_word: bool = False

    @property
    def category(self) -> str:
        """The grammar terminal."""
        return self.entry.category
