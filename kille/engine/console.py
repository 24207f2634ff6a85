"""The engine's console: talk to a bare dialogue domain (``kille console --domain FILE``).

Each line is the user's input as an n-best list, ``move left (0.7) ; move right (0.2)`` (an
utterance without a number has probability 1). The system's reply (the most likely value of the
system utterance variable, ``settings["system"]``) is printed when it changed this turn. Commands:
``:state``, ``:var NAME``, ``:help``, ``:quit``.
"""

from __future__ import annotations

import re
from typing import TextIO

from kille.engine.recorder import ReplyRecorder
from kille.engine.system import DialogueSystem
from kille.engine.values import split_top_level
from kille.errors import KilleError, ParseError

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


class Console:
    """The console's logic over a started system, writing to ``out`` (testable without a tty).

    Args:
        system: The dialogue system (not yet started).
        out: Where replies and state dumps go.
    """

    def __init__(self, system: DialogueSystem, out: TextIO) -> None:
        self.system = system
        self.out = out
        self.recorder = ReplyRecorder()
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
            self._say(self.system.query(argument.strip()).describe())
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
            self._say(self.system.query(variable).describe())

    def _reply(self) -> None:
        for reply in self.recorder.take(self.system):
            self._say(f"system: {reply}")

    def _say(self, text: str) -> None:
        print(text, file=self.out)
