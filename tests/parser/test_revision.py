"""Revoking words (recogniser revisions) and committing utterances."""

from __future__ import annotations

from parser_helpers import completion

from kille.parser.events import EntityOpened, EventRevoked, HeadNoun, ModifierAttached
from kille.parser.incremental import IncrementalParser


def test_revoke_takes_back_the_last_words_events(parser: IncrementalParser) -> None:
    for word in ["do", "you", "see", "the", "red"]:
        parser.add(word)
    revoked = parser.revoke()
    assert len(revoked) == 1 and isinstance(revoked[0], EventRevoked)
    assert isinstance(revoked[0].event, ModifierAttached)
    assert parser.words == ("do", "you", "see", "the")
    parser.add("blue")
    parser.add("cup")
    assert str(completion(parser.commit()).act) == "AskSee(def,[blue],cup)"


def test_revoke_returns_events_newest_first(parser: IncrementalParser) -> None:
    for word in ["put", "the", "cup", "on", "the", "box"]:
        parser.add(word)
    revoked = parser.revoke()
    kinds = [type(e.event).__name__ for e in revoked if isinstance(e, EventRevoked)]
    assert kinds == ["HeadNoun", "RelationAttached", "EntityOpened"]


def test_revoke_inside_a_multi_word_preposition(parser: IncrementalParser) -> None:
    for word in ["the", "book", "is", "to", "the", "left"]:
        parser.add(word)
    assert parser.revoke() == ()
    for word in ["right", "of", "the", "mug"]:
        parser.add(word)
    assert str(completion(parser.commit()).act) == "TeachRelation(book,right_of,mug)"


def test_revoke_on_empty_utterance_is_harmless(parser: IncrementalParser) -> None:
    assert parser.revoke() == ()


def test_revoking_everything_restores_a_clean_state(parser: IncrementalParser) -> None:
    for word in ["this", "is", "a", "zorp"]:
        parser.add(word)
    while parser.words:
        parser.revoke()
    assert parser.events == ()
    assert str(completion(parser.parse("What is this?")[-1][1]).act) == "AskWhat"


def test_commit_starts_the_next_utterance(parser: IncrementalParser) -> None:
    parser.add("yes")
    assert str(completion(parser.commit()).act) == "Confirm"
    assert parser.words == ()
    (opened,) = parser.add("the")
    assert isinstance(opened, EntityOpened) and opened.entity == "e1"


def test_a_recogniser_revision_replaces_a_noun(parser: IncrementalParser) -> None:
    for word in ["pick", "up", "the", "book"]:
        parser.add(word)
    (revoked,) = parser.revoke()
    assert isinstance(revoked, EventRevoked) and isinstance(revoked.event, HeadNoun)
    (head,) = parser.add("box")
    assert isinstance(head, HeadNoun) and head.noun == "box"


def test_revoking_an_alternative_restores_the_single_modifier(parser: IncrementalParser) -> None:
    for word in ["do", "you", "see", "the", "red", "or", "blue"]:
        parser.add(word)
    changes = parser.revoke()
    assert [type(e).__name__ for e in changes] == ["EventRevoked", "ModifierAttached"]
    restored = changes[1]
    assert isinstance(restored, ModifierAttached) and restored.constraint.words == ("red",)
    parser.revoke()  # "or"
    parser.add("object")
    assert str(completion(parser.commit()).act) == "AskSee(def,[red],object)"
