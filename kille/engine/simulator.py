"""A simulated user, as OpenDial's ``Simulator`` and ``RewardLearner`` modules.

The simulated user (or environment) is a dialogue domain of its own: its rules read the system's
action and write the user's next act, its observations (variables ``X^o``, which the system
receives as ``X``) and its rewards (utility rules). Each turn, as in OpenDial's
``Simulator.performTurn``: the user's parameters get their priors again and one draw from them
(OpenDial's first draw of the turn fixes them: the noise of the user's channel varies from
turn to turn), the system's action
enters the user's state, and round by round the user's rules fire; after a round, the utility
of the rules that fired is the reward for the system's action, the observations written in the
round are added to the system (all at once: one update), and the user's state becomes one joint
draw of itself (OpenDial's ``addEvidence(getSample())``: the user commits to one act). A turn
that gives no user input is tried again, up to five times.

The :class:`RewardLearner` learns the system's utility parameters from the rewards: it keeps the
state in which the system chose each action, draws the parameters (and the variables the
utility rules read) there, weighs each draw by ``1 / (|utility - reward| + 1)`` and gives the
parameters their posterior, as OpenDial's ``RewardLearner.learnFromFeedback``.

OpenDial runs a turn in a thread of its own whenever the system's action changes; kille's
:meth:`Simulator.run` plays the turns one after another, after each update of the system, with
the user's draws from its own seeded generator: every run gives the same dialogue.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from kille.engine.domain import Domain
from kille.engine.planner import Decisions, ForwardPlanner
from kille.engine.rules import AnchoredRule, Functions
from kille.engine.settings import EngineSettings
from kille.engine.state import InformationState
from kille.engine.system import DialogueSystem
from kille.engine.values import Value, format_value

RETRIES = 5
"""Times a turn that gave no user input is tried again (OpenDial's)."""
OBSERVED = "^o"


@dataclass
class SimulatedTurn:
    """One turn of the simulated user: the system's action, the reward it earned, the act the
    user meant and the distributions the system observed (values written as in domain files)."""

    action: Value
    reward: float | None = None
    user_act: Value = None
    observed: dict[str, dict[str, float]] = field(default_factory=dict)

    def lines(self, system_variable: str, user_variable: str) -> list[str]:
        """The turn as transcript lines."""
        lines = [f"system: {system_variable}={format_value(self.action)}"]
        if self.reward is not None:
            lines.append(f"reward: {self.reward:g}")
        lines.append(f"user: {user_variable}={format_value(self.user_act)}")
        for variable, table in self.observed.items():
            shown = ", ".join(f"{value} ({p:.3f})" for value, p in table.items())
            lines.append(f"observed: {variable}: {shown}")
        return lines


class RewardLearner:
    """Learns the system's utility parameters from rewards for its actions (OpenDial's).

    Attach it with :meth:`attach`: it keeps the state and pending decision each time the
    system's planner chooses, by the action variables chosen.
    """

    def __init__(self) -> None:
        self.decided: dict[frozenset[str], tuple[InformationState, Decisions]] = {}

    def attach(self, system: DialogueSystem) -> None:
        """Keep the system's decisions from now on (a system without planner makes none)."""
        if system.planner is not None and not isinstance(system.planner, _KeepingPlanner):
            system.planner = _KeepingPlanner(self)

    def remember(self, system: DialogueSystem) -> None:
        """Keep the state in which the system is about to choose its actions."""
        key = frozenset(system.decisions.actions)
        self.decided[key] = (system.state.copy(), system.decisions.copy())

    def feedback(self, system: DialogueSystem, actions: Mapping[str, Value], reward: float) -> None:
        """The system's ``actions`` earned ``reward``: its parameters read by the utility rules
        of that decision get their posterior given it."""
        kept = self.decided.get(frozenset(actions))
        if kept is None:
            return
        state, decisions = kept
        read = {p for rule in decisions.utilities.values() for p in rule.parameters}
        names = sorted(name for name in read if system.state.learnable(name))
        if not names:
            return
        count = system.settings.sample_count
        samples = state.sample_parameters(names, count)
        rows = _draw_rows(state, decisions, count)
        chosen = {var: None for var in decisions.actions} | dict(actions)
        weights = np.asarray(
            [
                1.0 / (abs(_utility(decisions, system, row, sample, chosen) - reward) + 1.0)
                for row, sample in zip(rows, samples, strict=True)
            ]
        )
        for name in names:
            system.state.set_posterior(name, [s[name] for s in samples], weights)


class Simulator:
    """A simulated user driven by its own domain, attached to a system as a module.

    Args:
        system: The system the user talks to. As OpenDial's, the simulator makes the ``user``
            and ``system`` settings of its domain the system's (``a_u`` and ``a_m`` in
            OpenDial's example: the user's acts go straight to the system).
        domain: The simulated user's domain.
    """

    def __init__(self, system: DialogueSystem, domain: Domain) -> None:
        self.system = system
        changed = {k: domain.settings[k] for k in ("user", "system") if k in domain.settings}
        system.settings = EngineSettings.from_mappings(system.domain.settings, changed)
        self.user = DialogueSystem(domain, planner=False)
        self.learner = RewardLearner()
        self.turns: list[SimulatedTurn] = []
        self._pending = False
        self._turn = SimulatedTurn(None)
        self.user.attach(_UserRounds(self))

    def start(self, system: DialogueSystem) -> None:
        """Reset the user and give the system an empty action, which starts the dialogue."""
        self.user.reset()
        self.user.decisions = _Rewards()
        self.turns = []
        self.learner.attach(system)
        system.observe(system.settings.system, {None: 1.0})

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """A new system action waits for the user's turn."""
        if system.settings.system in updated:
            self._pending = True

    def run(self, turns: int) -> list[SimulatedTurn]:
        """Play up to ``turns`` user turns (fewer when the system stops acting); the turns
        played so far, these included (also in :attr:`turns`)."""
        for _ in range(turns):
            if not self._pending:
                break
            self._pending = False
            self.respond(self.system.query(self.system.settings.system).best())
        return self.turns

    def respond(self, action: Value) -> SimulatedTurn:
        """The user's turn after the system's ``action`` (retried when it gives no input)."""
        for _ in range(RETRIES + 1):
            self._turn = SimulatedTurn(action)
            self._draw_parameters()
            self.user.observe(self.system.settings.system, {action: 1.0})
            self.user.update()
            if self.system.settings.user in self._turn.observed:
                break
        self.turns.append(self._turn)
        return self._turn

    def _draw_parameters(self) -> None:
        """Each parameter of the user gets its prior again, then one draw from it."""
        self.user.reset_parameters()
        state = self.user.state
        names = sorted(state.parameters)
        for name, value in state.sample_parameters(names, 1)[0].items():
            state.fix(name, value)

    def after_round(self, updated: set[str]) -> None:
        """The reward, the observations and the user's draw after one of its rounds."""
        self._reward()
        self._observe(updated)
        self._commit()

    def _reward(self) -> None:
        decisions = self.user.decisions
        assert isinstance(decisions, _Rewards)
        reward, decisions.total = decisions.total, None
        decisions.clear()
        if reward is None:
            return
        self._turn.reward = reward
        action = {self.system.settings.system: self._turn.action}
        self.learner.feedback(self.system, action, reward)

    def _observe(self, updated: set[str]) -> None:
        """Add the observations written this round (``X^o`` read as ``X``) to the system."""
        written = [v for v in self.user.variables() if v.endswith(OBSERVED) and v not in updated]
        if not written:
            return
        observed = {
            variable[: -len(OBSERVED)]: {
                format_value(value): p for value, p in self.user.query(variable).items()
            }
            for variable in written
        }
        user_variable = self.system.settings.user
        if user_variable in observed:
            self._turn.user_act = self.user.query(user_variable).best()
        self._turn.observed.update(observed)
        self.system.add_contents(observed)

    def _commit(self) -> None:
        """The user's state becomes one joint draw of it."""
        state = self.user.state
        for variable, value in state.draw().items():
            if value is None:
                state.remove(variable)
            else:
                state.set_distribution(variable, {value: 1.0})


class _Rewards(Decisions):
    """The simulated user's utility rules, each valued when it fires: on the state its round
    began with (OpenDial's utility nodes read the values the rules of the round replace)."""

    def __init__(self) -> None:
        super().__init__()
        self.total: float | None = None

    def add(self, anchored: AnchoredRule, state: InformationState, functions: Functions) -> None:
        """Add the rule's expected utility (no action taken) to the round's reward."""
        super().add(anchored, state, functions)
        alone = Decisions()
        alone.utilities[anchored.name] = anchored
        self.total = (self.total or 0.0) + alone.expected_utility(state, functions, {})


class _UserRounds:
    """The simulator's hook in the simulated user's update: after each round."""

    def __init__(self, simulator: Simulator) -> None:
        self.simulator = simulator

    def start(self, system: DialogueSystem) -> None:
        """Nothing to do."""

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """Reward, observations and draw."""
        self.simulator.after_round(updated)


class _KeepingPlanner(ForwardPlanner):
    """The forward planner, letting a reward learner keep each state it decides in."""

    def __init__(self, learner: RewardLearner) -> None:
        self.learner = learner

    def choose(self, system: DialogueSystem) -> dict[str, Value] | None:
        """Keep the state, then choose as the forward planner does."""
        self.learner.remember(system)
        return super().choose(system)


def _draw_rows(state: InformationState, decisions: Decisions, count: int) -> list[dict[str, Value]]:
    """``count`` joint draws of the variables the utility rules read."""
    inputs = [v for rule in decisions.utilities.values() for v in rule.inputs]
    names, table = state.joint(inputs)
    rows = list(table)
    weights = np.asarray([table[row] for row in rows])
    picks = state.rng.choice(len(rows), size=count, p=weights / weights.sum())
    return [dict(zip(names, rows[i], strict=True)) for i in picks]


def _utility(
    decisions: Decisions,
    system: DialogueSystem,
    row: Mapping[str, Value],
    sample: Mapping[str, Value],
    chosen: Mapping[str, Value],
) -> float:
    return decisions.utility_of(row, sample.__getitem__, system.functions, chosen)
