"""The speech node: the tutor's speech recognised and published word by word, replies spoken.

Words go out on ``/kille/hear/word`` as the recogniser's hypotheses stabilise (``<revoke>``
takes the last one back), the n-best list on ``/kille/hear/nbest`` when the utterance ends (it
ends the dialogue node's utterance); what the agent says on ``/kille/say`` is synthesised and
played or written to WAV files. The labels perception publishes join the node's lexicon, so its
language model knows the taught nouns.
"""

from __future__ import annotations

import json
import queue
import sys
import threading
import time
from collections.abc import Callable, Iterable
from pathlib import Path

import numpy as np

from kille.errors import KilleError
from kille.net.session import Publisher, Received, Session
from kille.net.topics import (
    DIALOGUE_HEAR_NBEST,
    DIALOGUE_HEAR_WORD,
    DIALOGUE_SAY,
    PERCEPTION_LABELS,
    REVOKE_WORD,
    STRING,
)
from kille.parser.lexicon import Lexicon
from kille.speech.audio import read_wav
from kille.speech.lexicon_recogniser import LexiconRecogniser
from kille.speech.listening import listen, listen_stream
from kille.speech.recogniser import Recognition, SphinxRecogniser


class _Publishing:
    """Word edits as messages on the word topic."""

    def __init__(self, node: SpeechNode) -> None:
        self.node = node

    def add(self, word: str) -> None:
        self.node.publish_word(word)

    def revoke(self) -> None:
        self.node.publish_word(REVOKE_WORD)


class SpeechNode:
    """Recognition and synthesis as a process of the distributed agent.

    Args:
        session: The session to publish and subscribe on.
        models: The recogniser for the lexicon (kille's language model by default).
        speak: Called with each reply heard on ``/kille/say`` (in a thread of its own), or None.
        lexicon: The lexicon the language model is built from (the packaged one by default).
    """

    def __init__(
        self,
        session: Session,
        models: LexiconRecogniser | None = None,
        speak: Callable[[str], object] | None = None,
        lexicon: Lexicon | None = None,
    ) -> None:
        self.session = session
        self.models = models or LexiconRecogniser()
        self.speak = speak
        self.lexicon = lexicon or Lexicon.default()
        self.replies: queue.Queue[str] = queue.Queue()
        self._to_speak: queue.Queue[str | None] = queue.Queue()
        self._speaker = threading.Thread(target=self._speak_replies, name="speech", daemon=True)
        self._words: Publisher | None = None
        self._nbest: Publisher | None = None

    def start(self) -> SpeechNode:
        """Declare the topics, start speaking replies; returns self."""
        self._words = self.session.publisher(
            DIALOGUE_HEAR_WORD.name, STRING, DIALOGUE_HEAR_WORD.qos
        )
        self._nbest = self.session.publisher(
            DIALOGUE_HEAR_NBEST.name, STRING, DIALOGUE_HEAR_NBEST.qos
        )
        self.session.subscribe(DIALOGUE_SAY.name, STRING, self._on_say, DIALOGUE_SAY.qos)
        self.session.subscribe(
            PERCEPTION_LABELS.name, STRING, self._on_labels, PERCEPTION_LABELS.qos
        )
        self._speaker.start()
        return self

    def wait_for_dialogue(self, timeout: float) -> bool:
        """Wait until a dialogue node subscribes to the words and the n-best lists (what is
        published before is lost); whether one did within ``timeout`` seconds."""
        assert self._words is not None and self._nbest is not None, "start() the node first"
        deadline = time.monotonic() + timeout
        return self._words.wait_for_subscribers(timeout) and self._nbest.wait_for_subscribers(
            max(deadline - time.monotonic(), 0.0)
        )

    def stop(self) -> None:
        """Stop speaking (after the replies already heard)."""
        self._to_speak.put(None)
        self._speaker.join(timeout=60)

    def hear(self, samples: np.ndarray) -> Recognition:
        """One utterance (16 kHz mono int16): its words and n-best list published."""
        recognition = listen(self._recogniser(), samples, _Publishing(self))
        self._end(recognition)
        return recognition

    def hear_file(self, path: str | Path) -> Recognition:
        """One utterance from a WAV file."""
        return self.hear(read_wav(path))

    def listen(self, blocks: Iterable[np.ndarray], go_on: Callable[[], bool]) -> None:
        """Utterances from a stream (a microphone), each published, while ``go_on()``."""

        def heard(recognition: Recognition) -> bool:
            self._end(recognition)
            return go_on()

        listen_stream(self._recogniser(), blocks, _Publishing(self), heard)

    def publish_word(self, word: str) -> None:
        """One message on the word topic."""
        assert self._words is not None, "start() the node first"
        self._words.put(self.session.wire.types[STRING](data=word))

    def _end(self, recognition: Recognition) -> None:
        """The utterance's n-best list (nothing when nothing was heard)."""
        if recognition.nbest:
            assert self._nbest is not None
            document = json.dumps(dict(recognition.nbest))
            self._nbest.put(self.session.wire.types[STRING](data=document))

    def _recogniser(self) -> SphinxRecogniser:
        recogniser = self.models.recogniser(self.lexicon)
        for problem in self.models.problems:
            print(f"kille: speech: {problem}", file=sys.stderr, flush=True)
        return recogniser

    def _on_say(self, received: Received) -> None:
        text = str(received.message.data)
        self.replies.put(text)
        self._to_speak.put(text)

    def _on_labels(self, received: Received) -> None:
        try:
            labels = json.loads(received.message.data).get("labels", [])
        except (json.JSONDecodeError, AttributeError):
            return
        for label in labels if isinstance(labels, list) else []:
            if isinstance(label, str) and label.strip():
                self.lexicon.add_noun(label)

    def _speak_replies(self) -> None:
        while (text := self._to_speak.get()) is not None:
            if self.speak is None:
                continue
            try:
                self.speak(text)
            except (KilleError, OSError) as error:
                print(f"kille: speech: cannot say {text!r}: {error}", file=sys.stderr, flush=True)
