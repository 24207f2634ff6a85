"""Whole conversations with an agent looking at a synthetic table: the questions people ask."""

from __future__ import annotations

import pytest
import yaml

from kille.agent.agent import Agent
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene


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
        thing("red-2", [0.12, 0.12, 0.1], [200, 30, 30], 0.3, 1.35),
    ],
}


@pytest.fixture(scope="module")
def agent() -> Agent:
    backend = SyntheticBackend(parse_scene(yaml.safe_dump(SCENE))).open()
    return Agent(backend, scans=1, told_of_changes=True).setup()


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("How many red objects are there?", "There are 2 red objects."),
        ("How many green objects do you see?", "There is one green object."),
        ("How many blue objects are there?", "There are no blue objects."),
        ("Which object is the tallest?", "The one in the middle is taller."),
        ("Which red object is bigger?", "The one on the right is bigger."),
        ("Where is the green object?", "The green object is in the middle."),
        ("Where is the tall object?", "The tall object is in the middle."),
        ("Do you see a green object?", "Yes: the green object is the one in the middle."),
        ("What colour is the tall object?", "The tall object is green."),
        (
            "Is the green object taller than the big red object?",
            "Yes, the green object is taller than the big red object.",
        ),
        (
            "Is the small red object bigger than the green object?",
            "No, the green object is bigger than the small red object.",
        ),
        ("Thank you.", "You are welcome."),
        ("Hello!", "Hello! Show me an object and tell me what it is, for example: This is a cup."),
    ],
)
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
    assert answer.reply == "Yes."  # the description now says which
    assert agent.say("the left one").reply is not None
    assert "did not ask you to choose" in str(agent.say("the left one").reply)


THREE = {
    "version": 1,
    "seed": 5,
    "objects": [
        thing("red-1", [0.08, 0.08, 0.06], [200, 30, 30], -0.3, 1.35),
        thing("green-1", [0.07, 0.07, 0.25], [40, 160, 60], 0.0, 1.45),
        thing("blue-1", [0.1, 0.1, 0.05], [40, 70, 170], 0.3, 1.35),
    ],
}


def test_relation_answers_agree_for_every_pair_both_ways() -> None:
    """ "Is A left of B" and "Is B left of A" never both hold; "left of" and "right of" agree."""
    backend = SyntheticBackend(parse_scene(yaml.safe_dump(THREE))).open()
    agent = Agent(backend, scans=1, told_of_changes=True).setup()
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
