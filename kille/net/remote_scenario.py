"""Scenario files against distributed processes (``kille run FILE --connect ENDPOINT``).

The same scenario file, played against a running camera, perception and dialogue node instead of
an in-process agent: ``user`` steps go to the dialogue node (n-best ``heard:`` lists on its n-best
topic), scene steps and ``backend`` steps to the camera node (scene steps need a backend that
controls its scene, as the synthetic one does; a ``backend`` step's relative paths are resolved
from the scenario's folder, which must then be on the camera's machine too), and after a scene
change the agent gets its chance to speak, as in process. The processes keep their own settings:
the scenario's top-level ``backend``, ``memory``, ``rules`` and ``scans`` belong to them.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from kille.agent.agent import Turn
from kille.agent.scenario import Outcome, Scenario, ScenarioRunner, Step, TranscriptLine
from kille.backends.scene_steps import SCENE_STEPS
from kille.backends.spec import loop_spec
from kille.errors import KilleError, NetConfigError, ScenarioError
from kille.net.config import load_net_config
from kille.net.console_client import ConsoleClient
from kille.net.requests import Requester
from kille.net.session import Session, open_session
from kille.net.topics import CAMERA_COMMAND, CAMERA_RESULT


class SceneClient:
    """Sends scene steps to the camera node and waits for each outcome.

    Args:
        session: Where the topics live.
        timeout: Seconds a step waits for its outcome.
    """

    def __init__(self, session: Session, timeout: float = 10.0) -> None:
        self.timeout = timeout
        self._requests = Requester(session, CAMERA_COMMAND, CAMERA_RESULT)

    def apply(self, step: Step, base: Path | None = None) -> None:
        """Carry out one scene or ``backend`` step on the camera (a backend's relative paths
        from ``base``).

        Raises:
            KilleError: No camera listens, no outcome in time, or the camera could not do it.
        """
        if not self._requests.has_listener(self.timeout):
            raise KilleError(f"nobody listens on {CAMERA_COMMAND.name}: is a camera node running?")
        command: dict[str, Any] = {"step": step.kind, "value": step.value}
        if base is not None:
            command["base"] = str(base.resolve())
        result = self._requests.request(command, self.timeout)
        if result is None:
            raise KilleError(f"the camera did not answer within {self.timeout:g} s")
        if not result.get("ok"):
            raise KilleError(str(result.get("error", "the camera could not do it")))


class RemoteScenarioRunner(ScenarioRunner):
    """Plays a scenario against running processes.

    Args:
        scenario: The scenario.
        session: A session connected to the processes.
        echo: Called with each transcript line as it happens.
        timeout: Seconds to wait for each reply or scene step.
    """

    def __init__(
        self,
        scenario: Scenario,
        session: Session,
        echo: Callable[[TranscriptLine], None] | None = None,
        timeout: float = 30.0,
    ) -> None:
        super().__init__(scenario, echo)
        self.dialogue = ConsoleClient(session, timeout)
        self.scene = SceneClient(session, timeout)

    def run(self) -> Outcome:
        """Run every step until the first expectation that fails.

        Raises:
            ScenarioError: A step a process could not carry out, or a process that does not
                answer (the message names the file and line).
        """
        for step in self.scenario.steps:
            try:
                self._remote_step(step)
            except ScenarioError:
                raise
            except KilleError as error:
                raise ScenarioError(
                    f"step '{step.kind}': {error.message}", path=self.scenario.path, line=step.line
                ) from None
            if self.outcome.failure is not None:
                break
        return self.outcome

    def _remote_step(self, step: Step) -> None:
        if step.kind in SCENE_STEPS:
            self.scene.apply(step)
            self._scene_changed = True
            return
        if self._scene_changed:
            self._scene_changed = False
            self._record(self.dialogue.notice_scene_change(), step.line)
        if step.kind == "backend":
            spec = loop_spec(str(step.value))
            self.scene.apply(Step("backend", spec, step.line), self.scenario.path.parent)
        elif step.kind == "user":
            self._line(TranscriptLine("user", str(step.value), step.line))
            self._record(self._turn(step), step.line)
        else:
            self._expect(step)

    def _turn(self, step: Step) -> Turn:
        if isinstance(step.heard, dict):
            return self.dialogue.turn_nbest(step.heard)
        return self.dialogue.turn(step.heard if step.heard is not None else str(step.value))


def run_remote(
    scenario: Scenario,
    connect: list[str],
    echo: Callable[[TranscriptLine], None] | None = None,
    settings: Path | None = None,
) -> Outcome:
    """Play ``scenario`` against the processes reached through the ``connect`` endpoints (with
    the network ``settings`` file's, if given).

    Raises:
        NetConfigError: The settings file cannot be used, or no endpoint is named.
    """
    config = load_net_config(settings, connect=tuple(connect) or None)
    if config.transport == "zenoh" and not config.connect:
        raise NetConfigError("no endpoint to connect to: give --connect or connect in the file")
    with open_session(config, "kille_scenario") as session:
        return RemoteScenarioRunner(scenario, session, echo).run()
