"""With --memory DIR, what was learned survives a SIGKILL and the next session starts with it."""

from __future__ import annotations

import json
import os
import selectors
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from kille.cli import main

COMMAND = [sys.executable, "-c", "import sys; from kille.cli import main; sys.exit(main())"]


def wait_for(process: subprocess.Popen[str], expected: str, timeout: float = 60.0) -> list[str]:
    """Lines of the process's output up to and including the one equal to ``expected``."""
    assert process.stdout is not None
    selector = selectors.DefaultSelector()
    selector.register(process.stdout, selectors.EVENT_READ)
    deadline = time.monotonic() + timeout
    seen: list[str] = []
    while time.monotonic() < deadline:
        if not selector.select(timeout=deadline - time.monotonic()):
            break
        line = process.stdout.readline()
        if not line:
            break
        seen.append(line.rstrip("\n"))
        if seen[-1] == expected:
            return seen
    raise AssertionError(f"never saw {expected!r}; got {seen}")


def test_learning_survives_sigkill(tmp_path: Path) -> None:
    memory = tmp_path / "memory"
    process = subprocess.Popen(
        [*COMMAND, "console", "--memory", str(memory), "--scans", "1"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    assert process.stdin is not None
    try:
        process.stdin.write(":show cup-1\nThis is a cup.\n")
        process.stdin.flush()
        wait_for(process, "kille: OK, I learned a cup.")
        process.stdin.write(":show book-1\nThis is a zorp.\n")
        process.stdin.flush()
        wait_for(process, "kille: OK, I learned a zorp.")
    finally:
        process.send_signal(signal.SIGKILL)
        process.wait(timeout=30)
    assert process.returncode == -signal.SIGKILL
    index = json.loads((memory / "objects.json").read_text(encoding="utf-8"))
    assert [instance["label"] for instance in index["instances"]] == ["cup", "zorp"]

    follow_up = subprocess.run(
        [*COMMAND, "console", "--memory", str(memory), "--scans", "1"],
        input=":show book-1\nWhat is this?\nForget a zorp.\n",
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    lines = follow_up.stdout.splitlines()
    assert lines[0].startswith("kille: I think this is a zorp"), lines
    assert lines[1] == "kille: OK. I forgot what a zorp is."
    index = json.loads((memory / "objects.json").read_text(encoding="utf-8"))
    assert [instance["label"] for instance in index["instances"]] == ["cup"]


def test_kille_run_with_memory_saves_and_reloads(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    teach = tmp_path / "teach.yaml"
    teach.write_text(
        "backend: synthetic:tabletop\nscans: 1\nsteps:\n  - show: cup-1\n"
        "  - user: This is a cup.\n  - expect: learned a cup\n",
        encoding="utf-8",
    )
    ask = tmp_path / "ask.yaml"
    ask.write_text(
        "backend: synthetic:tabletop\nmemory: memory\nscans: 1\nsteps:\n  - show: cup-2\n"
        "  - user: What is this?\n  - expect: this is a cup\n",
        encoding="utf-8",
    )
    assert main(["run", str(teach), "--memory", str(tmp_path / "memory")]) == 0
    assert main(["run", str(ask)]) == 0
    assert "passed" in capsys.readouterr().out
