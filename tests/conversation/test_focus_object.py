"""The object in focus: "this", "it", "this one" and "the object I am holding" are the object held
up (shown in the focus area) when there is one; else the last object a question found alone;
else the one object on the table the words fit, or the reply asks which one."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import pytest
import yaml

from kille.agent.agent import Agent
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from tests.conftest import SCENES, box

YELLOW = [220, 200, 30]


def _open(objects: list[dict[str, Any]]) -> SyntheticBackend:
    scene = {"version": 1, "seed": 5, "objects": objects}
    return SyntheticBackend(parse_scene(yaml.safe_dump(scene))).open()


def _off_table(name: str, colour: list[int]) -> dict[str, Any]:
    """A box waiting off the table until it is shown."""
    thing = box(name, [0.08, 0.08, 0.1], colour, 0.0, 0.0)
    del thing["place"]
    return thing


@pytest.fixture
def open_agent() -> Iterator[Callable[[list[dict[str, Any]]], Agent]]:
    backends: list[SyntheticBackend] = []

    def make(objects: list[dict[str, Any]]) -> Agent:
        backends.append(_open(objects))
        return Agent(backends[-1], scans=1, told_of_changes=True).setup()

    yield make
    for backend in backends:
        backend.close()


@pytest.fixture
def showing(open_agent: Callable[[list[dict[str, Any]]], Agent]) -> Agent:
    """Two red boxes and a green one on the table (``two-red``); a yellow box held up."""
    agent = open_agent([*SCENES["two-red"]["objects"], _off_table("yellow-1", YELLOW)])
    agent.backend.show("yellow-1")  # type: ignore[attr-defined]
    agent.notice_scene_change()
    return agent


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("What colour is this?", "It is yellow."),
        ("What color is it?", "It is yellow."),
        ("What colour is the object I am holding?", "It is yellow."),
        ("What's the colour of this one?", "It is yellow."),
        ("Is it red or blue?", "It is neither red nor blue: it is yellow."),
        ("Is this one yellow or blue?", "It is yellow."),
        ("Is this white?", "No, it is not white: it is yellow."),
        ("Is this red?", "No, it is not red: it is yellow."),  # not "which red object?"
        ("Is this yellow?", "Yes, it is yellow."),
        ("Is the thing I am holding yellow?", "Yes, it is yellow."),
        ("This one is blue.", "Are you sure? To me it does not look blue: it looks yellow."),
        ("This is yellow.", "Yes, I see that it is yellow."),
        ("Where is it?", "You are showing it to me, right in front of me."),
        ("Is it in front of the green object?", "Yes, it is in front of the green object."),
        ("Is it behind the green object?", "No, it is not behind the green object."),
        ("Is it to the left of the purple object?", "I could not find any purple object."),
        ("Is it next to the red object?", "I see more than one red object. Which one do you mean?"),
        ("Do you see it?", "Yes, I see it."),
        ("Is this bigger than the small red object?",
         "Yes, the object you are showing me is bigger than the small red object."),
        ("Is it taller than the green object?",
         "No, the green object is taller than the object you are showing me."),
        ("Is the green object taller than the thing I am holding?",
         "Yes, the green object is taller than the object you are showing me."),
        ("Which is bigger, this or the small red object?",
         "The object you are showing me is bigger."),
        ("Is it on the table?", "No, it is not on the table."),
        ("Is this one on the left?", "No, it is not on the left."),
        ("What is this?", "I do not know any objects yet. Please teach me one."),  # recognition
        ("What am I holding?", "I do not know any objects yet. Please teach me one."),
    ],
)  # fmt: skip
def test_this_and_it_are_the_object_held_up(showing: Agent, said: str, expected: str) -> None:
    assert showing.say(said).reply == expected


def test_instructions_about_it_move_the_object_held_up(showing: Agent) -> None:
    backend: Any = showing.backend
    assert showing.say("Pick it up.").reply == "I am picking up the object you are showing me."
    assert backend.focused == "yellow-1"
    reply = showing.say("Put it next to the green object.").reply
    assert reply == "I am putting the object you are showing me next to the green object."
    assert backend.focused is None and backend.pose("yellow-1") is not None


def test_no_early_feedback_about_this_while_an_object_is_held_up(showing: Agent) -> None:
    early = [showing.hear(word) for word in ["is", "this", "purple"]]
    assert early == [(), (), ()]
    assert showing.end_utterance().reply == "No, it is not purple: it is yellow."


def test_with_nothing_shown_it_is_the_last_object_found(
    table_agent: Callable[[str], Agent],
) -> None:
    agent = table_agent("two-red")
    assert agent.say("Where is the green object?").reply == "The green object is in the middle."
    assert agent.say("What colour is it?").reply == "It is green."
    assert agent.say("Is it red?").reply == "No, it is not red: it is green."
    assert agent.say("Where is it?").reply == "The green object is in the middle."
    assert agent.say("Is it taller than the small red object?").reply == (
        "Yes, the green object is taller than the small red object."
    )
    assert agent.say("Is it on the table?").reply == "Yes, it is on the table."
    assert agent.say("Is the small red object bigger than it?").reply == (
        "No, the green object is bigger than the small red object."
    )
    assert agent.say("Where is it?").reply == "The small red object is on the left."  # the last
    assert agent.say("Where is the green object?").reply == "The green object is in the middle."
    assert agent.say("Pick it up.").reply == "I am picking up the green object."
    assert agent.backend.focused == "green-1"  # type: ignore[attr-defined]
    assert agent.say("What colour is this?").reply == "It is green."  # now held up


def test_with_nothing_shown_and_nothing_found_before_the_reply_asks_which_one(
    table_agent: Callable[[str], Agent],
) -> None:
    agent = table_agent("three-boxes")
    assert agent.say("What colour is this?").reply == (
        "Which object: the one on the left, the one in the middle or the one on the right?"
    )
    assert agent.say("The one on the right.").reply == "It is blue."
    assert agent.say("Is this white?").reply == (
        "Which object: the one on the left, the one in the middle or the one on the right?"
    )
    assert agent.say("the left one").reply == "No, it is not white: it is red."


def test_with_one_object_on_the_table_this_is_that_object(
    open_agent: Callable[[list[dict[str, Any]]], Agent],
) -> None:
    agent = open_agent([box("green-1", [0.07, 0.07, 0.25], [40, 160, 60], 0.0, 1.45)])
    assert agent.say("What colour is this?").reply == "It is green."
    assert agent.say("Is it tall?").reply == "Yes, it is tall."
    assert agent.say("Is this one small or big?").reply is not None
