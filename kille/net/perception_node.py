"""The perception node: frames in, detections and command results out, memory on its own disk.

It subscribes to the camera's colour, depth and camera-info topics, pairs them by stamp, keeps the
latest frames for commands, and publishes a Detection3DArray per frame (from a worker thread that
always takes the newest frame, so a slow moment skips frames instead of queueing them). Commands
(:mod:`kille.net.perception_commands`) run one at a time on another worker thread against the
latest frames, a command sent again with the same id only once; after every learning command the
memory is saved into its directory, and the known labels are republished on a transient-local
topic (late joiners get them).
"""

from __future__ import annotations

import itertools
import json
import queue
import sys
import threading
import time
from collections import Counter, OrderedDict, deque
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

from kille.agent.actions import Action, PerceptionActions
from kille.agent.agent import RULES
from kille.agent.grounding import Grounder, rules_reply
from kille.errors import CommandError, KilleError, PerceptionError
from kille.frame import RGBDFrame
from kille.net.detections import detections_message, recognition_message
from kille.net.frames import FramePairer, describe_arrivals, frame_stamp
from kille.net.noun_ranking import segment_from_arguments
from kille.net.perception_commands import (
    LEARNING_COMMANDS,
    PerceptionCommand,
    encode_facts,
    failure_json,
    result_json,
)
from kille.net.requests import RecentRequests
from kille.net.session import Publisher, Received, Session
from kille.net.topics import (
    CAMERA_DEPTH,
    CAMERA_INFO_TOPIC,
    CAMERA_RGB,
    PERCEPTION_COMMAND,
    PERCEPTION_DETECTIONS,
    PERCEPTION_LABELS,
    PERCEPTION_RECOGNITIONS,
    PERCEPTION_RELATIONS,
    PERCEPTION_RESULT,
    STRING,
    Topic,
)
from kille.parser.incremental import IncrementalParser
from kille.parser.lexicon import Lexicon
from kille.perception.depth_band import DepthBandSegmenter
from kille.perception.learned_nouns import LearnedNouns
from kille.perception.memory import Recognition
from kille.perception.observation import Observation, Segmenter
from kille.perception.perceiver import SCANS, Perception
from kille.perception.visual_search import SearchManager, SearchToken

FRAME_WAIT = 2.0
"""Seconds a command waits for fresh camera frames before it makes do with the frames kept."""
RECENT_FRAMES = 30
"""Frames kept by stamp for ``rank`` commands (a second at 30 Hz)."""
INCOMPLETE_REPORT = 10.0
"""Seconds at least between two reports of frames that arrived with a part missing."""


class PerceptionNode:
    """Perception behind topics.

    Args:
        session: Where the topics live.
        memory: The directory the learned memory is loaded from and saved to.
        perception: The perception to use (default: kille's defaults).
        scans: Latest frames a command observes over.
        frame_id: The frame id of published detections.
    """

    def __init__(
        self,
        session: Session,
        memory: Path,
        perception: Perception | None = None,
        scans: int = SCANS,
        frame_id: str = "kille_camera",
    ) -> None:
        if scans < 1:
            raise PerceptionError(f"scans must be at least 1, got {scans}")
        self.session = session
        self.memory = memory
        self.perception = (perception or Perception()).load(memory)
        self.frame_id = frame_id
        self.frames: deque[RGBDFrame] = deque(maxlen=scans)
        self._by_stamp: OrderedDict[int, RGBDFrame] = OrderedDict()
        self._segmenter: Segmenter = DepthBandSegmenter()
        self._nouns = LearnedNouns(self.perception)
        self._searches = SearchManager(learned=self._nouns)
        self._pairer = FramePairer()
        self._reported: Counter[str] = Counter(self._pairer.counts)
        self._report_due = 0.0
        self._frames_arrived = threading.Condition()
        self._frames_added = 0
        self._newest = threading.Condition()
        self._newest_frame: RGBDFrame | None = None
        self._commands: queue.Queue[PerceptionCommand | None] = queue.Queue()
        self._recent = RecentRequests()
        self._stopping = threading.Event()
        self._threads: list[threading.Thread] = []
        self._publishers: dict[str, Publisher] = {}
        self._changed = False
        self._sent_ns = 0
        self._actions = PerceptionActions(self.perception, self._camera, self._learned, scans)
        self.perception.recognition_listeners.append(self._publish_recognition)

    def start(self) -> PerceptionNode:
        """Declare the topics and start the workers; returns self."""
        topics = (
            PERCEPTION_DETECTIONS,
            PERCEPTION_RECOGNITIONS,
            PERCEPTION_RELATIONS,
            PERCEPTION_RESULT,
            PERCEPTION_LABELS,
        )
        for topic in topics:
            self._publishers[topic.name] = self.session.publisher(
                topic.name, topic.msgtype, topic.qos
            )
        self._publish_labels()
        for part, topic in (("rgb", CAMERA_RGB), ("depth", CAMERA_DEPTH)):
            self._subscribe(topic, self._frame_part(part))
        self._subscribe(CAMERA_INFO_TOPIC, self._frame_part("camera_info"))
        self._subscribe(PERCEPTION_COMMAND, self._on_command)
        for work in (self._detect_loop, self._command_loop):
            thread = threading.Thread(target=work, name=f"perception-{work.__name__}", daemon=True)
            thread.start()
            self._threads.append(thread)
        return self

    def stop(self) -> None:
        """Stop the workers (the session is the caller's to close)."""
        self._stopping.set()
        self._commands.put(None)
        with self._newest:
            self._newest.notify_all()
        for thread in self._threads:
            thread.join(timeout=5)

    def handle(self, command: PerceptionCommand) -> str:
        """Carry out one command on the latest frames; returns the result as JSON."""
        self._changed = command.name in LEARNING_COMMANDS
        self._sent_ns = command.sent_ns
        try:
            fields = self._carry_out(command)
        except KilleError as error:
            return failure_json(command.id, command.name, str(error))
        if self._changed:
            self.perception.save(self.memory)
            self._publish_labels()
        return result_json(command, **fields)

    def _subscribe(self, topic: Topic, callback: Callable[[Received], None]) -> None:
        self.session.subscribe(topic.name, topic.msgtype, callback, topic.qos)

    def _frame_part(self, part: str) -> Callable[[Received], None]:
        def add(received: Received) -> None:
            frame = self._pairer.add(part, received.message)
            if frame is not None:
                self._add_frame(frame)
            elif self._pairer.counts["incomplete"] > self._reported["incomplete"]:
                self._report_incomplete()

        return add

    def _report_incomplete(self) -> None:
        """Say on stderr, every :data:`INCOMPLETE_REPORT` seconds at most, how many frames
        arrived with a part missing since the last report (a camera whose large messages are
        lost on the way)."""
        now = time.monotonic()
        if now < self._report_due:
            return
        counts = Counter(self._pairer.counts)
        since, self._reported, self._report_due = (
            counts - self._reported,
            counts,
            now + INCOMPLETE_REPORT,
        )
        print(
            f"kille: perception: camera frames {since['whole']} whole, {since['incomplete']}"
            f" incomplete, from {describe_arrivals(since)} (a frame needs the three of one"
            ' stamp; a ROS 2 camera driver on Fast DDS defaults? See "Camera drivers" in'
            " docs/distributed.md)",
            file=sys.stderr,
            flush=True,
        )

    def _add_frame(self, frame: RGBDFrame) -> None:
        with self._frames_arrived:
            self.frames.append(frame)
            self._by_stamp[frame_stamp(frame)] = frame
            while len(self._by_stamp) > RECENT_FRAMES:
                self._by_stamp.popitem(last=False)
            self._frames_added += 1
            self._frames_arrived.notify_all()
        with self._newest:
            self._newest_frame = frame
            self._newest.notify()

    def _on_command(self, received: Received) -> None:
        try:
            command = PerceptionCommand.from_json(received.message.data)
        except CommandError as error:
            self._publish_result(failure_json(_id_of(received.message.data), "", str(error)))
            return
        new, earlier = self._recent.arrived(command.id)
        if new:
            self._commands.put(replace(command, sent_ns=received.timestamp_ns))
        elif earlier is not None:  # sent again: its result may not have arrived
            self._publish_result(earlier)

    def _detect_loop(self) -> None:
        while not self._stopping.is_set():
            with self._newest:
                while self._newest_frame is None and not self._stopping.is_set():
                    self._newest.wait(timeout=0.5)
                frame, self._newest_frame = self._newest_frame, None
            if frame is not None:
                self._publish_detections(frame)

    def _publish_detections(self, frame: RGBDFrame) -> None:
        stamp = frame_stamp(frame)
        segments = list(self._segmenter.segment(frame))
        message = detections_message(self.session.wire, segments, stamp, self.frame_id)
        self._publishers[PERCEPTION_DETECTIONS.name].put(message)

    def _publish_recognition(self, observation: Observation, recognition: Recognition) -> None:
        publisher = self._publishers.get(PERCEPTION_RECOGNITIONS.name)
        if publisher is not None and recognition.label is not None:
            wire = self.session.wire
            publisher.put(recognition_message(wire, observation, recognition, self.frame_id))

    def _command_loop(self) -> None:
        while True:
            command = self._commands.get()
            if command is None:
                return
            result = self.handle(command)
            self._recent.answered(command.id, result)
            self._publish_result(result)

    def _publish_result(self, text: str) -> None:
        self._publishers[PERCEPTION_RESULT.name].put(self._string(text))

    def _publish_labels(self) -> None:
        labels = self.perception.memory.labels
        self._publishers[PERCEPTION_LABELS.name].put(self._string(json.dumps({"labels": labels})))

    def _string(self, text: str) -> Any:
        return self.session.wire.types[STRING](data=text)

    def _fresh_frames(self, count: int | None = None) -> list[RGBDFrame]:
        """``count`` frames (default: all kept) the camera took after the command being carried
        out was sent, as the in-process agent reads the next frames of its backend: what a
        command sees follows a scene change made before it. Whether a frame is later is read
        from its stamp against the command's send time (one wall clock on one host; between
        hosts, as far as their clocks agree); without a send time, or should the camera's clock
        lag, the frames arriving after this call do, the first skipped (it may have been on its
        way already). After :data:`FRAME_WAIT` seconds the frames kept do.

        Raises:
            PerceptionError: No frame at all.
        """
        wanted = min(count or self.frames.maxlen or 1, self.frames.maxlen or 1)
        sent = self._sent_ns
        with self._frames_arrived:
            target = self._frames_added + wanted + 1
            self._frames_arrived.wait_for(
                lambda: (
                    self._frames_added >= target or (sent and self._taken_since(sent) >= wanted)
                ),
                FRAME_WAIT,
            )
            frames = list(self.frames)[-wanted:]
        if not frames:
            raise PerceptionError(f"no camera frame has arrived within {FRAME_WAIT:g} s")
        return frames

    def _taken_since(self, stamp: int) -> int:
        """How many of the frames kept the camera stamped at or after ``stamp`` (lock held)."""
        return sum(
            1
            for _ in itertools.takewhile(
                lambda frame: frame_stamp(frame) >= stamp, reversed(self.frames)
            )
        )

    def _camera(self, count: int) -> list[RGBDFrame]:
        """The latest ``count`` frames (the agent's actions ask for frames this way)."""
        return self._fresh_frames(max(count, 1))

    def _learned(self) -> None:
        self._changed = True

    def _act(self, text: str) -> dict[str, Any]:
        """Run an agent action (``Learn(cup)``) as the in-process agent would; its facts."""
        action = Action.parse(text)
        if action is None or action.name not in self._actions.actions:
            raise CommandError(
                f"unknown action {text!r}; known: {', '.join(self._actions.actions)}"
            )
        facts = self._actions.run(action)
        relations = facts.get("relation")
        if isinstance(relations, dict):
            target, landmark = facts.get("relation_target"), facts.get("relation_landmark")
            self._publish_relations(str(target), str(landmark), relations)
        return {"facts": encode_facts(facts)}

    def _carry_out(self, command: PerceptionCommand) -> dict[str, Any]:
        perception, arguments = self.perception, command.arguments
        if command.name == "act":
            return self._act(arguments["action"])
        if command.name == "learn":
            observation = perception.observe(self._fresh_frames())
            instance = perception.learn(arguments["label"], observation)
            reliability = perception.reliability(instance.label)
            return {
                "label": instance.label,
                "features": len(instance.features),
                "examples": reliability.instances,
                "reliability": round(reliability.accuracy, 4),
            }
        if command.name == "recognise":
            if not perception.memory.instances_:
                raise PerceptionError("nothing learned yet")
            recognition = perception.recognise(perception.observe(self._fresh_frames()))
            return {
                "label": recognition.label,
                "score": round(recognition.score, 4),
                "ranking": [[label, round(score, 4)] for label, score in recognition.ranking],
                "location": [round(v, 4) for v in recognition.location],
            }
        if command.name == "unlearn":
            return {"label": perception.unlearn_last().label}
        if command.name == "describe-relation":
            return self._describe_relation(arguments)
        if command.name == "search":
            return self._search(arguments["text"])
        if command.name == "rank":
            return self._rank(arguments)
        if command.name == "forget":
            return {"label": arguments["label"], "removed": perception.forget(arguments["label"])}
        if command.name == "rename":
            return {"label": perception.rename_last(arguments["label"]).label}
        return self._learn_relation(arguments)

    def _learn_relation(self, arguments: dict[str, str]) -> dict[str, Any]:
        observations = self.perception.observe_all(self._fresh_frames())
        target = self._find(observations, arguments["target"])
        landmark = self._find(observations, arguments["landmark"], exclude=target)
        example = self.perception.learn_relation(arguments["relation"], target, landmark)
        return {
            "relation": example.description,
            "target": arguments["target"],
            "landmark": arguments["landmark"],
            "examples": len(self.perception.relations.examples_),
        }

    def _search(self, text: str) -> dict[str, Any]:
        """Ground ``text`` (a question or instruction about what is in view) on the newest
        frame, as the dialogue node grounds what it hears; what the search found."""
        lexicon = Lexicon.default()
        for label in self.perception.memory.labels:
            lexicon.add_noun(label)
        grounder = Grounder(self._searches, IncrementalParser(lexicon), self.perception.in_focus)
        result = grounder.ground(text, self._fresh_frames(1)[-1])
        return {
            "act": str(result.act),
            "outcome": result.outcome,
            "reply": rules_reply(grounder.facts(result), result.act, RULES),
            "objects": [_token_json(token) for token in result.tokens],
        }

    def _rank(self, arguments: dict[str, str]) -> dict[str, Any]:
        """Every label's score for an object of a recent frame (:mod:`kille.net.noun_ranking`)."""
        try:
            stamp = int(arguments["stamp"])
        except ValueError:
            raise CommandError(f"stamp {arguments['stamp']!r} is not a number") from None
        with self._frames_arrived:
            frame = self._by_stamp.get(stamp)
        if frame is None:
            raise PerceptionError(
                f"no frame with stamp {stamp} (the last {RECENT_FRAMES} frames are kept)"
            )
        scores = self._nouns.scores(frame, segment_from_arguments(arguments, frame))
        return {"ranking": [[label, round(score, 4)] for label, score in scores.items()]}

    def _describe_relation(self, arguments: dict[str, str]) -> dict[str, Any]:
        if not self.perception.relations.examples_:
            raise PerceptionError("no spatial relation learned yet")
        observations = self.perception.observe_all(self._fresh_frames())
        target = self._find(observations, arguments["target"])
        landmark = self._find(observations, arguments["landmark"], exclude=target)
        relations = self.perception.describe_relation(target, landmark)
        return self._publish_relations(arguments["target"], arguments["landmark"], relations)

    def _publish_relations(
        self, target: str, landmark: str, relations: dict[str, float]
    ) -> dict[str, Any]:
        """Publish a relation estimate on the relations topic; returns it."""
        estimate = {
            "target": target,
            "landmark": landmark,
            "relations": {name: round(p, 4) for name, p in relations.items()},
        }
        self._publishers[PERCEPTION_RELATIONS.name].put(self._string(json.dumps(estimate)))
        return estimate

    def _find(
        self, observations: list[Observation], label: str, exclude: Observation | None = None
    ) -> Observation:
        """The object in view (other than ``exclude``) that is most like ``label``."""
        scored = [(self.perception.recognise(o), o) for o in observations if o is not exclude]
        best = [(dict(r.ranking).get(label, 0.0), o) for r, o in scored if label in dict(r.ranking)]
        if not best:
            raise PerceptionError(f"no object in view looks like a {label!r}")
        return max(best, key=lambda pair: pair[0])[1]


def _token_json(token: SearchToken) -> dict[str, Any]:
    """An object a search found: its tracker id, pixel box, centroid (metres, camera frame) and
    the weakest of its confidences."""
    return {
        "track": token.track,
        "box": token.segment.box.as_list(),
        "centroid": [round(v, 4) for v in token.segment.centroid],
        "confidence": round(token.confidence, 4),
    }


def _id_of(text: str) -> str:
    try:
        document = json.loads(text)
    except json.JSONDecodeError:
        return ""
    return str(document.get("id", "")) if isinstance(document, dict) else ""
