"""Spoken turns: the tutor's audio recognised word by word into the agent, replies spoken.

The recogniser's words go to the agent as they stabilise (:meth:`Agent.hear`) and are taken back
when a later hypothesis changes them (:meth:`Agent.revoke`), so the parser and the visual searches
follow the recogniser; what the agent says before the utterance ends (early feedback: "I do not
see any purple object.") is said at once; at the end of the utterance its n-best list becomes
``u_u`` and, parsed, ``a_u``, each with its hypothesis' probability. The recogniser's language
model follows the agent's lexicon.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from kille.agent.agent import Agent, Turn
from kille.speech.audio import read_wav
from kille.speech.lexicon_recogniser import LexiconRecogniser
from kille.speech.listening import listen, listen_stream
from kille.speech.recogniser import Recognition, SphinxRecogniser
from kille.speech.synthesis import DEFAULT_VOICE, Loudspeaker, WavFolder, voice

if TYPE_CHECKING:
    from kille.agent.console import AgentConsole


@dataclass(frozen=True)
class SpokenTurn:
    """A turn taken on speech: what was recognised and what the agent answered."""

    recognition: Recognition
    turn: Turn
    early: tuple[str, ...] = ()
    """What the agent said while the utterance was still heard (early feedback)."""


class _AgentSink:
    """Words to the agent as the recogniser adds and revokes them; what the agent says to a
    word goes to ``said``."""

    def __init__(self, agent: Agent, said: Callable[[str], None]) -> None:
        self.agent = agent
        self.said = said

    def add(self, word: str) -> None:
        for reply in self.agent.hear(word):
            self.said(reply)

    def revoke(self) -> None:
        self.agent.revoke()


class SpokenSession:
    """The agent's ears (and, with ``speak``, its voice).

    Args:
        agent: The agent.
        models: The recogniser for the agent's lexicon (kille's language model by default).
        speak: Called with each reply (a synthesiser's ``speak``), or None.
        note: Called with messages for the user, e.g. about a taught word that cannot be heard.
        early: Called at once with each reply the agent gives before the utterance ends (the
            console prints it), besides ``speak``.
    """

    def __init__(
        self,
        agent: Agent,
        models: LexiconRecogniser | None = None,
        speak: Callable[[str], object] | None = None,
        note: Callable[[str], None] | None = None,
        early: Callable[[str], None] | None = None,
    ) -> None:
        self.agent = agent
        self.models = models or LexiconRecogniser()
        self.speak = speak
        self.note = note
        self.early = early
        self._early: list[str] = []

    def _sink(self) -> _AgentSink:
        return _AgentSink(self.agent, self._said_early)

    def _said_early(self, reply: str) -> None:
        self._early.append(reply)
        if self.speak is not None:
            self.speak(reply)
        if self.early is not None:
            self.early(reply)

    def hear(self, samples: np.ndarray) -> SpokenTurn:
        """One utterance of audio (16 kHz mono int16): recognised, answered, the reply spoken."""
        recognition = listen(self._recogniser(), samples, self._sink())
        return self._answer(recognition)

    def hear_file(self, path: str | Path) -> SpokenTurn:
        """One utterance from a WAV file (any rate; see :func:`kille.speech.audio.read_wav`)."""
        return self.hear(read_wav(path))

    def listen(self, blocks: Iterable[np.ndarray], answered: Callable[[SpokenTurn], bool]) -> None:
        """Utterances from a stream (a microphone), each answered; ``answered`` gets each turn
        and returns False to stop."""

        def heard(recognition: Recognition) -> bool:
            return answered(self._answer(recognition))

        listen_stream(self._recogniser(), blocks, self._sink(), heard)

    def _recogniser(self) -> SphinxRecogniser:
        recogniser = self.models.recogniser(self.agent.parser.lexicon)
        for problem in self.models.problems:
            if self.note is not None:
                self.note(problem)
        return recogniser

    def _answer(self, recognition: Recognition) -> SpokenTurn:
        nbest = dict(recognition.nbest)
        best = recognition.text
        alternatives = {text: p for text, p in nbest.items() if text != best}
        turn = self.agent.end_utterance(best, alternatives, nbest.get(best, 1.0))
        if self.speak is not None:
            for reply in turn.replies:
                self.speak(reply)
        self._recogniser()  # a noun taught this turn: the next utterance can use it
        early, self._early = tuple(self._early), []
        return SpokenTurn(recognition, turn, early)


def attach_speech(
    console: AgentConsole,
    stock: bool,
    voice_spec: str | None,
    folder: Path | None,
    new_nouns: bool = False,
) -> None:
    """Give a console ears (kille's language model, with new nouns in teaching sentences when
    asked, or the stock one) and, with a voice or a folder, a voice: replies played on the sound
    device, or written as WAV files.

    Raises:
        SpeechError: PocketSphinx, the synthesiser or the sound device is missing.
    """
    models = LexiconRecogniser(stock=stock, open_nouns=new_nouns)
    console.session = SpokenSession(console.agent, models, note=console.note, early=console.early)
    console.session.models.recogniser(console.agent.parser.lexicon)
    if folder is not None:
        console.speak = WavFolder(folder, voice(voice_spec or DEFAULT_VOICE)).speak
    elif voice_spec is not None:
        console.speak = Loudspeaker(voice(voice_spec)).speak
