"""Sound devices through ``sounddevice`` (PortAudio), with a clear message when one is missing."""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from typing import Any, Literal

import numpy as np

from kille.errors import SpeechError
from kille.speech.audio import RATE


def sound_device(kind: Literal["input", "output"]) -> Any:
    """The ``sounddevice`` module, once it is known that a default ``kind`` device exists.

    Raises:
        SpeechError: sounddevice is not installed, PortAudio is missing, or there is no device.
    """
    try:
        import sounddevice
    except ImportError:
        raise SpeechError("sound devices need sounddevice: pip install 'kille[speech]'") from None
    except OSError:
        raise SpeechError(
            "sound devices need the PortAudio library (Debian: apt-get install libportaudio2)"
        ) from None
    try:
        sounddevice.query_devices(kind=kind)
    except (sounddevice.PortAudioError, ValueError) as error:
        raise SpeechError(f"there is no sound {kind} device ({error})") from None
    return sounddevice


class Microphone:
    """Blocks of 16 kHz mono int16 samples from the default microphone, until closed; deaf while
    the agent speaks (:meth:`muting`), so that its own replies are not heard as the tutor's.

    Args:
        block: Samples a block (1,600: 100 ms).

    Raises:
        SpeechError: No sounddevice, PortAudio or microphone (at once, see :func:`sound_device`).
    """

    def __init__(self, block: int = 1600) -> None:
        self.block = block
        self._sd = sound_device("input")
        self._lock = threading.Lock()
        self._speaking = 0
        self._recorded_while_speaking = False

    def __iter__(self) -> Iterator[np.ndarray]:
        options = {"samplerate": RATE, "channels": 1, "dtype": "int16", "blocksize": self.block}
        with self._sd.InputStream(**options) as stream:
            while True:
                data, _ = stream.read(self.block)
                if self._speaking:
                    continue
                if self._recorded_while_speaking:  # what waited in the buffer was the reply
                    self._recorded_while_speaking = False
                    if stream.read_available:
                        stream.read(stream.read_available)
                    continue
                yield np.asarray(data, np.int16).reshape(-1)

    def muting(self, speak: Callable[[str], object]) -> Callable[[str], object]:
        """``speak`` with the microphone deaf while it runs (in this thread or another): blocks
        read meanwhile are dropped, and so is what the device recorded until the next read."""

        def muted(text: str) -> object:
            with self._lock:
                self._speaking += 1
            try:
                return speak(text)
            finally:
                with self._lock:
                    self._speaking -= 1
                    if not self._speaking:
                        self._recorded_while_speaking = True

        return muted
