"""Relation answers agree across questions, orderings and restarts (the same memory and layout)."""

from __future__ import annotations

import re
from pathlib import Path

from kille.agent.agent import Agent
from kille.backends.registry import open_backend
from kille.backends.scene_steps import apply_scene_step

DESCRIBED = re.compile(r"^The (\w+) is (to the left of|to the right of) the (\w+)\.$")
CONVERSE = {"to the left of": "to the right of", "to the right of": "to the left of"}


def at_the_table(memory: Path) -> Agent:
    """An agent on the tabletop scene with the book and the mug side by side, the book right.

    The paint can leaves the table: an untaught grey cylinder of the mug's form is a second
    "mug" to a memory of one mug and one book (docs/visual-search.md), and these are questions
    about relations, not about look-alikes."""
    agent = Agent(open_backend("synthetic:tabletop"), memory=memory, scans=3, told_of_changes=True)
    agent.setup()
    for step, value in [
        ("show", "none"),
        ("remove", "paint-can-1"),
        ("move", {"id": "book-1", "to": [0.13, 0.84, 0.17]}),
        ("move", {"id": "cup-1", "to": [-0.13, 0.84, 0.17]}),
    ]:
        apply_scene_step(agent.backend, step, value)
        agent.notice_scene_change()
    return agent


def taught(memory: Path) -> Agent:
    agent = Agent(open_backend("synthetic:tabletop"), memory=memory, scans=3, told_of_changes=True)
    agent.setup()
    for shown, said in [("book-1", "This is a book."), ("cup-1", "This is a mug.")]:
        apply_scene_step(agent.backend, "show", shown)
        agent.notice_scene_change()
        agent.say(said)
    agent.backend.close()
    agent = at_the_table(memory)
    assert "called" in str(agent.say("The book is to the right of the mug.").reply)
    return agent


def assert_consistent(agent: Agent) -> None:
    """Every where-answer and every yes/no question about every pair, both ways, agree."""
    stated = set()
    for question in ("Where are the objects?", "Where is the mug?", "Where is the book?"):
        match = DESCRIBED.match(str(agent.say(question).reply))
        assert match is not None, question
        target, relation, landmark = match.groups()
        stated |= {(target, relation, landmark), (landmark, CONVERSE[relation], target)}
    assert len(stated) == 2, stated  # one arrangement, said either way round
    for a, b in (("book", "mug"), ("mug", "book")):
        for relation in CONVERSE:
            reply = str(agent.say(f"Is the {a} {relation} the {b}?").reply)
            assert reply.startswith("Yes") == ((a, relation, b) in stated), (a, relation, b, reply)


def test_relation_answers_agree_before_and_after_a_restart(tmp_path: Path) -> None:
    agent = taught(tmp_path)
    assert_consistent(agent)
    before = agent.say("Where are the objects?").reply
    agent.backend.close()
    restarted = at_the_table(tmp_path)
    assert restarted.say("Where are the objects?").reply == before
    assert_consistent(restarted)
    restarted.backend.close()
