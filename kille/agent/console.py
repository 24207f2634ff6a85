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
from typing import TYPE_CHECKING, TextIO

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
  :rotate ID DEGREES           turn it about its vertical axis
  :remove ID                   take it off the table
  :backend SPEC                take frames from another backend (synthetic:..., replay:..., kinect)
  :view FILE.png [WORD ...]    save the current view with the segmentation and the saliency of
                               the words (e.g. red tall) drawn
  :state                       every variable of the information state
  :var NAME                    one variable
  :save DIR | :load DIR        save or load what was learned
  :hear FILE.wav               say a recording (speech, docs/speech.md)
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

    def __init__(self, agent: Agent, out: TextIO, opener: Opener) -> None:
        self.agent = agent
        self.out = out
        self.opener = opener
        self.session: SpokenSession | None = None
        self.speak: Callable[[str], object] | None = None

    def handle(self, line: str) -> bool:
        """Process one input line; False when the user asked to quit."""
        text = line.strip()
        try:
            if text.startswith(":"):
                return self._command(text)
            if NBEST.search(text):
                self._turn(self.agent.say_nbest(parse_nbest(text)))
            else:
                self._turn(self.agent.say(text))
        except KilleError as error:
            self._say(f"error: {error}")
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
            ":backend": self._backend,
            ":view": self._view,
            ":state": lambda _: self._state(),
            ":var": self._variable,
            ":save": lambda a: self._models(a, self.agent.save_to, "saved what I learned in"),
            ":load": lambda a: self._models(a, self.agent.load_from, "loaded what was learned in"),
        }
        for kind in SCENE_STEPS:
            commands[f":{kind}"] = partial(self._scene, kind)
        return commands

    def _scene(self, kind: str, arguments: list[str]) -> None:
        backend = self.agent.backend
        if "scene-control" not in backend.capabilities:
            self._say("error: this backend cannot change the scene")
            return
        apply_scene_step(backend, kind, _scene_value(kind, arguments))
        self._turn(self.agent.notice_scene_change())

    def _backend(self, arguments: list[str]) -> None:
        if len(arguments) != 1:
            raise ValueError("usage: :backend SPEC")
        replacement = self.opener(loop_spec(arguments[0]))
        old = self.agent.backend
        self.agent.switch_backend(replacement)
        old.close()
        self._say(f"now reading frames from {arguments[0]}")

    def _view(self, arguments: list[str]) -> None:
        if not arguments:
            raise ValueError("usage: :view FILE.png [WORD ...]")
        path = save_view(self.agent.frames(1)[0], arguments[0], arguments[1:])
        self._say(f"wrote {path}")

    def _state(self) -> None:
        for variable in self.agent.system.variables():
            self._say(self.agent.system.query(variable).describe())

    def _variable(self, arguments: list[str]) -> None:
        if len(arguments) != 1:
            raise ValueError("usage: :var NAME (for example :var a_u)")
        self._say(self.agent.system.query(arguments[0]).describe())

    def _models(self, arguments: list[str], act: Callable[[Path], None], done: str) -> None:
        if len(arguments) != 1:
            raise ValueError("usage: :save DIR or :load DIR")
        act(Path(arguments[0]))
        self._say(f"{done} {arguments[0]}")

    def hear(self, path: str | Path) -> None:
        """A recording said to the agent (speech is set up on first use)."""
        if self.session is None:
            from kille.agent.speech import SpokenSession

            self.session = SpokenSession(self.agent, note=self.note)
        self._spoken(self.session.hear_file(path))

    def listen(self, blocks: Iterable[np.ndarray]) -> None:
        """Utterances from a stream of audio blocks (a microphone), each answered."""
        assert self.session is not None
        self.session.listen(blocks, self._spoken)

    def note(self, message: str) -> None:
        """A message for the user, e.g. about a taught word the recogniser cannot hear."""
        self._say(f"note: {message}")

    def _hear(self, arguments: list[str]) -> None:
        if len(arguments) != 1:
            raise ValueError("usage: :hear FILE.wav")
        self.hear(arguments[0])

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
