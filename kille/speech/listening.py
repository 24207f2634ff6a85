"""Listening: audio through a recogniser, its word edits passed on as they happen.

A :class:`WordSink` (the agent, a network publisher) receives ``add`` and ``revoke``; the caller
gets the :class:`~kille.speech.recogniser.Recognition` with the n-best list when the utterance
ends. From a file an utterance is the whole file; from a stream (a microphone) PocketSphinx's
voice-activity endpointer finds where each utterance begins and ends.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Protocol

import numpy as np

from kille.speech.audio import RATE, chunks
from kille.speech.increments import WordEdit
from kille.speech.recogniser import Recogniser, Recognition


class WordSink(Protocol):
    """Whatever takes words as they are recognised."""

    def add(self, word: str) -> None:
        """The next word."""

    def revoke(self) -> None:
        """Take back the last word."""


def apply(edits: Iterable[WordEdit], sink: WordSink) -> None:
    """Pass word edits on to a sink."""
    for edit in edits:
        if edit.kind == "add":
            sink.add(edit.word)
        else:
            sink.revoke()


def listen(recogniser: Recogniser, samples: np.ndarray, sink: WordSink) -> Recognition:
    """One utterance (a whole recording), fed in 100 ms blocks; its words go to the sink."""
    recogniser.start()
    for block in chunks(samples):
        apply(recogniser.feed(block), sink)
    recognition = recogniser.finish()
    apply(recognition.closing, sink)
    return recognition


def listen_stream(
    recogniser: Recogniser,
    blocks: Iterable[np.ndarray],
    sink: WordSink,
    heard: Callable[[Recognition], bool],
) -> None:
    """Utterances from a stream of blocks, cut by PocketSphinx's endpointer; ``heard`` gets each
    recognition when its utterance ends and returns False to stop listening."""
    from pocketsphinx import Endpointer

    endpointer = Endpointer(sample_rate=RATE)
    size = endpointer.frame_bytes // 2
    pending = np.zeros(0, np.int16)
    speaking = False
    for block in blocks:
        pending = np.concatenate([pending, np.asarray(block, np.int16)])
        while len(pending) >= size:
            frame, pending = pending[:size], pending[size:]
            speech = endpointer.process(frame.tobytes())
            if speech is not None:
                if not speaking:
                    recogniser.start()
                    speaking = True
                apply(recogniser.feed(np.frombuffer(speech, np.int16)), sink)
            if speaking and not endpointer.in_speech:
                speaking = False
                recognition = recogniser.finish()
                apply(recognition.closing, sink)
                if not heard(recognition):
                    return
