"""Action values, the facts built from recognitions, and the replies to actions that fail."""

from __future__ import annotations

import pytest
from agent_helpers import blank_agent

from kille.agent.actions import (
    Action,
    label_distribution,
    label_of,
    recognition_facts,
    write_facts,
)
from kille.perception.memory import Recognition


@pytest.mark.parametrize(
    ("text", "name", "arguments"),
    [
        ("Learn(cup)", "Learn", ("cup",)),
        ("Unlearn", "Unlearn", ()),
        (
            "LearnRelation(to the left of,book,mug)",
            "LearnRelation",
            ("to the left of", "book", "mug"),
        ),
        (" Describe ", "Describe", ()),
    ],
)
def test_actions_parse(text: str, name: str, arguments: tuple[str, ...]) -> None:
    assert Action.parse(text) == Action(name, arguments)


def test_text_that_is_no_action() -> None:
    assert Action.parse("OK, I learned a cup.") is None


def test_labels_read_underscores_as_spaces() -> None:
    assert label_of("teddy_bear") == "teddy bear"


def test_facts_of_a_recognition() -> None:
    recognition = Recognition("book", 0.6, (("book", 0.6), ("mug", 0.3)), (0.0, 0.0, 0.8))
    assert label_distribution(recognition) == pytest.approx({"book": 2 / 3, "mug": 1 / 3})
    facts = recognition_facts(recognition)
    assert facts["focus_best"] == "book"
    assert facts["focus_second"] == "mug"
    assert facts["focus_score"] == 0.6
    assert facts["focus_ratio"] == 0.5


def test_facts_of_a_single_label() -> None:
    facts = recognition_facts(Recognition("cup", 0.4, (("cup", 0.4),), (0.0, 0.0, 0.8)))
    assert facts["focus_second"] is None and facts["focus_ratio"] == 0.0


@pytest.mark.parametrize(
    ("utterance", "reply"),
    [
        ("That is not what I said.", "I have not said anything you could say no to."),
        ("Forget a cup.", "I do not know what a cup is, so there is nothing to forget."),
        ("What is this?", "I cannot see any object in front of me. Please show me one."),
        ("Where are the objects?", "I do not know how to say where things are yet."),
        ("The book is to the left of the mug.", "I cannot see a book here."),
        ("That is correct.", "There is nothing for me to confirm yet."),
        ("This is not a cup.", "OK. What is it then?"),
        ("The red object is a cup.", "I learn what you show me."),
        ("Do you see the red object?", "I cannot make out the table and what stands on it."),
    ],
)
def test_replies_when_there_is_nothing_to_act_on(utterance: str, reply: str) -> None:
    agent, _ = blank_agent()
    turn = agent.say(utterance)
    assert turn.reply is not None and turn.reply.startswith(reply), turn


def test_an_before_vowels() -> None:
    agent, _ = blank_agent()
    assert agent.say("Forget an apple.").reply == (
        "I do not know what an apple is, so there is nothing to forget."
    )
    agent.system.add_content("percept", "Forgot(apple)")
    assert agent.system.query("u_m").best() == "OK. I forgot what an apple is."


@pytest.mark.parametrize(
    ("facts", "reply"),
    [
        (
            {"instances": 2.0, "accuracy": 0.0, "percept": "Learned(cup)"},
            "OK, I learned a cup. I cannot recognise a cup reliably yet: "
            "please show me another cup.",
        ),
        ({"instances": 2.0, "accuracy": 1.0, "percept": "Learned(cup)"}, "OK, I learned a cup."),
        (
            {
                "focus_score": 0.01,
                "focus_margin": -0.2,
                "focus_ratio": 0.9,
                "percept": "Recognised(cup)",
            },
            "I do not know what this is. What is it?",
        ),
        (
            {"focus_score": 0.3, "focus_ratio": 0.1, "accuracy": 1.0, "percept": "Recognised(cup)"},
            "This is a cup.",
        ),
        (
            {
                "relation": {"to the left of": 0.7, "behind": 0.3},
                "relation_target": "cup",
                "relation_landmark": "box",
                "percept": "RelationDescribed",
            },
            "The cup is to the left of the box.",
        ),
        (
            {
                "visible_count": 2.0,
                "relation_examples": 0.0,
                "object(1)": "cup",
                "score(1)": 0.4,
                "object(2)": "cup",
                "score(2)": 0.4,
                "percept": "SceneObserved",
            },
            None,
        ),
    ],
)
def test_reply_rules_read_the_facts(facts: dict[str, object], reply: str | None) -> None:
    agent, _ = blank_agent()
    write_facts(agent.system, facts)
    assert agent.recorder.take(agent.system) == ((reply,) if reply else ())
