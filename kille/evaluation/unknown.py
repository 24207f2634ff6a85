"""Unknown objects: does the agent say it does not know an object it was never taught?

The tutor teaches the first categories of the bundled scene (instance 1 of each, presented twice,
as two rounds of the objects protocol do) and then asks "What is this?" about the taught objects
again (they must still be recognised) and about every instance of the categories it never
taught (they must be refused: "I do not know what this is.").
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from kille.evaluation.tutor import CATEGORIES, Answer, SimulatedTutor, evaluation_scene, instance_id

TAUGHT = 5
"""Categories taught; the other five are the unknown objects."""
INSTANCES = 3
UNKNOWN_REPLY = "do not know"


@dataclass(frozen=True)
class UnknownResults:
    """The answers about taught objects and about objects never taught."""

    known: tuple[Answer, ...]
    unknown: tuple[Answer, ...]

    @property
    def recognised(self) -> float:
        """Share of taught objects named right."""
        return sum(a.correct for a in self.known) / max(len(self.known), 1)

    @property
    def refused(self) -> float:
        """Share of untaught objects the agent said it did not know."""
        return sum(UNKNOWN_REPLY in a.reply for a in self.unknown) / max(len(self.unknown), 1)


def run_unknown(seed: int, scans: int, on_step: Callable[[], None] | None = None) -> UnknownResults:
    """Teach :data:`TAUGHT` categories twice, then query them and every untaught instance."""
    taught, untaught = CATEGORIES[:TAUGHT], CATEGORIES[TAUGHT:]
    with SimulatedTutor(evaluation_scene(seed), seed, scans=scans) as tutor:
        for _ in range(2):
            for category in taught:
                tutor.teach(instance_id(category, 1), category)
        known = [tutor.ask(instance_id(c, 1), c) for c in taught for _ in range(2)]
        if on_step is not None:
            on_step()
        unknown = [
            tutor.ask(instance_id(c, n), c) for c in untaught for n in range(1, INSTANCES + 1)
        ]
    return UnknownResults(tuple(known), tuple(unknown))
