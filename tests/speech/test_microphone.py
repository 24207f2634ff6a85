"""The microphone and the loudspeaker through the real PortAudio and ALSA libraries, with a
recording standing in for the microphone: ALSA's ``file`` plugin reads capture data from a file
and writes what is played to another (an ``.asoundrc`` in the console's HOME)."""

from __future__ import annotations

import os
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from kille.speech.synthesis import cached_speech

ASOUNDRC = """pcm.!default {{ type asym capture.pcm "mic" playback.pcm "speaker" }}
pcm.mic {{ type file slave.pcm "null" file "/dev/null" infile "{recording}" format "raw" }}
pcm.speaker {{ type file slave.pcm "null" file "{played}" format "raw" }}
"""
SAID = ("Is there a book?", "Where is the book?")


def alsa_home(folder: Path) -> Path:
    """A HOME whose ALSA default device captures the tutor's two questions (16 kHz mono
    int16, a second of silence around each) and plays into ``played.raw``."""
    silence = np.zeros(16_000, np.int16)
    parts = [silence]
    for text in SAID:
        parts += [cached_speech("festival:cmu_us_slt_arctic_hts", text), silence, silence]
    recording = folder / "recording.raw"
    np.concatenate(parts).astype("<i2").tofile(recording)
    played = folder / "played.raw"
    (folder / ".asoundrc").write_text(ASOUNDRC.format(recording=recording, played=played))
    return folder


def console_lines(process: subprocess.Popen[str], wanted: int, seconds: float) -> list[str]:
    """The console's output lines until ``wanted`` replies were printed (or time ran out)."""
    assert process.stdout is not None
    lines: list[str] = []
    deadline = time.monotonic() + seconds
    while sum(line.startswith("kille:") for line in lines) < wanted:
        left = deadline - time.monotonic()
        if left <= 0 or not select.select([process.stdout], [], [], left)[0]:
            break
        line = process.stdout.readline()
        if not line:
            break
        lines.append(line.rstrip("\n"))
    return lines


@pytest.mark.slow
def test_the_console_listens_on_the_microphone_and_speaks_on_the_loudspeaker(
    tmp_path: Path,
) -> None:
    home = alsa_home(tmp_path)
    command = [sys.executable, "-c", "from kille.cli import entry_point; entry_point()"]
    command += ["console", "--microphone", "--voice", "espeak:en-us"]
    process = subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env={**os.environ, "HOME": str(home)},
    )  # fmt: skip
    try:
        lines = console_lines(process, len(SAID), seconds=90)
    finally:
        process.send_signal(signal.SIGINT)  # Ctrl-C ends a microphone session
        _, errors = process.communicate(timeout=30)
    assert lines[0] == "listening on the microphone; Ctrl-C ends the session", (lines, errors)
    assert [line for line in lines if line.startswith("heard:")] == [
        "heard: is there a book", "heard: where is the book",
    ], (lines, errors)  # fmt: skip
    replies = [line for line in lines if line.startswith("kille:")]
    assert len(replies) == 2 and all(len(reply) > len("kille: ") for reply in replies)
    assert process.returncode == 0, errors
    played = np.fromfile(home / "played.raw", "<i2")
    assert len(played) > 16_000 and np.abs(played).max() > 1000  # seconds of speech, not silence
