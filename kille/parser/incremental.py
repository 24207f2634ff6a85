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
from kille.parser.lexicon import OPEN_CLASS, LexicalEntry, Lexicon, singular_guess
from kille.parser.logical_form import DialogueAct, not_understood
from kille.parser.semantics import ActBuilder
from kille.parser.units import LexicalUnit

PUNCTUATION = '.,;:!?"()'
CONTRACTIONS = {"n't": "not", "'s": "is", "'re": "are", "'d": "would", "'m": "am", "'ll": "will",
                "'ve": "have"}  # fmt: skip
NEGATED_STEMS = {"ca": "can", "wo": "will", "sha": "shall"}
"""Stems of "can't", "won't", "shan't" that are not the verb."""
UNMARKED = {"whats": "what's", "wheres": "where's", "thats": "that's", "theres": "there's",
            "heres": "here's", "hows": "how's", "its": "it's", "isnt": "isn't", "arent": "aren't",
            "dont": "don't", "doesnt": "doesn't", "cant": "can't", "wont": "won't",
            "didnt": "didn't", "im": "i'm"}  # fmt: skip
"""Contractions typed without their apostrophe (a closed class of English words)."""
MAX_TYPO_DISTANCE = 1


def words_of(text: str) -> list[str]:
    """Split typed text into words: lower case, punctuation around words dropped, hyphens kept,
    contractions spelt out ("that's" is "that is", "isn't" "is not", also typed without the
    apostrophe: "whats")."""
    words: list[str] = []
    for raw in text.replace("\u2019", "'").split():
        word = raw.strip(PUNCTUATION).lower()
        word = UNMARKED.get(word, word)
        ending = next((e for e in CONTRACTIONS if word.endswith(e) and len(word) > len(e)), None)
        if ending is None:
            words.append(word)
            continue
        stem = word[: -len(ending)]
        if ending == "n't":
            stem = NEGATED_STEMS.get(stem, stem)
        words += [stem, CONTRACTIONS[ending]]
    return [word for word in words if word]


def typo_distance(a: str, b: str) -> int:
    """The optimal-string-alignment edit distance (insertions, deletions, substitutions and
    transpositions of neighbours each cost 1)."""
    rows = [list(range(len(b) + 1))]
    for i in range(1, len(a) + 1):
        row = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            cost = a[i - 1] != b[j - 1]
            row[j] = min(rows[-1][j] + 1, row[j - 1] + 1, rows[-1][j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                row[j] = min(row[j], rows[-2][j - 2] + 1)
        rows.append(row)
    return rows[-1][-1]


class IncrementalParser:
    """Parses one utterance after another, word by word.

    Args:
        lexicon: The lexicon to read with and to teach new nouns to (the packaged one by default).
    """

    def __init__(self, lexicon: Lexicon | None = None) -> None:
        self.lexicon = lexicon if lexicon is not None else Lexicon.default()
        self._state = _UtteranceState.fresh()
        self._rereading = False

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
        failed = self._state.failure is not None
        before = list(self._state.events)
        events = self._read_word(word)
        if failed or self._state.failure is None or self._rereading:
            return events
        return self._reread(before) or events

    def _reread(self, before: list[WordEvent]) -> list[Increment] | None:
        """The utterance so far read again with another category for an earlier word that has
        several ("one" the head of "the red one" or the numeral of "one red ball"; "actually" a
        correction or a filler), latest word first; None when no reading fits. Returns the
        events the new reading revokes and adds."""
        state = self._state
        self._rereading = True
        try:
            for unit in reversed(state.units):
                tried = {unit.category, state.preferred.get(unit.position)}
                others = {e.category for e in self.lexicon.lookup(unit.text)} - tried
                for category in sorted(others):
                    self._state = _UtteranceState.fresh()
                    self._state.preferred = {**state.preferred, unit.position: category}
                    for word in state.words:
                        self._read_word(word)
                    if self._state.failure is None:
                        after = self._state.events
                        undone = [e for e in before if e not in after]
                        revoked: list[Increment] = [
                            EventRevoked(len(state.words) - 1, e) for e in reversed(undone)
                        ]
                        return revoked + [e for e in after if e not in before]
            self._state = state
            return None
        finally:
            self._rereading = False

    def _read_word(self, word: str) -> list[Increment]:
        state = self._state
        state.words.append(word)
        position = len(state.words) - 1
        if self._is_filler(word):
            return []
        events: list[Increment] = []
        parts = [word]
        if not self.lexicon.knows_word(word):
            continued = self._continuation(word)
            if continued is not None:
                parts = [continued]
            else:  # the words held for a longer form make their own units now
                events += self._drain(final=True)
                parts = self._repaired(word)
        state.buffer += [(part, position) for part in parts]
        return events + self._drain(final=False)

    def _is_filler(self, word: str) -> bool:
        """A word dropped at once ("can you please tell me"), unless it may begin a longer
        form ("look for", "well done")."""
        entries = self.lexicon.lookup(word)
        filler = bool(entries) and all(entry.category == FILLER for entry in entries)
        held = " ".join([*(w for w, _ in self._state.buffer), word])
        return filler and not self.lexicon.is_prefix(word) and not self._continues(held)

    def _continues(self, form: str) -> bool:
        """True when the held words and the next one make or begin a form of several words."""
        return " " in form and (self.lexicon.is_prefix(form) or bool(self.lexicon.lookup(form)))

    def _continuation(self, word: str) -> str | None:
        """The closed-class word one typo away from ``word`` that continues the multi-word
        form the held words begin ("next too" → to), if any."""
        pending = " ".join(w for w, _ in self._state.buffer)
        if not pending:
            return None
        for candidate in sorted(self._near(word)):
            form = f"{pending} {candidate}"
            if self.lexicon.is_prefix(form) or self.lexicon.lookup(form):
                return candidate
        return None

    def _near(self, word: str) -> list[str]:
        closed = self.lexicon.closed_class()
        return [
            w
            for w in closed
            if abs(len(w) - len(word)) <= MAX_TYPO_DISTANCE
            and typo_distance(word, w) <= MAX_TYPO_DISTANCE
        ]

    def _repaired(self, word: str) -> list[str]:
        """An unknown word as the lexicon may know it: two closed-class words run together
        ("infront" → in front), or the one closed-class word a typo away that fits here ("teh"
        → the; short words only by a swap); else as heard (it may be a new noun)."""
        lexicon = self.lexicon
        closed = lexicon.closed_class()
        for cut in range(1, len(word)):
            if word[:cut] in closed and word[cut:] in closed:
                return [word[:cut], word[cut:]]
        if len(word) < 3:
            return [word]
        acceptable = self._state.acceptable() - OPEN_CLASS
        fitting = sorted(
            w
            for w in self._near(word)
            if closed[w] & acceptable and (len(word) > 3 or _transposed(word, w))
        )
        meanings = {frozenset((e.category, e.lemma) for e in lexicon.lookup(w)) for w in fitting}
        return [fitting[0]] if len(meanings) == 1 else [word]  # "colur": colour = color

    def _drain(self, final: bool) -> list[Increment]:
        """Turn buffered words into units, longest lexicon form first; wait on open prefixes."""
        state = self._state
        events: list[Increment] = []
        while state.buffer:
            words = [word for word, _ in state.buffer]
            if not final and self.lexicon.is_prefix(" ".join(words)):
                break
            length = self._form_length(words)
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

    def _form_length(self, words: list[str]) -> int:
        """How many of the buffered words make the next unit: the longest form the grammar can
        take here ("what do you know": "do", not "do you know"), else the longest form known
        (0: the first word is unknown)."""
        acceptable = self._state.acceptable() | {FILLER}
        known = [n for n in range(len(words), 0, -1) if self.lexicon.lookup(" ".join(words[:n]))]
        for n in known:
            if any(e.category in acceptable for e in self.lexicon.lookup(" ".join(words[:n]))):
                return n
        return known[0] if known else 0

    def _feed(self, entries: Iterable[LexicalEntry], text: str, position: int) -> list[Increment]:
        state = self._state
        acceptable = state.acceptable()
        preferred = state.preferred.get(position)
        if preferred == FILLER:
            return []
        entries = tuple(sorted(entries, key=lambda entry: entry.category != preferred))
        for entry in entries:
            if entry.category in acceptable:
                unit = LexicalUnit(entry, position, text)
                if state.shift(unit):
                    return state.chunker.feed(unit)
        if any(entry.category == FILLER for entry in entries):
            return []  # "um", "please": not for the grammar
        if state.units and state.units[-1].text == text:
            return []  # a disfluent repetition: "where is is the cup"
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


FILLER = "FILLER"
"""The category of words the parser drops (hesitations, "please")."""


def _transposed(word: str, other: str) -> bool:
    """True when ``other`` is ``word`` with two neighbouring letters swapped ("teh", "the")."""
    return len(word) == len(other) and sorted(word) == sorted(other) and word != other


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
    preferred: dict[int, str] = field(default_factory=dict)
    """Word position → the category to read it as first (set when re-reading)."""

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
