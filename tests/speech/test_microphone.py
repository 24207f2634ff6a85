"""The microphone and the loudspeaker through the real PortAudio and ALSA libraries, with a
recording standing in for the microphone: ALSA's ``file`` plugin reads capture data from a file
and writes what is played to another (an ``.asoundrc`` in the console's HOME)."""

from __future__ import annotations

import os
import queue
import signal
import subprocess
import sys
import threading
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
    lines: queue.Queue[str] = queue.Queue()
    assert process.stdout is not None
    stdout = process.stdout
    threading.Thread(target=lambda: [lines.put(line) for line in stdout], daemon=True).start()
    out: list[str] = []
    deadline = time.monotonic() + seconds
    while sum(line.startswith("kille:") for line in out) < wanted:
        try:
            out.append(lines.get(timeout=max(0.0, deadline - time.monotonic())).rstrip("\n"))
        except queue.Empty:
            break
    return out


@pytest.mark.slow
def test_the_console_listens_on_the_microphone_and_speaks_on_the_loudspeaker(
    tmp_path: Path,
) -> None:
    home = alsa_home(tmp_path)
    command = [sys.executable, "-c", "from kille.cli import entry_point; entry_point()"]
    command += ["console", "--microphone", "--voice", "espeak:en-us"]
    log = tmp_path / "stderr.txt"  # a file, not a pipe: PocketSphinx's log would fill one
    with log.open("w") as stderr:
        process = subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=stderr, text=True,
            env={**os.environ, "HOME": str(home)},
        )  # fmt: skip
        try:
            lines = console_lines(process, len(SAID), seconds=90)
        finally:
            process.send_signal(signal.SIGINT)  # Ctrl-C ends a microphone session
            process.communicate(timeout=30)
    errors = log.read_text()[-2000:]
    assert lines[0] == "listening on the microphone; Ctrl-C ends the session", (lines, errors)
    assert [line for line in lines if line.startswith("heard:")] == [
        "heard: is there a book", "heard: where is the book",
    ], (lines, errors)  # fmt: skip
    replies = [line for line in lines if line.startswith("kille:")]
    assert len(replies) == 2 and all(len(reply) > len("kille: ") for reply in replies), errors
    assert process.returncode == 0, errors
    played = np.fromfile(home / "played.raw", "<i2")
    assert len(played) > 16_000 and np.abs(played).max() > 1000  # seconds of speech, not silence


MUTING = """
import numpy as np
from kille.speech.devices import Microphone

microphone = Microphone(block=800)
blocks = iter(microphone)
starts = [int(next(blocks)[0]) * 2 for _ in range(3)]
microphone.muting(lambda text: None)("a reply")  # the agent speaks: the buffer fills meanwhile
starts.append(int(next(blocks)[0]) * 2)
print(*starts)
"""


def test_what_the_microphone_records_while_the_agent_speaks_is_dropped(tmp_path: Path) -> None:
    """The recording is a ramp (sample i is i // 2), so each block says where it began."""
    (np.arange(60_000) // 2).astype("<i2").tofile(tmp_path / "recording.raw")
    rc = ASOUNDRC.format(recording=tmp_path / "recording.raw", played=tmp_path / "played.raw")
    (tmp_path / ".asoundrc").write_text(rc)
    done = subprocess.run(
        [sys.executable, "-c", MUTING], capture_output=True, text=True, timeout=60,
        env={**os.environ, "HOME": str(tmp_path)},
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    starts = [int(word) for word in done.stdout.split()]
    assert starts[1] - starts[0] == starts[2] - starts[1] == 800  # read in order, none lost
    assert starts[3] - starts[2] > 2 * 800  # the block and the buffer behind it are gone
