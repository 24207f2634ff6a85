"""Distributed mode: 30 Hz RGB + depth from the camera through perception over Zenoh on loopback.

A router and a perception node run as ``kille`` processes; this script is the camera (kille's
camera node on pre-rendered 640x480 frames of the bundled ``tabletop`` scene, so rendering does not
set the pace) and listens to perception's detections. Each Detection3DArray carries its frame's
stamp, so the latency printed is camera publish → perception (colour, depth and camera info over
the router or the direct peer link, CDR decoding, pairing, depth-band segmentation) → detections
back at the camera. Frames lost: frames published minus frames whose detections arrived.

Prints frames published, frames lost, and latency p50 / p99 / max in milliseconds (targets: 0 lost,
p99 at most 10 ms). TCP by default; ``--shared-memory`` for Zenoh's shared memory path.

Run: ``python benchmarks/net.py [--frames 300] [--rate 30] [--shared-memory]``
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from kille.backends.base import FunctionBackend
from kille.backends.registry import open_backend
from kille.net.camera_node import CameraNode
from kille.net.config import NetConfig
from kille.net.frames import stamp_ns
from kille.net.session import Received, ZenohSession
from kille.net.topics import PERCEPTION_DETECTIONS

KILLE = [sys.executable, "-c", "from kille.cli import entry_point; entry_point()"]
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


def measure(frames: int, rate: float, shared_memory: bool) -> None:
    """Run the processes, publish ``frames`` frames at ``rate`` and print the figures."""
    with open_backend("synthetic:tabletop") as backend:
        backend.show("cup-1")  # type: ignore[attr-defined]
        rendered = [backend.read() for _ in range(PRERENDERED)]
    endpoint = free_endpoint()
    memory_flag = "--shared-memory" if shared_memory else "--no-shared-memory"
    running: list[subprocess.Popen[str]] = []
    with tempfile.TemporaryDirectory() as memory:
        try:
            running.append(start(["router", "--listen", endpoint, memory_flag]))
            running.append(
                start(
                    [
                        "node",
                        "perception",
                        "--connect",
                        endpoint,
                        memory_flag,
                        "--memory",
                        str(Path(memory) / "memory"),
                    ]
                )
            )
            config = NetConfig(connect=(endpoint,), shared_memory=shared_memory)
            with (
                ZenohSession(config, "kille_camera") as session,
                FunctionBackend.from_frames(rendered, loop=True) as source,
            ):
                report(session, CameraNode(session, source, rate), frames)
        finally:
            for process in running:
                os.kill(process.pid, signal.SIGKILL)
                process.wait()


def report(session: ZenohSession, camera: CameraNode, frames: int) -> None:
    """Warm up until detections flow, then publish ``frames`` frames and print the figures."""
    clock = DetectionClock()
    topic = PERCEPTION_DETECTIONS
    session.subscribe(topic.name, topic.msgtype, clock, topic.qos)
    stop = threading.Event()
    while not clock.first.is_set():
        camera.run(stop, camera.published + 1)
        time.sleep(camera.period)
    time.sleep(0.5)
    first_stamp = time.time_ns()
    warm_up = camera.published
    camera.run(stop, warm_up + frames)
    time.sleep(1.0)
    latencies = (
        np.array([latency for stamp, latency in clock.latency_ns.items() if stamp >= first_stamp])
        / 1e6
    )
    lost = frames - latencies.size
    print(f"frames published {frames} at {1 / camera.period:.0f} Hz, frames lost {lost}")
    if latencies.size:
        p50, p99 = np.percentile(latencies, [50, 99])
        print(
            f"frame latency camera -> perception -> detections: p50 {p50:.2f} ms,"
            f" p99 {p99:.2f} ms, max {latencies.max():.2f} ms"
        )


def main() -> None:
    """Parse the options and measure."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--rate", type=float, default=30.0)
    parser.add_argument("--shared-memory", action="store_true", help="shared memory, not TCP")
    args = parser.parse_args()
    print(f"transport: {'shared memory' if args.shared_memory else 'TCP'} on loopback")
    measure(args.frames, args.rate, args.shared_memory)


if __name__ == "__main__":
    main()
