"""Whole conversations with an agent looking at a synthetic table: the questions people ask."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from kille.agent.agent import Agent

SESSIONS = yaml.safe_load(Path(__file__).with_name("corpus.yaml").read_text("utf-8"))["sessions"]
TableAgent = Callable[[str], Agent]


@pytest.fixture(scope="module")
def agent(table_agent: TableAgent) -> Agent:
    return table_agent("two-red")


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("How many red objects are there?", "There are 2 red objects."),
        ("How many green objects do you see?", "There is one green object."),
        ("How many blue objects are there?", "There are no blue objects."),
        ("Which object is the tallest?", "The one in the middle is the tallest."),
        ("Which red object is bigger?", "The one on the right is bigger."),
        ("Where is the green object?", "The green object is in the middle."),
        ("Where is the tall object?", "The tall object is in the middle."),
        ("Do you see a green object?", "Yes: the green object is the one in the middle."),
        ("What colour is the tall object?", "The tall object is green."),
        ("Is the green object taller than the big red object?",
         "Yes, the green object is taller than the big red object."),
        ("Is the small red object bigger than the green object?",
         "No, the green object is bigger than the small red object."),
        ("Which one is green?", "The one in the middle is green."),
        ("Which one is red?", "The ones on the left and on the right are red."),
        ("Which one is on the left?", "The red one is on the left."),
        ("Which object is blue?", "None of the objects is blue."),
        ("Could you tell me where the green object is?", "The green object is in the middle."),
        ("What's the colour of the tall one?", "The tall object is green."),
        ("Show me the green one.", "The green object is in the middle."),
        ("Thank you.", "You are welcome."),
        ("Hello!", "Hello! Show me an object and tell me what it is, for example: This is a cup."),
    ],
)  # fmt: skip
def test_questions_about_the_table(agent: Agent, said: str, expected: str) -> None:
    assert agent.say(said).reply == expected


def test_what_can_you_do_names_what_the_agent_learns_and_answers(agent: Agent) -> None:
    reply = agent.say("What can you do?").reply
    assert reply is not None and "This is a cup." in reply and "How many" in reply


def test_an_ambiguous_the_gets_the_papers_clarification_question_and_the_answer_resolves_it(
    agent: Agent,
) -> None:
    question = agent.say("Do you see the red object?")
    assert question.reply == "Which red object: the one on the left or the one on the right?"
    answer = agent.say("The one on the right.")
    assert answer.reply == "Yes, I see the red object on the right."
    assert agent.say("the left one").reply is not None
    assert "did not ask you to choose" in str(agent.say("the left one").reply)


def test_and_the_box_asks_the_last_question_again(agent: Agent) -> None:
    assert agent.say("What colour is the tall object?").reply == "The tall object is green."
    again = agent.say("And the small one on the left?")
    assert again.reply == "The small object on the left is red."
    assert agent.say("How many red objects are there?").reply == "There are 2 red objects."
    assert agent.say("What about green ones?").reply == "There is one green object."


def test_and_the_box_with_no_question_before_asks_for_the_whole_question(
    table_agent: TableAgent,
) -> None:
    reply = table_agent("two-red").say("And the green one?").reply
    assert reply == "Please ask me the whole question, for example: Where is the box?"


def test_yes_and_no_with_nothing_to_confirm_say_so(table_agent: TableAgent) -> None:
    fresh = table_agent("two-red")
    assert fresh.say("Yes.").reply is not None and "nothing for me to confirm" in str(
        fresh.say("Yes.").reply
    )
    assert "not said anything you could say no to" in str(fresh.say("No.").reply)
    fresh.say("How many objects are there?")  # an answer, nothing learned or recognised
    assert "nothing for me to confirm" in str(fresh.say("That's right.").reply)


def test_nearer_and_nearest_compare_the_distance_from_the_camera(
    table_agent: TableAgent,
) -> None:
    agent = table_agent("three-boxes")
    agent.backend.move("green-1", 0.0, -0.2)  # type: ignore[attr-defined]
    agent.notice_scene_change()
    assert agent.say("Which object is nearer?").reply == "The one in the middle is the nearest."
    assert agent.say("Which one is the farthest?").reply in (
        "The one on the left is the farthest.",
        "The one on the right is the farthest.",
    )
    assert agent.say("Is the green object nearer than the red object?").reply == (
        "Yes, the green object is nearer than the red object."
    )
    assert agent.say("Is the blue object closer than the green one?").reply == (
        "No, the green object is nearer than the blue object."
    )


def test_instructions_are_carried_out_on_the_synthetic_scene(table_agent: TableAgent) -> None:
    agent = table_agent("three-boxes")
    backend: Any = agent.backend
    assert agent.say("Pick up the short blue object.").reply == (
        "I am picking up the short blue object."
    )
    assert backend.focused == "blue-1"  # held in front of the camera
    assert agent.say("Give me the green one.").reply == "I am handing you the green object."
    assert backend.pose("green-1") is None  # off the table
    assert agent.say("Put the red object on the blue object.").reply == (
        "I am putting the red object on the blue object."
    )
    red, blue = backend.pose("red-1"), backend.pose("blue-1")
    assert red.position[:2] == pytest.approx(blue.position[:2])
    assert red.position[2] == pytest.approx(blue.position[2] + 0.05 / 2 + 0.06 / 2)  # on it
    assert agent.say("Put the purple object on the table.").reply == (
        "I could not find any purple object."
    )


def test_an_object_put_on_another_is_still_seen_as_two(table_agent: TableAgent) -> None:
    agent = table_agent("three-boxes")
    assert agent.say("Put the red object on the blue object.").reply == (
        "I am putting the red object on the blue object."
    )
    assert agent.say("How many objects are there?").reply == "There are 3 objects."
    assert agent.say("Is the red object on the blue object?").reply == (
        "Yes: the red object on the blue object is the one on the right."
    )
    assert agent.say("What colour is the object under the red object?").reply == (
        "The object under the red object is blue."
    )


def test_an_instruction_that_cannot_be_done_says_why(table_agent: TableAgent) -> None:
    agent = table_agent("three-boxes")
    for said in (
        "Put the green object to the right of the blue object.",
        "Put the red object to the right of the green object.",
    ):
        assert agent.say(said).reply == f"I am {said[:-1].replace('Put', 'putting')}."
    assert agent.say("Put the blue object to the right of the red object.").reply == (
        "I cannot put the blue object to the right of the red object."  # off the table
    )
    assert agent.say("Put the red object under the blue object.").reply == (
        "I cannot put the red object under the blue object."
    )


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("Is the red object to the left or to the right of the blue object?",
         "The red object is to the left of the blue object."),
        ("Is the blue object to the left or to the right of the red object?",
         "The blue object is to the right of the red object."),
        ("Is the red object green or red?", "The red object is red."),
        ("Is the tall object red or blue?",
         "The tall object is neither red nor blue: it is green."),
        ("Is the red one blue?", "No, the red object is not blue."),
        ("Is the tall object small?", "No, the tall object is not small."),
        ("Which is taller, the red object or the green object?", "The green object is taller."),
        ("Do you see one blue object?", "Yes: the blue object is the one on the right."),
        ("How many of the objects are red?", "There is one red object."),
    ],
)  # fmt: skip
def test_alternative_and_property_questions_say_what_holds(
    table_agent: TableAgent, said: str, expected: str
) -> None:
    assert table_agent("three-boxes").say(said).reply == expected


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("Which one is on the left?", "The red one is on the left."),
        ("Which one is in the middle?", "The green one is in the middle."),
        ("Is the green object on the left?", "No, the green object is not on the left."),
        ("Is the red object on the left?", "Yes, I see the red object on the left."),
    ],
)  # fmt: skip
def test_location_words_are_relative_to_the_other_objects(
    table_agent: TableAgent, said: str, expected: str
) -> None:
    """Every object stands in the right half of the image: "on the left" is the leftmost."""
    assert table_agent("right-half").say(said).reply == expected


def test_the_left_one_chooses_among_the_candidates(table_agent: TableAgent) -> None:
    agent = table_agent("right-half")
    assert agent.say("Do you see the red object?").reply == (
        "Which red object: the one on the left or the one on the right?"
    )
    assert agent.say("The one on the right.").reply == "Yes, I see the red object on the right."
    assert agent.say("Do you see the red object on the left?").reply == (
        "Yes, I see the red object on the left."
    )


def test_early_feedback_before_the_utterance_ends(table_agent: TableAgent) -> None:
    agent = table_agent("three-boxes")
    early = [agent.hear(word) for word in "Do you see the purple".split()]
    assert early[:-1] == [(), (), (), ()]
    assert early[-1] == ("I do not see any purple object.",)
    assert agent.hear("object") == ()  # said once per description
    assert agent.end_utterance().reply == "I could not find any purple object."
    assert [agent.hear(w) for w in "Is the red".split()] == [(), (), ()]


def test_revoked_words_are_heard_no_more(table_agent: TableAgent) -> None:
    agent = table_agent("three-boxes")
    for word in "Do you see the purple".split():
        agent.hear(word)
    assert agent.revoke() == 1
    agent.hear("green")
    assert agent.words == ("Do", "you", "see", "the", "green")
    agent.hear("object")
    assert agent.end_utterance().reply == "Yes: the green object is the one in the middle."
    assert agent.revoke(3) == 0  # nothing heard


def test_an_utterance_followed_as_it_is_revised(table_agent: TableAgent) -> None:
    """A typist's or recogniser's hypotheses so far: the words that changed are taken back."""
    agent = table_agent("three-boxes")
    assert agent.follow(["do", "you", "see"]) == ()
    assert agent.follow(["do", "you", "see", "the", "purple"]) == (
        "I do not see any purple object.",
    )
    assert agent.follow(["do", "you", "see", "the", "purple"]) == ()  # nothing new
    assert agent.follow(["do", "you", "see", "a", "green"]) == ()  # "the purple" taken back
    assert agent.words == ("do", "you", "see", "a", "green")
    assert agent.follow(["do", "you", "see", "a", "green", "object"], early=False) == ()
    assert agent.end_utterance().reply == agent.say("Do you see a green object?").reply


def test_relation_answers_agree_for_every_pair_both_ways(table_agent: TableAgent) -> None:
    """ "Is A left of B" and "Is B left of A" never both hold; "left of" and "right of" agree."""
    agent = table_agent("three-boxes")
    colours = ["red", "green", "blue"]

    def holds(a: str, relation: str, b: str) -> bool:
        reply = agent.say(f"Is the {a} object {relation} the {b} object?").reply
        return reply is not None and reply.startswith("Yes")

    for a in colours:
        for b in colours:
            if a == b:
                continue
            left, reverse = holds(a, "to the left of", b), holds(b, "to the left of", a)
            assert not (left and reverse), (a, b)
            assert left == holds(b, "to the right of", a), (a, b)
    assert holds("red", "to the left of", "blue")


@pytest.mark.parametrize("session", SESSIONS, ids=[s["name"] for s in SESSIONS])
def test_whole_sessions_get_the_expected_replies(
    table_agent: TableAgent, session: dict[str, object]
) -> None:
    agent = table_agent(str(session["table"]))
    for turn in session["turns"]:  # type: ignore[attr-defined]
        assert agent.say(turn["say"]).reply == turn["reply"], turn["say"]
