"""Replaying Java OpenDial's simulated dialogues (``data/opendial_transcripts/simulator.*.txt``,
written by ``benchmarks/opendial_java.py transcripts``) on kille's system and simulated user."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from opendial_reference import EXAMPLES, TRANSCRIPTS

from kille.engine import DialogueSystem, load_domain
from kille.engine.simulator import RewardLearner, Simulator
from kille.engine.values import format_value, parse_value

SYSTEM_DOMAIN = EXAMPLES / "example-step-by-step_params.xml"
USER_DOMAIN = EXAMPLES / "example-simulator.xml"
_PROBABILITY = re.compile(r"P\(a_u=(?P<value>.*?)\):=(?P<p>[-+.\deE]+)")


@dataclass
class JavaTurn:
    """One turn of Java's transcript: the system's action, its reward, the user's act and what
    the system observed."""

    action: str
    reward: float | None = None
    user_act: str = "None"
    observed: dict[str, float] = field(default_factory=dict)


def java_dialogues() -> list[list[JavaTurn]]:
    """Every simulated dialogue Java OpenDial gave."""
    return [_parse(path.read_text(encoding="utf-8")) for path in sorted(_files())]


def _files() -> list:
    return list(TRANSCRIPTS.glob("simulator.*.txt"))


def _parse(text: str) -> list[JavaTurn]:
    turns: list[JavaTurn] = []
    for line in text.splitlines():
        label, _, value = line.partition(": ")
        if label == "system":
            turns.append(JavaTurn(_canonical(value)))
        elif label == "reward":
            turns[-1].reward = float(value)
        elif label == "user":
            turns[-1].user_act = _canonical(value)
        elif label == "observed":
            turns[-1].observed = {
                found["value"]: float(found["p"]) for found in _PROBABILITY.finditer(value)
            }
    return turns


def _canonical(text: str) -> str:
    return format_value(parse_value(text.strip()))


def replay_system(turns: list[JavaTurn]) -> list[tuple[str, dict[str, float]]]:
    """kille's system fed Java's observations and rewards: the actions it takes (the first is
    the empty action that starts the dialogue), each with the expected utility it gave every
    candidate action (none when it had no decision to make)."""
    system = DialogueSystem(load_domain(SYSTEM_DOMAIN))
    Simulator(system, load_domain(USER_DOMAIN))  # its settings: a_u in, a_m out
    learner = RewardLearner()
    learner.attach(system)
    system.start()
    actions = [(format_value(system.query("a_m").best()), {})]
    for turn in turns[:-1]:
        if turn.reward is not None:
            learner.feedback(system, {"a_m": parse_value(turn.action)}, turn.reward)
        learner.decided.clear()
        system.add_contents({"a_u": turn.observed})
        actions.append((format_value(system.query("a_m").best()), _utilities(learner, system)))
    return actions


def _utilities(learner: RewardLearner, system: DialogueSystem) -> dict[str, float]:
    kept = learner.decided.get(frozenset({"a_m"}))
    if kept is None:
        return {}
    state, decisions = kept
    options = [*decisions.actions.get("a_m", {}).values(), None]
    return {
        format_value(option): decisions.expected_utility(state, system.functions, {"a_m": option})
        for option in options
    }


def replay_rewards(turns: list[JavaTurn]) -> list[float | None]:
    """kille's simulated user given, for each turn, the act Java's user meant the turn before
    and Java's system action: the rewards it gives."""
    rewards: list[float | None] = []
    for before, turn in zip(turns, turns[1:], strict=False):
        system = DialogueSystem(load_domain(SYSTEM_DOMAIN))
        simulator = Simulator(system, load_domain(USER_DOMAIN))
        system.attach(simulator)
        system.start()
        if before.user_act != "None":
            simulator.user.state.fix("a_u", parse_value(before.user_act))
        rewards.append(simulator.respond(parse_value(turn.action)).reward)
    return rewards
