"""The meaning of an utterance: referring expressions and the dialogue act built from them.

Every act has a canonical string in OpenDial's functional style (``AskSee(indef,[red],object)``) so
the dialogue engine can hold it as the string value of a state variable. A referring expression
renders as three arguments, ``quantifier,[modifiers],noun``; a relation to a landmark renders as a
modifier ``relation(quantifier,[modifiers],noun)``.
"""

from __future__ import annotations

from dataclasses import dataclass

#: The noun a referring expression has until its head noun arrives ("the red ..." is an object).
PLACEHOLDER_NOUN = "object"

#: Short names of the determiner semantics in canonical strings.
QUANTIFIER_CODES: dict[str, str] = {
    "existential": "indef",
    "referential": "def",
    "universal": "all",
    "demonstrative": "dem",
}


@dataclass(frozen=True)
class Constraint:
    """A property a referent must have, e.g. ``Constraint("colour", "red")``.

    Attributes:
        kind: The property's dimension: colour, height, size, orientation or location.
        value: The word's canonical value (``centre`` for "center").
        alternatives: Further values any of which will do ("red or blue": value red,
            alternatives blue).
    """

    kind: str
    value: str
    alternatives: tuple[str, ...] = ()

    @property
    def words(self) -> tuple[str, ...]:
        """Every value that satisfies the constraint."""
        return (self.value, *self.alternatives)

    def canonical(self) -> str:
        """``red``, or ``or(red,blue)`` for alternatives."""
        return f"or({','.join(self.words)})" if self.alternatives else self.value

    def describe(self) -> str:
        """``red``, or ``red or blue``."""
        return " or ".join(self.words)


@dataclass(frozen=True)
class Relation:
    """A spatial relation from a referent towards a landmark (``next_to`` the cup)."""

    relation: str
    landmark: Description


@dataclass(frozen=True)
class Description:
    """A referring expression: what vision must find.

    Attributes:
        entity: The discourse entity's id (``e1``, ``e2`` … in the order the phrases start).
        quantifier: existential, referential, universal or demonstrative.
        number: singular or plural.
        noun: The head noun, or None while only the placeholder is known.
        modifiers: The properties (adjectives, locations) in the order they were said.
        relations: The relations towards landmarks, in the order they were said.
    """

    entity: str
    quantifier: str
    number: str = "singular"
    noun: str | None = None
    modifiers: tuple[Constraint, ...] = ()
    relations: tuple[Relation, ...] = ()

    @property
    def type(self) -> str:
        """The head noun, or the placeholder ``object``."""
        return self.noun if self.noun is not None else PLACEHOLDER_NOUN

    def canonical(self) -> str:
        """``quantifier,[modifiers],noun`` as in ``def,[red,on(def,[],box)],shoe``."""
        words = [constraint.canonical() for constraint in self.modifiers]
        words += [relation_string(relation) for relation in self.relations]
        return f"{QUANTIFIER_CODES[self.quantifier]},[{','.join(words)}],{term_atom(self.type)}"


def relation_string(relation: Relation) -> str:
    """``next_to(def,[],cup)``."""
    return f"{relation.relation}({relation.landmark.canonical()})"


def term_atom(word: str) -> str:
    """A word as one argument of a functional term: spaces become underscores (teddy_bear)."""
    return word.replace(" ", "_")


@dataclass(frozen=True)
class DialogueAct:
    """One interpretation of a finished utterance.

    Attributes:
        kind: The act's functor (``AskSee``, ``Teach`` …, see docs/parser.md).
        arguments: The canonical strings of its arguments, in order.
        referents: The referring expressions vision must ground, the main one first.
    """

    kind: str
    arguments: tuple[str, ...] = ()
    referents: tuple[Description, ...] = ()

    def __str__(self) -> str:
        if not self.arguments:
            return self.kind
        return f"{self.kind}({','.join(self.arguments)})"

    @property
    def understood(self) -> bool:
        """False for ``NotUnderstood`` acts."""
        return self.kind != NOT_UNDERSTOOD


NOT_UNDERSTOOD = "NotUnderstood"


MAX_BLAMED = 40
"""Characters of the word a NotUnderstood act names (a run of 10,000 letters is not a word)."""


def not_understood(word: str | None = None) -> DialogueAct:
    """The act for an utterance that cannot be interpreted, naming the word to blame if any."""
    return DialogueAct(NOT_UNDERSTOOD, (term_atom(word[:MAX_BLAMED]),) if word else ())
