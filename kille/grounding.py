"""Grounding language in vision, word by word: parser events steer visual searches.

The wiring between :mod:`kille.parser` and :mod:`kille.perception.visual_search` (neither knows the
other). Each entity the parser opens starts a search, each modifier narrows it at once, the head
noun sets its type and each relation ties it to the landmark's search. When the utterance is
committed, the searches run on the frame, PP-attachment ambiguity is resolved by what they find,
and the determiner of the main referent decides the reply.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, replace

from kille.backends.frame import RGBDFrame
from kille.parser.ambiguity import resolve_attachment
from kille.parser.events import (
    EntityOpened,
    Event,
    EventRevoked,
    HeadNoun,
    ModifierAttached,
    RelationAttached,
    UtteranceComplete,
)
from kille.parser.incremental import IncrementalParser, words_of
from kille.parser.logical_form import Constraint, Description, DialogueAct
from kille.perception.visual_search import (
    AMBIGUOUS,
    FOUND,
    SearchConstraints,
    SearchManager,
    SearchToken,
    referent_outcome,
)

#: The acts whose referring expressions are looked for (verification, as in the paper).
GROUNDED_ACTS = frozenset(
    {
        "AskSee",
        "AskExists",
        "AssertExists",
        "AssertProperty",
        "AskProperty",
        "AskRelation",
        "AskWhere",
        "AskWhat",
        "AskAttribute",
        "Instruct",
    }
)
UNIQUE_REPLY = (
    "I was not able to identify a single referent. Please use a uniquely-identifying description."
)
RELATION_PHRASES = {
    "left_of": "to the left of",
    "right_of": "to the right of",
    "in_front_of": "in front of",
    "next_to": "next to",
    "close_to": "close to",
    "near": "near",
}
LOCATION_PHRASES = {
    "left": "on the left",
    "right": "on the right",
    "top": "at the top",
    "bottom": "at the bottom",
    "centre": "in the centre",
    "middle": "in the middle",
}


@dataclass(frozen=True)
class GroundingResult:
    """What grounding an utterance gave.

    Attributes:
        act: The dialogue act (the reading vision chose when there were several).
        reply: What the robot says.
        referents: Names of the objects the main referring expression picks out.
        seconds: CPU seconds of the main search until its first referent was found (None when
            nothing was found or nothing was looked for).
        outcome: ``found``, ``not-found``, ``ambiguous``, ``unsupported`` or
            ``nothing-to-ground``.
        tokens: The main search's satisfying tokens (confidences, times), in the order found.
    """

    act: DialogueAct
    reply: str
    referents: tuple[str, ...]
    seconds: float | None
    outcome: str
    tokens: tuple[SearchToken, ...] = ()


class Grounder:
    """Feeds words to the parser and the parser's events to visual searches.

    Args:
        manager: The search manager (its ``attention`` setting decides the mode).
        parser: The incremental parser (a fresh one by default).
    """

    def __init__(self, manager: SearchManager, parser: IncrementalParser | None = None) -> None:
        self.manager = manager
        self.parser = parser if parser is not None else IncrementalParser()
        self._searches: dict[str, int] = {}

    def add(self, word: str) -> tuple[Event, ...]:
        """Add a word; its events start and narrow searches at once."""
        events = self.parser.add(word)
        if any(isinstance(event, EventRevoked) for event in events):
            self._rebuild()  # "red or blue" replaced "red"
        else:
            self._apply(events)
        return events

    def revoke(self) -> tuple[Event, ...]:
        """Take back the last word; the searches are rebuilt from the events that stand."""
        events = self.parser.revoke()
        if any(isinstance(event, EventRevoked) for event in events):
            self._rebuild()
        return events

    def look(self, frame: RGBDFrame) -> dict[str, tuple[SearchToken, ...]]:
        """Run the searches as they stand mid-utterance; entity id → its satisfying tokens.

        "Do you see the red" already finds the red objects before the noun arrives.
        """
        self.manager.process(frame)
        return {entity: self.manager.tokens(search) for entity, search in self._searches.items()}

    def commit(self, frame: RGBDFrame) -> GroundingResult:
        """End the utterance, run the searches on the frame and answer."""
        events = self.parser.commit()
        self._apply(events)
        complete = next(e for e in events if isinstance(e, UtteranceComplete))
        try:
            return self._answer(complete, frame)
        finally:
            self._end_searches()

    def ground(self, text: str, frame: RGBDFrame) -> GroundingResult:
        """Feed the words of ``text`` one by one, then commit on ``frame``."""
        for word in words_of(text):
            self.add(word)
        return self.commit(frame)

    def _apply(self, events: Iterable[Event]) -> None:
        manager = self.manager
        for event in events:
            if isinstance(event, EntityOpened):
                self._searches[event.entity] = manager.start_search()
            elif isinstance(event, ModifierAttached):
                add_modifier(manager, self._searches[event.entity], event.constraint)
            elif isinstance(event, HeadNoun):
                manager.set_type(self._searches[event.entity], event.noun)
            elif isinstance(event, RelationAttached):
                search = self._searches[event.entity]
                manager.add_relation(search, event.relation, self._searches[event.landmark])

    def _rebuild(self) -> None:
        """Searches anew from the events that stand."""
        self._end_searches()
        self._apply(self.parser.events)

    def _end_searches(self) -> None:
        for search in self._searches.values():
            self.manager.end_search(search)
        self._searches = {}

    def _answer(self, complete: UtteranceComplete, frame: RGBDFrame) -> GroundingResult:
        act = complete.act
        if len(complete.readings) > 1:
            act = resolve_attachment(
                complete.readings, lambda d: exists(self.manager.fresh_copy(), d, frame)
            )
        referents = [d for d in act.referents if is_groundable(d)]
        if act.kind not in GROUNDED_ACTS or not referents:
            return GroundingResult(
                act, f"There is nothing to look for in {act}.", (), None, "nothing-to-ground"
            )
        searches = [self._search_matching(d) for d in referents]
        self.manager.process(frame)
        results = [self._judge(search, d) for search, d in zip(searches, referents, strict=True)]
        reply, tokens, outcome = results[0]
        for landmark_reply, _tokens, landmark_outcome in results[1:]:
            if outcome == FOUND and landmark_outcome != FOUND:
                reply, outcome = landmark_reply, landmark_outcome
        if act.kind == "AskAttribute" and outcome == FOUND:
            reply = self._attribute_reply(act.arguments[0], tokens)
        seconds = min((token.seconds for token in tokens), default=None)
        names = tuple(t.name for t in tokens)
        return GroundingResult(act, reply, names, seconds, outcome, tokens)

    def _attribute_reply(self, processor: str, tokens: tuple[SearchToken, ...]) -> str:
        """ "It is red." (the best word of the processor for each referent)."""
        best = [self.manager.rank_words(token, processor)[0][0] for token in tokens]
        if not best:
            return f"I do not know how to tell its {processor}."
        words = list(dict.fromkeys(best))
        listed = words[0] if len(words) == 1 else f"{', '.join(words[:-1])} and {words[-1]}"
        return f"{'It is' if len(tokens) == 1 else 'They are'} {listed}."

    def _search_matching(self, description: Description) -> int:
        """The incremental search for the description if it looks for exactly this (the
        preferred reading), else a new search built from the description."""
        landmarks = [self._search_matching(r.landmark) for r in description.relations]
        expected = SearchConstraints(
            tuple(c.describe() for c in description.modifiers),
            description.type,
            tuple((r.relation, s) for r, s in zip(description.relations, landmarks, strict=True)),
        )
        existing = self._searches.get(description.entity)
        if existing is not None and self.manager.constraints(existing) == expected:
            return existing
        search = search_for(self.manager, replace(description, relations=()), {})
        for relation, landmark in zip(description.relations, landmarks, strict=True):
            self.manager.add_relation(search, relation.relation, landmark)
        self._searches[f"{description.entity}/{search}"] = search
        return search

    def _judge(
        self, search: int, description: Description
    ) -> tuple[str, tuple[SearchToken, ...], str]:
        manager = self.manager
        unsupported = manager.unsupported(search)
        if unsupported:
            return unsupported_reply(unsupported[0], description), (), "unsupported"
        tokens = manager.tokens(search)
        outcome = referent_outcome(description.quantifier, len(tokens))
        if outcome == FOUND:
            return "Yes.", tokens, outcome
        if outcome == AMBIGUOUS:
            return UNIQUE_REPLY, tokens, outcome
        return f"I could not find any {phrase_of(description)}.", tokens, outcome


def is_groundable(description: Description) -> bool:
    """A description vision can look for: one with a head noun or a constraint."""
    return description.noun is not None or bool(description.modifiers or description.relations)


def add_modifier(manager: SearchManager, search: int, constraint: Constraint) -> bool:
    """Narrow a search by a constraint (by any of its words when it has alternatives)."""
    if constraint.alternatives:
        return manager.add_alternatives(search, constraint.words)
    return manager.add_constraint(search, constraint.value)


def search_for(manager: SearchManager, description: Description, searches: dict[str, int]) -> int:
    """Start a search for the description and, recursively, for its landmarks."""
    search = manager.start_search()
    searches[description.entity] = search
    for constraint in description.modifiers:
        add_modifier(manager, search, constraint)
    manager.set_type(search, description.type)
    for relation in description.relations:
        landmark = search_for(manager, relation.landmark, searches)
        manager.add_relation(search, relation.relation, landmark)
    return search


def exists(manager: SearchManager, description: Description, frame: RGBDFrame) -> bool:
    """Whether vision finds at least one object matching the description (relations included)."""
    searches: dict[str, int] = {}
    search = search_for(manager, description, searches)
    manager.process(frame)
    return bool(manager.tokens(search))


def phrase_of(description: Description) -> str:
    """The description in words, without determiner: "tall green object on the right"."""
    words = [c.describe() for c in description.modifiers if c.kind != "location"]
    words.append(description.type)
    words += [
        LOCATION_PHRASES.get(c.value, c.value)
        for c in description.modifiers
        if c.kind == "location"
    ]
    for relation in description.relations:
        preposition = RELATION_PHRASES.get(relation.relation, relation.relation.replace("_", " "))
        words.append(f"{preposition} the {phrase_of(relation.landmark)}")
    return " ".join(words)


def unsupported_reply(word: str, description: Description) -> str:
    """What the robot says when no processor handles a word of the description."""
    if word == description.type:
        return f"I do not know what a {word} looks like."
    return f"I do not know how to see '{word.replace('_', ' ')}'."
