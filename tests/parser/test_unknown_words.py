"""Unknown words: new nouns where a noun can stand, a clear result elsewhere."""

from __future__ import annotations

from parser_helpers import act_of, completion, word_events

from kille.parser.events import HeadNoun, WordNotUnderstood
from kille.parser.incremental import IncrementalParser


def test_unknown_word_in_noun_place_is_a_new_noun(parser: IncrementalParser) -> None:
    trace = parser.parse("This is a zorp.")
    head = trace[3][1][0]
    assert isinstance(head, HeadNoun) and head.noun == "zorp" and head.new_word
    complete = completion(trace[-1][1])
    assert str(complete.act) == "Teach(zorp)"
    assert complete.new_nouns == ("zorp",)


def test_learned_nouns_stay_known(parser: IncrementalParser) -> None:
    parser.parse("This is a zorp.")
    assert parser.lexicon.knows_noun("zorp")
    events = word_events(parser, "Do you see the red zorps?")
    assert events[5] == ("zorps", ["head e1: zorp"])
    assert completion(parser.parse("Is there a zorp?")[-1][1]).new_nouns == ()


def test_unknown_multi_word_noun_is_learned_whole(parser: IncrementalParser) -> None:
    parser.parse("This is a rubber duck.")
    assert parser.lexicon.knows_noun("rubber duck")
    act = act_of(parser, "Do you see the yellow rubber duck?")
    assert act == "AskSee(def,[yellow],rubber_duck)"


def test_plural_new_noun_is_learned_singular(parser: IncrementalParser) -> None:
    assert act_of(parser, "Do you see these zorps?") == "AskSee(dem,[],zorp)"
    assert parser.lexicon.knows_noun("zorp")


def test_unknown_word_elsewhere_names_the_word(parser: IncrementalParser) -> None:
    trace = parser.parse("Do you blorf the cup?")
    failure = trace[2][1][0]
    assert failure == WordNotUnderstood(2, "blorf", "unknown word")
    assert act_of(parser, "Do you blorf the cup?") == "NotUnderstood(blorf)"


def test_known_word_out_of_place_names_the_word(parser: IncrementalParser) -> None:
    trace = parser.parse("Do you see the the see?")
    failures = [e for _, es in trace for e in es if isinstance(e, WordNotUnderstood)]
    assert failures[0].word == "see" and failures[0].reason == "does not fit here"
    assert str(completion(trace[-1][1]).act) == "NotUnderstood(see)"


def test_failed_utterance_teaches_nothing(parser: IncrementalParser) -> None:
    parser.parse("Do you blorf the zorp?")
    assert not parser.lexicon.knows_noun("zorp")
