"""Partial hypotheses become words added once stable and revoked when they change."""

from __future__ import annotations

from speech_helpers import replay

from kille.speech.increments import Stabiliser, WordEdit


def test_words_wait_until_hypotheses_agree() -> None:
    stabiliser = Stabiliser(stable_after=2)
    assert stabiliser.update(["this"]) == []
    assert stabiliser.update(["this", "is"]) == [WordEdit("add", "this", 0)]
    assert stabiliser.update(["this", "is", "a"]) == [WordEdit("add", "is", 1)]


def test_a_changed_hypothesis_revokes_newest_first() -> None:
    stabiliser = Stabiliser(stable_after=2)
    edits = []
    for partial in (
        ["this", "is", "a", "cop"],
        ["this", "is", "a", "cop"],
        ["this", "is", "a", "cup"],
        ["this", "is", "a", "cup"],
    ):
        edits += stabiliser.update(partial)
    assert [e.kind for e in edits] == ["add"] * 4 + ["revoke", "add"]
    assert replay(edits) == ["this", "is", "a", "cup"]
    assert sum(edit.kind == "revoke" for edit in edits) == 1


def test_finish_brings_the_words_to_the_final_hypothesis() -> None:
    stabiliser = Stabiliser(stable_after=2)
    edits = stabiliser.update(["it", "is", "a"]) + stabiliser.update(["it", "is", "a"])
    edits += stabiliser.finish(["this", "is", "a", "box"])
    assert replay(edits) == ["this", "is", "a", "box"]
    assert [e.word for e in edits if e.kind == "revoke"] == ["a", "is", "it"]
    assert stabiliser.added == []  # ready for the next utterance
    assert stabiliser.finish([]) == []
