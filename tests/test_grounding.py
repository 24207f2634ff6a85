"""Grounding: parser events steer visual searches; determiners decide the reply."""

from __future__ import annotations

from functools import cache

import pytest
import yaml

from kille.agent.agent import RULES
from kille.agent.grounding import Grounder, GroundingResult, phrase_of, rules_reply
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.frame import RGBDFrame
from kille.parser.logical_form import Constraint, Description, Relation
from kille.perception.search_config import SearchConfig
from kille.perception.visual_search import SearchManager


def thing(name: str, size: list[float], colour: list[int], x: float, y: float) -> dict[str, object]:
    return {
        "id": name,
        "category": "thing",
        "shape": "box",
        "size": size,
        "colour": colour,
        "texture": {"style": "plain"},
        "place": {"x": x, "y": y},
    }


SCENE = {
    "version": 1,
    "seed": 5,
    "objects": [
        thing("red-1", [0.08, 0.08, 0.06], [200, 30, 30], -0.3, 1.35),
        thing("green-1", [0.07, 0.07, 0.25], [40, 160, 60], 0.0, 1.45),
        thing("blue-1", [0.1, 0.1, 0.05], [40, 70, 170], 0.3, 1.35),
    ],
}


@cache
def frame() -> RGBDFrame:
    with SyntheticBackend(parse_scene(yaml.safe_dump(SCENE))) as backend:
        return backend.read()


UNIQUE_REPLY = "Which?"


def gist(reply: str | None) -> str | None:
    """The outcome a reply gives: "Yes." for any yes (which also says which object), "Which?" for
    the clarification question (their full wording: tests/conversation)."""
    if reply is not None and reply.startswith("Yes"):
        return "Yes."
    if reply is not None and reply.startswith("Which "):
        return "Which?"
    return reply


def worded(grounder: Grounder, result: GroundingResult) -> str | None:
    """The reply the agent's rules give to the grounder's outcome."""
    return gist(rules_reply(grounder.facts(result), result.act, RULES))


def ground(text: str, attention: bool = True) -> tuple[str | None, tuple[str, ...]]:
    grounder = Grounder(SearchManager(attention=attention))
    result = grounder.ground(text, frame())
    return worded(grounder, result), result.referents


NONE = "I could not find any {}."

DETERMINER_CASES = [
    # existentials: at least one
    ("Do you see a red object?", "Yes.", ("red-1",)),
    ("Do you see some short objects?", "Yes.", ("red-1", "blue-1")),
    ("Is there any white object?", NONE.format("white object"), ()),
    # referentials: exactly one
    ("Do you see the red object?", "Yes.", ("red-1",)),
    ("Do you see the short object?", UNIQUE_REPLY, ("red-1", "blue-1")),
    ("Pick up the white object.", NONE.format("white object"), ()),
    # universals: any number, but not none
    ("Do you see every green object?", "Yes.", ("green-1",)),
    ("Do you see all the short objects?", "Yes.", ("red-1", "blue-1")),
    ("Do you see each white object?", NONE.format("white object"), ()),
]


@pytest.mark.parametrize(("text", "reply", "referents"), DETERMINER_CASES)
def test_determiners_decide_the_reply(text: str, reply: str, referents: tuple[str, ...]) -> None:
    found_reply, found = ground(text)
    assert found_reply == reply
    assert sorted(found) == sorted(referents)


EXPECTED_BY_CLASS = {
    "existential": ("Yes.", "Yes.", NONE),
    "referential": ("Yes.", UNIQUE_REPLY, NONE),
    "universal": ("Yes.", "Yes.", NONE),
}
DETERMINERS = [
    ("a", "existential", "object"),
    ("some", "existential", "objects"),
    ("any", "existential", "objects"),
    ("the", "referential", "object"),
    ("your", "referential", "object"),
    ("every", "universal", "object"),
    ("each", "universal", "object"),
    ("all", "universal", "objects"),
    ("all the", "universal", "objects"),
]


@pytest.mark.parametrize(("determiner", "kind", "noun"), DETERMINERS)
def test_each_determiner_has_three_outcomes(determiner: str, kind: str, noun: str) -> None:
    one, several, none = EXPECTED_BY_CLASS[kind]
    assert ground(f"Do you see {determiner} red {noun}?")[0] == one
    assert ground(f"Do you see {determiner} short {noun}?")[0] == several
    assert ground(f"Do you see {determiner} white {noun}?")[0] == none.format("white object")


def test_the_paper_sentence_with_three_constraints() -> None:
    assert ground("Do you see a tall green object on the right?") == (
        NONE.format("tall green object on the right"),
        (),
    )
    assert ground("Do you see a tall green object in the centre?") == ("Yes.", ("green-1",))


def test_without_attention_the_answer_is_the_same() -> None:
    for text, reply, referents in DETERMINER_CASES:
        found_reply, found = ground(text, attention=False)
        assert (found_reply, sorted(found)) == (reply, sorted(referents)), text


def test_time_until_found_is_reported() -> None:
    result = Grounder(SearchManager()).ground("Do you see the blue object?", frame())
    assert result.outcome == "found" and result.seconds is not None and result.seconds > 0
    missing = Grounder(SearchManager()).ground("Do you see the white object?", frame())
    assert missing.seconds is None


def test_relations_ground_against_the_landmark() -> None:
    assert ground("Do you see the object to the left of the red object?") == (
        NONE.format("object to the left of the red object"),
        (),
    )
    assert ground("Do you see the short object to the right of the green object?") == (
        "Yes.",
        ("blue-1",),
    )


def test_vision_resolves_pp_attachment() -> None:
    """Only "the red object left of the green one" exists, so it is what goes to the blue one."""
    result = Grounder(SearchManager()).ground(
        "Put the red object to the left of the green object to the right of the blue object.",
        frame(),
    )
    assert str(result.act) == (
        "Instruct(put,def,[red,left_of(def,[green],object)],object,right_of(def,[blue],object))"
    )
    assert result.referents == ("red-1",)


def test_alternatives_accept_any_of_their_words() -> None:
    reply, found = ground("Do you see a red or blue object?")
    assert reply == "Yes." and sorted(found) == ["blue-1", "red-1"]
    assert ground("Do you see the red or white object?") == ("Yes.", ("red-1",))
    assert ground("Is there a white or black object?") == (
        NONE.format("white or black object"),
        (),
    )


def test_questions_about_properties_and_relations_are_verified() -> None:
    assert ground("Is the red object on the left?") == ("Yes.", ("red-1",))
    assert ground("Is the blue object on the left?") == (
        NONE.format("blue object on the left"),
        (),
    )
    assert ground("Is the blue object to the right of the red object?") == ("Yes.", ("blue-1",))
    assert ground("The green object is tall.") == ("Yes.", ("green-1",))


def test_what_colour_names_the_best_colour_word() -> None:
    assert ground("What colour is the tall object?") == ("The tall object is green.", ("green-1",))
    reply, found = ground("What color are the short objects?")
    assert reply in {"The short object is red and blue.", "The short object is blue and red."}
    assert sorted(found) == ["blue-1", "red-1"]
    assert ground("What colour is the short object?")[0] == UNIQUE_REPLY


def test_words_without_processor_are_named() -> None:
    assert ground("Is there a blue box?") == ("I do not know what a box looks like.", ())
    colours_only = SearchConfig.from_yaml(
        "version: 1\nprocessors:\n  colour: {operator: colour, words: {red: [[200, 30, 30]]}}\n"
        "  objects: {detector: clusters, words: [object]}\n",
        "colours-only",
    )
    grounder = Grounder(SearchManager(colours_only))
    result = grounder.ground("Do you see a big red object?", frame())
    assert result.outcome == "unsupported" and grounder.facts(result)["search_unsupported"] == "big"
    assert ground("Do you see a big object?") == ("Yes.", ("green-1",))


def test_acts_without_referents_are_not_grounded() -> None:
    result = Grounder(SearchManager()).ground("This is a cup.", frame())
    assert result.outcome == "nothing-to-ground" and result.referents == ()


def test_searches_narrow_while_the_words_arrive() -> None:
    grounder = Grounder(SearchManager())
    for word in ["do", "you", "see", "the"]:
        grounder.add(word)
    assert len(grounder.look(frame())["e1"]) == 3  # "the ..." is any object so far
    grounder.add("short")
    assert sorted(t.name for t in grounder.look(frame())["e1"]) == ["blue-1", "red-1"]
    grounder.add("red")
    assert [t.name for t in grounder.look(frame())["e1"]] == ["red-1"]  # before the noun
    grounder.add("object")
    result = grounder.commit(frame())
    assert (result.outcome, worded(grounder, result)) == ("found", "Yes.")


def test_revoked_words_leave_the_searches() -> None:
    grounder = Grounder(SearchManager())
    for word in ["do", "you", "see", "the", "red"]:
        grounder.add(word)
    grounder.revoke()
    for word in ["blue", "object"]:
        grounder.add(word)
    result = grounder.commit(frame())
    assert (result.outcome, result.referents) == ("found", ("blue-1",))
    assert grounder.manager.searches == ()


def test_phrases_of_descriptions() -> None:
    cup = Description("e2", "referential", noun="cup")
    book = Description(
        "e1",
        "existential",
        noun="book",
        modifiers=(Constraint("colour", "red"), Constraint("location", "left")),
        relations=(Relation("next_to", cup),),
    )
    assert phrase_of(book) == "red book on the left next to the cup"
