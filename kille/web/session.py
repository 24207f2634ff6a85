"""The agent behind the page: one worker thread runs every turn, scene change and look at the
frame, in order; what happens is sent to the page as JSON messages.

Messages to the page (``emit``): ``turn`` (an exchange, as soon as the agent replied), ``state``
(dialogue, information state, categories, relations, scene), ``overlay`` (the segments of the
latest frame), ``grounding`` (the searches of what is being typed, or of the last utterance),
``feedback`` (what the agent says while the words are typed, before the utterance ends: "I do not
see any purple object."), ``notice`` and ``error``. Camera and depth images go by
:attr:`WebSession.on_frames`.

The views look at the frame the agent grounds on while it still shows the scene (a scene under
the page's control), so they share its work (:mod:`kille.perception.seeded_segmentation`).
"""

from __future__ import annotations

import math
import re
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from concurrent.futures import Future, ThreadPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
from numpy.typing import NDArray

from kille.agent.agent import MAX_WORDS, Agent, Turn
from kille.agent.console import NBEST
from kille.agent.grounding import Grounder, GroundingResult
from kille.backends.base import SCENE_CONTROL, Backend
from kille.backends.scene_steps import apply_scene_step
from kille.backends.spec import loop_spec
from kille.engine import summary
from kille.engine.console import parse_nbest
from kille.errors import KilleError, PerceptionError
from kille.frame import RGBDFrame
from kille.parser.events import EntityOpened, HeadNoun, ModifierAttached, RelationAttached
from kille.parser.incremental import IncrementalParser, words_of
from kille.perception.depth_band import DepthBandSegmenter
from kille.perception.learned_nouns import LearnedNouns, NounRecogniser
from kille.perception.memory import Recognition
from kille.perception.observation import Observation
from kille.perception.saliency import FrameContext
from kille.perception.search_config import SearchConfig
from kille.perception.seeded_segmentation import SeededSegmenter
from kille.perception.segment import SegmentedObject
from kille.perception.tabletop import TabletopSegmenter
from kille.perception.visual_search import SearchToken
from kille.web import state, views
from kille.web.camera import FramePump, SharedCamera
from kille.web.worker import TURN, VIEW, Superseded, Worker

Message = dict[str, Any]
T = TypeVar("T")
Emit = Callable[[Message], None]
Opener = Callable[[str], Backend]

DIALOGUE_KEPT = 200
"""Dialogue lines kept for the page."""
MAX_TEXT = 2000
"""Longer utterances are refused (the agent parses at most 60 words anyway)."""
SCENE_VALUES = {
    "show": "an object id or 'none'",
    "place": "{id, x, y[, yaw]}",
    "move": "{id, by: [dx, dy, dz]} or {id, to: [x, y, z]}",
    "rotate": "{id, degrees}",
    "remove": "an object id",
}
"""What each scene step's value is (as in scenario files)."""
SCENE_KINDS = tuple(SCENE_VALUES)
TYPED_PROBABILITY = re.compile(r"\(\s*[-+]?[\d.eE+-]*\s*\)?\s*$")
"""A probability being typed at the end of an n-best hypothesis: ``(0.6)``, ``(0.``, ``(``."""
STEP_POLL = 0.005
"""Seconds between a view's looks for a waiting turn while a long step runs."""
TURN_PAUSE = 0.25
"""Seconds of a turn during which the frame pump stands aside and no frame is sent to the pages
(a longer turn streams again)."""
DELIVERY_WAIT = 0.05
"""Seconds the worker waits at most for a turn's message to be sent before going on."""


@dataclass
class Frames:
    """The latest frame and its images for the page, each encoded when first asked for (by
    the server, off the thread that read the frame: the agent's turn never waits for it)."""

    seq: int
    frame: RGBDFrame

    @cached_property
    def camera(self) -> bytes:
        """The colour image as JPEG."""
        return views.camera_jpeg(self.frame)

    @cached_property
    def depth(self) -> bytes:
        """The depth image as JPEG."""
        return views.depth_jpeg(self.frame)


class PageSession(ABC):
    """What a page is served from: the camera and its frame pump, one worker thread that runs
    every job in order, the dialogue and the views. :class:`WebSession` runs the agent here;
    :class:`kille.web.remote.RemoteDialogue` watches a dialogue node in another process.

    Args:
        camera: The shared camera the page (and an agent here) reads from.
        opener: Opens a backend from a spec (for switching backends).
        fps: The rate the frame pump keeps the stream at.
    """

    def __init__(self, camera: SharedCamera, opener: Opener, fps: float = 15.0) -> None:
        self.camera = camera
        self.opener = opener
        self.backend_spec = "?"
        self.emit: Emit = lambda message: None
        self.on_frames: Callable[[Frames], None] = lambda frames: None
        self.dialogue: list[Message] = []
        self.latest: Frames | None = None
        self._seq = 0
        self._frame_lock = threading.Lock()
        self._worker = Worker()
        self._helper = ThreadPoolExecutor(1, thread_name_prefix="kille-web-view")
        self._typing: str | None = None
        self._turn_started: float | None = None
        self.delivered = threading.Event()
        """Set by the server once a turn's message is written to the pages' sockets (or there
        is no page): the worker waits for it before making the state, which would otherwise
        hold the interpreter while the reply is sent."""
        self.delivery_wait = 0.0
        """Seconds to wait for :attr:`delivered` at most (the server sets
        :data:`DELIVERY_WAIT`)."""
        self._typing_lock = threading.Lock()
        self._recognition: tuple[str | None, float] | None = None
        self._grounding: Message | None = None
        self._overlay: Message | None = None
        self._segmenter = SeededSegmenter(TabletopSegmenter(**SearchConfig.default().segmentation))
        camera.listener = self._frame_read
        self.pump = FramePump(camera, fps, lambda text: self.emit(_error(text)))

    def start(self) -> None:
        """Read a first frame, start the frame pump and take the first look."""
        self.camera.read()
        self.pump.start()
        self.submit(self.look, VIEW, "look")

    def close(self) -> None:
        """Stop the pump and the worker and release the backend."""
        self.pump.stop()
        self._worker.close()
        self._helper.shutdown(wait=False, cancel_futures=True)
        self.camera.close()

    @property
    def idle(self) -> bool:
        """Whether the worker has nothing to do."""
        return self._worker.idle

    def submit(
        self,
        job: Callable[[], Message | None],
        priority: int = TURN,
        key: str | None = None,
        interrupts: bool = False,
    ) -> Future[Message | None]:
        """Run ``job`` on the agent's thread (see :class:`~kille.web.worker.Worker`)."""
        return self._worker.submit(job, priority, key, interrupts)

    @property
    def turn_running(self) -> bool:
        """Whether the agent is answering an utterance, for at most :data:`TURN_PAUSE`
        seconds so far (the frame pump stands aside meanwhile: see :meth:`say`)."""
        started = self._turn_started
        return started is not None and time.monotonic() - started < TURN_PAUSE

    def _frame_read(self, frame: RGBDFrame) -> None:
        """Every frame read (by the agent or the pump): the newest for the page."""
        with self._frame_lock:
            self._seq += 1
            self.latest = latest = Frames(self._seq, frame)
        self.on_frames(latest)

    def newest_frame(self) -> RGBDFrame:
        """The newest frame read, reading one when there is none."""
        latest = self.latest
        return latest.frame if latest is not None else self.camera.read()

    def view_frame(self) -> RGBDFrame:
        """The frame the views look at (here: the newest)."""
        return self.newest_frame()

    @property
    def segmenter(self) -> SeededSegmenter:
        """What segments the frames of the views (keeping the work of the latest frames)."""
        return self._segmenter

    def typing(self, text: str) -> None:
        """What is typed so far (on the worker; only the newest text is grounded, and of an
        n-best list being typed its first hypothesis, without its probability)."""
        first_hypothesis = TYPED_PROBABILITY.sub("", text[:MAX_TEXT].split(";", 1)[0])
        with self._typing_lock:
            first = self._typing is None
            self._typing = first_hypothesis
        if first:
            self.submit(self._typed, VIEW)

    def _typed(self) -> None:
        with self._typing_lock:
            text, self._typing = self._typing, None
        if text is not None:
            self._follow(text)
            self._ground(text, final=False)

    def _follow(self, text: str) -> None:  # noqa: B027 (nothing by default)
        """The words typed so far, heard (here: by nobody)."""

    def last_views(self) -> list[Message]:
        """The last overlay and grounding sent (for a page that just connected)."""
        return [m for m in (self._overlay, self._grounding) if m is not None]

    def _scene_state(self) -> Message:
        inner = self.camera.inner
        if SCENE_CONTROL not in self.camera.capabilities:
            return {"controllable": False, "objects": [], "focus": None}
        scene = getattr(inner, "scene", None)
        objects = []
        for item in getattr(scene, "objects", ()):
            pose = inner.pose(item.id)  # type: ignore[attr-defined]
            objects.append(
                {
                    "id": item.id,
                    "category": item.category,
                    "position": None if pose is None else [round(c, 3) for c in pose.position],
                    "yaw": None if pose is None else round(pose.yaw, 1),
                }
            )
        return {"controllable": True, "objects": objects, "focus": inner.focused}  # type: ignore[attr-defined]

    def look(self) -> Message:
        """Segment the newest frame: the objects on the table (labelled by
        :meth:`_table_label`), the object in focus (by the agent's last recognition). As a
        view it gives way to a turn between its steps and is looked at again after it."""
        try:
            return self._look()
        except Superseded:
            self.submit(self.look, VIEW, "look")
            raise

    def _step(self, work: Callable[[], T]) -> T:
        """A long step of a view (segmenting, searching a frame), run on a helper thread while
        the worker watches for the tutor: a turn waiting abandons the view
        (:class:`~kille.web.worker.Superseded`) and runs at once, the step finishing unwatched.
        A step only reads what the agent holds (the frame is its own, the searches a fresh
        copy; it may set the support plane they share, which is the same camera's), so a turn
        running beside it is unchanged by it. Outside a view the step simply runs."""
        if not self._worker.in_view:
            return work()
        self._give_way()  # a step not begun costs the turn nothing
        running = self._helper.submit(work)
        while True:
            try:
                return running.result(timeout=STEP_POLL)
            except FutureTimeout:
                self._give_way()

    def _give_way(self) -> None:
        """Between the steps of a view: raise :class:`~kille.web.worker.Superseded` when a turn
        waits for it."""
        if self._worker.turn_waiting:
            raise Superseded

    def _look(self) -> Message:
        frame = self.view_frame()
        segmenter = self.segmenter
        outlines = []
        try:
            table = self._step(lambda: list(segmenter.segments(segmenter.prepare(frame))))
        except PerceptionError:
            table = []
        for number, segment in enumerate(table, start=1):
            self._give_way()
            label, score = self._step(lambda: self._table_label(frame, segment))  # noqa: B023
            name = views.name_of(frame, segment, f"seg-{number}")
            outlines.append(views.outline(segment, name, "table", label, score))
        self._give_way()
        label, score = self._recognition or (None, None)
        for number, segment in enumerate(DepthBandSegmenter().segment(frame), start=1):
            name = views.name_of(frame, segment, f"focus-{number}")
            outlines.append(views.outline(segment, name, "focus", label, score))
        height, width = frame.shape
        self._overlay = {
            "type": "overlay",
            "size": [width, height],
            "segments": [o.as_json() for o in outlines],
            "focus": frame.ground_truth.get("focus"),
        }
        self.emit(self._overlay)
        return self._overlay

    # ------------------------------------------------------------------ what a page asks

    @abstractmethod
    def say(self, text: str, request: object = None) -> Message:
        """The tutor says ``text`` (on the worker); the turn message, emitted to the pages."""

    @abstractmethod
    def scene(self, kind: str, value: object) -> Message:
        """A scene step (on the worker)."""

    @abstractmethod
    def switch_backend(self, spec: str) -> Message:
        """Read frames from another backend (on the worker)."""

    @abstractmethod
    def save(self, directory: str | None) -> Message:
        """Write what was learned (on the worker)."""

    @abstractmethod
    def state(self) -> Message:
        """Everything the page shows but the images and views (on the worker)."""

    @abstractmethod
    def _ground(self, text: str, final: bool) -> Message:
        """The searches of ``text`` as the page shows them (on the worker)."""

    def _table_label(
        self, frame: RGBDFrame, segment: SegmentedObject
    ) -> tuple[str | None, float | None]:
        """What :meth:`look` calls an object on the table, with its score (here: nothing)."""
        return None, None


class WebSession(PageSession):
    """An agent served to browsers.

    Args:
        agent: The agent; its backend must be ``camera``.
        camera: The shared camera the agent reads from.
        opener: Opens a backend from a spec (for switching backends).
        fps: The rate the frame pump keeps the stream at.
    """

    def __init__(
        self, agent: Agent, camera: SharedCamera, opener: Opener, fps: float = 15.0
    ) -> None:
        super().__init__(camera, opener, fps)
        self.agent = agent
        self._categories: list[Message] = []
        self._categories_key: object = None
        agent.perception.recognition_listeners.append(self._recognised)

    @property
    def segmenter(self) -> SeededSegmenter:
        """The agent's segmenter: the views share its work on a frame."""
        return self.agent.searches.segmenter

    def view_frame(self) -> RGBDFrame:
        """The frame the agent grounds the next utterance on while it still shows the scene
        (a scene the page controls: the views share the agent's work), else the newest."""
        return self.agent.current_frame() or self.newest_frame()

    def _follow(self, text: str) -> None:
        """The agent hears the words typed so far (those changed since taken back), as from a
        recogniser; what it says before the utterance ends goes to the dialogue at once."""
        words = words_of(text)[:MAX_WORDS]
        for reply in self.agent.follow(words):
            line = {"speaker": "kille", "text": reply, "act": "early", "heard": " ".join(words)}
            self.dialogue.append(line)
            del self.dialogue[:-DIALOGUE_KEPT]
            self.emit({"type": "feedback"} | line)

    def say(self, text: str, request: object = None) -> Message:
        """The tutor says ``text`` (on the worker): the turn, then the state, the grounding of
        the utterance and the segments are emitted; returns the turn message.

        ``text`` with probabilities is a recogniser's n-best list, as in the console
        (``this is a cup (0.6) ; this is a car (0.3)``: :func:`~kille.engine.console.parse_nbest`).
        While the agent answers, the frame pump reads no frames and the pages are sent none
        (for up to :data:`TURN_PAUSE` seconds; the newest frame the agent read goes with the
        reply), so the reply does not wait for frames read, sent or shown beside it."""
        if len(text) > MAX_TEXT:
            raise KilleError(
                f"an utterance of {len(text)} characters is too long (at most {MAX_TEXT})"
            )
        with self._typing_lock:
            self._typing = None
        nbest = parse_nbest(text) if NBEST.search(text) else None
        learned, recognised = _memory_key(self.agent), self._recognition
        started, cpu = time.perf_counter(), time.thread_time()
        self._turn_started = time.monotonic()
        try:
            turn = self._answer(text, nbest)
        finally:
            self._turn_started = None
        message = self._turn_message(turn, request, time.perf_counter() - started, nbest)
        message["cpu_seconds"] = round(time.thread_time() - cpu, 4)
        self.delivered.clear()
        self.emit(message)
        self.delivered.wait(self.delivery_wait)  # the reply goes out before the state is made
        self.emit(self.state())
        heard = turn.user or text
        self.submit(lambda: self._final_grounding(heard), VIEW, "ground")
        if learned != _memory_key(self.agent) or recognised != self._recognition:
            self.submit(self.look, VIEW, "look")  # the labels changed
        return message

    def _answer(self, text: str, nbest: Mapping[str, float] | None) -> Turn:
        """The agent's turn: the words typed and heard so far are kept where the utterance
        still has them (an n-best list is heard anew)."""
        agent = self.agent
        if nbest:
            agent.follow([], early=False)
            return agent.say_nbest(nbest)
        agent.follow(words_of(text), early=False)
        return agent.end_utterance(text)

    def scene(self, kind: str, value: object) -> Message:
        """A scene step (``show``, ``place``, ``move``, ``rotate``, ``remove``; values as in
        scenario files), then the agent notices the change."""
        if SCENE_CONTROL not in self.camera.capabilities:
            raise KilleError(f"the backend {self.backend_spec} cannot change the scene")
        if kind not in SCENE_KINDS:
            raise KilleError(f"unknown scene step '{kind}' (one of {', '.join(SCENE_KINDS)})")
        if not _finite(value):
            raise KilleError(f"a '{kind}' step needs finite numbers, not {value!r}")
        with self.camera.lock:
            try:
                apply_scene_step(self.camera.inner, kind, value)
            except (KeyError, TypeError, ValueError) as error:
                raise KilleError(
                    f"a '{kind}' step takes {SCENE_VALUES[kind]}, not {value!r} ({error})"
                ) from None
        self._recognition = None
        started = time.perf_counter()
        message = self._turn_message(
            self.agent.notice_scene_change(), None, time.perf_counter() - started
        )
        self.agent.frames(1)  # the changed scene, for the views and the next turn
        if message["replies"]:
            self.emit(message)
        self.emit(self.state())
        self.look()
        return message

    def switch_backend(self, spec: str) -> Message:
        """Read frames from another backend; learned models stay."""
        replacement = self.opener(loop_spec(spec))
        old = self.camera.replace(replacement)
        self.agent.switch_backend(self.camera)
        old.close()
        self.backend_spec = spec
        self._recognition = None
        self.emit(self.state())
        self.submit(self.look, VIEW, "look")
        return {"type": "notice", "message": f"now reading frames from {spec}"}

    def save(self, directory: str | None) -> Message:
        """Write what was learned into ``directory`` (default: the memory folder)."""
        target = Path(directory) if directory else self.agent.memory
        if target is None:
            raise KilleError("no folder to save in: give one (the agent has no --memory)")
        target.mkdir(parents=True, exist_ok=True)
        self.agent.save_to(target)
        return {"type": "notice", "message": f"saved what I learned in {target}"}

    def state(self) -> Message:
        """Everything the page shows but the images (call on the worker)."""
        agent = self.agent
        key = _memory_key(agent)
        if key != self._categories_key:
            self._categories, self._categories_key = state.categories(agent.perception), key
        return {
            "type": "state",
            "dialogue": self.dialogue[-DIALOGUE_KEPT:],
            "variables": summary.variables(agent.system),
            "categories": self._categories,
            "relations": state.relations(agent.perception),
            "scene": self._scene_state(),
            "backend": self.backend_spec,
            "memory": None if agent.memory is None else str(agent.memory),
        }

    def _final_grounding(self, text: str) -> Message:
        """The searches of the utterance ``text`` (looked at again after a turn it gave way to,
        unless another utterance's replaced it)."""
        try:
            return self._ground(text, final=True)
        except Superseded:
            self.submit(lambda: self._final_grounding(text), VIEW, "ground")
            raise

    def _ground(self, text: str, final: bool) -> Message:
        """The searches of ``text`` on the views' frame (:meth:`view_frame`; the utterance's
        own when ``final``), as the page shows them: with each search's words, saliency and
        candidates; ``final`` commits (the agent's reading)."""
        frame = self.agent.frame() if final else self.view_frame()
        parser = IncrementalParser(self.agent.parser.lexicon)
        focus = self.agent.perception.in_focus
        grounder = Grounder(self.agent.searches.fresh_copy(), parser, focus)
        words = words_of(text)[:60]
        for word in words:
            self._give_way()
            grounder.add(word)
        searches = _entities(parser)
        message: Message = {"type": "grounding", "text": text, "final": final, "words": words}
        self._give_way()
        try:
            if final:
                result = self._step(lambda: grounder.commit(frame))
                found = {_main_entity(result): result.tokens}
                message |= {"outcome": result.outcome, "referents": list(result.referents)}
                if result.outcome == "nothing-to-ground":
                    searches = {}
            else:
                found = self._step(lambda: grounder.look(frame)) if searches else {}
            context = self._step(lambda: _context(self.segmenter, frame))
        except PerceptionError as error:
            message |= {"searches": [], "outcome": "no-view", "error": str(error)}
            self._grounding = message
            self.emit(message)
            return message
        config, learned = self.agent.searches.config, self.agent.searches.learned
        shown = []
        for entity, described in searches.items():
            self._give_way()
            colours, saliency = self._step(
                lambda: _search_maps(context, described, config, learned)  # noqa: B023
            )
            tokens = found.get(entity, ())
            shown.append(
                {
                    "entity": entity,
                    "words": described["words"],
                    "noun": described["noun"],
                    "saliency": views.saliency_data_url(frame, saliency),
                    "saliency_max": _peak(saliency),
                    "noun_colours": None
                    if colours is None
                    else views.saliency_data_url(frame, colours),
                    "noun_colours_max": _peak(colours),
                    "candidates": [_candidate(frame, t) for t in tokens],
                }
            )
        message["searches"] = shown
        self._grounding = message
        self.emit(message)
        return message

    def _turn_message(
        self,
        turn: Turn,
        request: object,
        seconds: float,
        nbest: Mapping[str, float] | None = None,
    ) -> Message:
        system = self.agent.system
        act_value, act_p = summary.most_likely(system, "a_u") if turn.act else (None, None)
        action, action_p = summary.most_likely(system, "a_m")
        hypotheses = None if nbest is None else [[text, round(p, 4)] for text, p in nbest.items()]
        if turn.user is not None:
            self.dialogue.append(
                {
                    "speaker": "user",
                    "text": turn.user,
                    "act": turn.act,
                    "probability": act_p,
                    "nbest": hypotheses,
                }
            )
        for reply in turn.replies:
            self.dialogue.append(
                {"speaker": "kille", "text": reply, "act": action, "probability": action_p}
            )
        del self.dialogue[:-DIALOGUE_KEPT]
        return {
            "type": "turn",
            "request": request,
            "user": turn.user,
            "act": turn.act,
            "act_value": act_value,
            "act_probability": act_p,
            "action": action,
            "action_probability": action_p,
            "replies": list(turn.replies),
            "nbest": hypotheses,
            "seconds": round(seconds, 4),
        }

    def _recognised(self, observation: Observation, recognition: Recognition) -> None:
        self._recognition = (recognition.label, recognition.score)

    def _table_label(
        self, frame: RGBDFrame, segment: SegmentedObject
    ) -> tuple[str | None, float | None]:
        """The object memory's best label (none below its least score: unknown, not a poor
        cup)."""
        learned = LearnedNouns(self.agent.perception)
        label, score = views.best_label(learned.scores(frame, segment))
        if score is not None and score < learned.min_score:
            return None, None
        return label, score


def _search_maps(
    context: FrameContext,
    described: dict[str, Any],
    config: SearchConfig,
    learned: NounRecogniser | None,
) -> tuple[NDArray[np.float32] | None, NDArray[np.float32] | None]:
    """A search's taught-noun colour map and its saliency map (see :mod:`kille.web.views`)."""
    colours = views.noun_colours(context, described["noun"], learned)
    return colours, views.saliency_map(context, described["constraints"], config, colours)


def _peak(saliency: NDArray[np.float32] | None) -> float | None:
    return None if saliency is None else round(float(saliency.max()), 3)


def _finite(value: object) -> bool:
    """Whether every number in a JSON value is finite (JSON from Python may hold NaN)."""
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(_finite(v) for v in value.values())
    if isinstance(value, list):
        return all(_finite(v) for v in value)
    return True


def _memory_key(agent: Agent) -> tuple[str, ...]:
    """What the object memory holds, for noticing changes: the labels of its instances."""
    return tuple(instance.label for instance in agent.perception.memory.instances_)


def _error(text: str) -> Message:
    return {"type": "error", "message": text}


def _context(segmenter: SeededSegmenter, frame: RGBDFrame) -> FrameContext:
    prepared = segmenter.prepare(frame)
    return FrameContext(frame, prepared.plane, prepared.stride, prepared.above)


def _entities(parser: IncrementalParser) -> dict[str, dict[str, Any]]:
    """Each entity the parser opened: its words in order, its noun, its constraints' words."""
    entities: dict[str, dict[str, Any]] = {}
    for event in parser.events:
        if isinstance(event, EntityOpened):
            entities[event.entity] = {"words": [], "noun": None, "constraints": []}
        elif isinstance(event, ModifierAttached) and event.entity in entities:
            entities[event.entity]["words"].append(event.constraint.describe())
            entities[event.entity]["constraints"].append(event.constraint.words)
        elif isinstance(event, HeadNoun) and event.entity in entities:
            entities[event.entity]["noun"] = event.noun
        elif isinstance(event, RelationAttached) and event.entity in entities:
            entities[event.entity]["words"].append(f"{event.relation} {event.landmark}")
    return entities


def _main_entity(result: GroundingResult) -> str:
    referents = result.act.referents
    return referents[0].entity if referents else ""


def _candidate(frame: RGBDFrame, token: SearchToken) -> Message:
    drawn = views.outline(token.segment, token.name, "referent", None, token.confidence)
    return drawn.as_json() | {
        "confidences": {word: round(value, 3) for word, value in token.confidences.items()}
    }


def open_session(
    spec: str,
    opener: Opener,
    memory: str | Path | None = None,
    rules: str | Path | None = None,
    scans: int | None = None,
    fps: float = 15.0,
) -> WebSession:
    """An agent on the backend ``spec`` (opened by ``opener``), ready to serve."""
    camera = SharedCamera(opener(loop_spec(spec)))
    options: dict[str, Any] = {"memory": memory, "told_of_changes": True}
    if rules is not None:
        options["rules"] = rules
    if scans is not None:
        options["scans"] = scans
    try:
        agent = Agent(camera, **options).setup()
    except BaseException:
        camera.close()
        raise
    session = WebSession(agent, camera, opener, fps)
    session.backend_spec = spec
    return session
