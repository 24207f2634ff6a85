"""Synthesis: replies spoken by espeak-ng or festival (Debian's ``espeak-ng``, ``festival``),
run as processes, to WAV data, WAV files or the sound device.

A voice is named by a spec: ``espeak:VOICE[@RATE]`` (``espeak:en-us``, ``espeak:en-us+f3@140``:
an espeak-ng voice and words per minute) or ``festival:VOICE`` (``festival:cmu_us_slt_arctic_hts``,
``festival:kal_diphone``).
"""

from __future__ import annotations

import functools
import os
import shutil
import subprocess
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from kille.errors import SpeechError
from kille.speech.audio import decode_wav, read_wav, write_wav

DEFAULT_VOICE = "espeak:en-us"
TIMEOUT = 60.0
"""Seconds a synthesiser may take for one text."""


class Synthesiser(Protocol):
    """Text in, 16 kHz mono int16 samples out."""

    def synthesise(self, text: str) -> np.ndarray:
        """The text spoken."""


@dataclass(frozen=True)
class Espeak:
    """espeak-ng as a process.

    Attributes:
        voice: An espeak-ng voice (``en-us``, ``en-us+f3``, ``en-gb``).
        rate: Words per minute (espeak-ng's default is 175).
    """

    voice: str = "en-us"
    rate: int = 175

    def command(self, text: str) -> list[str]:
        """The espeak-ng command line writing the text's WAV to standard output."""
        program = _program("espeak-ng", "espeak-ng")
        return [program, "-v", self.voice, "-s", str(self.rate), "--stdout", "--", text]

    def synthesise(self, text: str) -> np.ndarray:
        """The text spoken by espeak-ng."""
        return decode_wav(_run(self.command(text), None))

    def first_sample(self, text: str) -> float:
        """Seconds from starting espeak-ng until its first audio sample arrives (a WAV header is
        44 bytes; the samples follow as espeak-ng produces them)."""
        began = time.perf_counter()
        with subprocess.Popen(self.command(text), stdout=subprocess.PIPE) as process:
            assert process.stdout is not None
            received = b""
            while len(received) <= 44:
                piece = os.read(process.stdout.fileno(), 4096)
                if not piece:
                    raise SpeechError("espeak-ng produced no audio")
                received += piece
            elapsed = time.perf_counter() - began
            process.stdout.read()
        return elapsed


@dataclass(frozen=True)
class Festival:
    """festival's ``text2wave`` as a process.

    Attributes:
        voice: A festival voice (``cmu_us_slt_arctic_hts``, ``kal_diphone``).
    """

    voice: str = "cmu_us_slt_arctic_hts"

    def synthesise(self, text: str) -> np.ndarray:
        """The text spoken by festival."""
        program = _program("text2wave", "festival")
        with tempfile.TemporaryDirectory(prefix="kille-festival-") as folder:
            target = Path(folder) / "speech.wav"
            command = [program, "-eval", f"(voice_{self.voice})", "-o", str(target)]
            _run(command, text.encode("utf-8"), output=False)
            if not target.exists():
                raise SpeechError(f"festival made no audio: is the voice {self.voice!r} installed?")
            return read_wav(target)


def voice(spec: str) -> Espeak | Festival:
    """The synthesiser a voice spec names (see the module's docstring).

    Raises:
        SpeechError: The spec is malformed.
    """
    kind, _, name = spec.partition(":")
    if kind == "festival" and name.replace("_", "").isalnum():
        return Festival(name)
    if kind == "espeak":
        name, _, rate = name.partition("@")
        if name and all(c.isalnum() or c in "+-_" for c in name) and (rate.isdigit() or not rate):
            return Espeak(name, int(rate) if rate else 175)
    raise SpeechError(
        f"bad voice {spec!r}: use espeak:VOICE[@RATE] (espeak:en-us@150) or festival:VOICE"
        " (festival:cmu_us_slt_arctic_hts)"
    )


def _program(name: str, package: str) -> str:
    found = shutil.which(name)
    if found is None:
        raise SpeechError(f"{name} is not installed (Debian: apt-get install {package})")
    return found


def _run(command: list[str], stdin: bytes | None, output: bool = True) -> bytes:
    try:
        result = subprocess.run(command, input=stdin, capture_output=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        raise SpeechError(f"{Path(command[0]).name} took longer than {TIMEOUT:g} s") from None
    if result.returncode != 0 or (output and not result.stdout):
        message = result.stderr.decode("utf-8", "replace").strip().splitlines()
        raise SpeechError(f"{Path(command[0]).name} failed: {message[-1] if message else '?'}")
    return result.stdout


class WavFolder:
    """Replies written to ``reply-001.wav``, ``reply-002.wav`` … in a folder."""

    def __init__(self, folder: str | Path, synthesiser: Synthesiser) -> None:
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.synthesiser = synthesiser
        self.count = 0

    def speak(self, text: str) -> Path:
        """Write the text spoken to the next file; its path."""
        self.count += 1
        path = self.folder / f"reply-{self.count:03d}.wav"
        write_wav(path, self.synthesiser.synthesise(text))
        return path


class Loudspeaker:
    """Replies played on the default sound device (through ``sounddevice`` and PortAudio)."""

    def __init__(self, synthesiser: Synthesiser) -> None:
        self.synthesiser = synthesiser
        self._play: Callable[[np.ndarray], None] = _player()

    def speak(self, text: str) -> None:
        """Play the text spoken and wait until it has been heard."""
        self._play(self.synthesiser.synthesise(text))


def _player() -> Callable[[np.ndarray], None]:
    """A function that plays 16 kHz samples on the default output device.

    Raises:
        SpeechError: sounddevice, PortAudio or an output device is missing (says which).
    """
    from kille.speech.devices import sound_device

    sd = sound_device("output")

    def play(samples: np.ndarray) -> None:
        sd.play(samples, 16_000, blocking=True)

    return play


@functools.lru_cache(maxsize=512)
def cached_speech(spec: str, text: str) -> np.ndarray:
    """The text said by the voice a spec names, made once per process (tests and scenarios say
    the same utterances many times)."""
    samples = voice(spec).synthesise(text)
    samples.setflags(write=False)
    return samples
