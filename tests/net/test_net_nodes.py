"""Camera and perception nodes over the in-process session: frames, detections, commands,
memory autosaved and found again."""

from __future__ import annotations

import dataclasses
import json
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from net_helpers import streaming_camera

from kille.errors import CommandError, PerceptionError, WireError
from kille.frame import Intrinsics, RGBDFrame
from kille.net import perception_node
from kille.net.camera_node import CameraNode
from kille.net.frames import (
    PENDING_STAMPS,
    FrameMessages,
    FramePairer,
    describe_arrivals,
    frame_stamp,
    frame_to_messages,
    messages_to_frame,
)
from kille.net.noun_ranking import segment_arguments, segment_from_arguments
from kille.net.perception_commands import PerceptionCommand
from kille.net.perception_node import PerceptionNode
from kille.net.session import InProcessBus, InProcessSession, Received
from kille.net.topics import (
    CAMERA_INFO_TOPIC,
    CAMERA_RGB,
    PERCEPTION_COMMAND,
    PERCEPTION_DETECTIONS,
    PERCEPTION_LABELS,
    PERCEPTION_RECOGNITIONS,
    PERCEPTION_RESULT,
    STRING,
)
from kille.net.wire import WireFormat
from kille.perception.depth_band import DepthBandSegmenter

WIRE = WireFormat()


def small_frame() -> RGBDFrame:
    rgb = np.arange(4 * 5 * 3, dtype=np.uint8).reshape(4, 5, 3)
    depth = np.linspace(0.5, 2.0, 20, dtype=np.float32).reshape(4, 5)
    depth[1, 2] = np.nan
    return RGBDFrame(rgb, depth, Intrinsics(500.0, 510.0, 2.0, 1.5), 12.5)


def wired(messages: FrameMessages) -> FrameMessages:
    """The messages after serialising and reading them back."""
    return FrameMessages(
        *(
            WIRE.deserialize(WIRE.serialize(m, m.__msgtype__), m.__msgtype__)
            for m in (messages.rgb, messages.depth, messages.camera_info)
        )
    )


def test_millimetre_depth_round_trip_through_cdr() -> None:
    frame = small_frame()
    messages = wired(frame_to_messages(WIRE, frame, 12_500_000_000, "cam", "16UC1"))
    back = messages_to_frame(messages)
    assert messages.depth.encoding == "16UC1" and messages.depth.step == 5 * 2
    np.testing.assert_array_equal(back.rgb, frame.rgb)
    np.testing.assert_allclose(back.depth, frame.depth, atol=0.0005)
    assert np.isnan(back.depth[1, 2]) and np.isnan(back.depth).sum() == 1


def test_unknown_depth_encoding_for_the_camera() -> None:
    with pytest.raises(WireError, match="depth encoding 'mono8'"):
        frame_to_messages(WIRE, small_frame(), 0, "cam", "mono8")


def test_frame_round_trip_through_cdr() -> None:
    frame = small_frame()
    messages = wired(frame_to_messages(WIRE, frame, 12_500_000_000, "cam"))
    back = messages_to_frame(messages)
    assert messages.rgb.encoding == "rgb8" and messages.depth.encoding == "32FC1"
    assert messages.depth.step == 5 * 4 and messages.rgb.header.frame_id == "cam"
    np.testing.assert_array_equal(back.rgb, frame.rgb)
    np.testing.assert_array_equal(back.depth, frame.depth)
    assert back.intrinsics == frame.intrinsics
    assert back.timestamp == pytest.approx(12.5)
    today = 1_797_580_000_123_456_789  # a stamp of today: a float of seconds loses its last digits
    assert frame_stamp(messages_to_frame(wired(frame_to_messages(WIRE, frame, today)))) == today


def test_bgr_colour_and_millimetre_depth_are_read() -> None:
    frame = small_frame()
    messages = frame_to_messages(WIRE, frame, 0, "cam")
    messages.rgb.encoding = "bgr8"
    millimetres = np.array([[0, 1500, 2000, 0, 1]] * 4, dtype="<u2")
    messages.depth.encoding, messages.depth.step = "16UC1", 10
    messages.depth.data = millimetres.view(np.uint8).reshape(-1)
    back = messages_to_frame(messages)
    np.testing.assert_array_equal(back.rgb, frame.rgb[:, :, ::-1])
    assert np.isnan(back.depth[0, 0]) and back.depth[0, 1] == pytest.approx(1.5)


def test_unsupported_encoding() -> None:
    messages = frame_to_messages(WIRE, small_frame(), 0, "cam")
    messages.depth.encoding = "8UC1"
    with pytest.raises(WireError, match="depth encoding '8UC1'"):
        messages_to_frame(messages)


def test_pairer_joins_three_parts_of_one_stamp() -> None:
    pairer = FramePairer()
    first = frame_to_messages(WIRE, small_frame(), 1, "cam")
    second = frame_to_messages(WIRE, small_frame(), 2, "cam")
    assert pairer.add("rgb", first.rgb) is None
    assert pairer.add("depth", second.depth) is None
    assert pairer.add("camera_info", first.camera_info) is None
    frame = pairer.add("depth", first.depth)
    assert frame is not None and frame.timestamp == pytest.approx(1e-9)


def test_pairer_counts_what_arrived() -> None:
    pairer = FramePairer()
    for stamp in range(1, 11):  # colour and camera info of ten frames, depth of the last only
        messages = frame_to_messages(WIRE, small_frame(), stamp, "cam")
        pairer.add("rgb", messages.rgb)
        pairer.add("camera_info", messages.camera_info)
    assert pairer.add("depth", messages.depth) is not None
    counts = pairer.counts
    assert (counts["rgb"], counts["depth"], counts["camera_info"]) == (10, 1, 10)
    assert counts["whole"] == 1 and counts["incomplete"] == 10 - PENDING_STAMPS  # 1 and 2
    assert describe_arrivals(counts) == "10 colour, 1 depth and 10 camera-info messages"


def test_commands_are_checked() -> None:
    command = PerceptionCommand.from_json('{"id": 3, "command": "learn", "label": " cup "}')
    assert command == PerceptionCommand("learn", {"label": "cup"}, "3")
    assert PerceptionCommand.from_json(command.to_json()) == command
    with pytest.raises(CommandError, match="unknown command 'fly'"):
        PerceptionCommand.from_json('{"command": "fly"}')
    with pytest.raises(CommandError, match="needs a text field 'landmark'"):
        PerceptionCommand.from_json(
            '{"command": "learn-relation", "relation": "left", "target": "cup"}'
        )
    with pytest.raises(CommandError, match="not JSON"):
        PerceptionCommand.from_json("learn cup")


class Tutor:
    """The test's side of the topics: sends commands, collects results."""

    def __init__(self, bus: InProcessBus) -> None:
        self.session = InProcessSession(bus, "tutor")
        self.results: list[dict[str, Any]] = []
        self.labels: list[list[str]] = []
        self.detections: list[Received] = []
        self._arrived = threading.Condition()
        self.session.subscribe(PERCEPTION_RESULT.name, STRING, self._on_result)
        self.session.subscribe(
            PERCEPTION_LABELS.name, STRING, self._on_labels, PERCEPTION_LABELS.qos
        )
        self.session.subscribe(
            PERCEPTION_DETECTIONS.name, PERCEPTION_DETECTIONS.msgtype, self.detections.append
        )
        self._commands = self.session.publisher(PERCEPTION_COMMAND.name, STRING)

    def ask(self, **command: str) -> dict[str, Any]:
        expected = len(self.results) + 1
        self._commands.put(self.session.wire.types[STRING](data=json.dumps(command)))
        with self._arrived:
            assert self._arrived.wait_for(lambda: len(self.results) >= expected, timeout=30)
        return self.results[-1]

    def _on_result(self, received: Received) -> None:
        with self._arrived:
            self.results.append(json.loads(received.message.data))
            self._arrived.notify_all()

    def _on_labels(self, received: Received) -> None:
        self.labels.append(json.loads(received.message.data)["labels"])


@pytest.fixture
def bus() -> InProcessBus:
    return InProcessBus()


@pytest.fixture
def camera(bus: InProcessBus, cup_frames: list[RGBDFrame]) -> Iterator[CameraNode]:
    """A camera node streaming at 30 Hz while the test runs."""
    with streaming_camera(bus, cup_frames) as node:
        yield node


def start_perception(bus: InProcessBus, memory: Path) -> PerceptionNode:
    return PerceptionNode(InProcessSession(bus, "perception"), memory, scans=3).start()


def test_perception_says_when_frames_arrive_incomplete(
    bus: InProcessBus, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    node = start_perception(bus, tmp_path / "memory")
    camera = InProcessSession(bus, "camera")
    rgb, info = (
        camera.publisher(t.name, t.msgtype, t.qos) for t in (CAMERA_RGB, CAMERA_INFO_TOPIC)
    )
    try:
        for stamp in range(1, 31):  # depth lost on the way
            messages = frame_to_messages(WIRE, small_frame(), stamp, "cam")
            rgb.put(messages.rgb)
            info.put(messages.camera_info)
    finally:
        node.stop()
    reports = [line for line in capsys.readouterr().err.splitlines() if "perception:" in line]
    assert reports == [  # the first stamp given up, and no more within INCOMPLETE_REPORT
        "kille: perception: camera frames 0 whole, 1 incomplete, from 9 colour, 0 depth and"
        " 8 camera-info messages (a frame needs the three of one stamp; a ROS 2 camera driver"
        ' on Fast DDS defaults? See "Camera drivers" in docs/distributed.md)'
    ]


def test_learn_then_recognise_over_topics(
    bus: InProcessBus, camera: CameraNode, tmp_path: Path
) -> None:
    perception = start_perception(bus, tmp_path / "memory")
    tutor = Tutor(bus)
    try:
        early = tutor.ask(id="0", command="recognise")
        assert early["ok"] is False and "nothing learned" in early["error"]
        learned = tutor.ask(id="1", command="learn", label="cup")
        assert learned["ok"] and learned["label"] == "cup" and learned["features"] > 0
        recognised = tutor.ask(id="2", command="recognise")
        assert recognised["id"] == "2" and recognised["label"] == "cup"
        assert tutor.labels[-1] == ["cup"]
        assert (tmp_path / "memory" / "objects.json").exists()
        assert tutor.ask(command="rename", label="mug")["label"] == "mug"
        assert tutor.ask(command="forget", label="mug")["removed"] == 1
        assert tutor.labels[-1] == []
    finally:
        perception.stop()


def test_recognitions_carry_every_label_as_a_hypothesis(
    bus: InProcessBus, camera: CameraNode, tmp_path: Path
) -> None:
    recognitions: list[Received] = []
    InProcessSession(bus, "listener").subscribe(
        PERCEPTION_RECOGNITIONS.name, PERCEPTION_RECOGNITIONS.msgtype, recognitions.append
    )
    perception = start_perception(bus, tmp_path / "memory")
    tutor = Tutor(bus)
    try:
        assert tutor.ask(command="learn", label="cup")["ok"]
        assert tutor.ask(command="learn", label="mug")["ok"]
        assert not recognitions
        answer = tutor.ask(command="recognise")
        acted = tutor.ask(command="act", action="Describe")
    finally:
        perception.stop()
    assert acted["ok"] and len(recognitions) == 2
    (detection,) = recognitions[0].message.detections
    hypotheses = [(r.hypothesis.class_id, r.hypothesis.score) for r in detection.results]
    assert hypotheses == [
        (label, pytest.approx(score, abs=1e-4)) for label, score in answer["ranking"]
    ]
    assert detection.results[0].pose.pose.position.z == pytest.approx(
        answer["location"][2], abs=1e-3
    )
    assert 0.7 < detection.bbox.center.position.z < 1.0 and detection.bbox.size.x > 0.02
    assert recognitions[0].message.header.stamp.sec > 0


def stamp_of(message: Any) -> tuple[int, int]:
    return (message.header.stamp.sec, message.header.stamp.nanosec)


def test_detections_describe_the_objects(bus: InProcessBus, camera: CameraNode) -> None:
    arrived = threading.Event()
    seen: list[Received] = []
    listener = InProcessSession(bus, "listener")
    listener.subscribe(
        PERCEPTION_DETECTIONS.name,
        PERCEPTION_DETECTIONS.msgtype,
        lambda received: (seen.append(received), arrived.set()),
    )
    images: set[tuple[int, int]] = set()
    listener.subscribe(
        CAMERA_RGB.name,
        CAMERA_RGB.msgtype,
        lambda received: images.add(stamp_of(received.message)),
    )
    perception = start_perception(bus, Path("/nonexistent-kille-memory"))
    try:
        assert arrived.wait(timeout=30)
    finally:
        perception.stop()
    assert stamp_of(seen[0].message) in images  # the images' stamp to the nanosecond
    detections = seen[0].message.detections
    assert len(detections) >= 1
    box = detections[0].bbox
    assert 0.7 < box.center.position.z < 1.0
    assert 0.02 < box.size.x < 0.3 and 0.02 < box.size.y < 0.3


def test_memory_survives_a_new_node(bus: InProcessBus, camera: CameraNode, tmp_path: Path) -> None:
    memory = tmp_path / "memory"
    first = start_perception(bus, memory)
    tutor = Tutor(bus)
    assert tutor.ask(command="learn", label="cup")["ok"]
    first.stop()
    first.session.close()
    second = start_perception(bus, memory)
    try:
        assert tutor.ask(command="recognise")["label"] == "cup"
        assert tutor.labels[-1] == ["cup"]
    finally:
        second.stop()


def test_bad_command_gets_a_failure(bus: InProcessBus, tmp_path: Path) -> None:
    perception = start_perception(bus, tmp_path / "memory")
    tutor = Tutor(bus)
    try:
        failed = tutor.ask(id="9", command="fly")
    finally:
        perception.stop()
    assert failed == {"id": "9", "command": "", "ok": False, "error": failed["error"]}
    assert "unknown command 'fly'" in failed["error"]


def test_a_segment_travels_as_box_and_mask(cup_frames: list[RGBDFrame]) -> None:
    frame = cup_frames[0]
    (segment, *_) = DepthBandSegmenter().segment(frame)
    arguments = segment_arguments(frame, segment)
    assert len(arguments["mask"]) < segment.box.width * segment.box.height // 4
    back = segment_from_arguments(arguments, frame)
    assert back.box == segment.box and (back.mask == segment.mask).all()
    assert back.centroid == pytest.approx(segment.centroid)
    with pytest.raises(PerceptionError, match="does not fit"):
        segment_from_arguments({**arguments, "box": "630,0,40,40"}, frame)
    with pytest.raises(PerceptionError, match="cannot read the segment"):
        segment_from_arguments({**arguments, "mask": "not base64!"}, frame)


def test_rank_names_the_labels_of_an_object_of_a_recent_frame(
    bus: InProcessBus, camera: CameraNode, tmp_path: Path
) -> None:
    perception = start_perception(bus, tmp_path / "memory")
    tutor = Tutor(bus)
    try:
        assert tutor.ask(command="learn", label="cup")["ok"]
        frame = perception.frames[-1]
        (segment, *_) = DepthBandSegmenter().segment(frame)
        ranked = tutor.ask(command="rank", **segment_arguments(frame, segment))
        stale = tutor.ask(command="rank", **{**segment_arguments(frame, segment), "stamp": "1"})
    finally:
        perception.stop()
    assert ranked["ok"] and ranked["ranking"][0][0] == "cup" and ranked["ranking"][0][1] > 0.18
    assert not stale["ok"] and "no frame with stamp 1" in stale["error"]


@contextmanager
def started_perception(memory: Path) -> Iterator[PerceptionNode]:
    """A perception node of three scans on a bus of its own, without a camera."""
    node = PerceptionNode(InProcessSession(InProcessBus(), "perception"), memory, scans=3).start()
    try:
        yield node
    finally:
        node.stop()


class WatchedCondition(threading.Condition):
    """A condition that tells when someone first waits on it."""

    def __init__(self) -> None:
        super().__init__()
        self.waiting = threading.Event()

    def wait(self, timeout: float | None = None) -> bool:
        self.waiting.set()  # the lock is still held: what is added next, the waiter sees
        return super().wait(timeout)


def run_learning(node: PerceptionNode, sent_ns: int) -> threading.Thread:
    """``learn`` carried out on another thread, sent at ``sent_ns``; returns once it waits for
    frames."""
    watched = node._frames_arrived = WatchedCondition()
    command = PerceptionCommand("learn", {"label": "cup"}, sent_ns=sent_ns)
    thread = threading.Thread(target=node.handle, args=(command,), daemon=True)
    thread.start()
    assert watched.waiting.wait(timeout=30)
    return thread


def stamped(frames: list[RGBDFrame], stamps: range) -> list[RGBDFrame]:
    return [dataclasses.replace(frames[0], stamp_ns=stamp) for stamp in stamps]


def goes_on_at_the_last(
    node: PerceptionNode, learning: threading.Thread, frames: list[RGBDFrame], early: str
) -> None:
    """``learning`` waits through ``frames`` but the last (else fails with ``early``), then ends."""
    for frame in frames[:-1]:
        node._add_frame(frame)
    learning.join(timeout=0.3)
    assert learning.is_alive(), early
    node._add_frame(frames[-1])
    learning.join(timeout=30)
    assert not learning.is_alive()


def test_a_command_looks_at_the_frames_taken_after_it_was_sent(
    cup_frames: list[RGBDFrame], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Frames stamped before the command's send time are not its own; once ``scans`` frames
    stamped after it are in, it goes on without waiting for one more (a turn across processes
    waited a frame longer than one in process)."""
    monkeypatch.setattr(perception_node, "FRAME_WAIT", 60.0)
    sent = 1_000_000
    with started_perception(tmp_path) as node:
        for frame in stamped(cup_frames, range(sent - 3, sent)):
            node._add_frame(frame)
        learning = run_learning(node, sent)
        fresh = stamped(cup_frames, range(sent, sent + 3))
        goes_on_at_the_last(
            node, learning, fresh, "it went on with frames taken before it was sent"
        )
        assert node.perception.memory.labels == ["cup"]


def test_without_a_send_time_a_command_skips_the_first_frame_to_arrive(
    cup_frames: list[RGBDFrame], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(perception_node, "FRAME_WAIT", 60.0)
    with started_perception(tmp_path) as node:
        learning = run_learning(node, 0)
        frames = stamped(cup_frames, range(1, 5))
        goes_on_at_the_last(
            node, learning, frames, "it did not skip the frame that may have been on its way"
        )
