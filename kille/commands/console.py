"""``kille console``: talk to the KILLE agent, or with ``--domain FILE`` to a bare dialogue domain.

Without ``--domain`` the console runs the agent (``kille.agent_console``) on ``--backend`` (the
bundled synthetic scene by default), with ``--memory DIR`` and ``--rules FILE``. With ``--domain``:

Each line is the user's input as an n-best list, ``move left (0.7) ; move right (0.2)`` (an
utterance without a number has probability 1). The system's reply (the most likely value of the
system utterance variable, ``settings["system"]``) is printed when it changed this turn. Commands:
``:state``, ``:var NAME``, ``:help``, ``:quit``. Lines are edited with readline (and kept in its
history) when the input is a terminal.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from kille.agent import DEFAULT_SCANS, RULES
from kille.backends.base import Backend
from kille.engine.loader import load_domain
from kille.engine.system import DialogueSystem
from kille.engine.values import format_value, split_top_level
from kille.errors import KilleError, ParseError
from kille.scenario import loop_spec

if TYPE_CHECKING:
    from kille.agent_console import AgentConsole

HELP = """\
Type what the user says, as an n-best list:  move left (0.7) ; move right (0.2)
(an utterance without a number has probability 1). Commands:
  :state       every variable of the dialogue state with its distribution
  :var NAME    the distribution of one variable
  :help        this text
  :quit        leave (end of input does too)"""

_HYPOTHESIS = re.compile(
    r"^(?P<text>.*?)\s*\(\s*(?P<prob>[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*\)$"
)


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``kille console``."""
    parser = subparsers.add_parser(
        "console", help="talk to the KILLE agent (or, with --domain, to a dialogue domain)"
    )
    parser.add_argument("--domain", help="only the engine: a domain file (YAML or OpenDial XML)")
    parser.add_argument(
        "--no-planner", action="store_true", help="do not let the planner choose actions"
    )
    parser.add_argument("--backend", default="synthetic:tabletop", help="the agent's camera")
    parser.add_argument("--memory", type=Path, help="load learned models from and save them to DIR")
    parser.add_argument("--rules", type=Path, default=RULES, help="the agent's dialogue rules")
    parser.add_argument("--scans", type=int, default=DEFAULT_SCANS, help="scans per observation")
    speech = parser.add_argument_group("speech (kille[speech], docs/speech.md)")
    speech.add_argument(
        "--speech", nargs="+", type=Path, metavar="FILE.wav", help="say these recordings first"
    )
    speech.add_argument("--microphone", action="store_true", help="listen on the microphone")
    speech.add_argument(
        "--stock-model", action="store_true", help="PocketSphinx's general English model"
    )
    speech.add_argument("--voice", help="speak replies on the sound device (espeak:en-us ...)")
    speech.add_argument("--say-to", type=Path, metavar="DIR", help="write replies as WAV files")
    parser.set_defaults(handler=run_console)


def parse_nbest(line: str) -> dict[str, float]:
    """Read an n-best list: ``move left (0.7) ; move right (0.2)``; no number means 1.

    The same utterance given twice gets the sum of its probabilities; empty parts are skipped.

    Raises:
        ParseError: when there is no utterance, a probability has no utterance or lies outside
            [0, 1], or the probabilities add up to more than 1.
    """
    nbest: dict[str, float] = {}
    for part in filter(None, split_top_level(line, ";")):
        text, prob = _hypothesis(part)
        nbest[text] = nbest.get(text, 0.0) + prob
    if not nbest:
        raise ParseError("there is no utterance in the input")
    total = sum(nbest.values())
    if total > 1.0 + 1e-6:
        raise ParseError(f"the probabilities add up to {total:g}, more than 1")
    return nbest


def _hypothesis(part: str) -> tuple[str, float]:
    found = _HYPOTHESIS.match(part)
    if found is None:
        return part, 1.0
    text, prob = found.group("text").strip(), float(found.group("prob"))
    if not text:
        raise ParseError(f"'{part}' has no utterance before its probability")
    if not 0.0 <= prob <= 1.0:
        raise ParseError(f"the probability of '{text}' must lie in [0, 1], not {prob:g}")
    return text, prob


class _TurnRecorder:
    """A module that notes which variables were updated since the last reset."""

    def __init__(self) -> None:
        self.updated: set[str] = set()

    def start(self, system: DialogueSystem) -> None:
        self.updated.clear()

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        self.updated |= updated


class Console:
    """The console's logic over a started system, writing to ``out`` (testable without a tty).

    Args:
        system: The dialogue system (not yet started).
        out: Where replies and state dumps go.
    """

    def __init__(self, system: DialogueSystem, out: TextIO) -> None:
        self.system = system
        self.out = out
        self.recorder = _TurnRecorder()
        system.attach(self.recorder)

    def start(self) -> None:
        """Start the system and print its first reply, if any."""
        self.system.start()
        self._reply()

    def handle(self, line: str) -> bool:
        """Process one input line; False when the user asked to quit."""
        line = line.strip()
        if not line:
            return True
        if line.startswith(":"):
            return self._command(line)
        try:
            nbest = parse_nbest(line)
        except ParseError as error:
            self._say(f"Sorry, I cannot read that input: {error.message}. Type :help for help.")
            return True
        self.recorder.updated.clear()
        try:
            self.system.add_user_input(nbest)
        except KilleError as error:
            self._say(f"Sorry, the dialogue system could not process that: {error}")
            return True
        self._reply()
        return True

    def _command(self, line: str) -> bool:
        name, _, argument = line.partition(" ")
        if name in (":quit", ":q", ":exit"):
            return False
        if name == ":help":
            self._say(HELP)
        elif name == ":state":
            self._state()
        elif name == ":var" and argument.strip():
            self._say(self._describe(argument.strip()))
        elif name == ":var":
            self._say("Usage: :var NAME (for example :var a_u)")
        else:
            self._say(f"Unknown command '{name}'. Type :help for the commands.")
        return True

    def _state(self) -> None:
        variables = self.system.variables()
        if not variables:
            self._say("The dialogue state is empty.")
        for variable in variables:
            self._say(self._describe(variable))

    def _describe(self, variable: str) -> str:
        marginal = self.system.query(variable)
        if marginal.density is not None:
            return f"{variable} ~ {marginal.density.describe()}"
        shown = ", ".join(f"{format_value(v)} ({p:.3f})" for v, p in marginal.items())
        return f"{variable}: {shown or 'None (1.000)'}"

    def _reply(self) -> None:
        name = self.system.settings.system
        if name in self.recorder.updated:
            best = self.system.query(name).best()
            if best is not None:
                self._say(f"system: {format_value(best)}")

    def _say(self, text: str) -> None:
        print(text, file=self.out)


def run_console(args: argparse.Namespace) -> int:
    """Run the console on stdin/stdout until :quit or end of input."""
    if args.domain is None:
        return run_agent_console(args)
    system = DialogueSystem(load_domain(args.domain), planner=not args.no_planner)
    console = Console(system, sys.stdout)
    interactive = sys.stdin.isatty()
    if interactive:
        import readline  # noqa: F401  (importing it gives input() line editing and history)

        print(f"kille console: domain '{system.domain.name}'. Type :help for help.")
    console.start()
    for line in _lines(interactive):
        if not console.handle(line):
            break
    return 0


def run_agent_console(args: argparse.Namespace) -> int:
    """The agent's console: what the tutor types is said to the agent."""
    from kille.agent import Agent
    from kille.agent_console import AgentConsole
    from kille.backends.registry import open_backend

    def opener(spec: str) -> Backend:
        return open_backend(spec, Path.cwd())

    backend = opener(loop_spec(args.backend))
    try:
        agent = Agent(backend, args.rules, args.memory, args.scans, told_of_changes=True)
    except KilleError:
        backend.close()
        raise
    console = AgentConsole(agent, sys.stdout, opener)
    try:
        if _spoken(args) and _speech(console, args):
            return 0
        interactive = sys.stdin.isatty()
        if interactive:
            import readline  # noqa: F401  (importing it gives input() line editing and history)

            print(f"kille console: the agent on {args.backend}. Type :help for help.")
        for line in _lines(interactive):
            if not console.handle(line):
                break
    finally:
        console.close()
    return 0


def _spoken(args: argparse.Namespace) -> bool:
    """Whether a speech option was given."""
    return bool(args.speech or args.microphone or args.voice or args.say_to)


def _speech(console: AgentConsole, args: argparse.Namespace) -> bool:
    """Give the console ears and a voice, say the recordings; True when the microphone was
    listened to (until Ctrl-C), so the session is over."""
    from kille.agent_speech import attach_speech
    from kille.speech.devices import microphone

    attach_speech(console, args.stock_model, args.voice, args.say_to)
    for path in args.speech or []:
        console.hear(path)
    if not args.microphone:
        return False
    blocks = microphone()
    print("listening on the microphone; Ctrl-C ends the session", flush=True)
    try:
        console.listen(blocks)
    except KeyboardInterrupt:
        print()
    return True


def _lines(interactive: bool) -> Iterator[str]:
    """Input lines: typed at a prompt (until end of input or Ctrl-C), or read from a pipe."""
    if not interactive:
        yield from sys.stdin
        return
    while True:
        try:
            yield input("user> ")
        except (EOFError, KeyboardInterrupt):
            print()
            return
