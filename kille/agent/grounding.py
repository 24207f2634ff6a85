"""Grounding language in vision, word by word: parser events steer visual searches.

The wiring between :mod:`kille.parser` and :mod:`kille.perception.visual_search` (neither knows the
other). Each entity the parser opens starts a search, each modifier narrows it at once, the head
noun sets its type and each relation ties it to the landmark's search. When the utterance is
committed, the searches run on the frame, PP-attachment ambiguity is resolved by what they find,
and the determiner of the main referent decides the reply.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from functools import cache
from pathlib import Path

from kille.agent.actions import USER_ACT
from kille.engine import DialogueSystem, load_domain
from kille.engine.domain import Domain
from kille.engine.recorder import ReplyRecorder
from kille.frame import RGBDFrame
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
from kille.parser.lexicon import plural_of
from kille.parser.logical_form import (
    PLACEHOLDER_NOUN,
    Constraint,
    Description,
    DialogueAct,
    Relation,
)
from kille.parser.semantics import GENERIC_NOUNS
from kille.perception.segment import SegmentedObject
from kille.perception.visual_search import (
    AMBIGUOUS,
    FOUND,
    NOT_FOUND,
    SearchConstraints,
    SearchManager,
    SearchToken,
    referent_outcome,
)

#: The acts whose referring expressions are looked for (verification, as in the paper).
GROUNDED_ACTS = frozenset(
    {
        "AskSee",
        "Mention",
        "AskExists",
        "AssertExists",
        "AssertProperty",
        "AskProperty",
        "AskRelation",
        "AskWhere",
        "AskWhat",
        "AskAttribute",
        "Instruct",
        "Count",
        "AskWhich",
        "AskWhichIs",
        "AskCompare",
        "AssertCompare",
    }
)
#: Acts that compare their referents along a dimension (the act's first argument, big or tall).
COMPARING_ACTS = frozenset({"AskWhich", "AskCompare", "AssertCompare"})
RELATION_PHRASES = {
    "left_of": "to the left of",
    "right_of": "to the right of",
    "in_front_of": "in front of",
    "next_to": "next to",
    "close_to": "close to",
    "near": "near",
}
Judged = tuple[tuple[SearchToken, ...], str]
"""A search's satisfying tokens and the determiner's outcome."""
SUPERLATIVE = "superlative"
#: Facts only some outcomes give; cleared for the others, so no rule reads a past turn's.
DETAIL_FACTS = (
    "search_plural",
    "search_attribute",
    "search_position",
    "search_choices",
    "search_winner",
    "search_loser",
    "search_holds",
    "search_measure",
    "search_among",
    "search_asked",
    "search_candidates",
    "search_which_positions",
    "search_which_colours",
    "search_instruction",
    "search_goal_phrase",
    "search_choice",
    "search_actual",
    "search_neither",
    "search_nor",
    "search_subject",
    "search_denied",
    "search_focus",
)
CONTRASTIVE = frozenset({"referential", "demonstrative"})
"""Quantifiers whose location words place the object among the other candidates ("the one on the
left"; ``SearchManager.start_search``); with "a", bare plurals and "all" where the objects stand
is asked of the image ("is there a cup on the left?", "all the objects on the right")."""
CONTRASTING_ACTS = frozenset({"AskWhichIs"})
"""Acts that choose among their candidates by location ("Which one is on the left?")."""
ASKED_OF_IT = frozenset({"AskProperty", "AssertProperty", "AskWhichIs"})
"""Acts whose main referent carries, after the modifiers said, the properties asked about."""
FOCUS_ACTS = GROUNDED_ACTS - {"AskWhat"}
"""Acts whose "this" and "it" are grounded on the object in focus ("What is this?" is the
describing game's: the object memory recognises the object in focus)."""
SHOWN = "object you are showing me"
"""How the object held up or shown is named in the replies (``search_phrase``)."""
FocusFinder = Callable[[RGBDFrame], SegmentedObject | None]
"""The object in focus in a frame, or None when nothing is shown."""
PRONOUNS = frozenset({"anything", "something"})
"""Nouns that say nothing of the kind: "anything green" is worded "green object"."""
DISTANCE_WORDS = {"near": -1.0, "far": 1.0}
"""Comparison words measured by the distance from the camera (nearer: the smaller)."""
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
    """What grounding an utterance gave: outcomes, no words (the dialogue rules word them from
    :meth:`Grounder.facts`, ``dialogue_rules/grounding.yaml``).

    Attributes:
        act: The dialogue act (the reading vision chose when there were several).
        referents: Names of the objects the main referring expression picks out.
        seconds: CPU seconds of the main search until its first referent was found (None when
            nothing was found or nothing was looked for).
        outcome: ``found``, ``not-found``, ``ambiguous``, ``unsupported``,
            ``nothing-to-ground`` or ``no-view``; a landmark's outcome when the main referent was
            found but a landmark was not.
        tokens: The main search's satisfying tokens (confidences, times), in the order found.
        attribute: For ``AskAttribute``: the processor's best word for each referent, once each.
    """

    act: DialogueAct
    referents: tuple[str, ...]
    seconds: float | None
    outcome: str
    tokens: tuple[SearchToken, ...] = ()
    attribute: tuple[str, ...] = ()
    details: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class Held:
    """The object "this" or "it" is.

    Attributes:
        segment: Its segment in the frame.
        place: ``shown`` (held up or shown in the focus area), else where it stands on the
            table ("on the left").
        meant: As what it was found: what was said, or the antecedent ("the green object").
    """

    segment: SegmentedObject
    place: str
    meant: Description

    @property
    def phrase(self) -> str:
        """Its name in the replies: "green object", "object you are showing me"."""
        if self.place != "shown":
            return phrase_of(self.meant)
        generic = self.meant.type in GENERIC_NOUNS  # "the thing I am holding"
        return phrase_of(replace(self.meant, noun=None) if generic else self.meant).replace(
            PLACEHOLDER_NOUN, SHOWN, 1
        )


class Grounder:
    """Feeds words to the parser and the parser's events to visual searches.

    "This", "it", "this one" and "the object I am holding" are the object in focus: the one
    held up or shown (``focus``, what :meth:`Perception.observe` looks at) when there is one,
    else the last object a question found alone (``it`` after "Where is the red cup?"), else the
    one object on the table the words fit; with several, the reply asks which one.

    Args:
        manager: The search manager (its ``attention`` setting decides the mode).
        parser: The incremental parser (a fresh one by default).
        focus: Finds the object in focus in a frame (None: nothing is ever shown).
    """

    def __init__(
        self,
        manager: SearchManager,
        parser: IncrementalParser | None = None,
        focus: FocusFinder | None = None,
    ) -> None:
        self.manager = manager
        self.parser = parser if parser is not None else IncrementalParser()
        self.focus = focus
        self.antecedent: Description | None = None
        """The last referent a question found alone: what "it" is when nothing is shown."""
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

    def misses(self, frame: RGBDFrame) -> list[Description]:
        """The descriptions heard so far whose search finds nothing on the frame (words no
        processor handles aside: those are said at the end)."""
        found = self.look(frame)
        described = [self.partial(entity) for entity, tokens in found.items() if not tokens]
        return [
            d
            for d in described
            if d.quantifier != "demonstrative"  # "is this purple": asked of what is shown
            and not self.manager.unsupported(self._searches[d.entity])
        ]

    def partial(self, entity: str) -> Description:
        """An entity's description as the events that stand so far make it."""
        events = self.parser.events
        opened = next(e for e in events if isinstance(e, EntityOpened) and e.entity == entity)
        nouns = [e.noun for e in events if isinstance(e, HeadNoun) and e.entity == entity]
        modifiers = tuple(
            e.constraint for e in events if isinstance(e, ModifierAttached) and e.entity == entity
        )
        noun = nouns[-1] if nouns else None
        return Description(entity, opened.quantifier, opened.number or "singular", noun, modifiers)

    def commit(self, frame: RGBDFrame) -> GroundingResult:
        """End the utterance, run the searches on the frame and answer."""
        events = self.parser.commit()
        self._apply(events)
        complete = next(e for e in events if isinstance(e, UtteranceComplete))
        try:
            return self._answer(complete.act, complete.readings, frame)
        finally:
            self._end_searches()

    def ground_act(self, act: DialogueAct, frame: RGBDFrame) -> GroundingResult:
        """Ground an act built outside the parser (a question narrowed by a clarification)."""
        try:
            return self._answer(act, (act,), frame)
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
                relative = event.quantifier in CONTRASTIVE
                self._searches[event.entity] = manager.start_search(relative)
            elif isinstance(event, ModifierAttached):
                add_modifier(manager, self._searches[event.entity], event.constraint)
            elif isinstance(event, HeadNoun):
                manager.set_type(self._searches[event.entity], event.noun)
            elif isinstance(event, RelationAttached):
                search = self._searches[event.entity]
                manager.add_relation(search, event.relation, self._searches[event.landmark])

    def facts(self, result: GroundingResult) -> dict[str, object]:
        """The outcome as the ``search_*`` facts the dialogue rules answer
        (``docs/state-variables.md``)."""
        if result.outcome in ("nothing-to-ground", "no-view"):
            return {"search_outcome": result.outcome}
        main = result.act.referents[0]
        facts: dict[str, object] = dict.fromkeys(DETAIL_FACTS)
        facts |= {
            "search_outcome": result.outcome,
            "search_phrase": phrase_of(main),
            "search_noun": main.type,
            "search_referents": frozenset(result.referents),
            "search_unsupported": self._unsupported_word(main),
        }
        facts["search_plural"] = phrase_of(replace(main, noun=plural_of(main.type)))
        facts["search_count"] = str(len(result.referents))
        if result.attribute:
            facts["search_attribute"] = " and ".join(result.attribute)
        facts.update(result.details)
        return facts

    def _unsupported_word(self, description: Description) -> str | None:
        """The first word of a description (relations aside) no visual processor handles."""
        probe = self.manager.fresh_copy()
        search = search_for(probe, replace(description, relations=()), {})
        unsupported = probe.unsupported(search)
        return unsupported[0] if unsupported else None

    def _rebuild(self) -> None:
        """Searches anew from the events that stand."""
        self._end_searches()
        self._apply(self.parser.events)

    def _end_searches(self) -> None:
        for search in self._searches.values():
            self.manager.end_search(search)
        self._searches = {}

    def _answer(
        self, act: DialogueAct, readings: tuple[DialogueAct, ...], frame: RGBDFrame
    ) -> GroundingResult:
        if len(readings) > 1:
            act = resolve_attachment(
                readings, lambda d: exists(self.manager.fresh_copy(), d, frame)
            )
        asked, alternatives = split_alternative(act)
        act = replace(act, referents=asked)
        focusing = act.kind in FOCUS_ACTS
        referents = [d for d in act.referents if is_groundable(d) or (focusing and is_deictic(d))]
        if act.kind not in GROUNDED_ACTS or not referents:
            return GroundingResult(act, (), None, "nothing-to-ground")
        held: dict[int, Held] = {}  # "this", "it": the object in focus
        for index, described in enumerate(referents):
            if focusing and is_deictic(described):
                resolved = self._in_focus(act, said_part(act) if index == 0 else described, frame)
                if isinstance(resolved, GroundingResult):
                    return resolved
                held[index] = resolved
        contrasting = act.kind in CONTRASTING_ACTS
        searches = [self._search_matching(d, contrasting) for d in referents]
        self.manager.process(frame, {searches[i]: h.segment for i, h in held.items()})
        results = [self._judge(search, d) for search, d in zip(searches, referents, strict=True)]
        tokens, outcome = results[0]
        for landmark, (found, landmark_outcome) in zip(referents[1:], results[1:], strict=True):
            if landmark_outcome != FOUND and 0 in held:  # "is it left of the box?"
                missing = {"search_phrase": phrase_of(landmark), "search_noun": landmark.type}
                unsupported = self._unsupported_word(landmark)  # or no box in view
                if unsupported is not None:
                    missing["search_unsupported"] = unsupported
                return GroundingResult(act, (), None, landmark_outcome, found, (), missing)
            if outcome == FOUND and landmark_outcome != FOUND:
                outcome = landmark_outcome
        attribute: tuple[str, ...] = ()
        if act.kind == "AskAttribute" and outcome == FOUND:
            processor = act.arguments[0]
            best = [self.manager.rank_words(token, processor)[0][0] for token in tokens]
            attribute = tuple(dict.fromkeys(best))
        seconds = min((token.seconds for token in tokens), default=None)
        names = tuple(t.name for t in tokens)
        details = self._details(act, searches, results)
        for index, object_held in held.items():  # "Is this bigger than the book?"
            own = phrase_of(referents[index])
            for key in ("search_winner", "search_loser"):
                if details.get(key) == own:
                    details[key] = object_held.phrase
        if 0 in held:
            details.pop("search_position", None)
            details |= self._focus_facts(act, held[0], outcome)
        elif act.kind == "AskProperty" and alternatives is None and outcome == NOT_FOUND:
            details.update(self._denial(act, frame))
        if alternatives is not None and outcome == FOUND and len(tokens) == 1:
            details.update(self._choice(act, alternatives, tokens[0], frame))
        if outcome == FOUND and len(tokens) == 1 and 0 not in held:
            self.antecedent = said_part(act)
        return GroundingResult(act, names, seconds, outcome, tokens, attribute, details)

    def _in_focus(
        self, act: DialogueAct, said: Description, frame: RGBDFrame
    ) -> Held | GroundingResult:
        """The object "this" or "it" (as ``said``) is; when nothing is shown and the table
        holds none or several, the result to reply with (not found, or which one: the
        clarification question)."""
        located = any(c.kind == "location" for c in said.modifiers) or bool(said.relations)
        shown = None if located or self.focus is None else self.focus(frame)
        if shown is not None:
            return Held(shown, "shown", said)
        meant = said if located or self.antecedent is None else self.antecedent
        probe = self.manager.fresh_copy()
        search = search_for(probe, replace(meant, quantifier="demonstrative"), {}, True)
        everything = probe.start_search()
        probe.process(frame)
        found = probe.tokens(search)
        if len(found) == 1:
            return Held(found[0].segment, position_word(found[0], probe.tokens(everything)), meant)
        outcome = referent_outcome("demonstrative", len(found))
        details = {"search_phrase": phrase_of(meant)} | self._choices(found, probe)
        names = tuple(token.name for token in found)
        return GroundingResult(act, names, None, outcome, found, (), details)

    def _focus_facts(self, act: DialogueAct, held: Held, outcome: str) -> dict[str, str]:
        """Facts of an answer about the object in focus: ``search_focus`` (``shown``, or its
        place on the table), its name in the replies, what was asked of it (``search_asked``:
        "red", "to the left of the book") and, when a property asked does not hold, the one
        that does (``search_actual``)."""
        main, said = act.referents[0], said_part(act)
        facts = {"search_focus": held.place, "search_phrase": held.phrase}
        if held.place != "shown":
            facts["search_position"] = held.place
        asked = replace(
            main,
            modifiers=main.modifiers[len(said.modifiers) :],
            relations=main.relations[len(said.relations) :],
        )
        if asked.modifiers or asked.relations:
            facts["search_asked"] = predicate_of(asked)
        kinds = {c.kind for c in asked.modifiers}
        if outcome == NOT_FOUND and kinds and "location" not in kinds and not asked.relations:
            processor = self.manager.config.processor_of(asked.modifiers[0].value)
            token = SearchToken(0, held.segment, {}, True, 1, 0.0)
            ranked = self.manager.rank_words(token, processor) if processor else []
            if ranked:
                facts["search_actual"] = ranked[0][0]
        return facts

    def _choice(
        self, act: DialogueAct, alternatives: Constraint | Relation, token: SearchToken,
        frame: RGBDFrame,
    ) -> dict[str, str]:
        """Which alternative of "is it red or blue?", "is the cup to the left or to the right of
        the book?" holds: ``search_choice``, else ``search_neither``/``search_nor`` (and
        ``search_actual``, what holds instead, for a property)."""
        if isinstance(alternatives, Constraint):
            words = alternatives.words
            processor = self.manager.config.processor_of(words[0])
            ranked = [word for word, _ in self.manager.rank_words(token, processor or "")]
            if ranked and ranked[0] in words:
                return {"search_choice": ranked[0]}
            neither = {"search_neither": " nor ".join(words[:-1]), "search_nor": words[-1]}
            return neither | ({"search_actual": ranked[0]} if ranked else {})
        subject, landmark = act.referents[0], alternatives.landmark
        relations = alternatives.relation[len("or(") : -1].split(",")
        holding = [
            relation_phrase(Relation(r, landmark))
            for r in relations
            if exists(self.manager.fresh_copy(), _related(subject, r, landmark), frame)
        ]
        if holding:
            return {"search_choice": " and ".join(holding)}
        phrases = [relation_phrase(Relation(r, landmark)) for r in relations]
        first = RELATION_PHRASES.get(relations[0], relations[0].replace("_", " "))
        if phrases[-1].split(" the ")[0].endswith(" of"):  # "to the left nor to the right of"
            first = first.removesuffix(" of")
        return {"search_neither": first, "search_nor": phrases[-1]}

    def _denial(self, act: DialogueAct, frame: RGBDFrame) -> dict[str, str]:
        """ "Is the cup red?" when the cup is found but not red: ``search_subject`` (the cup)
        and ``search_denied`` (red), for "No, the cup is not red."."""
        main = act.referents[0]
        subject = replace(main, modifiers=main.modifiers[: listed_count(act.arguments[0])])
        if not exists(self.manager.fresh_copy(), subject, frame):
            return {}
        denied = replace(main, modifiers=main.modifiers[len(subject.modifiers) :], relations=())
        return {"search_subject": phrase_of(subject), "search_denied": predicate_of(denied)}

    def _search_matching(self, description: Description, contrasting: bool = False) -> int:
        """The incremental search for the description if it looks for exactly this (the
        preferred reading), else a new search built from the description (``contrasting``:
        its location words relative to the other candidates whatever its quantifier)."""
        landmarks = [self._search_matching(r.landmark) for r in description.relations]
        relative = contrasting or description.quantifier in CONTRASTIVE
        expected = SearchConstraints(
            tuple(c.describe() for c in description.modifiers if c.kind != SUPERLATIVE),
            description.type,
            tuple((r.relation, s) for r, s in zip(description.relations, landmarks, strict=True)),
        )
        existing = self._searches.get(description.entity)
        if (
            existing is not None
            and self.manager.constraints(existing) == expected
            and self.manager.relative(existing) == relative
        ):
            return existing
        search = search_for(self.manager, replace(description, relations=()), {}, relative)
        for relation, landmark in zip(description.relations, landmarks, strict=True):
            self.manager.add_relation(search, relation.relation, landmark)
        self._searches[f"{description.entity}/{search}"] = search
        return search

    def _judge(self, search: int, description: Description) -> tuple[tuple[SearchToken, ...], str]:
        """The search's tokens and what the description's determiner makes of them."""
        if self.manager.unsupported(search):
            return (), "unsupported"
        tokens = self.manager.tokens(search)
        for constraint in description.modifiers:
            if constraint.kind == SUPERLATIVE and tokens:
                word = self._lemma(constraint.value)
                tokens = (max(tokens, key=lambda token: self.measure(token, word)),)
        return tokens, referent_outcome(description.quantifier, len(tokens))

    def _lemma(self, form: str) -> str:
        entries = self.parser.lexicon.lookup(form)
        return entries[0].lemma if entries else form

    def measure(self, token: SearchToken, word: str) -> float:
        """How well ``word`` (big, small, tall, short) fits a token of the last frame."""
        if word in DISTANCE_WORDS:
            return DISTANCE_WORDS[word] * math.dist(token.segment.centroid, (0.0, 0.0, 0.0))
        processor = self.manager.config.processor_of(word)
        if processor is None:
            return 0.0
        return dict(self.manager.rank_words(token, processor)).get(word, 0.0)

    def _details(
        self, act: DialogueAct, searches: list[int], results: list[Judged]
    ) -> dict[str, str]:
        """Where the main referent is, the choices of an ambiguous one, and comparisons."""
        tokens, outcome = results[0]
        scene = self.manager.judged(searches[0])
        details: dict[str, str] = {}
        said_where = any(c.kind == "location" for c in act.referents[0].modifiers)
        if outcome == FOUND and len(tokens) == 1 and not said_where:
            details["search_position"] = position_word(tokens[0], scene)
        if outcome == AMBIGUOUS:
            details.update(self._choices(tokens))
        if act.kind in COMPARING_ACTS:
            details.update(self._comparison(act, results))
        if act.kind == "AskWhichIs":
            details.update(self._which_is(act, tokens, scene))
        if act.kind == "Instruct" and outcome == FOUND:
            details.update(instruction_facts(act, [found for found, _ in results]))
        return details

    def _choices(
        self, tokens: tuple[SearchToken, ...], manager: SearchManager | None = None
    ) -> dict[str, str]:
        """``search_choices`` of a clarification question: the objects by where they stand
        ("the one on the left or the one on the right"), else by colour ("the red one or the
        blue one"); none when neither tells them apart (``manager``: the one that found the
        tokens, by default the grounder's)."""
        manager = manager or self.manager
        ordered = sorted(tokens, key=_x)
        places = [f"the one {position_word(t, ordered)}" for t in ordered]
        if len(set(places)) == len(places):
            return {"search_choices": listed(places, "or")}
        colours = [f"the {manager.rank_words(t, 'colour')[0][0]} one" for t in ordered]
        if len(set(colours)) == len(colours):
            return {"search_choices": listed(colours, "or")}
        return {}

    def _which_is(
        self, act: DialogueAct, tokens: tuple[SearchToken, ...], scene: Iterable[SearchToken]
    ) -> dict[str, str]:
        """Which candidates have what was asked: by where they stand, or (asked where they
        stand) by their colour."""
        main = act.referents[0]
        known = listed_count(act.arguments[0])
        candidates = replace(main, modifiers=main.modifiers[:known], relations=())
        asked = replace(main, modifiers=main.modifiers[known:])
        details = {
            "search_asked": predicate_of(asked),
            "search_candidates": phrase_of(replace(candidates, noun=plural_of(candidates.type))),
        }
        ordered = sorted(tokens, key=_x)
        if any(c.kind == "location" for c in asked.modifiers):
            colours = [self.manager.rank_words(t, "colour")[0][0] for t in ordered]
            details["search_which_colours"] = listed(list(dict.fromkeys(colours)))
        elif ordered:
            among = list(scene)
            places = [position_word(t, among) for t in ordered]
            details["search_which_positions"] = listed(list(dict.fromkeys(places)))
        return details

    def _comparison(self, act: DialogueAct, results: list[Judged]) -> dict[str, str]:
        """``search_winner`` (what fits the act's word best) and ``search_holds`` (yes/no)."""
        word = act.arguments[0]
        if len(results) == 1:  # "which object is bigger?": among the objects found
            tokens = results[0][0]
            if len(tokens) < 2:
                return {"search_measure": word, "search_winner": "none"}
            best = max(tokens, key=lambda token: self.measure(token, word))
            return {
                "search_measure": word,
                "search_winner": f"one {position_word(best, tokens)}",
                "search_among": "two" if len(tokens) == 2 else "many",
            }
        if any(len(found) != 1 for found, _ in results[:2]):
            return {}
        first, second = (found[0] for found, _ in results[:2])
        holds = self.measure(first, word) >= self.measure(second, word)
        names = [phrase_of(d) for d in act.referents[:2]]
        return {
            "search_measure": word,
            "search_winner": names[0] if holds else names[1],
            "search_loser": names[1] if holds else names[0],
            "search_holds": "yes" if holds else "no",
        }


def split_alternative(
    act: DialogueAct,
) -> tuple[tuple[Description, ...], Constraint | Relation | None]:
    """An alternative question's referents without the alternatives (vision finds the object,
    then chooses among them), and the alternatives: a property ``or(red,blue)`` or a relation
    ``or(left_of,right_of)`` towards a landmark; (referents, None) for other acts."""
    main, rest = act.referents[0] if act.referents else None, act.referents[1:]
    if main is None:
        return act.referents, None
    if act.kind == "AskProperty" and main.modifiers and main.modifiers[-1].alternatives:
        asked = main.modifiers[listed_count(act.arguments[0]) :]
        if len(asked) == 1:
            return (replace(main, modifiers=main.modifiers[:-1]), *rest), asked[0]
    if act.kind == "AskRelation" and main.relations and main.relations[-1].relation[:3] == "or(":
        return (replace(main, relations=main.relations[:-1]), *rest), main.relations[-1]
    return act.referents, None


def is_deictic(description: Description) -> bool:
    """ "this", "it", "this one", "this cup", "the object I am holding": one object in focus."""
    return description.quantifier == "demonstrative" and description.number == "singular"


def said_part(act: DialogueAct) -> Description:
    """The act's main referent as the tutor described it: without the properties asked of it
    ("is this red?") or the relation asked about ("is it left of the box?"); itself for acts
    that ask nothing of it."""
    main = act.referents[0]
    if act.kind in ASKED_OF_IT:
        return replace(main, modifiers=main.modifiers[: listed_count(act.arguments[0])])
    if act.kind == "AskRelation" and main.relations:
        return replace(main, relations=main.relations[:-1])
    return main


def _related(subject: Description, relation: str, landmark: Description) -> Description:
    return replace(subject, relations=(Relation(relation, landmark),))


def listed(items: list[str], conjunction: str = "and") -> str:
    """ "a", "a and b", "a, b and c"."""
    if len(items) < 3:
        return f" {conjunction} ".join(items)
    return f"{', '.join(items[:-1])} {conjunction} {items[-1]}"


def listed_count(canonical: str) -> int:
    """How many modifiers the canonical description ``q,[m1,m2(…)],noun`` lists."""
    inner = canonical[canonical.index("[") + 1 : canonical.rindex("]")]
    depth, count = 0, 0
    for character in inner:
        depth += {"(": 1, "[": 1, ")": -1, "]": -1}.get(character, 0)
        count += character == "," and depth == 0
    return count + 1 if inner else 0


def predicate_of(description: Description) -> str:
    """What a description says beyond its noun, as a predicate: "red", "on the left", "next to
    the box" (several joined by "and")."""
    words = [c.describe() for c in description.modifiers if c.kind != "location"]
    words += [LOCATION_PHRASES.get(c.value, c.value) for c in description.modifiers
              if c.kind == "location"]  # fmt: skip
    words += [relation_phrase(r) for r in description.relations]
    return " and ".join(words)


def relation_phrase(relation: Relation) -> str:
    """ "next to the red box"."""
    preposition = RELATION_PHRASES.get(relation.relation, relation.relation.replace("_", " "))
    return f"{preposition} the {phrase_of(relation.landmark)}"


def instruction_facts(act: DialogueAct, found: list[tuple[SearchToken, ...]]) -> dict[str, str]:
    """``search_instruction`` (verb, object id, and the goal: relation and landmark id, or
    ``location`` and the region) and ``search_goal_phrase`` ("on the box"), when the object
    and its landmark are each one object found."""
    if any(len(tokens) != 1 for tokens in found):
        return {}
    verb, target = act.arguments[0], found[0][0].name
    if len(act.arguments) < 3:
        return {"search_instruction": f"{verb},{target}"}
    goal = act.arguments[2]
    relation = goal[: goal.index("(")]
    if relation == "location":
        region = goal[len("location(") : -1]
        return {
            "search_instruction": f"{verb},{target},location,{region}",
            "search_goal_phrase": LOCATION_PHRASES.get(region, region),
        }
    landmark = act.referents[1]
    return {
        "search_instruction": f"{verb},{target},{relation},{found[1][0].name}",
        "search_goal_phrase": relation_phrase(Relation(relation, landmark)),
    }


def position_word(token: SearchToken, among: Iterable[SearchToken]) -> str:
    """Where a token stands among others, left to right: ``on the left``, ``on the right``,
    ``in the middle``; ``on the table`` when it stands alone."""
    xs = sorted(_x(other) for other in among)
    if len(xs) < 2:
        return "on the table"
    if _x(token) <= xs[0]:
        return "on the left"
    if _x(token) >= xs[-1]:
        return "on the right"
    return "in the middle"


def _x(token: SearchToken) -> float:
    return token.segment.centroid[0]


def is_groundable(description: Description) -> bool:
    """A description vision can look for: one with a head noun or a constraint."""
    return description.noun is not None or bool(description.modifiers or description.relations)


def add_modifier(manager: SearchManager, search: int, constraint: Constraint) -> bool:
    """Narrow a search by a constraint (by any of its words when it has alternatives)."""
    if constraint.kind == SUPERLATIVE:
        return True  # chosen among the objects found (Grounder._judge)
    if constraint.alternatives:
        return manager.add_alternatives(search, constraint.words)
    return manager.add_constraint(search, constraint.value)


def search_for(
    manager: SearchManager,
    description: Description,
    searches: dict[str, int],
    relative: bool | None = None,
) -> int:
    """Start a search for the description and, recursively, for its landmarks (location words
    relative to the other candidates when ``relative``; by default for :data:`CONTRASTIVE`
    quantifiers)."""
    relative = description.quantifier in CONTRASTIVE if relative is None else relative
    search = manager.start_search(relative)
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
    words.append(PLACEHOLDER_NOUN if description.type in PRONOUNS else description.type)
    words += [
        LOCATION_PHRASES.get(c.value, c.value)
        for c in description.modifiers
        if c.kind == "location"
    ]
    words += [relation_phrase(relation) for relation in description.relations]
    return " ".join(words)


def rules_reply(facts: Mapping[str, object], act: DialogueAct, rules: Path) -> str | None:
    """What the dialogue rules say to a grounding outcome (its :meth:`Grounder.facts`) and its
    act, without perception; None when they answer it only through a perception action or
    not at all (``nothing-to-ground``)."""
    system = DialogueSystem(_domain(rules.resolve()))
    recorder = ReplyRecorder()
    system.attach(recorder)
    system.start()
    recorder.take(system)
    for variable, value in facts.items():
        system.add_content(variable, value)
    system.add_content(USER_ACT, str(act))
    replies = recorder.take(system)
    return replies[-1] if replies else None


@cache
def _domain(rules: Path) -> Domain:
    return load_domain(rules)
