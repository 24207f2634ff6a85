"""Grounding: parser events steer visual searches; determiners decide the reply."""

from __future__ import annotations

import pytest

from kille.agent.agent import RULES
from kille.agent.grounding import Grounder, GroundingResult, phrase_of, rules_reply
from kille.frame import RGBDFrame
from kille.parser.logical_form import Constraint, Description, Relation
from kille.perception.search_config import SearchConfig
from kille.perception.visual_search import SearchManager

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


def ground(
    frame: RGBDFrame, text: str, attention: bool = True
) -> tuple[str | None, tuple[str, ...]]:
    grounder = Grounder(SearchManager(attention=attention))
    result = grounder.ground(text, frame)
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
def test_determiners_decide_the_reply(
    text: str, reply: str, referents: tuple[str, ...], three_boxes: RGBDFrame
) -> None:
    found_reply, found = ground(three_boxes, text)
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
def test_each_determiner_has_three_outcomes(
    determiner: str, kind: str, noun: str, three_boxes: RGBDFrame
) -> None:
    one, several, none = EXPECTED_BY_CLASS[kind]
    assert ground(three_boxes, f"Do you see {determiner} red {noun}?")[0] == one
    assert ground(three_boxes, f"Do you see {determiner} short {noun}?")[0] == several
    assert ground(three_boxes, f"Do you see {determiner} white {noun}?")[0] == none.format(
        "white object"
    )


def test_the_paper_sentence_with_three_constraints(three_boxes: RGBDFrame) -> None:
    assert ground(three_boxes, "Do you see a tall green object on the right?") == (
        NONE.format("tall green object on the right"),
        (),
    )
    assert ground(three_boxes, "Do you see a tall green object in the centre?") == (
        "Yes.",
        ("green-1",),
    )


def test_without_attention_the_answer_is_the_same(three_boxes: RGBDFrame) -> None:
    for text, reply, referents in DETERMINER_CASES:
        found_reply, found = ground(three_boxes, text, attention=False)
        assert (found_reply, sorted(found)) == (reply, sorted(referents)), text


def test_time_until_found_is_reported(three_boxes: RGBDFrame) -> None:
    result = Grounder(SearchManager()).ground("Do you see the blue object?", three_boxes)
    assert result.outcome == "found" and result.seconds is not None and result.seconds > 0
    missing = Grounder(SearchManager()).ground("Do you see the white object?", three_boxes)
    assert missing.seconds is None


def test_relations_ground_against_the_landmark(three_boxes: RGBDFrame) -> None:
    assert ground(three_boxes, "Do you see the object to the left of the red object?") == (
        NONE.format("object to the left of the red object"),
        (),
    )
    assert ground(three_boxes, "Do you see the short object to the right of the green object?") == (
        "Yes.",
        ("blue-1",),
    )


def test_vision_resolves_pp_attachment(three_boxes: RGBDFrame) -> None:
    """Only "the red object left of the green one" exists, so it is what goes to the blue one."""
    result = Grounder(SearchManager()).ground(
        "Put the red object to the left of the green object to the right of the blue object.",
        three_boxes,
    )
    assert str(result.act) == (
        "Instruct(put,def,[red,left_of(def,[green],object)],object,right_of(def,[blue],object))"
    )
    assert result.referents == ("red-1",)


def test_alternatives_accept_any_of_their_words(three_boxes: RGBDFrame) -> None:
    reply, found = ground(three_boxes, "Do you see a red or blue object?")
    assert reply == "Yes." and sorted(found) == ["blue-1", "red-1"]
    assert ground(three_boxes, "Do you see the red or white object?") == ("Yes.", ("red-1",))
    assert ground(three_boxes, "Is there a white or black object?") == (
        NONE.format("white or black object"),
        (),
    )


def test_questions_about_properties_and_relations_are_verified(three_boxes: RGBDFrame) -> None:
    assert ground(three_boxes, "Is the red object on the left?") == ("Yes.", ("red-1",))
    assert ground(three_boxes, "Is the blue object on the left?") == (
        "No, the blue object is not on the left.",  # found, but not there
        (),
    )
    assert ground(three_boxes, "Is the blue object to the right of the red object?") == (
        "Yes.",
        ("blue-1",),
    )
    assert ground(three_boxes, "The green object is tall.") == ("Yes.", ("green-1",))


def test_what_colour_names_the_best_colour_word(three_boxes: RGBDFrame) -> None:
    assert ground(three_boxes, "What colour is the tall object?") == (
        "The tall object is green.",
        ("green-1",),
    )
    reply, found = ground(three_boxes, "What color are the short objects?")
    assert reply in {"The short object is red and blue.", "The short object is blue and red."}
    assert sorted(found) == ["blue-1", "red-1"]
    assert ground(three_boxes, "What colour is the short object?")[0] == UNIQUE_REPLY


def test_words_without_processor_are_named(three_boxes: RGBDFrame) -> None:
    assert ground(three_boxes, "Is there a blue box?") == (
        "I do not know what a box looks like.",
        (),
    )
    colours_only = SearchConfig.from_yaml(
        "version: 1\nprocessors:\n  colour: {operator: colour, words: {red: [[200, 30, 30]]}}\n"
        "  objects: {detector: clusters, words: [object]}\n",
        "colours-only",
    )
    grounder = Grounder(SearchManager(colours_only))
    result = grounder.ground("Do you see a big red object?", three_boxes)
    assert result.outcome == "unsupported" and grounder.facts(result)["search_unsupported"] == "big"
    assert ground(three_boxes, "Do you see a big object?") == ("Yes.", ("green-1",))


def test_acts_without_referents_are_not_grounded(three_boxes: RGBDFrame) -> None:
    result = Grounder(SearchManager()).ground("This is a cup.", three_boxes)
    assert result.outcome == "nothing-to-ground" and result.referents == ()


def test_searches_narrow_while_the_words_arrive(three_boxes: RGBDFrame) -> None:
    grounder = Grounder(SearchManager())
    for word in ["do", "you", "see", "the"]:
        grounder.add(word)
    assert len(grounder.look(three_boxes)["e1"]) == 3  # "the ..." is any object so far
    grounder.add("short")
    assert sorted(t.name for t in grounder.look(three_boxes)["e1"]) == ["blue-1", "red-1"]
    grounder.add("red")
    assert [t.name for t in grounder.look(three_boxes)["e1"]] == ["red-1"]  # before the noun
    grounder.add("object")
    result = grounder.commit(three_boxes)
    assert (result.outcome, worded(grounder, result)) == ("found", "Yes.")


def test_revoked_words_leave_the_searches(three_boxes: RGBDFrame) -> None:
    grounder = Grounder(SearchManager())
    for word in ["do", "you", "see", "the", "red"]:
        grounder.add(word)
    grounder.revoke()
    for word in ["blue", "object"]:
        grounder.add(word)
    result = grounder.commit(three_boxes)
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
