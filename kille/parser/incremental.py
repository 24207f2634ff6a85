"""The incremental parser: words in one at a time (add / revoke / commit), events out at once.

Each word is looked up in the lexicon (multi-word forms wait for their last word), given the
category the LALR parser can take next (lark's interactive parser, fed one token at a time), and
handed to the chunker, which emits the entity, modifier, head-noun and relation events. ``commit``
ends the utterance: the parse tree becomes dialogue acts, one per PP-attachment reading, and the
nouns the utterance taught join the lexicon.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from lark import Token
from lark.exceptions import UnexpectedInput
from lark.parsers.lalr_interactive_parser import InteractiveParser

from kille.parser.chunker import Chunker
from kille.parser.events import (
    Event,
    EventRevoked,
    HeadNoun,
    Increment,
    UtteranceComplete,
    WordEvent,
    WordNotUnderstood,
)
from kille.parser.grammar import TERMINALS, lalr_parser
from kille.parser.lexicon import LexicalEntry, Lexicon, singular_guess
from kille.parser.logical_form import DialogueAct, not_understood
from kille.parser.semantics import ActBuilder
from kille.parser.units import LexicalUnit

PUNCTUATION = '.,;:!?"()'
CONTRACTIONS = {"'s": "is", "'re": "are", "\u2019s": "is", "\u2019re": "are"}


def words_of(text: str) -> list[str]:
    """Split typed text into words: lower case, punctuation around words dropped, hyphens kept,
    "that's" read as "that is"."""
    words: list[str] = []
    for raw in text.split():
        word = raw.strip(PUNCTUATION).lower()
        ending = next((e for e in CONTRACTIONS if word.endswith(e) and len(word) > len(e)), None)
        if ending is None:
            words.append(word)
        else:
            words += [word[: -len(ending)], CONTRACTIONS[ending]]
    return [word for word in words if word]


class IncrementalParser:
    """Parses one utterance after another, word by word.

    Args:
        lexicon: The lexicon to read with and to teach new nouns to (the packaged one by default).
    """

    def __init__(self, lexicon: Lexicon | None = None) -> None:
        self.lexicon = lexicon if lexicon is not None else Lexicon.default()
        self._state = _UtteranceState.fresh()

    @property
    def words(self) -> tuple[str, ...]:
        """The words of the current utterance so far."""
        return tuple(self._state.words)

    @property
    def events(self) -> tuple[WordEvent, ...]:
        """The events of the current utterance that stand (revoked ones removed)."""
        return tuple(self._state.events)

    def add(self, word: str) -> tuple[Event, ...]:
        """Add the next word; return the events it causes (none while a multi-word form is open)."""
        cleaned = words_of(word)
        events: list[Event] = []
        for part in cleaned:
            events += self._add_word(part)
        return tuple(events)

    def revoke(self) -> tuple[Event, ...]:
        """Take back the last word (a recogniser revision); return what it took back, and the
        events it had revoked in turn, which stand again ("red or blue" → "red")."""
        if not self._state.words:
            return ()
        kept = self._state.words[:-1]
        before = list(self._state.events)
        self._state = _UtteranceState.fresh()
        for word in kept:
            self._add_word(word)
        after = self._state.events
        undone = [event for event in before if event not in after]
        restored: list[Event] = [event for event in after if event not in before]
        revoked: list[Event] = [EventRevoked(len(kept), event) for event in reversed(undone)]
        return tuple(revoked + restored)

    def commit(self) -> tuple[Event, ...]:
        """End the utterance: flush held words, build its acts, learn new nouns, start afresh."""
        state = self._state
        events: list[Event] = list(self._drain(final=True))
        flushed = state.chunker.flush()
        state.record(flushed)
        events += flushed
        readings = self._readings()
        learned = self._learn(readings[0])
        events.append(UtteranceComplete(len(state.words), readings[0], readings, learned))
        self._state = _UtteranceState.fresh()
        return tuple(events)

    def parse(self, text: str) -> list[tuple[str, tuple[Event, ...]]]:
        """Parse a whole utterance; the events per word, the last pair ``("", commit events)``."""
        trace = [(word, self.add(word)) for word in words_of(text)]
        trace.append(("", self.commit()))
        return trace

    def _add_word(self, word: str) -> list[Increment]:
        self._state.words.append(word)
        self._state.buffer.append((word, len(self._state.words) - 1))
        return self._drain(final=False)

    def _drain(self, final: bool) -> list[Increment]:
        """Turn buffered words into units, longest lexicon form first; wait on open prefixes."""
        state = self._state
        events: list[Increment] = []
        while state.buffer:
            words = [word for word, _ in state.buffer]
            if not final and self.lexicon.is_prefix(" ".join(words)):
                break
            length = next(
                (n for n in range(len(words), 0, -1) if self.lexicon.lookup(" ".join(words[:n]))),
                0,
            )
            position = state.buffer[0][1]
            if length:
                text = " ".join(words[:length])
                events += self._feed(self.lexicon.lookup(text), text, position)
            else:
                length = 1
                events += self._feed_unknown(words[0], position)
            del state.buffer[:length]
        state.record(events)
        return events

    def _feed(self, entries: Iterable[LexicalEntry], text: str, position: int) -> list[Increment]:
        acceptable = self._state.acceptable()
        for entry in entries:
            if entry.category in acceptable:
                unit = LexicalUnit(entry, position, text)
                if self._state.shift(unit):
                    return self._state.chunker.feed(unit)
        return self._fail(WordNotUnderstood(position, text, "does not fit here"))

    def _feed_unknown(self, word: str, position: int) -> list[Increment]:
        if "NOUN" not in self._state.acceptable():
            return self._fail(WordNotUnderstood(position, word, "unknown word"))
        plural = self._state.chunker.expects_plural
        lemma = singular_guess(word) if plural else word
        entry = LexicalEntry(word, "NOUN", lemma, number="plural" if plural else "singular")
        unit = LexicalUnit(entry, position, word, new_word=True)
        if not self._state.shift(unit):
            return self._fail(WordNotUnderstood(position, word, "unknown word"))
        return self._state.chunker.feed(unit)

    def _fail(self, failure: WordNotUnderstood) -> list[Increment]:
        if self._state.failure is None:
            self._state.failure = failure
        return [failure]

    def _readings(self) -> tuple[DialogueAct, ...]:
        state = self._state
        if state.failure is not None:
            return (not_understood(state.failure.word),)
        if not state.units:
            return (not_understood(),)
        try:
            tree = state.interactive.feed_eof()
        except UnexpectedInput:
            return (not_understood(),)
        return ActBuilder(state.units).readings(tree)

    def _learn(self, act: DialogueAct) -> tuple[str, ...]:
        """Teach the lexicon the head nouns of an understood act that it did not know."""
        if not act.understood:
            return ()
        heads: dict[str, str] = {}
        for event in self._state.events:
            if isinstance(event, HeadNoun):
                heads[event.entity] = event.noun
        return tuple(noun for noun in dict.fromkeys(heads.values()) if self.lexicon.add_noun(noun))


@dataclass
class _UtteranceState:
    """Everything one utterance has built so far (replayed from its words on revoke)."""

    interactive: InteractiveParser
    chunker: Chunker
    words: list[str] = field(default_factory=list)
    buffer: list[tuple[str, int]] = field(default_factory=list)
    units: list[LexicalUnit] = field(default_factory=list)
    events: list[WordEvent] = field(default_factory=list)
    failure: WordNotUnderstood | None = None

    @classmethod
    def fresh(cls) -> _UtteranceState:
        return cls(lalr_parser().parse_interactive(""), Chunker())

    def record(self, increments: list[Increment]) -> None:
        """Keep the new events; drop the ones revoked."""
        for increment in increments:
            if isinstance(increment, EventRevoked):
                self.events.remove(increment.event)
            else:
                self.events.append(increment)

    def acceptable(self) -> frozenset[str]:
        """The grammar terminals the parser can take next."""
        return frozenset(name for name in self.interactive.choices() if name in TERMINALS)

    def shift(self, unit: LexicalUnit) -> bool:
        """Feed the unit to the parser; False (and nothing changed) if the grammar rejects it."""
        saved = self.interactive.copy()
        try:
            self.interactive.feed_token(Token(unit.category, unit.text, start_pos=len(self.units)))
        except UnexpectedInput:
            self.interactive = saved
            return False
        self.units.append(unit)
        return True
