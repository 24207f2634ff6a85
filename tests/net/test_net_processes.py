"""kille's parts as processes on loopback: a router, a camera, perception and the dialogue node,
with the test as the tutor's console. A session flows across them; a killed perception or dialogue
process rejoins when restarted with nothing learned lost; a killed router does not stop running
flows. Every process is stopped by its PID in teardown."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from kille.cli import main
from kille.net.config import NetConfig
from kille.net.console_client import ConsoleClient
from kille.net.session import Received, ZenohSession
from kille.net.topics import (
    PERCEPTION_DETECTIONS,
    PERCEPTION_LABELS,
    STRING,
)

pytestmark = pytest.mark.slow  # every test here starts kille processes

KILLE = [sys.executable, "-c", "from kille.cli import entry_point; entry_point()"]
READY_TIMEOUT = 60.0


def free_endpoint() -> str:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{probe.getsockname()[1]}"


class Processes:
    """Starts ``kille`` processes and kills every one of them by PID."""

    def __init__(self, logs: Path) -> None:
        self.logs = logs
        self.running: dict[str, subprocess.Popen[str]] = {}
        self.ready: dict[str, threading.Event] = {}

    def start(self, name: str, *arguments: str) -> None:
        """Launch ``kille ARGUMENTS``; :meth:`wait_ready` waits for its ready line."""
        log = (self.logs / f"{name}.log").open("a")
        process = subprocess.Popen(
            [*KILLE, *arguments], stdout=subprocess.PIPE, stderr=log, text=True
        )
        self.running[name] = process
        self.ready[name] = threading.Event()
        threading.Thread(target=self._watch, args=(process, self.ready[name]), daemon=True).start()

    def wait_ready(self, *names: str) -> None:
        for name in names:
            if not self.ready[name].wait(READY_TIMEOUT):
                log = (self.logs / f"{name}.log").read_text()
                raise AssertionError(f"{name} did not get ready: {log}")

    def kill(self, name: str) -> None:
        process = self.running.pop(name)
        os.kill(process.pid, signal.SIGKILL)
        process.wait(timeout=10)

    def stop_all(self) -> None:
        for name in list(self.running):
            process = self.running.pop(name)
            try:
                os.kill(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            process.wait(timeout=10)

    @staticmethod
    def _watch(process: subprocess.Popen[str], ready: threading.Event) -> None:
        assert process.stdout is not None
        for line in process.stdout:
            if "ready" in line:
                ready.set()


@pytest.fixture
def processes(tmp_path: Path) -> Iterator[Processes]:
    started = Processes(tmp_path)
    try:
        yield started
    finally:
        started.stop_all()


class Tutor:
    """The test's side: a Zenoh peer watching perception's labels and detections."""

    def __init__(self, endpoint: str, shared_memory: bool) -> None:
        config = NetConfig(connect=(endpoint,), shared_memory=shared_memory)
        self.session = ZenohSession(config, "kille_tutor")
        self.labels: list[list[str]] = []
        self.detections = 0
        self._changed = threading.Condition()
        self.session.subscribe(
            PERCEPTION_LABELS.name, STRING, self._on_labels, PERCEPTION_LABELS.qos
        )
        self.session.subscribe(
            PERCEPTION_DETECTIONS.name,
            PERCEPTION_DETECTIONS.msgtype,
            self._on_detections,
            PERCEPTION_DETECTIONS.qos,
        )

    def wait_for_detections(self, timeout: float = 10.0) -> None:
        """Wait for the next detection message (frames flow through perception again)."""
        before = self.detections
        deadline = time.monotonic() + timeout
        while self.detections == before:
            assert time.monotonic() < deadline, "no detections"
            time.sleep(0.05)

    def detections_after(self, seconds: float) -> int:
        """How many detection messages arrive within ``seconds``."""
        before = self.detections
        time.sleep(seconds)
        return self.detections - before

    def wait_for_labels(self, labels: list[str], after: int = 0, timeout: float = 10.0) -> None:
        """Wait until ``labels`` is announced (counting announcements from number ``after``)."""
        with self._changed:
            assert self._changed.wait_for(lambda: labels in self.labels[after:], timeout=timeout)

    def _on_labels(self, received: Received) -> None:
        with self._changed:
            self.labels.append(json.loads(received.message.data)["labels"])
            self._changed.notify_all()

    def _on_detections(self, received: Received) -> None:
        self.detections += 1


def network_flags(endpoint: str, shared_memory: bool) -> list[str]:
    memory_flag = "--shared-memory" if shared_memory else "--no-shared-memory"
    return ["--connect", endpoint, memory_flag]


def start_perception(processes: Processes, flags: list[str], memory: Path) -> None:
    processes.start(
        "perception", "node", "perception", *flags, "--memory", str(memory), "--scans", "3"
    )


def start_dialogue(processes: Processes, flags: list[str]) -> None:
    processes.start("dialogue", "node", "dialogue", *flags)


def start_all(processes: Processes, endpoint: str, flags: list[str], memory: Path) -> None:
    """Router, camera and perception, started together (they find each other when ready)."""
    processes.start("router", "router", "--listen", endpoint, flags[-1])
    processes.start(
        "camera",
        "node",
        "camera",
        *flags,
        "--backend",
        "synthetic:small",
        "--show",
        "cup-1",
        "--rate",
        "10",
    )
    start_perception(processes, flags, memory)
    processes.wait_ready("router", "camera", "perception")


SCENARIO = """\
backend: synthetic:small
steps:
  - user: This is a cup.
  - expect: OK, I learned a cup.
  - user: Is this a cup?
    heard: {"Is this a cap?": 0.3, "Is this a cup?": 0.6}
  - expect: Yes, this is a cup.
"""


def test_kille_run_connect_over_shared_memory(
    processes: Processes, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``kille run FILE --net-config FILE`` plays a scenario across the processes (shared
    memory), n-best list included."""
    endpoint = free_endpoint()
    flags = network_flags(endpoint, shared_memory=True)
    start_dialogue(processes, flags)
    start_all(processes, endpoint, flags, tmp_path / "memory")
    processes.wait_ready("dialogue")
    scenario = tmp_path / "scenario.yaml"
    scenario.write_text(SCENARIO, encoding="utf-8")
    settings = tmp_path / "net.yaml"
    settings.write_text(f"connect: [{endpoint}]\nshared_memory: true\n", encoding="utf-8")
    assert main(["run", str(scenario), "--net-config", str(settings)]) == 0
    output = capsys.readouterr().out
    assert "kille: OK, I learned a cup." in output and "passed:" in output


def test_session_across_processes_recovers_from_kills(processes: Processes, tmp_path: Path) -> None:
    """Teach and ask through the dialogue node; SIGKILL perception, the dialogue node and the
    router in turn; the session goes on with nothing learned lost (TCP, no shared memory)."""
    endpoint = free_endpoint()
    flags = network_flags(endpoint, shared_memory=False)
    memory = tmp_path / "memory"
    start_dialogue(processes, flags)
    start_all(processes, endpoint, flags, memory)
    processes.wait_ready("dialogue")
    tutor = Tutor(endpoint, shared_memory=False)
    console = ConsoleClient(tutor.session, timeout=30)
    try:
        tutor.wait_for_detections()
        assert console.say("This is a cup.") == ["OK, I learned a cup."]
        assert "this is a cup" in console.say("What is this?")[0]

        processes.kill("perception")
        time.sleep(0.3)  # what was already in flight
        assert tutor.detections_after(0.5) == 0
        heard = len(tutor.labels)
        start_perception(processes, flags, memory)
        processes.wait_ready("perception")
        tutor.wait_for_labels(["cup"], after=heard)
        tutor.wait_for_detections()
        assert console.say("Is this a cup?") == ["Yes, this is a cup."]

        processes.kill("dialogue")
        start_dialogue(processes, flags)
        processes.wait_ready("dialogue")
        assert "this is a cup" in console.say("What is this?")[0]

        processes.kill("router")  # newcomers would now wait for it; running flows go on
        assert tutor.detections_after(1.0) > 0
        assert console.turn_by_words("Is this a cup?").replies == ("Yes, this is a cup.",)
    finally:
        tutor.session.close()
