"""kille's nodes on native ROS 2 (``--transport ros2``: rclpy on Fast DDS), with ROS 2 nodes
written with rclpy alone in other processes: a camera driver feeding kille's perception, a
listener reading the dialogue's replies, commands published by rclpy, kille's speech node
saying recordings to the dialogue; and the process tests of
the Zenoh transport (kill and restart perception and the dialogue; nothing learned lost).
Loopback only, a domain of this run's own (conftest); every process is stopped by its PID, and
the Fast DDS shared memory it leaves is removed."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String
from vision_msgs.msg import Detection3DArray

from kille.net.console_client import ConsoleClient
from kille.net.fastdds_shm import mapped_files, remove_unused
from kille.net.ros2_session import FASTDDS_PROFILE, Ros2Session
from kille.net.wire import SENSOR_QOS, WireFormat

ROOT = Path(__file__).resolve().parents[1]
KILLE = [sys.executable, "-c", "from kille.cli import entry_point; entry_point()"]
ROS2 = ["--transport", "ros2"]
READY_TIMEOUT = 60.0
LABELS_QOS = QoSProfile(
    depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)


class Processes:
    """Starts processes, remembers what each printed, and kills every one by PID."""

    def __init__(self, logs: Path) -> None:
        self.logs = logs
        self.running: dict[str, subprocess.Popen[str]] = {}
        self.ready: dict[str, threading.Event] = {}
        self.lines: dict[str, list[str]] = {}

    def start(self, name: str, *command: str, env: dict[str, str] | None = None) -> None:
        log = (self.logs / f"{name}.log").open("a")
        process = subprocess.Popen(
            list(command),
            stdout=subprocess.PIPE,
            stderr=log,
            text=True,
            cwd=ROOT,
            env={**os.environ, **(env or {})},
        )
        self.running[name] = process
        self.ready[name] = threading.Event()
        self.lines[name] = []
        watch = threading.Thread(target=self._watch, args=(name, process), daemon=True)
        watch.start()

    def kille(self, name: str, *arguments: str) -> None:
        self.start(name, *KILLE, *arguments)

    def rclpy_camera(self) -> None:
        """The rclpy camera driver at 10 Hz, on kille's Fast DDS profile as docs/distributed.md
        ("Camera drivers") says a driver should be: on Fast DDS's defaults its 640x480 frames
        travel in fragments, and on a loaded machine most of them are lost."""
        profile = {"FASTRTPS_DEFAULT_PROFILES_FILE": str(FASTDDS_PROFILE)}
        self.start("camera", sys.executable, "-m", "tests_ros2.rclpy_camera", "10", env=profile)

    def wait_ready(self, *names: str) -> None:
        for name in names:
            if not self.ready[name].wait(READY_TIMEOUT):
                log = (self.logs / f"{name}.log").read_text()
                raise AssertionError(f"{name} did not get ready: {log}")

    def wait_line(self, name: str, wanted: str, after: int = 0, timeout: float = 30.0) -> str:
        """The first line from number ``after`` on that contains ``wanted``."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for line in self.lines[name][after:]:
                if wanted in line:
                    return line
            time.sleep(0.05)
        raise AssertionError(f"{name} never printed {wanted!r}: {self.lines[name]}")

    def kill(self, name: str) -> None:
        """SIGKILL the process, then remove the Fast DDS shared memory it leaves behind."""
        process = self.running.pop(name)
        files = mapped_files(process.pid)
        os.kill(process.pid, signal.SIGKILL)
        process.wait(timeout=10)
        remove_unused(files)

    def stop_all(self) -> None:
        for name in list(self.running):
            try:
                self.kill(name)
            except ProcessLookupError:
                pass

    def _watch(self, name: str, process: subprocess.Popen[str]) -> None:
        assert process.stdout is not None
        for line in process.stdout:
            self.lines[name].append(line.rstrip("\n"))
            if "ready" in line:
                self.ready[name].set()


@pytest.fixture
def processes(tmp_path: Path) -> Iterator[Processes]:
    started = Processes(tmp_path)
    try:
        yield started
    finally:
        started.stop_all()


class RclpyTutor:
    """The test's side written with rclpy alone: counts detections, sends perception commands
    and utterances, collects results and labels."""

    def __init__(self) -> None:
        self.context = Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node("rclpy_tutor", context=self.context)
        self.detections = 0
        self.results: list[dict[str, Any]] = []
        self.labels: list[list[str]] = []
        best_effort = QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT)
        self.node.create_subscription(
            Detection3DArray, "/kille/perception/detections", self._on_detections, best_effort
        )
        self.node.create_subscription(String, "/kille/perception/result", self._on_result, 10)
        self.node.create_subscription(
            String, "/kille/perception/labels", self._on_labels, LABELS_QOS
        )
        self.commands = self.node.create_publisher(String, "/kille/perception/command", 10)
        self.hear = self.node.create_publisher(String, "/kille/hear", 10)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.spinner = threading.Thread(target=self.executor.spin, daemon=True)
        self.spinner.start()

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        self.node.destroy_node()
        self.context.shutdown()

    def wait_for(self, condition: Any, what: str, timeout: float = 30.0) -> None:
        deadline = time.monotonic() + timeout
        while not condition():
            assert time.monotonic() < deadline, f"no {what}"
            time.sleep(0.05)

    def command(self, **fields: Any) -> dict[str, Any]:
        self.wait_for(lambda: self.commands.get_subscription_count() > 0, "perception")
        ident = str(len(self.results) + 100)
        self.commands.publish(String(data=json.dumps({"id": ident, **fields})))
        self.wait_for(lambda: any(r.get("id") == ident for r in self.results), "result")
        return next(r for r in self.results if r.get("id") == ident)

    def say(self, text: str) -> None:
        self.wait_for(lambda: self.hear.get_subscription_count() > 0, "dialogue")
        self.hear.publish(String(data=text))

    def _on_detections(self, message: Detection3DArray) -> None:
        self.detections += 1

    def _on_result(self, message: String) -> None:
        self.results.append(json.loads(message.data))

    def _on_labels(self, message: String) -> None:
        self.labels.append(json.loads(message.data)["labels"])


@pytest.fixture
def tutor() -> Iterator[RclpyTutor]:
    side = RclpyTutor()
    try:
        yield side
    finally:
        side.close()


@pytest.mark.slow
def test_rclpy_nodes_work_with_kille_on_ros2(
    processes: Processes, tutor: RclpyTutor, tmp_path: Path
) -> None:
    """An rclpy camera feeds kille's perception; rclpy commands teach it; an rclpy listener
    reads the dialogue node's replies to utterances rclpy publishes."""
    processes.rclpy_camera()
    processes.start("listener", sys.executable, "-m", "tests_ros2.rclpy_listener", "/kille/say")
    memory = str(tmp_path / "memory")
    processes.kille("perception", "node", "perception", *ROS2, "--memory", memory, "--scans", "3")
    processes.kille("dialogue", "node", "dialogue", *ROS2)
    processes.wait_ready("camera", "listener", "perception", "dialogue")
    tutor.wait_for(lambda: tutor.detections > 3, "detections")

    learned = tutor.command(command="learn", label="mug")
    assert learned["ok"] and learned["label"] == "mug" and learned["features"] > 0
    tutor.wait_for(lambda: ["mug"] in tutor.labels, "labels")
    recognised = tutor.command(command="recognise")
    assert recognised["ok"] and recognised["label"] == "mug"

    tutor.say("This is a cup.")
    processes.wait_line("listener", "OK, I learned a cup.")
    heard = len(processes.lines["listener"])
    tutor.say("What is this?")
    assert "mug" in processes.wait_line("listener", "cup", after=heard)


@pytest.mark.slow
def test_session_on_ros2_recovers_from_kills(processes: Processes, tmp_path: Path) -> None:
    """The Zenoh transport's process test on ROS 2: teach and ask through the dialogue node;
    SIGKILL perception, then the dialogue node; each restarted, nothing learned lost."""
    memory = str(tmp_path / "memory")
    perception = ("node", "perception", *ROS2, "--memory", memory, "--scans", "3")
    camera = ("node", "camera", *ROS2, "--backend", "synthetic:small", "--show", "cup-1")
    processes.kille("camera", *camera, "--rate", "10")
    processes.kille("perception", *perception)
    processes.kille("dialogue", "node", "dialogue", *ROS2)
    processes.wait_ready("camera", "perception", "dialogue")
    wire = WireFormat(domain_id=int(os.environ["ROS_DOMAIN_ID"]), distro=os.environ["ROS_DISTRO"])
    session = Ros2Session(wire, "kille_tutor")
    detections: list[int] = []
    session.subscribe(
        "/kille/perception/detections",
        "vision_msgs/msg/Detection3DArray",
        lambda received: detections.append(1),
        SENSOR_QOS,
    )
    console = ConsoleClient(session, timeout=30)
    try:
        wait(lambda: len(detections) > 0, "detections")
        assert console.say("This is a cup.") == ["OK, I learned a cup."]
        assert "this is a cup" in console.say("What is this?")[0]

        processes.kill("perception")
        time.sleep(0.3)  # what was already in flight
        before = len(detections)
        time.sleep(0.5)
        assert len(detections) == before
        processes.kille("perception", *perception)
        processes.wait_ready("perception")
        wait(lambda: len(detections) > before, "detections after the restart")
        # Asked at once: DDS may not have matched the new process yet, and may still count the
        # dead one's endpoints; requests are sent again until answered (docs/distributed.md).
        assert console.say("Is this a cup?") == ["Yes, this is a cup."]

        processes.kill("dialogue")
        processes.kille("dialogue", "node", "dialogue", *ROS2)
        processes.wait_ready("dialogue")
        assert "this is a cup" in console.say("What is this?")[0]
        assert console.turn_by_words("Is this a cup?").replies == ("Yes, this is a cup.",)
    finally:
        session.close()


def wait(condition: Any, what: str, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, f"no {what}"
        time.sleep(0.05)


@pytest.mark.slow
def test_the_speech_node_speaks_to_the_dialogue_on_ros2(
    processes: Processes, tmp_path: Path
) -> None:
    """Recordings said to kille's speech node on ROS 2: its words and n-best lists reach the
    dialogue node, whose replies an rclpy listener and the speech node both hear."""
    from kille.speech.audio import write_wav
    from kille.speech.synthesis import cached_speech

    recordings = []
    for name, text in (("cup", "This is a cup."), ("what", "What is this?")):
        recordings.append(str(tmp_path / f"{name}.wav"))
        write_wav(recordings[-1], cached_speech("festival:kal_diphone", text))
    processes.rclpy_camera()
    processes.start("listener", sys.executable, "-m", "tests_ros2.rclpy_listener", "/kille/say")
    memory = str(tmp_path / "memory")
    processes.kille("perception", "node", "perception", *ROS2, "--memory", memory, "--scans", "3")
    processes.kille("dialogue", "node", "dialogue", *ROS2)
    processes.wait_ready("camera", "listener", "perception", "dialogue")
    processes.kille("speech", "node", "speech", *ROS2, "--speech", *recordings)
    assert processes.wait_line("speech", "heard:", timeout=60) == "heard: this is a cup"
    processes.wait_line("listener", "OK, I learned a cup.")
    assert "OK, I learned a cup." in processes.wait_line("speech", "kille: OK")
    processes.wait_line("speech", "heard: what is this")
    assert "cup" in processes.wait_line("listener", "I think this is a cup")
