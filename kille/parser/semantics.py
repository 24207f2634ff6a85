"""From a parse tree to dialogue acts, one per PP-attachment reading.

The grammar keeps prepositional phrases flat after their noun phrase. Here every PP is attached to
an entity on the right frontier of what came before (projective attachment), which yields all
readings of "the book on the table next to the cup"; an instruction "put NP PP PP" also chooses
which PP is the destination. Readings are ordered nearest attachment first, the reading the
incremental events follow.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from lark import Token, Transformer, Tree

from kille.parser.logical_form import (
    PLACEHOLDER_NOUN,
    Constraint,
    Description,
    DialogueAct,
    Relation,
    not_understood,
    relation_string,
    term_atom,
)
from kille.parser.units import LexicalUnit

GENERIC_NOUNS = frozenset({"object", "thing", "item", "anything", "something"})


@dataclass(frozen=True)
class NounPhrase:
    """A noun phrase before its PPs are attached."""

    start: int
    quantifier: str
    number: str
    noun: str | None
    modifiers: tuple[Constraint, ...] = ()
    bare: bool = False
    new_word: str | None = None


@dataclass(frozen=True)
class Prepositional:
    """A PP: a relation towards a landmark NP, or a location (``on the left``)."""

    relation: str | None
    landmark: NounPhrase | None
    location: Constraint | None


@dataclass(frozen=True)
class Reference:
    """A noun phrase with the PPs after it, still unattached."""

    head: NounPhrase
    pps: tuple[Prepositional, ...]


@dataclass(frozen=True)
class _Modifiers:
    start: int
    constraints: tuple[Constraint, ...]


# An attachment: for each PP, the index of the noun phrase it modifies (0 = the head, i + 1 = the
# landmark of PP i).
Attachment = tuple[int, ...]


class ActBuilder:
    """Turns one parse tree of an utterance into its readings.

    Args:
        units: The lexical units fed to the parser; token ``start_pos`` indexes this list.
    """

    def __init__(self, units: Sequence[LexicalUnit]) -> None:
        self._units = units
        self._entities: dict[int, str] = {}

    def readings(self, tree: Tree[Token]) -> tuple[DialogueAct, ...]:
        """Every reading of the utterance, nearest attachment first."""
        starts = sorted(self._start(node) for node in tree.iter_subtrees() if _is_entity(node))
        self._entities = {start: f"e{index + 1}" for index, start in enumerate(starts)}
        return self._acts(_PhraseTransformer(self._units).transform(tree))

    def _start(self, node: Tree[Token]) -> int:
        first = next(node.scan_values(lambda value: isinstance(value, Token)))
        return int(first.start_pos or 0)

    def _entity(self, phrase: NounPhrase) -> str:
        return self._entities.get(phrase.start, "e0")

    def _acts(self, phrases: Tree[object]) -> tuple[DialogueAct, ...]:
        sentence = _sentence(phrases)
        builder = getattr(self, f"_act_{sentence.data}")
        acts: tuple[DialogueAct, ...] = builder(*[c for c in sentence.children if c is not None])
        return acts

    # --- noun phrases and attachment ----------------------------------------------------------

    def describe(self, phrase: NounPhrase, extra: Sequence[Constraint] = ()) -> Description:
        """The description of a noun phrase without PPs."""
        return Description(
            self._entity(phrase),
            phrase.quantifier,
            phrase.number,
            phrase.noun,
            phrase.modifiers + tuple(extra),
        )

    def reference_readings(self, reference: Reference) -> list[Description]:
        """The head's description under every attachment of its PPs."""
        return [
            self._attached(reference.head, reference.pps, attachment)
            for attachment in attachments(reference.pps)
        ]

    def _attached(
        self, head: NounPhrase, pps: Sequence[Prepositional], attachment: Attachment, index: int = 0
    ) -> Description:
        phrase = head if index == 0 else pps[index - 1].landmark
        assert phrase is not None
        locations = [
            pp.location
            for pp, target in zip(pps, attachment, strict=True)
            if target == index and pp.location is not None
        ]
        relations = tuple(
            Relation(str(pp.relation), self._attached(head, pps, attachment, number + 1))
            for number, (pp, target) in enumerate(zip(pps, attachment, strict=True))
            if target == index and pp.landmark is not None
        )
        return replace(self.describe(phrase, locations), relations=relations)

    def _destinations(
        self, object_phrase: NounPhrase, pps: Sequence[Prepositional]
    ) -> list[tuple[Description, Prepositional, Description | None]]:
        """(object, destination PP, destination landmark) for every split of "put NP PP+"."""
        found = []
        for split in range(len(pps)):
            destination = pps[split]
            rest = pps[split + 1 :]
            if destination.landmark is None and rest:
                continue
            for object_attachment in attachments(pps[:split]):
                thing = self._attached(object_phrase, pps[:split], object_attachment)
                for landmark in self._landmark_readings(destination, rest):
                    found.append((thing, destination, landmark))
        return found

    def _landmark_readings(
        self, destination: Prepositional, rest: Sequence[Prepositional]
    ) -> list[Description | None]:
        if destination.landmark is None:
            return [None]
        return list(self.reference_readings(Reference(destination.landmark, tuple(rest))))

    # --- one method per sentence rule -----------------------------------------------------------
    # Children come in the rule's order; the methods pick them by type, as indirect questions
    # ("where the cup is") give the same rule with another word order.

    def _act_copular(
        self, subject: NounPhrase | Reference, _cop: Token, complement: Tree[object]
    ) -> tuple[DialogueAct, ...]:
        result: tuple[DialogueAct, ...] = getattr(self, f"_complement_{complement.data}")(
            subject, *complement.children
        )
        return result

    def _act_called(
        self, _call: Token, subject: NounPhrase | Reference, predicate: NounPhrase
    ) -> tuple[DialogueAct, ...]:
        """ "We call this a cup.": naming, as "this is called a cup"."""
        return self._complement_naming(subject, predicate)

    def _subjects(self, subject: NounPhrase | Reference) -> list[Description]:
        if isinstance(subject, Reference):
            return self.reference_readings(subject)
        return [self.describe(subject)]

    def _complement_naming(
        self, subject: NounPhrase | Reference, *children: object
    ) -> tuple[DialogueAct, ...]:
        predicate = _phrase(children)
        assert isinstance(predicate, NounPhrase)
        if predicate.noun is None and not predicate.modifiers:  # "(yes,) that is the one"
            return (DialogueAct("Confirm"),) if _is_pronoun(subject) else (not_understood(),)
        noun = term_atom(predicate.noun or PLACEHOLDER_NOUN)
        acts = []
        for described in self._subjects(subject):
            arguments = (noun,) if _is_pronoun(subject) else (noun, described.canonical())
            acts.append(DialogueAct("Teach", arguments, (described, self.describe(predicate))))
        return tuple(acts)

    def _complement_locating(
        self, subject: NounPhrase | Reference, *pps: Prepositional
    ) -> tuple[DialogueAct, ...]:
        acts = []
        for described in self._subjects(subject):
            first, rest = pps[0], pps[1:]
            if first.location is not None:
                if rest:
                    continue
                acts.append(_property(described, (first.location,)))
                continue
            for landmark in self._landmark_readings(first, rest):
                assert landmark is not None
                arguments = (_name(described), str(first.relation), _name(landmark))
                acts.append(DialogueAct("TeachRelation", arguments, (described, landmark)))
        return tuple(acts) or (not_understood(),)

    def _complement_property(
        self, subject: NounPhrase | Reference, modifiers: _Modifiers
    ) -> tuple[DialogueAct, ...]:
        return tuple(_property(d, modifiers.constraints) for d in self._subjects(subject))

    def _complement_positive(
        self, subject: NounPhrase | Reference, *_words: object
    ) -> tuple[DialogueAct, ...]:
        return (DialogueAct("Confirm"),) if _is_pronoun(subject) else (not_understood(),)

    def _complement_negative(
        self, subject: NounPhrase | Reference, *_words: object
    ) -> tuple[DialogueAct, ...]:
        return (DialogueAct("Reject"),) if _is_pronoun(subject) else (not_understood(),)

    def _complement_negated(
        self, subject: NounPhrase | Reference, _not: Token, predicate: NounPhrase
    ) -> tuple[DialogueAct, ...]:
        """ "This is not a cup": Deny(cup); a described subject is named (Deny(cup,def,[],box))."""
        noun = term_atom(predicate.noun or PLACEHOLDER_NOUN)
        acts = []
        for described in self._subjects(subject):
            arguments = (noun,) if _is_pronoun(subject) else (noun, described.canonical())
            acts.append(DialogueAct("Deny", arguments, (described,)))
        return tuple(acts)

    def _complement_denial(
        self, subject: NounPhrase | Reference, *_words: Token
    ) -> tuple[DialogueAct, ...]:
        return (DialogueAct("Reject"),) if _is_pronoun(subject) else (not_understood(),)

    def _complement_comparison(
        self, subject: NounPhrase | Reference, *children: object
    ) -> tuple[DialogueAct, ...]:
        """ "The book is (a bit) bigger than the cup": AssertCompare(big,def,[],book,def,[],cup)."""
        word = self._lemma(_token(children, "COMPARATIVE"))
        other = children[-1]
        assert isinstance(other, NounPhrase)
        standard = self.describe(other)
        return tuple(
            DialogueAct("AssertCompare", (word, d.canonical(), standard.canonical()), (d, standard))
            for d in self._subjects(subject)
        )

    def _lemma(self, token: Token) -> str:
        return self._units[int(token.start_pos or 0)].entry.lemma

    def _act_ask_count(self, *children: object) -> tuple[DialogueAct, ...]:
        """ "How many red objects are there?": Count(indef,[red],object)."""
        subject = _phrase(children)
        assert isinstance(subject, Reference)
        pps = subject.pps + tuple(p for p in children if isinstance(p, Prepositional))
        asked = tuple(c for m in children if isinstance(m, _Modifiers) for c in m.constraints)
        head = replace(subject.head, modifiers=subject.head.modifiers + asked)  # "of them are red"
        counted = Reference(replace(head, quantifier="existential", number="plural"), pps)
        return tuple(_about("Count", d) for d in self.reference_readings(counted))

    def _act_count(self, _verb: Token, subject: Reference) -> tuple[DialogueAct, ...]:
        """ "Count the red objects.": the same question as "how many red objects are there"."""
        return self._act_ask_count(subject)

    def _act_ask_which(self, *children: object) -> tuple[DialogueAct, ...]:
        """ "Which object is bigger?": AskWhich(big,all,[],object): the candidates compared."""
        parts = _flat(children)
        word = self._lemma(_token(parts, "COMPARATIVE", "SUPERLATIVE"))
        candidates = self._candidates(next((p for p in parts if isinstance(p, NounPhrase)), None))
        return (DialogueAct("AskWhich", (word, candidates.canonical()), (candidates,)),)

    def _act_ask_which_of(self, *children: object) -> tuple[DialogueAct, ...]:
        """ "Which is bigger, the cup or the book?": AskWhich(big,def,[],cup,def,[],book)."""
        parts = _flat(children)
        first, _or, second = parts[-3:]
        measure = _token(parts, "COMPARATIVE", "SUPERLATIVE")
        options = (self.describe(first), self.describe(second))  # type: ignore[arg-type]
        arguments = (self._lemma(measure), *(o.canonical() for o in options))
        return (DialogueAct("AskWhich", arguments, options),)

    def _act_ask_which_is(self, *children: object) -> tuple[DialogueAct, ...]:
        """ "Which one is red?": AskWhichIs(all,[],object,[red]): the candidates that have the
        properties (or stand in the relations) asked about."""
        parts = _flat(children)
        phrase = next((p for p in parts if isinstance(p, NounPhrase)), None)
        candidates = self._candidates(phrase)
        head = NounPhrase(phrase.start if phrase else -1, "universal", "plural", candidates.noun)
        constraints = tuple(c for p in parts if isinstance(p, _Modifiers) for c in p.constraints)
        asked = Reference(replace(head, modifiers=constraints), _pps(parts))
        acts = []
        for reading in self.reference_readings(asked):
            verified = replace(reading, modifiers=candidates.modifiers + reading.modifiers)
            asked_words = [c.canonical() for c in reading.modifiers]
            asked_words += [relation_string(r) for r in reading.relations]
            arguments = (candidates.canonical(), f"[{','.join(asked_words)}]")
            acts.append(DialogueAct("AskWhichIs", arguments, (verified,)))
        return tuple(acts) or (not_understood(),)

    def _candidates(self, phrase: object) -> Description:
        """The objects a which-question chooses among: all objects of the phrase's kind."""
        if not isinstance(phrase, NounPhrase):
            return Description("e0", "universal", "plural", PLACEHOLDER_NOUN)
        noun = phrase.noun if phrase.noun is not None else PLACEHOLDER_NOUN
        return replace(self.describe(phrase), quantifier="universal", number="plural", noun=noun)

    def _act_ask_abilities(self, *children: Token) -> tuple[DialogueAct, ...]:
        """ "What can you do?": AskAbilities."""
        return (DialogueAct("AskAbilities"),)

    def _act_social(self, *children: Token) -> tuple[DialogueAct, ...]:
        """ "Thank you.": Social(thanks); "Hello.": Social(greeting)."""
        return (DialogueAct("Social", (self._lemma(children[0]),)),)

    def _act_select(self, *children: object) -> tuple[DialogueAct, ...]:
        """An answer to "which one?": "the one on the left" → Select(def,[left],object)."""
        start = next((c.start for c in children if isinstance(c, NounPhrase)), -1)
        locations = tuple(c for c in children if isinstance(c, Constraint))
        head = NounPhrase(start, "referential", "singular", None, locations)
        pps = tuple(c for c in children if isinstance(c, Prepositional))
        return self._selection(Reference(head, pps))

    def _selection(self, reference: Reference) -> tuple[DialogueAct, ...]:
        head = replace(reference.head, quantifier="referential", number="singular")
        acts = [_about("Select", d) for d in self.reference_readings(replace(reference, head=head))]
        return tuple(acts) or (not_understood(),)

    def _act_ask_what(self, *children: object) -> tuple[DialogueAct, ...]:
        holding = [c for c in children if isinstance(c, Token) and c.type == "HOLDING"]
        if holding:  # "what am I holding?": the object in focus
            held = NounPhrase(int(holding[0].start_pos or 0), "demonstrative", "singular", None)
            return (DialogueAct("AskWhat", (), tuple(self._subjects(held))),)
        if not any(isinstance(c, NounPhrase | Reference) for c in children):  # what is left of X
            head = NounPhrase(-1, "existential", "singular", None)
            return tuple(
                _about("AskWhat", d)
                for d in self.reference_readings(Reference(head, _pps(children)))
            )
        subject = _phrase(children)
        if _is_pronoun(subject):
            return (DialogueAct("AskWhat", (), tuple(self._subjects(subject))),)
        return tuple(_about("AskWhat", d) for d in self._subjects(subject))

    def _act_ask_attribute(self, *children: object) -> tuple[DialogueAct, ...]:
        """ "What colour is the cup?", "How big is the box?": AskAttribute(colour,def,[],cup)."""
        dimension = _token(children, "DIMENSION", "ADJ")
        entry = self._units[int(dimension.start_pos or 0)].entry
        kind = entry.lemma if dimension.type == "DIMENSION" else str(entry.kind)
        return tuple(
            DialogueAct("AskAttribute", (kind, d.canonical()), (d,))
            for d in self._subjects(_phrase(children))
        )

    def _act_ask_where(self, *children: object) -> tuple[DialogueAct, ...]:
        if not any(isinstance(c, NounPhrase | Reference) for c in children):  # what do you see
            return (DialogueAct("AskWhere"),)
        readings = self._subjects(_phrase(children))
        if len(readings) == 1 and _is_all_objects(readings[0]):
            return (DialogueAct("AskWhere", (), (readings[0],)),)
        return tuple(_about("AskWhere", d) for d in readings)

    def _act_show(self, _verb: Token, subject: NounPhrase | Reference) -> tuple[DialogueAct, ...]:
        """ "Show me the red cup.": where it is (AskWhere), the robot having no arm to point."""
        return self._act_ask_where(subject)

    def _act_again(self, _word: Token, subject: Reference) -> tuple[DialogueAct, ...]:
        """ "And the box?": AskAgain(def,[],box), the last question asked about the box."""
        return tuple(_about("AskAgain", d) for d in self.reference_readings(subject))

    def _act_ask_see(self, *children: object) -> tuple[DialogueAct, ...]:
        return tuple(_about("AskSee", d) for d in self._subjects(_phrase(children)))

    def _act_ask_exists(self, *children: object) -> tuple[DialogueAct, ...]:
        subject = _phrase(children)
        assert isinstance(subject, Reference)
        return tuple(_about("AskExists", d) for d in self.reference_readings(subject))

    def _act_assert_exists(
        self, _there: Token, _cop: Token, subject: Reference
    ) -> tuple[DialogueAct, ...]:
        return tuple(_about("AssertExists", d) for d in self.reference_readings(subject))

    def _act_mention(self, subject: Reference) -> tuple[DialogueAct, ...]:
        """A bare description; "the one on the left" (no noun) answers a clarification
        question; words never heard without a determiner are not a description."""
        head = subject.head
        if head.noun is None:
            return self._selection(subject)
        if head.bare and head.new_word is not None:
            return (not_understood(head.new_word),)
        return tuple(_about("Mention", d) for d in self.reference_readings(subject))

    def _act_ask_is(self, *children: object) -> tuple[DialogueAct, ...]:
        """A copular question: the statement's act, asked."""
        cop = _token(children, "COP")
        subject = _phrase(children)
        complement = next(c for c in children if isinstance(c, Tree))
        return _questions(self._act_copular(subject, cop, complement))

    def _act_ask_statement(self, *children: object) -> tuple[DialogueAct, ...]:
        """ "Do you think this is a cup?": the statement's act, asked, as "Is this a cup?"."""
        statement = next(c for c in children if isinstance(c, Tree))
        return _questions(self._statement(statement))

    def _statement(self, statement: Tree[object]) -> tuple[DialogueAct, ...]:
        """The act of a statement rule (copular, called, presented)."""
        acts: tuple[DialogueAct, ...] = getattr(self, f"_act_{statement.data}")(
            *statement.children
        )
        return acts

    def _act_presented(
        self, subject: NounPhrase, predicate: NounPhrase
    ) -> tuple[DialogueAct, ...]:
        """ "I am showing you a glass.": naming the object in focus, as "this is a glass"."""
        return self._complement_naming(subject, predicate)

    def _act_correction(self, _answer: Token, said: object) -> tuple[DialogueAct, ...]:
        """ "No, this is a book" / "Yes, it is a cup": naming the object in focus in answer to
        feedback is a correction; "No, the left one" a selection; feedback stays feedback."""
        if isinstance(said, Reference):
            return self._act_mention(said)
        assert isinstance(said, Tree)
        if said.data == "select":
            return self._act_select(*said.children)
        acts = self._statement(said)
        return tuple(
            DialogueAct("Correct", act.arguments, act.referents)
            if act.kind == "Teach" and len(act.arguments) == 1
            else act
            for act in acts
        )

    def _act_pick(self, verb: Token, *children: object) -> tuple[DialogueAct, ...]:
        lemma = self._units[int(verb.start_pos or 0)].entry.lemma
        return tuple(
            DialogueAct("Instruct", (lemma, d.canonical()), (d,))
            for d in self._subjects(_phrase(children))
        )

    def _act_put(
        self, verb: Token, thing: NounPhrase, *pps: Prepositional
    ) -> tuple[DialogueAct, ...]:
        lemma = self._units[int(verb.start_pos or 0)].entry.lemma
        acts = []
        for described, destination, landmark in self._destinations(thing, pps):
            if landmark is None:
                assert destination.location is not None
                goal = f"location({destination.location.value})"
                referents: tuple[Description, ...] = (described,)
            else:
                goal = relation_string(Relation(str(destination.relation), landmark))
                referents = (described, landmark)
            acts.append(DialogueAct("Instruct", (lemma, described.canonical(), goal), referents))
        return tuple(acts)

    def _act_confirm(self, *_children: object) -> tuple[DialogueAct, ...]:
        return (DialogueAct("Confirm"),)

    def _act_reject(self, *_children: object) -> tuple[DialogueAct, ...]:
        return (DialogueAct("Reject"),)

    def _act_correct(self, *children: object) -> tuple[DialogueAct, ...]:
        phrase = _phrase(children)
        assert isinstance(phrase, NounPhrase)
        pps = tuple(c for c in children if isinstance(c, Prepositional))
        if phrase.noun is None:  # "I mean the one on the left"
            return self._selection(Reference(phrase, pps))
        noun = term_atom(phrase.noun)
        return (DialogueAct("Correct", (noun,), (self.describe(phrase),)),)

    def _act_forget(self, _verb: Token, *children: object) -> tuple[DialogueAct, ...]:
        subject = _phrase(children)
        if isinstance(subject, NounPhrase):  # "forget what a cup is"
            subject = Reference(subject, ())
        noun = term_atom(subject.head.noun or PLACEHOLDER_NOUN)
        return tuple(DialogueAct("Forget", (noun,), (d,)) for d in self.reference_readings(subject))


def _phrase(children: Sequence[object]) -> NounPhrase | Reference:
    """The first noun phrase (or reference) among a rule's children."""
    return next(c for c in children if isinstance(c, NounPhrase | Reference))


def _pps(children: Sequence[object]) -> tuple[Prepositional, ...]:
    return tuple(c for c in children if isinstance(c, Prepositional))


def _token(children: Sequence[object], *types: str) -> Token:
    """The first token of one of the types among a rule's children."""
    return next(c for c in children if isinstance(c, Token) and c.type in types)


def _flat(children: Sequence[object]) -> list[object]:
    """Children with the ``which`` phrase ("which of the boxes") spread out."""
    flat: list[object] = []
    for child in children:
        if isinstance(child, Tree) and child.data == "which":
            flat += child.children
        else:
            flat.append(child)
    return flat


def attachments(pps: Sequence[Prepositional]) -> list[Attachment]:
    """Every projective attachment of ``pps`` after a head noun phrase, nearest attachment first.

    Each PP modifies a noun phrase on the right frontier of what precedes it: the head, or the
    landmark of an earlier PP not closed off by a later attachment higher up.
    """
    return [tuple(choice) for choice in _attach(pps, 0, [0])]


def _attach(pps: Sequence[Prepositional], index: int, frontier: list[int]) -> list[list[int]]:
    if index == len(pps):
        return [[]]
    found = []
    for depth in range(len(frontier) - 1, -1, -1):
        grown = frontier[: depth + 1]
        if pps[index].landmark is not None:
            grown = grown + [index + 1]
        for rest in _attach(pps, index + 1, grown):
            found.append([frontier[depth], *rest])
    return found


QUESTIONS = {
    "AssertCompare": "AskCompare",
    "Teach": "AskIs",
    "AssertProperty": "AskProperty",
    "TeachRelation": "AskRelation",
}
"""The question asking each kind of statement."""


def _questions(statements: Sequence[DialogueAct]) -> tuple[DialogueAct, ...]:
    return tuple(
        _asked(act, QUESTIONS[act.kind]) if act.kind in QUESTIONS else not_understood()
        for act in statements
    )


def _asked(statement: DialogueAct, kind: str) -> DialogueAct:
    """The question of a statement; a relation asked about is carried by the subject's
    description, so vision verifies it."""
    if kind != "AskRelation":
        return replace(statement, kind=kind)
    subject, landmark = statement.referents
    relation = Relation(statement.arguments[1], landmark)
    verified = replace(subject, relations=subject.relations + (relation,))
    return DialogueAct(kind, statement.arguments, (verified, landmark))


def _property(described: Description, constraints: tuple[Constraint, ...]) -> DialogueAct:
    """AssertProperty; its referent carries the properties, so vision verifies them."""
    values = ",".join(constraint.canonical() for constraint in constraints)
    verified = replace(described, modifiers=described.modifiers + constraints)
    return DialogueAct("AssertProperty", (described.canonical(), f"[{values}]"), (verified,))


def _about(kind: str, described: Description) -> DialogueAct:
    return DialogueAct(kind, (described.canonical(),), (described,))


def _name(described: Description) -> str:
    if described.noun is None and described.quantifier == "demonstrative":
        return "this"
    return term_atom(described.type)


def _is_pronoun(subject: object) -> bool:
    """ "this", "it", "this one": the object in focus."""
    if isinstance(subject, Reference) and not subject.pps:
        subject = subject.head
    return (
        isinstance(subject, NounPhrase)
        and subject.quantifier == "demonstrative"
        and (subject.noun is None or (subject.noun in GENERIC_NOUNS and not subject.modifiers))
    )


def _is_all_objects(described: Description) -> bool:
    return (
        described.number == "plural"
        and described.type in GENERIC_NOUNS
        and not described.modifiers
        and not described.relations
    )


def _is_entity(node: Tree[Token]) -> bool:
    return node.data in ("np", "pronoun", "demonstrative", "presenting")


def _sentence(tree: Tree[object]) -> Tree[object]:
    """The sentence rule under ``start`` (skipping PLEASE and "do you" of requests)."""
    for child in tree.children:
        if isinstance(child, Tree):
            return child
    raise ValueError("a parse without a sentence")


class _PhraseTransformer(Transformer[Token, Tree[object]]):
    """Bottom-up: tokens → NounPhrase / Prepositional / Reference; sentence rules stay trees."""

    def __init__(self, units: Sequence[LexicalUnit]) -> None:
        super().__init__()
        self._units = units

    def _unit(self, token: Token) -> LexicalUnit:
        return self._units[int(token.start_pos or 0)]

    def determiner(self, tokens: list[Token]) -> NounPhrase:
        first = self._unit(tokens[0]).entry
        if tokens[0].type == "NUMERAL":  # "one red ball"
            return NounPhrase(int(tokens[0].start_pos or 0), "existential", "singular", None)
        number = next(
            (self._unit(t).entry.number for t in tokens if self._unit(t).entry.number), None
        )
        return NounPhrase(
            int(tokens[0].start_pos or 0),
            str(first.kind),
            number or "",
            None,
        )

    def pronoun(self, tokens: list[Token]) -> NounPhrase:
        entry = self._unit(tokens[0]).entry
        return NounPhrase(
            int(tokens[0].start_pos or 0),
            "demonstrative",
            entry.number or "singular",
            None,
        )

    def presenting(self, tokens: list[Token]) -> NounPhrase:
        """ "I am showing you (a glass)": the object in focus, as "this"."""
        return NounPhrase(int(tokens[0].start_pos or 0), "demonstrative", "singular", None)

    def held(self, children: list[object]) -> NounPhrase:
        """ "the object I am holding": the object in focus, as "this"."""
        phrase = children[0]
        assert isinstance(phrase, NounPhrase)
        return replace(phrase, quantifier="demonstrative", number="singular")

    def demonstrative(self, children: list[object]) -> NounPhrase:
        """A demonstrative with a head noun after "is": "is this one ...", "is this thing ..."."""
        token, head = children
        assert isinstance(token, Token) and isinstance(head, NounPhrase)
        pronoun = self.pronoun([token])
        return replace(head, start=pronoun.start, quantifier="demonstrative", number=pronoun.number)

    def modifier(self, tokens: list[Token]) -> tuple[int, Constraint]:
        if tokens[0].type == "LOC":  # "the left one"
            location = Constraint("location", self._unit(tokens[0]).entry.lemma)
            return int(tokens[0].start_pos or 0), location
        entries = [self._unit(t).entry for t in tokens if t.type == "ADJ"]
        lemmas = tuple(dict.fromkeys(entry.lemma for entry in entries))
        constraint = Constraint(str(entries[0].kind), lemmas[0], lemmas[1:])
        return int(tokens[0].start_pos or 0), constraint

    def modifiers(self, constraints: list[tuple[int, Constraint]]) -> _Modifiers:
        return _Modifiers(constraints[0][0], tuple(c for _, c in constraints))

    def head(self, tokens: list[Token]) -> NounPhrase:
        units = [self._unit(token) for token in tokens]
        start = int(tokens[0].start_pos or 0)
        if tokens[0].type == "ONE" and len(tokens) == 1:  # "the red one": noun from context
            number = "plural" if units[0].text == "ones" else "singular"
            return NounPhrase(start, "", number, None)
        if tokens[0].type == "ONE":  # "one cup": a numeral
            units = units[1:]
        noun = " ".join(unit.entry.lemma for unit in units)
        new = next((unit.text for unit in units if unit.new_word), None)
        return NounPhrase(start, "", units[-1].entry.number or "singular", noun, new_word=new)

    def nominal(self, children: list[object]) -> NounPhrase:
        head = children[-1]
        assert isinstance(head, NounPhrase)
        constraints: list[Constraint] = []
        start = head.start
        for child in reversed(children[:-1]):
            if isinstance(child, _Modifiers):
                constraints[:0] = child.constraints
                start = child.start
            elif isinstance(child, Token):  # a superlative: "the biggest cup"
                constraints.insert(0, Constraint("superlative", self._unit(child).text))
                start = int(child.start_pos or 0)
        if not constraints:
            return head
        return replace(head, start=start, modifiers=tuple(constraints))

    def np(self, children: list[NounPhrase]) -> NounPhrase:
        nominal = children[-1]
        if len(children) == 1:
            return replace(nominal, quantifier="existential", bare=True)
        determiner = children[0]
        quantifier = determiner.quantifier
        number = determiner.number or nominal.number
        if quantifier == "referential" and nominal.number == "plural":
            quantifier = "universal"
        return replace(nominal, start=determiner.start, quantifier=quantifier, number=number)

    def ref(self, children: list[object]) -> Reference:
        head = children[0]
        assert isinstance(head, NounPhrase)
        after = [c for c in children[1:] if isinstance(c, _Modifiers)]  # "anything red"
        if after:
            head = replace(head, modifiers=head.modifiers + after[0].constraints)
        return Reference(head, tuple(c for c in children[1:] if isinstance(c, Prepositional)))

    def relation(self, children: list[object]) -> Prepositional:
        preposition, landmark = children
        assert isinstance(preposition, Token) and isinstance(landmark, NounPhrase)
        return Prepositional(self._unit(preposition).entry.lemma, landmark, None)

    def alternative(self, children: list[object]) -> Prepositional:
        """One landmark, a choice of relations: or(left_of,right_of)."""
        first, _or, second, landmark = children
        assert isinstance(first, Token) and isinstance(second, Token)
        assert isinstance(landmark, NounPhrase)
        lemmas = dict.fromkeys(self._unit(t).entry.lemma for t in (first, second))
        return Prepositional(f"or({','.join(lemmas)})", landmark, None)

    def select(self, children: list[object]) -> Tree[object]:
        """Keeps the determiner's position and a bare location ("the left one") as a
        constraint."""
        kept: list[object] = []
        for child in children:
            if isinstance(child, Token) and child.type == "LOC":
                kept.append(Constraint("location", self._unit(child).entry.lemma))
            elif not isinstance(child, Token):
                kept.append(child)
        return Tree("select", kept)

    def location(self, children: list[object]) -> Prepositional:
        place = children[-1]
        assert isinstance(place, Constraint)
        return Prepositional(None, None, place)

    def place(self, children: list[object]) -> Constraint:
        token = children[-1]
        assert isinstance(token, Token)
        return Constraint("location", self._unit(token).entry.lemma)
