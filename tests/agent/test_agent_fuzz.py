"""Nothing a user types crashes a session: 10,000 seeded random inputs all get a reply."""

from __future__ import annotations

import random

import pytest
from agent_helpers import blank_agent

from kille.agent.actions import Action, Facts

WORDS = (
    "this is a cup the book to right of left what where forget said that not correct do you "
    "see red blue object pick up put on box and or it teddy bear I no yes please"
).split()
SYNTAX = ["{X}", "*", "[a,", "1+2", "(", ")", "a,b", "None", "true", "0.5", "'", '"', "\\", "%s"]


def random_input(rng: random.Random) -> str:
    """Unicode noise, random bytes, shuffled vocabulary or template syntax, or nothing."""
    kind = rng.randrange(5)
    if kind == 0:
        return "".join(chr(rng.randrange(0, 0x3000)) for _ in range(rng.randrange(0, 40)))
    if kind == 1:
        return bytes(rng.randrange(256) for _ in range(rng.randrange(40))).decode("latin-1")
    if kind == 2:
        return " ".join(rng.choice(WORDS) for _ in range(rng.randrange(0, 12)))
    if kind == 3:
        return " ".join(rng.choice(WORDS + SYNTAX) for _ in range(rng.randrange(0, 8)))
    return rng.choice(["", " ", "\n", "\t", ".", "?!"])


@pytest.mark.slow
def test_ten_thousand_random_inputs_get_polite_replies() -> None:
    agent, _ = blank_agent()
    ran: list[tuple[str, str]] = []
    original = agent.actions.run

    def counting_run(action: Action) -> Facts:
        ran.append((action.name, current))
        return original(action)

    agent.actions.run = counting_run  # type: ignore[method-assign]
    rng = random.Random(20261213)
    not_understood = 0
    for _ in range(10_000):
        current = random_input(rng)
        turn = agent.say(current)
        assert turn.reply, f"no reply to {current!r}"
        assert turn.act is not None
        if turn.act.startswith("NotUnderstood"):
            not_understood += 1
            assert not ran or ran[-1][1] != current, f"{current!r} was not parsed but perceived"
    assert not_understood > 5_000


def test_empty_long_and_unknown_inputs() -> None:
    agent, _ = blank_agent()
    assert agent.say("").reply == (
        "Sorry, I did not understand that. You can teach me, for example: This is a cup."
    )
    assert agent.say("x" * 10_000).reply is not None
    assert agent.say("word " * 2_000).act == "NotUnderstood"
    assert agent.say("Do you blorf the cup?").reply == "Sorry, I do not know the word 'blorf'."
    assert agent.say("\x00\x01\x02 \udcff").reply is not None


def test_a_turn_with_nothing_in_view_says_so() -> None:
    agent, _ = blank_agent()
    assert agent.say("This is a cup.").reply == (
        "I cannot see any object in front of me. Please show me one."
    )
    assert agent.say("What is this?").reply is not None
