"""kille's simulated user against Java OpenDial's: its example (example-step-by-step_params.xml
with the user of example-simulator.xml) replayed turn by turn (``simulator_reference``).

Java's simulated dialogues all differ (its user samples); the replay feeds kille's system the
observations and rewards Java's system received and kille's user the acts and actions of Java's.
Java's planner values actions with sampled parameters (its theta_repeat is a cloud of weighted
samples after each reward), so where a move and a repetition request are close, its choice
varies from run to run: kille must take Java's action in at least 80 % of the turns."""

from simulator_reference import USER_DOMAIN, java_dialogues, replay_rewards, replay_system

from kille.engine import DialogueSystem, load_domain
from kille.engine.simulator import Simulator
from kille.engine.values import format_value


def test_java_transcripts_are_there() -> None:
    dialogues = java_dialogues()
    assert len(dialogues) >= 4
    assert all(len(turns) == 20 for turns in dialogues)


def test_system_takes_javas_actions_given_its_observations() -> None:
    for turns in java_dialogues():
        ours = replay_system(turns)
        agreed = [action == turn.action for (action, _), turn in zip(ours, turns, strict=True)]
        assert agreed[0] and sum(agreed) >= 0.8 * len(turns), [
            (number, action, turn.action, utilities)
            for number, ((action, utilities), turn) in enumerate(zip(ours, turns, strict=True))
            if action != turn.action
        ]


def test_user_gives_javas_rewards() -> None:
    """Where Java's user had meant a request the turn before (its transcript shows the likeliest
    act of the user's state, which is the act it drew when that is a request)."""
    compared = 0
    for turns in java_dialogues():
        ours = replay_rewards(turns)
        for before, turn, reward in zip(turns, turns[1:], ours, strict=False):
            if before.user_act.startswith("Request("):
                assert reward == turn.reward, (before, turn, reward)
                compared += 1
    assert compared >= 35


def _play(turns: int) -> list[str]:
    examples = USER_DOMAIN.parent
    system = DialogueSystem(load_domain(examples / "example-step-by-step_params.xml"))
    simulator = Simulator(system, load_domain(USER_DOMAIN))
    system.attach(simulator)
    system.start()
    played = simulator.run(turns)
    return [line for turn in played for line in turn.lines("a_m", "a_u")] + [
        format_value(system.query("theta_repeat").mean())
    ]


def test_simulated_dialogue_plays_and_repeats_exactly() -> None:
    lines = _play(12)
    assert sum(line.startswith("system: ") for line in lines) == 12
    assert any(line.startswith("system: a_m=Move(") for line in lines)
    assert any(line.startswith("reward: 0.5") for line in lines)
    assert lines == _play(12)
