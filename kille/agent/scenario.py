"""Scripted sessions: a scenario file's steps played against the agent, replies checked.

A scenario names a backend, a memory and a list of steps: what the tutor says (``user``), what
the reply must contain (``expect``, a case-insensitive regular expression searched in the last
reply), scene changes for synthetic scenes (``show``, ``place``, ``move``, ``rotate``,
``remove``) and a change of sensor source (``backend``). See ``docs/agent.md``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from kille.agent.agent import DEFAULT_SCANS, RULES, Agent, Turn
from kille.backends.base import Backend
from kille.backends.registry import open_backend
from kille.backends.scene_steps import SCENE_STEPS, apply_scene_step
from kille.backends.spec import loop_spec
from kille.errors import KilleError, ScenarioError
from kille.yaml_reader import compose_yaml, load_yaml

STEP_KINDS = ("user", "audio", "expect", "backend", *SCENE_STEPS)
TOP_LEVEL = ("backend", "memory", "rules", "scans", "voice", "noise", "steps")


@dataclass(frozen=True)
class Step:
    """One step of a scenario.

    Attributes:
        kind: ``user``, ``expect``, ``backend`` or a scene step.
        value: The step's value as written (text, or a mapping for place and move).
        line: Its line in the scenario file.
        heard: For ``user``: what the agent hears instead (a simulated mishearing): a text, or
            a recogniser's n-best list (hypothesis → probability).
        audio: For ``user`` and ``audio``: a WAV file of the utterance, recognised by speech.
    """

    kind: str
    value: Any
    line: int
    heard: str | dict[str, float] | None = None
    audio: Path | None = None


@dataclass(frozen=True)
class Scenario:
    """A parsed scenario file (paths already resolved against its folder)."""

    path: Path
    backend: str
    backend_line: int
    memory: Path | None
    rules: Path
    scans: int
    steps: tuple[Step, ...]
    voice: str | None = None
    noise: float | None = None

    @property
    def spoken(self) -> bool:
        """Whether the tutor's turns are heard through speech recognition."""
        return self.voice is not None or any(step.audio is not None for step in self.steps)


@dataclass(frozen=True)
class TranscriptLine:
    """A line of the transcript: who spoke (``user`` or ``kille``), what, and at which line."""

    speaker: str
    text: str
    line: int
    act: str | None = None


@dataclass
class Outcome:
    """What running a scenario gave."""

    scenario: Path
    transcript: list[TranscriptLine] = field(default_factory=list)
    failure: str | None = None

    @property
    def passed(self) -> bool:
        """Whether every expectation held."""
        return self.failure is None

    def as_json(self) -> dict[str, object]:
        """The transcript and the verdict as JSON-ready data."""
        return {
            "scenario": str(self.scenario),
            "passed": self.passed,
            "failure": self.failure,
            "transcript": [
                {"speaker": t.speaker, "text": t.text, "line": t.line, "act": t.act}
                for t in self.transcript
            ],
        }


def load_scenario(path: str | Path) -> Scenario:
    """Read and check a scenario file.

    Raises:
        ScenarioError: The file is missing, not YAML, or a step is malformed (names file:line).
    """
    source = Path(path)
    try:
        text = source.read_text(encoding="utf-8")
    except OSError as error:
        raise ScenarioError(f"cannot read the scenario: {error.strerror}", path=source) from None
    root = compose_yaml(text, source, ScenarioError)
    data = load_yaml(text, source, ScenarioError)
    if not isinstance(data, dict) or not isinstance(root, yaml.MappingNode):
        raise ScenarioError("a scenario is a mapping with 'backend' and 'steps'", path=source)
    lines = {key.value: value.start_mark.line + 1 for key, value in root.value}
    unknown = sorted(set(data) - set(TOP_LEVEL))
    if unknown:
        raise ScenarioError(
            f"unknown key '{unknown[0]}' (known: {', '.join(TOP_LEVEL)})",
            path=source,
            line=lines.get(unknown[0]),
        )
    base = source.parent
    steps_node = next((v for k, v in root.value if k.value == "steps"), None)
    return Scenario(
        path=source,
        backend=_text(data, "backend", source, lines),
        backend_line=lines.get("backend", 1),
        memory=_memory(data, source, lines),
        rules=_path(data.get("rules"), base) if "rules" in data else RULES,
        scans=_scans(data, source, lines),
        steps=_steps(data.get("steps"), steps_node, source),
        voice=_text(data, "voice", source, lines) if "voice" in data else None,
        noise=_noise(data, source, lines),
    )


def _text(data: Mapping[str, Any], key: str, source: Path, lines: Mapping[str, int]) -> str:
    value = data.get(key)
    if not isinstance(value, str) or not value.strip():
        raise ScenarioError(f"'{key}' must be a text", path=source, line=lines.get(key, 1))
    return value


def _memory(data: Mapping[str, Any], source: Path, lines: Mapping[str, int]) -> Path | None:
    value = data.get("memory", "fresh")
    if not isinstance(value, str):
        raise ScenarioError("'memory' is 'fresh' or a folder", path=source, line=lines["memory"])
    return None if value == "fresh" else _path(value, source.parent)


def _scans(data: Mapping[str, Any], source: Path, lines: Mapping[str, int]) -> int:
    value = data.get("scans", DEFAULT_SCANS)
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ScenarioError("'scans' must be a positive integer", path=source, line=lines["scans"])
    return value


def _noise(data: Mapping[str, Any], source: Path, lines: Mapping[str, int]) -> float | None:
    value = data.get("noise")
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float):
        message = "'noise' is a signal-to-noise ratio in dB, e.g. 20"
        raise ScenarioError(message, path=source, line=lines["noise"])
    return float(value)


def _path(value: object, base: Path) -> Path:
    path = Path(str(value))
    return path if path.is_absolute() else base / path


def _steps(data: object, node: yaml.Node | None, source: Path) -> tuple[Step, ...]:
    if not isinstance(data, list) or not isinstance(node, yaml.SequenceNode) or not data:
        line = node.start_mark.line + 1 if node is not None else None
        raise ScenarioError("'steps' must be a non-empty list", path=source, line=line)
    steps = []
    for number, (item, item_node) in enumerate(zip(data, node.value, strict=True), start=1):
        line = item_node.start_mark.line + 1
        try:
            steps.append(_step(item, line, source))
        except ScenarioError as error:
            raise ScenarioError(f"step {number}: {error.message}", path=source, line=line) from None
    return tuple(steps)


def _step(item: object, line: int, source: Path) -> Step:
    if not isinstance(item, dict) or not item:
        raise ScenarioError("a step is a mapping such as 'user: ...'", path=source, line=line)
    kinds = [key for key in item if key in STEP_KINDS]
    if kinds == ["user", "audio"]:
        kinds = ["user"]  # the text the recording says
    extra = sorted(set(item) - set(STEP_KINDS) - {"heard"})
    if len(kinds) != 1 or extra or ("heard" in item and (kinds != ["user"] or "audio" in item)):
        raise ScenarioError(
            f"a step has exactly one of {', '.join(STEP_KINDS)} (got {', '.join(map(str, item))})",
            path=source,
            line=line,
        )
    kind = kinds[0]
    value = item[kind]
    _check_value(kind, value, source, line)
    if kind == "expect":
        try:
            re.compile(str(value))
        except re.error as error:
            message = f"bad regular expression: {error}"
            raise ScenarioError(message, path=source, line=line) from None
    audio = _path(item["audio"], source.parent) if "audio" in item else None
    return Step(kind, value, line, _heard(item.get("heard"), source, line), audio)


def _heard(value: object, source: Path, line: int) -> str | dict[str, float] | None:
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, dict) and value and all(_probability(p) for p in value.values()):
        if sum(value.values()) <= 1 + 1e-6:
            return {str(text): float(p) for text, p in value.items()}
    raise ScenarioError(
        "'heard' is a text or an n-best list {text: probability} adding up to at most 1",
        path=source,
        line=line,
    )


def _probability(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and 0 <= value <= 1


def _check_value(kind: str, value: object, source: Path, line: int) -> None:
    shapes = {
        "place": ("id", "x", "y"),
        "move": ("id",),
        "rotate": ("id", "degrees"),
    }
    if kind in shapes:
        if not isinstance(value, dict) or any(key not in value for key in shapes[kind]):
            wanted = ", ".join(shapes[kind])
            raise ScenarioError(f"'{kind}' needs a mapping with {wanted}", path=source, line=line)
        if kind == "move" and not _vector(value.get("by", value.get("to"))):
            raise ScenarioError(
                "'move' needs 'by: [dx, dy, dz]' or 'to: [x, y, z]'", path=source, line=line
            )
    elif kind == "show" and value is None:
        return
    elif not isinstance(value, str | int | float) or isinstance(value, bool):
        raise ScenarioError(f"'{kind}' needs a text", path=source, line=line)


def _vector(value: object) -> bool:
    return (
        isinstance(value, list)
        and len(value) == 3
        and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
    )


class ScenarioRunner:
    """Plays a scenario against a fresh agent.

    Args:
        scenario: The scenario.
        echo: Called with each transcript line as it happens (e.g. to print it).
    """

    def __init__(
        self, scenario: Scenario, echo: Callable[[TranscriptLine], None] | None = None
    ) -> None:
        self.scenario = scenario
        self.echo = echo
        self.outcome = Outcome(scenario.path)
        self._last: Turn | None = None
        self._scene_changed = False
        self._session: Any = None

    def run(self) -> Outcome:
        """Run every step until the first expectation that fails."""
        scenario = self.scenario
        backend = self._open(scenario.backend, scenario.backend_line)
        try:
            agent = Agent(backend, scenario.rules, scenario.memory, scenario.scans, True).setup()
            if scenario.spoken:
                from kille.agent.speech import SpokenSession

                self._session = SpokenSession(agent)
            for step in scenario.steps:
                backend = self._play(agent, step, backend)
                if self.outcome.failure is not None:
                    break
        finally:
            backend.close()
        return self.outcome

    def _open(self, spec: str, line: int) -> Backend:
        try:
            return open_backend(loop_spec(spec), self.scenario.path.parent)
        except KilleError as error:
            message = f"backend: {error}"
            raise ScenarioError(message, path=self.scenario.path, line=line) from None

    def _play(self, agent: Agent, step: Step, backend: Backend) -> Backend:
        if step.kind in SCENE_STEPS:
            self._change_scene(backend, step)
            return backend
        if self._scene_changed:
            self._scene_changed = False
            self._record(agent.notice_scene_change(), step.line)
        if step.kind == "backend":
            replacement = self._open(str(step.value), step.line)
            backend.close()
            agent.switch_backend(replacement)
            return replacement
        if step.kind == "audio" or step.audio is not None:
            self._speak(step, step.audio)
        elif step.kind == "user" and self.scenario.voice is not None and step.heard is None:
            self._speak(step, None)
        elif step.kind == "user":
            self._say(agent, step)
        else:
            self._expect(step)
        return backend

    def _say(self, agent: Agent, step: Step) -> None:
        self._line(TranscriptLine("user", str(step.value), step.line))
        if isinstance(step.heard, dict):
            turn = agent.say_nbest(step.heard)
        else:
            turn = agent.say(step.heard if step.heard is not None else str(step.value))
        self._record(turn, step.line)

    def _speak(self, step: Step, recording: Path | None) -> None:
        """A spoken turn: a recording, or the step's text said by the scenario's voice."""
        from kille.speech.audio import add_noise, read_wav
        from kille.speech.synthesis import cached_speech

        if step.kind == "user":
            self._line(TranscriptLine("user", str(step.value), step.line))
        try:
            if recording is not None:
                samples = read_wav(recording)
            else:
                samples = cached_speech(str(self.scenario.voice), str(step.value))
            if self.scenario.noise is not None:
                samples = add_noise(samples, self.scenario.noise, seed=step.line)
        except KilleError as error:
            path, line = self.scenario.path, step.line
            raise ScenarioError(f"step '{step.kind}': {error}", path=path, line=line) from None
        spoken = self._session.hear(samples)
        self._line(TranscriptLine("heard", spoken.recognition.text or "(nothing)", step.line))
        self._record(spoken.turn, step.line)

    def _record(self, turn: Turn, line: int) -> None:
        self._last = turn
        for reply in turn.replies:
            self._line(TranscriptLine("kille", reply, line, turn.act))

    def _expect(self, step: Step) -> None:
        reply = self._last.reply if self._last is not None else None
        if reply is None or re.search(str(step.value), reply, re.IGNORECASE) is None:
            self.outcome.failure = (
                f"{self.scenario.path}:{step.line}: expected /{step.value}/,"
                f" the reply was: {reply if reply is not None else '(nothing)'}"
            )

    def _change_scene(self, backend: Backend, step: Step) -> None:
        if "scene-control" not in backend.capabilities:
            raise ScenarioError(
                f"step '{step.kind}': this backend cannot change the scene",
                path=self.scenario.path,
                line=step.line,
            )
        try:
            apply_scene_step(backend, step.kind, step.value)
        except KilleError as error:
            raise ScenarioError(
                f"step '{step.kind}': {error.message}", path=self.scenario.path, line=step.line
            ) from None
        self._scene_changed = True

    def _line(self, line: TranscriptLine) -> None:
        self.outcome.transcript.append(line)
        if self.echo is not None:
            self.echo(line)


def run_scenario(path: str | Path, echo: Callable[[TranscriptLine], None] | None = None) -> Outcome:
    """Load and run a scenario file."""
    return ScenarioRunner(load_scenario(path), echo).run()
