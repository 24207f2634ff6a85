"""The agent's console: talk to KILLE, change the scene, look at what it sees and knows.

Each line is what the tutor says (or a recogniser's n-best list, ``this is a book (0.6) ; this
is a box (0.3)``), or a command starting with ``:`` (``:help`` lists them). The
console writes ``kille: REPLY`` for every reply. It never stops on bad input: errors a user can
cause (an unknown object id, a corrupt model folder, a bad backend spec) are printed and the
session goes on.
"""

from __future__ import annotations

import re
import shlex
from collections.abc import Callable, Iterable
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from kille.agent.agent import Agent, Turn
from kille.backends.base import Backend
from kille.backends.scene_steps import SCENE_STEPS, apply_scene_step
from kille.backends.spec import loop_spec
from kille.engine.console import parse_nbest
from kille.errors import KilleError
from kille.perception.drawing import save_view

if TYPE_CHECKING:
    import numpy as np

    from kille.agent.speech import SpokenSession, SpokenTurn

HELP = """\
Type what you say to the robot, e.g.  This is a cup.   What is this?   Where are the objects?
or what a recogniser heard, as an n-best list:  This is a book (0.6) ; This is a box (0.3)
Commands:
  :show ID | :show none        present a scene object in the focus area (synthetic scenes)
  :place ID X Y [YAW]          stand it on the table at (X, Y) metres
  :move ID DX DY [DZ]          shift it by (DX, DY, DZ) metres
  :move ID to X Y [Z]          put it at (X, Y, Z) metres, on the table or anywhere (Z: keep)
  :objects                     the scene's objects: where each is (table, focus, off) and at
                               which (x, y, z) metres
  :rotate ID DEGREES           turn it about its vertical axis
  :remove ID                   take it off the table
  :backend SPEC                take frames from another backend (synthetic:..., replay:..., kinect)
  :view FILE.png [WORD ...]    save the current view with the segmentation and the saliency of
                               the words (e.g. red tall) drawn
  :state [--full]              every variable of the information state (distributions
                               summarised; --full lists every value)
  :var NAME                    one variable
  :save DIR                    save what was learned into DIR
  :load DIR [--salvage]        replace what was learned by DIR's memory (nothing changes if it
                               cannot be read whole; --salvage skips damaged files)
  :hear FILE.wav               say a recording (speech, docs/speech.md)
  :word WORD ...               hear words of an utterance one by one, as a recogniser sends
                               them (the robot may answer at once: "I do not see any purple ...")
  :revoke [N]                  take back the last N words heard (default 1)
  :end                         end the utterance heard word by word; the robot answers
  :help                        this text
  :quit                        leave (end of input does too)"""

Opener = Callable[[str], Backend]

NBEST = re.compile(r"\(\s*[-+]?(?:\d+\.?\d*|\.\d+)\s*\)\s*(?:;|$)")
"""A line with a probability in parentheses is a recogniser's n-best list."""


class AgentConsole:
    """The console's logic, writing to ``out`` (testable without a terminal).

    Args:
        agent: The agent.
        out: Where replies and command output go.
        opener: Opens a backend from a spec (for ``:backend``).
    """

    def __init__(self, agent: Agent, out: TextIO, opener: Opener, spec: str = "") -> None:
        self.agent = agent
        self.out = out
        self.opener = opener
        self.spec = spec
        """The backend spec as the user typed it (errors name bundled scenes by it)."""
        self.session: SpokenSession | None = None
        self.speak: Callable[[str], object] | None = None

    def handle(self, line: str) -> bool:
        """Process one input line; False when the user asked to quit."""
        text = line.strip()
        if not text:
            return True
        try:
            if text.startswith(":"):
                return self._command(text)
            if NBEST.search(text):
                self._turn(self.agent.say_nbest(parse_nbest(text)))
            else:
                self._turn(self.agent.say(text))
        except KilleError as error:
            self._say(f"error: {self._as_typed(error)}")
        except ValueError as error:
            self._say(f"error: {error}. Type :help for the commands.")
        return True

    def close(self) -> None:
        """Release the backend."""
        self.agent.backend.close()

    def _command(self, text: str) -> bool:
        name, *arguments = shlex.split(text)
        if name in (":quit", ":q", ":exit"):
            return False
        handler = self._commands().get(name)
        if handler is None:
            self._say(f"Unknown command '{name}'. Type :help for the commands.")
        else:
            handler(arguments)
        return True

    def _commands(self) -> dict[str, Callable[[list[str]], None]]:
        commands: dict[str, Callable[[list[str]], None]] = {
            ":help": lambda _: self._say(HELP),
            ":hear": self._hear,
            ":word": self._word,
            ":revoke": self._revoke,
            ":end": lambda _: self._turn(self.agent.end_utterance(" ".join(self.agent.words))),
            ":backend": self._backend,
            ":view": self._view,
            ":state": lambda a: self._state(a == ["--full"]),
            ":objects": lambda _: self._objects(),
            ":var": self._variable,
            ":save": self._save,
            ":load": self._load,
        }
        for kind in SCENE_STEPS:
            commands[f":{kind}"] = partial(self._scene, kind)
        return commands

    def _scene(self, kind: str, arguments: list[str]) -> None:
        backend = self.agent.backend
        if "scene-control" not in backend.capabilities:
            self._say("error: this backend cannot change the scene")
            return
        if kind == "move" and len(arguments) in (4, 5) and arguments[1] == "to":
            arguments = self._offsets(arguments[0], [float(a) for a in arguments[2:]])
        apply_scene_step(backend, kind, _scene_value(kind, arguments))
        self._turn(self.agent.notice_scene_change())

    def _poses(self) -> dict[str, Any]:
        poses = self.agent.frames(1)[0].ground_truth.get("poses")
        if not isinstance(poses, dict):
            raise ValueError("this backend does not say where its objects are")
        return poses

    def _offsets(self, object_id: str, target: list[float]) -> list[str]:
        """``:move ID to X Y [Z]`` as the shift from where the object is now."""
        pose = self._poses().get(object_id)
        if pose is None:
            raise ValueError(f"'{object_id}' is not in the scene now (:objects lists them)")
        x, y, z = pose.position
        goal = [*target, z][:3]
        return [object_id, *(f"{g - c!r}" for g, c in zip(goal, (x, y, z), strict=True))]

    def _objects(self) -> None:
        frame = self.agent.frames(1)[0]
        poses = self._poses()
        focus = frame.ground_truth.get("focus")
        categories = frame.ground_truth.get("categories", {})
        assert isinstance(categories, dict)
        table = getattr(getattr(self.agent.backend, "scene", None), "table", None)
        for object_id, category in categories.items():
            pose = poses.get(object_id)
            if pose is None:
                self._say(f"{object_id} ({category}): removed")
                continue
            x, y, z = pose.position
            on_table = table is None or (
                table.x[0] <= x <= table.x[1] and table.y[0] <= y <= table.y[1]
            )
            where = (
                "in focus"
                if object_id == focus
                else "on the table"
                if on_table
                else "off the table"
            )
            self._say(
                f"{object_id} ({category}): {where} at ({x:.2f}, {y:.2f}, {z:.2f}) m,"
                f" turned {pose.yaw:.0f}°"
            )

    def _as_typed(self, error: KilleError) -> str:
        """The error, a bundled scene's file named by the spec the user typed."""
        text = str(error)
        scene = getattr(getattr(self.agent.backend, "scene", None), "source", None)
        if error.path and scene and error.path == scene and self.spec:
            text = text.replace(error.path, self.spec, 1)
        return text

    def _backend(self, arguments: list[str]) -> None:
        if len(arguments) != 1:
            raise ValueError("usage: :backend SPEC")
        replacement = self.opener(loop_spec(arguments[0]))
        old = self.agent.backend
        self.agent.switch_backend(replacement)
        old.close()
        self.spec = arguments[0]
        self._say(f"now reading frames from {arguments[0]}")

    def _view(self, arguments: list[str]) -> None:
        if not arguments:
            raise ValueError("usage: :view FILE.png [WORD ...]")
        path = save_view(
            self.agent.frames(1)[0], arguments[0], arguments[1:], nouns=self.agent.searches.learned
        )
        self._say(f"wrote {path}")

    def _state(self, full: bool) -> None:
        for variable in self.agent.system.variables():
            self._say(self.agent.system.query(variable).describe(full))

    def _variable(self, arguments: list[str]) -> None:
        if len(arguments) != 1:
            raise ValueError("usage: :var NAME (for example :var a_u)")
        self._say(self.agent.system.query(arguments[0]).describe(full=True))

    def _save(self, arguments: list[str]) -> None:
        if len(arguments) != 1:
            raise ValueError("usage: :save DIR")
        self.agent.save_to(Path(arguments[0]))
        self._say(f"saved what I learned in {arguments[0]}")

    def _load(self, arguments: list[str]) -> None:
        salvage = "--salvage" in arguments
        folders = [a for a in arguments if a != "--salvage"]
        if len(folders) != 1:
            raise ValueError("usage: :load DIR [--salvage]")
        for path in self.agent.load_from(Path(folders[0]), salvage):
            self._say(f"skipped the damaged file {path}")
        self._say(f"loaded what was learned in {folders[0]}")

    def hear(self, path: str | Path) -> None:
        """A recording said to the agent (speech is set up on first use)."""
        if self.session is None:
            from kille.agent.speech import SpokenSession

            self.session = SpokenSession(self.agent, note=self.note, early=self.early)
        self._spoken(self.session.hear_file(path))

    def listen(self, blocks: Iterable[np.ndarray]) -> None:
        """Utterances from a stream of audio blocks (a microphone), each answered."""
        assert self.session is not None
        self.session.listen(blocks, self._spoken)

    def early(self, reply: str) -> None:
        """What the agent says before a spoken utterance ends, at once (as ``:word`` does)."""
        self._say(f"kille: {reply}")
        if self.speak is not None:
            self.speak(reply)

    def note(self, message: str) -> None:
        """A message for the user, e.g. about a taught word the recogniser cannot hear."""
        self._say(f"note: {message}")

    def _hear(self, arguments: list[str]) -> None:
        if len(arguments) != 1:
            raise ValueError("usage: :hear FILE.wav")
        self.hear(arguments[0])

    def _word(self, arguments: list[str]) -> None:
        if not arguments:
            raise ValueError("usage: :word WORD ... (then :end)")
        for word in arguments:
            for reply in self.agent.hear(word):
                self._say(f"kille: {reply}")
        self._say(f"heard so far: {' '.join(self.agent.words)}")

    def _revoke(self, arguments: list[str]) -> None:
        if len(arguments) > 1 or (arguments and not arguments[0].isdigit()):
            raise ValueError("usage: :revoke [N]")
        taken = self.agent.revoke(int(arguments[0]) if arguments else 1)
        if taken == 0:
            self._say("no word to take back")
        else:
            self._say(f"heard so far: {' '.join(self.agent.words) or '(nothing)'}")

    def _spoken(self, spoken: SpokenTurn) -> bool:
        """Print what was heard and the replies; True: go on listening."""
        self._say(f"heard: {spoken.recognition.text or '(nothing)'}")
        self._turn(spoken.turn)
        return True

    def _turn(self, turn: Turn) -> None:
        for reply in turn.replies:
            self._say(f"kille: {reply}")
            if self.speak is not None:
                self.speak(reply)

    def _say(self, text: str) -> None:
        print(text, file=self.out, flush=True)


def _scene_value(kind: str, arguments: list[str]) -> object:
    """A console scene command's arguments as the scenario step's value."""
    if kind in ("show", "remove"):
        if len(arguments) != 1:
            raise ValueError(f"usage: :{kind} ID")
        return arguments[0]
    numbers = [float(a) for a in arguments[1:]]
    if kind == "place" and len(numbers) in (2, 3):
        yaw = numbers[2] if len(numbers) == 3 else None
        return {"id": arguments[0], "x": numbers[0], "y": numbers[1], "yaw": yaw}
    if kind == "move" and len(numbers) in (2, 3):
        return {"id": arguments[0], "by": [*numbers, 0.0][:3]}
    if kind == "rotate" and len(numbers) == 1:
        return {"id": arguments[0], "degrees": numbers[0]}
    raise ValueError(f"wrong arguments for :{kind} (see :help)")
