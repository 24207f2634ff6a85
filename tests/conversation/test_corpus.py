"""The conversation corpus and the held-out sets: every utterance parsed to its dialogue act."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from kille.parser.events import HeadNoun, UtteranceComplete, WordNotUnderstood
from kille.parser.incremental import IncrementalParser

HERE = Path(__file__).parent
CORPUS = HERE / "corpus.yaml"
HELD_OUT = HERE / "heldout.yaml"
"""Written before the grammar was changed for them (10 of 108 parsed right then)."""
UNSEEN = HERE / "unseen.yaml"
"""Written after the changes for HELD_OUT (26 of 50 parsed right then)."""
UNSEEN2 = HERE / "unseen2.yaml"
"""Written in session 5 before its grammar changes (54 of 75 parsed right then)."""
UNSEEN3 = HERE / "unseen3.yaml"
"""Written after the changes for UNSEEN2 (20 of 22 parsed right then)."""
UNSEEN4 = HERE / "unseen4.yaml"
"""Written in session 6 before its grammar changes (71 of 92 parsed right then)."""
UNSEEN5 = HERE / "unseen5.yaml"
"""Written after the changes for UNSEEN4 (65 of 69 parsed right then)."""
TARGET = 0.95


def utterances(path: Path = CORPUS) -> list[dict[str, str]]:
    data = yaml.safe_load(path.read_text("utf-8"))
    return list(data["utterances"])


def act_of(parser: IncrementalParser, text: str) -> str:
    trace = parser.parse(text)
    return str(next(e.act for e in trace[-1][1] if isinstance(e, UtteranceComplete)))


def parse_accuracy(path: Path = CORPUS) -> tuple[float, list[tuple[str, str, str]]]:
    """The share of a set parsed to the expected act, and the misses (said, expected, got)."""
    parser = IncrementalParser()
    misses = []
    items = utterances(path)
    for item in items:
        got = act_of(parser, item["say"])
        if got != item["act"]:
            misses.append((item["say"], item["act"], got))
    return 1 - len(misses) / len(items), misses


def test_the_corpus_holds_at_least_300_utterances_of_many_acts() -> None:
    corpus = utterances()
    assert len(corpus) >= 300
    kinds = {item["act"].split("(")[0] for item in corpus}
    assert len(kinds) >= 20


def test_the_held_out_sets_hold_new_phrasings() -> None:
    sets = (HELD_OUT, UNSEEN, UNSEEN2, UNSEEN3, UNSEEN4, UNSEEN5)
    held_out = [item for path in sets for item in utterances(path)]
    assert len(held_out) >= 317
    corpus = {item["say"].lower() for item in utterances()}
    assert not [item["say"] for item in held_out if item["say"].lower() in corpus]


@pytest.mark.parametrize(
    "path", [CORPUS, HELD_OUT, UNSEEN, UNSEEN2, UNSEEN3, UNSEEN4, UNSEEN5], ids=lambda p: p.stem
)
def test_parse_accuracy_reaches_the_target(path: Path) -> None:
    accuracy, misses = parse_accuracy(path)
    size = len(utterances(path))
    print(f"{path.name}: parse accuracy {accuracy:.1%} of {size}; misses: {misses}")
    assert accuracy >= TARGET, misses


@pytest.mark.parametrize(
    "item", [u for u in utterances() if u["act"].split("(")[0] in ("Social", "AskAbilities")]
)
def test_social_turns_are_never_read_as_teaching(item: dict[str, str]) -> None:
    assert act_of(IncrementalParser(), item["say"]) == item["act"]


@pytest.mark.parametrize(
    ("said", "act"),
    [
        ("Do you see one red ball?", "AskSee(indef,[red],ball)"),  # the numeral
        ("Is the red one big?", "AskProperty(def,[red],object,[big])"),  # the head
        ("Which one is red?", "AskWhichIs(all,[],object,[red])"),
        ("Actually, what is this?", "AskWhat"),  # "actually" a filler here
        ("Actually, this is a cup.", "Correct(cup)"),  # a correction here
    ],
)
def test_a_word_of_two_categories_is_read_as_the_rest_fits(said: str, act: str) -> None:
    assert act_of(IncrementalParser(), said) == act


def test_a_word_read_again_gives_the_events_of_the_new_reading() -> None:
    parser = IncrementalParser()
    for word in "do you see one red".split():
        parser.add(word)
    events = parser.add("ball")
    assert [e.noun for e in events if isinstance(e, HeadNoun)] == ["ball"]
    assert not [e for e in parser.events if isinstance(e, WordNotUnderstood)]
    assert parser.commit()[-1].act.arguments == ("indef,[red],ball",)


@pytest.mark.parametrize(
    ("said", "word"),
    [("go forward ten meters", "go"), ("blorf zorp", "blorf"), ("fly away now", "fly")],
)
def test_a_bare_phrase_of_unknown_words_is_not_a_description(said: str, word: str) -> None:
    assert act_of(IncrementalParser(), said) == f"NotUnderstood({word})"


@pytest.mark.parametrize(
    ("said", "act"),
    [
        ("cups", "Mention(indef,[],cup)"),
        ("the zorp", "Mention(def,[],zorp)"),
        ("This is a cap.", "Teach(cap)"),  # one letter from "can": a new noun, not a typo
        ("This is a tray.", "Teach(tray)"),  # one letter from "gray"
        ("This is a hat.", "Teach(hat)"),  # one letter from "that"
        ("This is a shoebox.", "Teach(shoebox)"),
    ],
)
def test_known_nouns_and_new_nouns_stay_what_they_are(said: str, act: str) -> None:
    assert act_of(IncrementalParser(), said) == act


@pytest.mark.parametrize(
    ("said", "act"),
    [
        ("Nope, not that one.", "Reject"),
        ("Not this one.", "Reject"),
        ("No, not quite.", "Reject"),
        ("That's not the one I meant.", "Reject"),
        ("Yes, that is the one.", "Confirm"),
        ("I said book, not box.", "Correct(book)"),
    ],
)
def test_feedback_about_which_one_was_meant(said: str, act: str) -> None:
    assert act_of(IncrementalParser(), said) == act


@pytest.mark.parametrize(
    ("said", "act"),
    [
        ("Is the object in my hand red?", "AskProperty(dem,[],object,[red])"),
        ("Could you pick this up?", "Instruct(pickup,dem,[],object)"),
        ("Put the thing I am holding on the box.", "Instruct(put,dem,[],thing,on(def,[],box))"),
        ("Is the box bigger than the thing I am holding?",
         "AskCompare(big,def,[],box,dem,[],thing)"),
        ("Which one is closest, this or the box?", "AskWhich(near,dem,[],object,def,[],box)"),
        ("What would you call this?", "AskWhat"),
        ("I call this a mug.", "Teach(mug)"),
    ],
)
def test_the_object_in_focus_in_every_kind_of_act(said: str, act: str) -> None:
    assert act_of(IncrementalParser(), said) == act
