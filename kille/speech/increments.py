"""Words as incremental units: added when a partial hypothesis has held them, revoked when a
later one changes them (retico's add / revoke / commit)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

STABLE_AFTER = 3
"""Consecutive partial hypotheses that must agree on a word before it is added."""


@dataclass(frozen=True)
class WordEdit:
    """One increment of the recogniser's output.

    Attributes:
        kind: ``add`` (a new word at the end) or ``revoke`` (the last word added is taken back).
        word: The word.
        position: Its 0-based index in the utterance.
    """

    kind: Literal["add", "revoke"]
    word: str
    position: int


@dataclass
class Stabiliser:
    """Turns the recogniser's partial hypotheses into word edits.

    A word is added once the last ``stable_after`` partial hypotheses agree on it and on every
    word before it; when a hypothesis changes words already added they are revoked, newest
    first. :meth:`finish` makes the words match the final hypothesis.
    """

    stable_after: int = STABLE_AFTER
    added: list[str] = field(default_factory=list)
    _recent: list[tuple[str, ...]] = field(default_factory=list)

    def update(self, words: Sequence[str]) -> list[WordEdit]:
        """The edits a new partial hypothesis causes."""
        self._recent = [*self._recent, tuple(words)][-self.stable_after :]
        if len(self._recent) < self.stable_after:
            return []
        return self._move_to(_common_prefix(self._recent))

    def finish(self, words: Sequence[str]) -> list[WordEdit]:
        """The edits that make the words added those of the final hypothesis; then start anew."""
        edits = self._move_to(tuple(words))
        self.added, self._recent = [], []
        return edits

    def _move_to(self, target: tuple[str, ...]) -> list[WordEdit]:
        keep = len(_common_prefix([tuple(self.added), target]))
        edits = [
            WordEdit("revoke", self.added[i], i) for i in range(len(self.added) - 1, keep - 1, -1)
        ]
        edits += [WordEdit("add", target[i], i) for i in range(keep, len(target))]
        self.added = list(target)
        return edits


def _common_prefix(sequences: Sequence[tuple[str, ...]]) -> tuple[str, ...]:
    """The words every sequence begins with."""
    prefix: list[str] = []
    for column in zip(*sequences, strict=False):
        if len(set(column)) != 1:
            break
        prefix.append(column[0])
    return tuple(prefix)
