"""Helpers of the speech tests."""

from __future__ import annotations

from kille.speech.increments import WordEdit


def replay(edits: list[WordEdit]) -> list[str]:
    """The words edits leave, checking each revoke takes back the last word added."""
    words: list[str] = []
    for edit in edits:
        if edit.kind == "add":
            assert edit.position == len(words)
            words.append(edit.word)
        else:
            assert words and words[-1] == edit.word and edit.position == len(words) - 1
            words.pop()
    return words
