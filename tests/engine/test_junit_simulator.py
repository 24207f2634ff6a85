"""OpenDial's ``test/opendial/modules/SimulatorTest.java``: the simulated user and the reward
learner, with OpenDial's domains and expected values.

OpenDial runs the simulator in threads for a time (``testSimulator``: up to 40 × 200 ms, three
restarts; ``testRewardLearner``: up to 20 × 100 ms, three restarts) and checks the record as it
goes; kille plays the same turns one after another, checking after each turn."""

from dataclasses import replace

from opendial_reference import DATA

from kille.engine import DialogueSystem, load_domain
from kille.engine.simulator import Simulator

TEST_DOMAINS = DATA / "opendial_repository" / "test" / "domains"


def _simulated(system_domain: str, user_domain: str, drop_models: int = 0) -> Simulator:
    domain = load_domain(TEST_DOMAINS / system_domain)
    system = DialogueSystem(replace(domain, models=domain.models[drop_models:]))
    simulator = Simulator(system, load_domain(TEST_DOMAINS / user_domain))
    system.attach(simulator)
    system.start()
    return simulator


def _record(simulator: Simulator) -> str:
    """What OpenDial's DialogueRecorder holds: the acts of both sides and the rewards."""
    lines = [line for turn in simulator.turns for line in turn.lines("a_m", "a_u")]
    return "\n".join(lines).replace("reward: ", "Reward: ")


def _check_condition(record: str) -> bool:
    return all(
        text in record for text in ("AskRepeat", "Do(Move", "YouSee", "Reward: 10", "Do(Pick")
    )


def test_simulator() -> None:
    """``testSimulator``: domain-demo.xml without its first three models, against the
    simulated user of domain-simulator.xml; the record comes to hold a repetition request, a
    movement, a question on what the robot sees, a reward of 10 and a pick-up."""
    simulator = _simulated("domain-demo.xml", "domain-simulator.xml", drop_models=3)
    for _ in range(40):
        simulator.run(1)
        if _check_condition(_record(simulator)):
            break
    assert _check_condition(_record(simulator)), _record(simulator)


def _means(system: DialogueSystem) -> tuple[float, float, float]:
    names = ("theta_correct", "theta_incorrect", "theta_repeat")
    means = [system.query(name).mean() for name in names]
    assert all(isinstance(m, float) for m in means)
    return means[0], means[1], means[2]  # type: ignore[return-value]


def _check_condition2(system: DialogueSystem) -> bool:
    correct, incorrect, repeat = _means(system)
    return abs(correct - 2.0) <= 0.7 and abs(incorrect + 2.0) <= 1.5 and abs(repeat - 0.5) <= 0.7


def test_reward_learner() -> None:
    """``testRewardLearner``: example-domain-params.xml learns its utility parameters from the
    rewards of example-simulator.xml's user: theta_correct 2 ± 0.7, theta_incorrect -2 ± 1.5,
    theta_repeat 0.5 ± 0.7 (OpenDial's tolerances)."""
    simulator = _simulated("example-domain-params.xml", "example-simulator.xml")
    for _ in range(20):
        simulator.run(1)
        if _check_condition2(simulator.system):
            break
    assert _check_condition2(simulator.system), _means(simulator.system)
    assert simulator.turns and all(turn.reward is not None for turn in simulator.turns[1:])


def test_rewards_teach_the_parameters() -> None:
    """Beyond OpenDial's check (its priors already pass it): each move earns 2 when it is the
    one the user asked for in the turn before and -2 otherwise, and theta_correct, which starts
    at 2 with variance 5, keeps its mean near 2 and becomes nearly certain."""
    simulator = _simulated("example-domain-params.xml", "example-simulator.xml")
    turns = simulator.run(30)
    assert len(turns) == 30
    for before, turn in zip(turns, turns[1:], strict=False):
        if str(turn.action).startswith("Move("):
            asked = str(before.user_act).replace("Request(", "Move(")
            assert turn.reward == (2.0 if turn.action == asked else -2.0)
    correct = simulator.system.query("theta_correct")
    assert abs(float(correct.mean() or 0.0) - 2.0) < 0.3
    assert correct.density is not None and correct.density.variance < 1.0  # type: ignore[attr-defined]
