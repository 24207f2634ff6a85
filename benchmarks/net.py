"""Distributed mode: 30 Hz RGB + depth from the camera through perception on loopback, and the
time from an utterance to its reply across processes, over Zenoh and over native ROS 2 (rclpy on
Fast DDS) side by side.

A perception node and a dialogue node (and for Zenoh a router) run as ``kille`` processes, with
``--transport zenoh`` or ``--transport ros2``; this script is the
camera (kille's camera node on pre-rendered 640x480 frames of the bundled ``tabletop`` scene, so
rendering does not set the pace), listens to perception's detections and is the tutor's console.

- Frames: each Detection3DArray carries its frame's stamp, so the latency printed is camera
  publish -> perception (colour, depth and camera info over the network, CDR decoding, pairing,
  depth-band segmentation) -> detections back at the camera. Frames lost: frames published minus
  frames whose detections arrived. The dialogue node is running but takes frames only while it
  grounds an utterance (kille.net.network_camera), so between turns perception alone takes them;
  the latency while the turns ran (dialogue taking frames, perception recognising) is printed
  too. Targets: 0 lost, p99 at most 10 ms.
- Transport: then a listener process subscribes beside perception and another ``--frames``
  frames are sent; the time from publishing to colour and depth decoded in the listener.
- Turns: after "This is a cup.", the median time of "What is this?" from the console to its reply
  (the dialogue node grounds on the next streamed frame, perception observes the next 5 scans and
  recognises), and the same with kille's in-process agent on the same frames delivered at the same
  rate, as from a live camera. Target: within 50 ms of in process.

Zenoh over its shared memory by default, as kille's nodes run on one host
(``--no-shared-memory``: TCP on loopback, as between hosts). ROS 2 needs rclpy
(ROS 2's wheels: the ``ros2-test`` extra, or a sourced ROS 2; for vision_msgs see
``.ci/build_vision_msgs.py``); it runs in a ROS domain of its own, discovery on this host only.

Run: ``python benchmarks/net.py [--transport zenoh|ros2|both] [--frames 300] [--rate 30]
[--turns 10] [--no-shared-memory]``
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from kille.agent.agent import DEFAULT_SCANS, Agent
from kille.backends.base import FunctionBackend
from kille.backends.registry import open_backend
from kille.frame import RGBDFrame
from kille.net.camera_node import CameraNode
from kille.net.choices import Transport
from kille.net.config import load_net_config
from kille.net.console_client import ConsoleClient
from kille.net.fastdds_shm import mapped_files, remove_unused
from kille.net.frames import stamp_ns
from kille.net.session import Received, Session, open_session
from kille.net.topics import PERCEPTION_DETECTIONS

KILLE = [sys.executable, "-c", "from kille.cli import entry_point; entry_point()"]
LISTENER = """
import json, sys, time
from kille.net.config import load_net_config
from kille.net.frames import stamp_ns
from kille.net.session import open_session
from kille.net.topics import CAMERA_DEPTH, CAMERA_RGB
arrivals = {}
def clock(name):
    def record(received):
        arrivals.setdefault(stamp_ns(received.message), {})[name] = time.time_ns()
    return record
transport, endpoint, shared_memory = sys.argv[1:4]
config = load_net_config(None, transport=transport, connect=[endpoint],
                         shared_memory=shared_memory == "1")
with open_session(config, "kille_listener") as session:
    for topic in (CAMERA_RGB, CAMERA_DEPTH):
        session.subscribe(topic.name, topic.msgtype, clock(topic.name), topic.qos)
    print("ready", flush=True)
    sys.stdin.readline()
print(json.dumps({s: max(t.values()) - s for s, t in arrivals.items() if len(t) == 2}), flush=True)
"""
"""A process that only receives the camera's colour and depth images: the transport hop."""
PRERENDERED = 10


def free_endpoint() -> str:
    """A loopback endpoint on a port that was free a moment ago."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{probe.getsockname()[1]}"


def start(arguments: list[str]) -> subprocess.Popen[str]:
    """Start ``kille ARGUMENTS`` and wait for its ready line."""
    process = subprocess.Popen([*KILLE, *arguments], stdout=subprocess.PIPE, text=True)
    assert process.stdout is not None
    for line in process.stdout:
        if "ready" in line:
            return process
    raise RuntimeError(f"kille {' '.join(arguments)} exited with {process.wait()}")


class DetectionClock:
    """Latency of each frame's detections, by frame stamp."""

    def __init__(self) -> None:
        self.latency_ns: dict[int, int] = {}
        self.first = threading.Event()

    def __call__(self, received: Received) -> None:
        self.latency_ns.setdefault(
            stamp_ns(received.message), time.time_ns() - stamp_ns(received.message)
        )
        self.first.set()


def measure(
    frames: int, rate: float, turns: int, shared_memory: bool, transport: Transport
) -> None:
    """Run the processes, then print the frame figures and the turn figures."""
    rendered = prerendered_frames()
    endpoint = free_endpoint()
    memory_flag = "--shared-memory" if shared_memory else "--no-shared-memory"
    network = ["--connect", endpoint, memory_flag] if transport == "zenoh" else []
    network += ["--transport", transport]
    running: list[subprocess.Popen[str]] = []
    with tempfile.TemporaryDirectory() as memory:
        try:
            if transport == "zenoh":
                running.append(start(["router", "--listen", endpoint, memory_flag]))
            perception = ["node", "perception", *network, "--scans", str(DEFAULT_SCANS)]
            running.append(start([*perception, "--memory", str(Path(memory) / "memory")]))
            running.append(start(["node", "dialogue", *network]))
            names = ["router"] if transport == "zenoh" else []
            processes = dict(zip([*names, "perception", "dialogue"], running, strict=True))
            config = load_net_config(  # as the processes read it: ROS_DOMAIN_ID included
                None, transport=transport, connect=[endpoint], shared_memory=shared_memory
            )
            with (
                open_session(config, "kille_camera") as session,
                FunctionBackend.from_frames(rendered, loop=True) as source,
            ):
                camera = CameraNode(session, source, rate)
                clock = report_frames(session, camera, frames, processes)
                listener = start_listener(transport, endpoint, shared_memory)
                running.append(listener)
                report_transport(listener, camera, frames)
                report_turns(session, camera, turns, rendered, clock)
        finally:
            for process in running:
                files = mapped_files(process.pid)
                os.kill(process.pid, signal.SIGKILL)
                process.wait()
                remove_unused(files)  # the Fast DDS shared memory a killed process leaves


def start_listener(transport: str, endpoint: str, shared_memory: bool) -> subprocess.Popen[str]:
    """Start the image listener process and wait until it is subscribed."""
    memory = "1" if shared_memory else "0"
    command = [sys.executable, "-c", LISTENER, transport, endpoint, memory]
    process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    assert process.stdout is not None
    if "ready" not in process.stdout.readline():
        raise RuntimeError(f"the image listener exited with {process.wait()}")
    return process


def report_transport(listener: subprocess.Popen[str], camera: CameraNode, frames: int) -> None:
    """Publish ``frames`` frames and print when their colour and depth reached the listener
    process (perception takes them too)."""
    assert listener.stdin is not None and listener.stdout is not None
    time.sleep(0.5)
    first_stamp = time.time_ns()
    camera.run(threading.Event(), camera.published + frames)
    time.sleep(0.5)
    listener.stdin.write("\n")
    listener.stdin.flush()
    arrivals = json.loads(listener.stdout.readline())
    latencies = np.array([v for k, v in arrivals.items() if int(k) >= first_stamp]) / 1e6
    print_latency(
        "frame transport camera -> another process (colour and depth; perception takes them"
        f" too), {latencies.size} frames",
        latencies,
    )


def prerendered_frames() -> list[RGBDFrame]:
    """A few frames of the table-top scene with a cup presented."""
    with open_backend("synthetic:tabletop") as backend:
        backend.show("cup-1")  # type: ignore[attr-defined]
        return [backend.read() for _ in range(PRERENDERED)]


def cpu_seconds(pid: int) -> float:
    """The CPU time (user and system, all threads) process ``pid`` has used."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def report_frames(
    session: Session,
    camera: CameraNode,
    frames: int,
    processes: dict[str, subprocess.Popen[str]],
) -> DetectionClock:
    """Warm up until detections flow, publish ``frames`` frames and print the figures (with
    the CPU time each process spent per frame meanwhile); return the clock (it goes on timing
    detections)."""
    clock = DetectionClock()
    topic = PERCEPTION_DETECTIONS
    session.subscribe(topic.name, topic.msgtype, clock, topic.qos)
    stop = threading.Event()
    while not clock.first.is_set():
        camera.run(stop, camera.published + 1)
        time.sleep(camera.period)
    time.sleep(0.5)
    pids = {"camera": os.getpid(), **{name: p.pid for name, p in processes.items()}}
    cpu_before = {name: cpu_seconds(pid) for name, pid in pids.items()}
    first_stamp = time.time_ns()
    camera.run(stop, camera.published + frames)
    time.sleep(1.0)
    used = {
        name: (cpu_seconds(pid) - cpu_before[name]) * 1000 / frames for name, pid in pids.items()
    }
    latencies = (
        np.array([latency for stamp, latency in clock.latency_ns.items() if stamp >= first_stamp])
        / 1e6
    )
    lost = frames - latencies.size
    print(f"frames published {frames} at {1 / camera.period:.0f} Hz, frames lost {lost}")
    print_latency("frame latency camera -> perception -> detections", latencies)
    shares = ", ".join(f"{name} {ms:.2f}" for name, ms in used.items())
    print(
        f"CPU per frame (ms; the camera's includes timing detections): {shares};"
        f" all {sum(used.values()):.2f}; load average {os.getloadavg()[0]:.1f}"
    )
    return clock


def print_latency(what: str, latencies: np.ndarray) -> None:
    """Print p50, p99 and max of ``latencies`` (milliseconds)."""
    if latencies.size:
        p50, p99 = np.percentile(latencies, [50, 99])
        print(f"{what}: p50 {p50:.2f} ms, p99 {p99:.2f} ms, max {latencies.max():.2f} ms")


def report_turns(
    session: Session,
    camera: CameraNode,
    turns: int,
    rendered: list[RGBDFrame],
    clock: DetectionClock,
) -> None:
    """Teach a cup, then time ``turns`` "What is this?" turns across the processes (the camera
    streaming meanwhile) and in process, and print both medians; also the frame latency while
    the turns ran (the dialogue node takes frames then)."""
    stop = threading.Event()
    streaming = threading.Thread(target=camera.run, args=(stop,), daemon=True)
    first_stamp = time.time_ns()
    streaming.start()
    try:
        console = ConsoleClient(session, timeout=30)
        remote = time_turns(console.say, turns)
    finally:
        stop.set()
        streaming.join()
    during = [latency for stamp, latency in clock.latency_ns.items() if stamp >= first_stamp]
    print_latency("frame latency while the turns ran", np.array(during) / 1e6)
    with paced(rendered, 1 / camera.period) as source:
        agent = Agent(source).setup()
        local = time_turns(lambda text: list(agent.say(text).replies), turns)
    print(
        f"utterance -> reply ('What is this?', median of {turns}): across processes"
        f" {remote:.0f} ms, in process {local:.0f} ms, difference {remote - local:+.0f} ms"
    )


def paced(frames: list[RGBDFrame], rate: float) -> FunctionBackend:
    """An open backend playing ``frames`` in a loop at ``rate`` frames per second, as a live
    camera delivers them (the in-process agent then waits for its next frames as the remote
    perception does)."""
    playing = FunctionBackend.from_frames(frames, loop=True).open()
    period = 1.0 / rate
    due = time.monotonic()

    def next_frame() -> RGBDFrame:
        nonlocal due
        due = max(due + period, time.monotonic())
        time.sleep(max(due - time.monotonic(), 0.0))
        return playing.read()

    return FunctionBackend(next_frame).open()


def time_turns(say: Callable[[str], list[str]], turns: int) -> float:
    """Teach a cup, then the median time of ``turns`` "What is this?" turns in milliseconds."""
    say("This is a cup.")
    times = []
    for _ in range(turns):
        start_time = time.perf_counter()
        say("What is this?")
        times.append((time.perf_counter() - start_time) * 1000)
    return statistics.median(times) if times else 0.0


def main() -> None:
    """Parse the options and measure."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--transport", choices=("zenoh", "ros2", "both"), default="both")
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--rate", type=float, default=30.0)
    parser.add_argument("--turns", type=int, default=10)
    parser.add_argument(
        "--shared-memory",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="Zenoh: shared memory (the nodes' default) or TCP on loopback",
    )
    args = parser.parse_args()
    os.environ.setdefault("ROS_DOMAIN_ID", str(100 + os.getpid() % 100))
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    transports: list[Transport] = (
        ["zenoh", "ros2"] if args.transport == "both" else [args.transport]
    )
    for transport in transports:
        if transport == "zenoh":
            path = "shared memory" if args.shared_memory else "TCP"
            print(f"transport: Zenoh, {path} on loopback")
        else:
            print("transport: ROS 2 (rclpy), the default RMW (Fast DDS unless RMW_IMPLEMENTATION)")
        measure(args.frames, args.rate, args.turns, args.shared_memory, transport)


if __name__ == "__main__":
    main()
