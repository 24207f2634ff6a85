"""Sound devices through ``sounddevice`` (PortAudio), with a clear message when one is missing."""

from __future__ import annotations

from collections.abc import Iterator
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


def microphone(block: int = 1600) -> Iterator[np.ndarray]:
    """Blocks of 16 kHz mono int16 samples from the default microphone, until closed.

    Raises:
        SpeechError: No sounddevice, PortAudio or microphone (at once, see :func:`sound_device`).
    """
    return _blocks(sound_device("input"), block)


def _blocks(sd: Any, block: int) -> Iterator[np.ndarray]:
    with sd.InputStream(samplerate=RATE, channels=1, dtype="int16", blocksize=block) as stream:
        while True:
            data, _ = stream.read(block)
            yield np.asarray(data, np.int16).reshape(-1)
