"""Distributed mode: 30 Hz RGB + depth from the camera to perception on loopback, and the
time from an utterance to its reply across processes, over Zenoh and over native ROS 2 (rclpy on
Fast DDS) side by side.

A perception node and a dialogue node (and for Zenoh a router) run as ``kille`` processes, with
``--transport zenoh`` or ``--transport ros2``; this script is the camera (kille's camera node on
pre-rendered 640x480 frames of the bundled ``tabletop`` scene, so rendering does not set the
pace), listens to perception's detections and is the tutor's console.

- Frame latency (the transport's; target p99 at most 10 ms, 0 lost): from the moment the camera
  hands a frame to the transport (its header stamp: the wall clock taken when the frame has been
  read, just before its three messages are encoded and put) to the moment perception's
  subscriber callbacks have all three (colour, depth, camera info: CDR decoded, typed
  messages), timed inside the perception node (``kille node perception`` with its frame
  callbacks timed, its perception thread segmenting meanwhile). Colour and depth alone are
  printed too. Frames lost: frames published whose three messages did not all reach perception.
- Frame -> detections: the same stamp to perception's Detection3DArray back at the camera. This
  includes perception's own work (pairing, depth-band segmentation, encoding the detections)
  and the hop back: not transport latency, printed apart, with each process's CPU per frame.
  The dialogue node is running but takes frames only while it grounds an utterance
  (kille.net.network_camera), so between turns perception alone takes them; the latencies while
  the turns ran (dialogue taking frames, perception recognising) are printed too.
- Turns: after "This is a cup.", the median time of "What is this?" from the console to its reply
  (the dialogue node grounds on the next streamed frame, perception observes the next 5 scans and
  recognises), and the same with kille's in-process agent on the same frames delivered at the same
  rate, as from a live camera. Target: within 50 ms of in process.
- The hop alone: perception and dialogue stopped, another ``--frames`` frames from the camera to a
  process that only subscribes to colour and depth. For ROS 2 also the peer: rclpy's own
  publisher and subscriber (rclpy's sensor_msgs/Image, rclpy's serialisation and executor; the
  same Fast DDS profile) between two processes, the same frames at the same rate, stamped just
  before ``publish`` and timed when the subscriber's callback has the message.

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
from kille.net.choices import DEPTH_ENCODINGS, Transport
from kille.net.config import load_net_config
from kille.net.console_client import ConsoleClient
from kille.net.fastdds_shm import mapped_files, remove_unused
from kille.net.frames import depth_pixels, stamp_ns
from kille.net.session import Received, Session, open_session
from kille.net.topics import PERCEPTION_DETECTIONS

KILLE = [sys.executable, "-c", "from kille.cli import entry_point; entry_point()"]
TIMED_PERCEPTION = """
import os, sys, time
from kille.net import perception_node
from kille.net.frames import stamp_ns
log = os.open(sys.argv.pop(1), os.O_WRONLY | os.O_CREAT | os.O_APPEND)
untimed = perception_node.PerceptionNode._frame_part
def timed(self, part):
    add = untimed(self, part)
    def record(received):
        now = time.time_ns()
        os.write(log, f"{part} {stamp_ns(received.message)} {now}\\n".encode())
        add(received)
    return record
perception_node.PerceptionNode._frame_part = timed
from kille.cli import entry_point
entry_point()
"""
"""``kille node perception ...`` with the arrival of every frame message in its callbacks
written to a file (the first argument): part, stamp and wall clock, in ns."""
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
    for topic, name in ((CAMERA_RGB, "rgb"), (CAMERA_DEPTH, "depth")):
        session.subscribe(topic.name, topic.msgtype, clock(name), topic.qos)
    print("ready", flush=True)
    sys.stdin.readline()
print(json.dumps(arrivals), flush=True)
"""
"""A kille process that only receives the camera's colour and depth images: the hop alone."""
PEER_LISTENER = """
import json, sys, threading, time
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from sensor_msgs.msg import Image
from kille.net.ros2_session import ros_qos
from kille.net.wire import SENSOR_QOS
arrivals = {}
def clock(name):
    def record(message):
        now = time.time_ns()
        stamp = message.header.stamp.sec * 1_000_000_000 + message.header.stamp.nanosec
        arrivals.setdefault(stamp, {})[name] = now
    return record
context = Context()
rclpy.init(context=context)
node = rclpy.create_node("rclpy_peer_listener", context=context)
for name in ("rgb", "depth"):
    node.create_subscription(Image, f"/rclpy_peer/{name}", clock(name), ros_qos(SENSOR_QOS))
executor = SingleThreadedExecutor(context=context)
executor.add_node(node)
threading.Thread(target=executor.spin, daemon=True).start()
print("ready", flush=True)
sys.stdin.readline()
print(json.dumps(arrivals), flush=True)
"""
"""rclpy's own subscriber of colour and depth images, the peer of kille's ROS 2 listener."""
PRERENDERED = 10


def free_endpoint() -> str:
    """A loopback endpoint on a port that was free a moment ago."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{probe.getsockname()[1]}"


def start(arguments: list[str], command: list[str] = KILLE) -> subprocess.Popen[str]:
    """Start ``COMMAND ARGUMENTS`` (a kille command line) and wait for its ready line."""
    process = subprocess.Popen([*command, *arguments], stdout=subprocess.PIPE, text=True)
    assert process.stdout is not None
    for line in process.stdout:
        if "ready" in line:
            return process
    raise RuntimeError(f"kille {' '.join(arguments)} exited with {process.wait()}")


def stop(process: subprocess.Popen[str], grace: float = 0.0) -> None:
    """Stop ``process``: SIGTERM and up to ``grace`` seconds to leave the network (its
    endpoints then leave the graph at once), else SIGKILL; remove the Fast DDS shared memory it
    leaves."""
    files = mapped_files(process.pid)
    if grace > 0:
        process.terminate()
        try:
            process.wait(grace)
        except subprocess.TimeoutExpired:
            pass
    if process.poll() is None:
        os.kill(process.pid, signal.SIGKILL)
        process.wait()
    remove_unused(files)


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


def delivered(log: Path) -> dict[int, dict[str, int]]:
    """The timed perception's log: by frame stamp, each part's arrival (ns)."""
    arrivals: dict[int, dict[str, int]] = {}
    for line in log.read_text().splitlines(keepends=True):
        if line.endswith("\n"):  # not the line being written now
            part, stamp, now = line.split()
            arrivals.setdefault(int(stamp), {})[part] = int(now)
    return arrivals


def measure(
    frames: int,
    rate: float,
    turns: int,
    shared_memory: bool,
    transport: Transport,
    depth_encoding: str,
) -> None:
    """Run the processes, then print the frame figures, the turn figures and the hop alone."""
    rendered = prerendered_frames()
    endpoint = free_endpoint()
    memory_flag = "--shared-memory" if shared_memory else "--no-shared-memory"
    network = ["--connect", endpoint, memory_flag] if transport == "zenoh" else []
    network += ["--transport", transport]
    running: list[subprocess.Popen[str]] = []
    with tempfile.TemporaryDirectory() as scratch:
        log = Path(scratch) / "delivered"
        try:
            if transport == "zenoh":
                running.append(start(["router", "--listen", endpoint, memory_flag]))
            perception = ["node", "perception", *network, "--scans", str(DEFAULT_SCANS)]
            perception += ["--memory", str(Path(scratch) / "memory")]
            timed = [sys.executable, "-c", TIMED_PERCEPTION, str(log)]
            nodes = [start(perception, timed), start(["node", "dialogue", *network])]
            running += nodes
            names = ["router"] if transport == "zenoh" else []
            processes = dict(zip([*names, "perception", "dialogue"], running, strict=True))
            config = load_net_config(  # as the processes read it: ROS_DOMAIN_ID included
                None, transport=transport, connect=[endpoint], shared_memory=shared_memory
            )
            with (
                open_session(config, "kille_camera") as session,
                FunctionBackend.from_frames(rendered, loop=True) as source,
            ):
                camera = CameraNode(session, source, rate, depth_encoding=depth_encoding)
                clock = report_frames(session, camera, frames, processes, log)
                report_turns(session, camera, turns, rendered, clock, log)
                for node in nodes:  # so that the camera sends its frames to the listener alone
                    running.remove(node)
                    stop(node, grace=10.0)
                listener = start_listener(LISTENER, transport, endpoint, shared_memory)
                running.append(listener)
                report_hop(
                    listener, lambda: camera.run(threading.Event(), camera.published + frames)
                )
            if transport == "ros2":
                peer = start_listener(PEER_LISTENER, transport, endpoint, shared_memory)
                running.append(peer)
                report_hop(
                    peer,
                    lambda: publish_with_rclpy(rendered, frames, rate, depth_encoding),
                    "rclpy",
                )
        finally:
            for process in running:
                stop(process, grace=10.0)  # a killed Zenoh process leaves its shared memory


def start_listener(
    script: str, transport: str, endpoint: str, shared_memory: bool
) -> subprocess.Popen[str]:
    """Start a listener process and wait until it is subscribed."""
    memory = "1" if shared_memory else "0"
    command = [sys.executable, "-c", script, transport, endpoint, memory]
    process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    assert process.stdout is not None
    if "ready" not in process.stdout.readline():
        raise RuntimeError(f"the image listener exited with {process.wait()}")
    return process


def report_hop(
    listener: subprocess.Popen[str], publish: Callable[[], object], who: str = "kille"
) -> None:
    """Run ``publish`` (it sends frames) and print when their colour and depth reached the
    listener process, nothing else receiving them."""
    assert listener.stdin is not None and listener.stdout is not None
    time.sleep(1.0)
    first_stamp = time.time_ns()
    publish()
    time.sleep(0.5)
    listener.stdin.write("\n")
    listener.stdin.flush()
    arrivals = {int(k): v for k, v in json.loads(listener.stdout.readline()).items()}
    print_parts(
        f"hop alone, {who}: camera -> a process receiving only colour and depth",
        arrivals,
        first_stamp,
        ("rgb", "depth"),
    )


def publish_with_rclpy(
    rendered: list[RGBDFrame], frames: int, rate: float, depth_encoding: str
) -> None:
    """Publish ``frames`` colour and depth images at ``rate`` with rclpy's own publisher and
    message class, the stamp taken just before each frame's first ``publish`` (from this
    process, whose glibc thresholds kille's session raised: ``kille.net.allocator``)."""
    import rclpy
    from rclpy.context import Context
    from sensor_msgs.msg import Image

    from kille.net.ros2_session import ros_qos
    from kille.net.wire import SENSOR_QOS

    context = Context()
    rclpy.init(context=context)
    node = rclpy.create_node("rclpy_peer_camera", context=context)
    try:
        publishers = {
            name: node.create_publisher(Image, f"/rclpy_peer/{name}", ros_qos(SENSOR_QOS))
            for name in ("depth", "rgb")
        }
        deadline = time.monotonic() + 5.0
        while time.monotonic() < deadline and any(
            p.get_subscription_count() == 0 for p in publishers.values()
        ):
            time.sleep(0.05)
        images = [rclpy_images(Image, frame, depth_encoding) for frame in rendered]
        for index in range(frames):
            pair = images[index % len(images)]
            stamp = time.time_ns()
            for name, publisher in publishers.items():
                message = pair[name]
                message.header.stamp.sec, message.header.stamp.nanosec = divmod(stamp, 10**9)
                publisher.publish(message)
            time.sleep(max(1 / rate - (time.time_ns() - stamp) / 1e9, 0.0))
    finally:
        node.destroy_node()
        context.shutdown()


def rclpy_images(image: type, frame: RGBDFrame, depth_encoding: str) -> dict[str, object]:
    """rclpy's colour (rgb8) and depth messages of ``frame``, depth as kille's camera node
    encodes it (the same bytes)."""
    height, width = frame.shape
    messages = {}
    for name, pixels, encoding in (
        ("rgb", np.ascontiguousarray(frame.rgb), "rgb8"),
        ("depth", depth_pixels(frame.depth, depth_encoding), depth_encoding),
    ):
        message = image(height=height, width=width, encoding=encoding, is_bigendian=0)
        message.step = width * pixels.itemsize * (3 if name == "rgb" else 1)
        message.data = pixels.tobytes()
        message.header.frame_id = "rclpy_peer_camera"
        messages[name] = message
    return messages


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
    log: Path,
) -> DetectionClock:
    """Warm up until detections flow, publish ``frames`` frames and print the figures (with
    the CPU time each process spent per frame meanwhile); return the clock (it goes on timing
    detections)."""
    clock = DetectionClock()
    topic = PERCEPTION_DETECTIONS
    session.subscribe(topic.name, topic.msgtype, clock, topic.qos)
    stop_event = threading.Event()
    while not clock.first.is_set():
        camera.run(stop_event, camera.published + 1)
        time.sleep(camera.period)
    time.sleep(0.5)
    pids = {"camera": os.getpid(), **{name: p.pid for name, p in processes.items()}}
    cpu_before = {name: cpu_seconds(pid) for name, pid in pids.items()}
    first_stamp = time.time_ns()
    camera.run(stop_event, camera.published + frames)
    time.sleep(1.0)
    used = {
        name: (cpu_seconds(pid) - cpu_before[name]) * 1000 / frames for name, pid in pids.items()
    }
    print(f"frames published {frames} at {1 / camera.period:.0f} Hz")
    arrivals = {s: a for s, a in delivered(log).items() if s >= first_stamp}
    complete = print_parts(
        "frame latency camera -> perception's callbacks (the transport)",
        arrivals,
        first_stamp,
        FRAME_PARTS,
    )
    print(f"frames lost (not all three messages in perception): {frames - complete}")
    latencies = np.array([v for s, v in clock.latency_ns.items() if s >= first_stamp]) / 1e6
    print_latency(
        "frame -> detections back at the camera (perception's own work included, not"
        f" transport; {frames - latencies.size} frames without detections)",
        latencies,
    )
    shares = ", ".join(f"{name} {ms:.2f}" for name, ms in used.items())
    print(
        f"CPU per frame (ms; the camera's includes timing detections): {shares};"
        f" all {sum(used.values()):.2f}; load average {os.getloadavg()[0]:.1f}"
    )
    return clock


FRAME_PARTS = ("rgb", "depth", "camera_info")


def print_parts(
    what: str, arrivals: dict[int, dict[str, int]], first_stamp: int, parts: tuple[str, ...]
) -> int:
    """Print the latency of frames whose ``parts`` all arrived (the last one's arrival) and of
    colour and depth alone; returns how many frames arrived whole."""
    arrivals = {stamp: times for stamp, times in arrivals.items() if stamp >= first_stamp}
    whole = [max(t[p] for p in parts) - s for s, t in arrivals.items() if set(parts) <= set(t)]
    print_latency(f"{what}, {len(whole)} frames whole", np.array(whole) / 1e6)
    for part, name in (("rgb", "colour"), ("depth", "depth")):
        alone = [t[part] - s for s, t in arrivals.items() if part in t]
        print_latency(f"  {name} alone", np.array(alone) / 1e6)
    return len(whole)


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
    log: Path,
) -> None:
    """Teach a cup, then time ``turns`` "What is this?" turns across the processes (the camera
    streaming meanwhile) and in process, and print both medians; also the frame latencies while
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
    print_parts(
        "while the turns ran: frame latency camera -> perception's callbacks",
        delivered(log),
        first_stamp,
        FRAME_PARTS,
    )
    during = [latency for stamp, latency in clock.latency_ns.items() if stamp >= first_stamp]
    print_latency("while the turns ran: frame -> detections", np.array(during) / 1e6)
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
    parser.add_argument(
        "--depth-encoding",
        choices=DEPTH_ENCODINGS,
        default=DEPTH_ENCODINGS[0],
        help=f"how the camera sends depth (default {DEPTH_ENCODINGS[0]}, as kille node camera)",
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
        print(f"depth: {args.depth_encoding}")
        measure(
            args.frames, args.rate, args.turns, args.shared_memory, transport, args.depth_encoding
        )


if __name__ == "__main__":
    main()
