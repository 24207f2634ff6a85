"""The web package's parts on their own: the worker's order, the state summaries, the views."""

from __future__ import annotations

import threading
from typing import Any

import numpy as np
import pytest

from kille.backends.base import FunctionBackend
from kille.backends.registry import open_backend
from kille.engine import summary as summary_of
from kille.engine.distributions import Gaussian
from kille.engine.state import Marginal
from kille.web import state, views
from kille.web.app import exposure_warning
from kille.web.camera import FramePump, SharedCamera
from kille.web.worker import TURN, VIEW, Superseded, Worker


def test_turns_go_before_views_and_a_newer_view_replaces_a_waiting_one() -> None:
    worker = Worker()
    gate, ran = threading.Event(), []
    worker.submit(gate.wait)
    first = worker.submit(lambda: ran.append("old look"), VIEW, "look")
    worker.submit(lambda: ran.append("new look"), VIEW, "look")
    worker.submit(lambda: ran.append("turn"), TURN)
    assert not worker.idle
    gate.set()
    worker.submit(lambda: None, VIEW).result(timeout=5)
    assert ran == ["turn", "new look"] and first.cancelled()
    failing = worker.submit(lambda: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        failing.result(timeout=5)
    assert worker.submit(lambda: "goes on").result(timeout=5) == "goes on"
    worker.close()


def test_a_sampled_distribution_is_summarised_not_listed() -> None:
    rng = np.random.default_rng(0)
    samples = {float(v): 1 / 1000 for v in rng.normal(2.0, 0.5, 1000)}
    summary = summary_of.summarise("x", Marginal("x", samples, None))
    assert summary["kind"] == "continuous" and summary["samples"] == 1000
    assert summary["mean"] == pytest.approx(2.0, abs=0.05)
    assert summary["sd"] == pytest.approx(0.5, abs=0.05)
    assert len(summary["histogram"]) == summary_of.HISTOGRAM_BINS
    assert sum(count for _, count in summary["histogram"]) == pytest.approx(1.0)
    density = summary_of.summarise("y", Marginal("y", {}, Gaussian(1.0, 0.2)))
    assert density["kind"] == "continuous" and density["mean"] == 1.0 and "describe" in density


def test_a_categorical_distribution_shows_its_top_values_and_the_rest() -> None:
    table = {f"value{i}": p for i, p in enumerate([0.4, 0.2, 0.1, 0.1, 0.05, 0.05, 0.05, 0.05])}
    summary = summary_of.summarise("a", Marginal("a", table, None))
    assert summary["values"][0] == ["value0", 0.4]
    assert len(summary["values"]) == summary_of.TOP_VALUES + 1
    assert summary["values"][-1] == ["other (2)", 0.1]


def test_outlines_name_the_scene_objects() -> None:
    from kille.perception.seeded_segmentation import SeededSegmenter

    with open_backend("synthetic:tabletop") as backend:
        frame = backend.read()
    segmenter = SeededSegmenter()
    segment = next(iter(segmenter.segments(segmenter.prepare(frame))))
    drawn = views.outline(segment, views.name_of(frame, segment, "seg-1"), "table", "cup", 0.5)
    assert drawn.name in frame.ground_truth["ids"]
    xs = [x for x, _ in drawn.polygon]
    assert min(xs) >= drawn.box[0] - 1 and max(xs) <= drawn.box[0] + drawn.box[2]
    assert views.camera_jpeg(frame)[:3] == views.depth_jpeg(frame)[:3] == b"\xff\xd8\xff"
    assert views.saliency_data_url(frame, None).startswith("data:image/jpeg;base64,")


def test_the_pump_keeps_frames_coming_and_reports_errors() -> None:
    with open_backend("synthetic:small") as backend:
        frame = backend.read()
    frames: list[object] = []
    looping = FunctionBackend.from_frames([frame], loop=True).open()
    pump = FramePump(SharedCamera(looping, frames.append), fps=50)
    pump.start()
    threading.Event().wait(1.0)
    pump.stop()
    assert len(frames) >= 10
    errors: list[str] = []
    finite = FunctionBackend.from_frames([frame]).open()
    pump = FramePump(SharedCamera(finite), fps=50, on_error=errors.append)
    pump.start()
    threading.Event().wait(0.3)
    pump.stop()
    assert errors and "no more frames" in errors[0]
    with pytest.raises(ValueError, match="positive"):
        FramePump(SharedCamera(finite), fps=0)


def test_only_loopback_addresses_go_without_a_warning() -> None:
    assert exposure_warning("127.0.0.1") is None and exposure_warning("localhost") is None
    assert exposure_warning("::1") is None
    warning = exposure_warning("0.0.0.0")
    assert warning is not None and "anyone" in warning and "teach the robot" in warning


def test_the_command_is_registered(capsys: pytest.CaptureFixture[str]) -> None:
    from kille.cli import main

    with pytest.raises(SystemExit) as exit:
        main(["web", "--help"])
    assert exit.value.code == 0
    shown = capsys.readouterr().out
    assert "--memory" in shown and "--connect" in shown and "127.0.0.1" in shown
    assert main(["web", "--dialogue"]) != 0
    assert "--dialogue watches a dialogue node: give --connect" in capsys.readouterr().err


def test_the_shared_camera_passes_scene_control_through() -> None:
    with open_backend("synthetic:small") as backend:
        camera = SharedCamera(backend)
        camera.show("cup-1")
        assert camera.focused == "cup-1" and camera.read().ground_truth["focus"] == "cup-1"
        with pytest.raises(AttributeError):
            camera.fly  # noqa: B018


def test_relation_examples_and_categories_are_listed() -> None:
    from kille.perception.perceiver import Perception

    perception = Perception()
    perception.relations.learn("to the left of", (-0.2, 0.0, 1.0), (0.0, 0.0, 1.0))
    assert state.relations(perception) == [
        {"description": "to the left of", "offset": [-0.2, 0.0, 0.0]}
    ]
    assert state.categories(perception) == []


def test_the_pump_reads_only_while_someone_watches() -> None:
    with open_backend("synthetic:small") as backend:
        frame = backend.read()
    frames: list[object] = []
    looping = FunctionBackend.from_frames([frame], loop=True).open()
    pump = FramePump(SharedCamera(looping, frames.append), fps=50)
    pump.wanted = lambda: False
    pump.start()
    threading.Event().wait(0.3)
    assert frames == []
    pump.wanted = lambda: True
    threading.Event().wait(0.5)
    pump.stop()
    assert len(frames) >= 3


def test_a_taught_nouns_colour_map_is_hot_on_its_objects() -> None:
    from kille.web.session import _context, open_session

    session = open_session("synthetic:tabletop", open_backend, scans=1, fps=5)
    try:
        session.scene("show", "cup-1")
        assert session.say("This is a cup.")["replies"] == ["OK, I learned a cup."]
        session.scene("show", "none")
        frame = session.camera.read()
        context, learned = _context(session.segmenter, frame), session.agent.searches.learned
        assert views.noun_colours(context, "book", learned) is None  # not taught
        colours = views.noun_colours(context, "cup", learned)
        assert colours is not None and colours.shape == frame.shape
        means = {
            name: float(colours[mask].mean())
            for name, mask in frame.ground_truth["masks"].items()
            if mask.any()
        }
        # the white shoe and the grey paint can share the white cup's colours: colour alone
        # cannot tell them apart; every object of another colour is cold
        alike = {"cup-1", "shoe-1", "paint-can-1"}
        others = max(mean for name, mean in means.items() if name not in alike)
        assert means["cup-1"] > 5 * others, means
        assert min(means[name] for name in alike) > 2 * others, means
        config = session.agent.searches.config
        assert views.saliency_map(context, [], config, colours) is colours
        red = views.saliency_map(context, [["red"]], config, colours)
        assert red is not None and float(red.max()) <= float(colours.max())
        grounding = session._ground("do you see a cup", final=True)
        search = grounding["searches"][0]
        assert search["noun"] == "cup" and search["noun_colours_max"] == 1.0
        assert search["noun_colours"].startswith("data:image/jpeg;base64,")
    finally:
        session.close()


def test_a_running_view_is_told_when_a_turn_waits_and_a_turn_never_is() -> None:
    worker = Worker()
    started, seen = threading.Event(), []

    def view() -> None:
        started.set()
        for _ in range(500):
            if worker.turn_waiting:
                seen.append("turn waiting")
                raise Superseded
            threading.Event().wait(0.01)

    looked = worker.submit(view, VIEW)
    assert started.wait(5)
    state = worker.submit(lambda: "state")  # not the tutor's: the view need not give way
    threading.Event().wait(0.1)
    assert not seen and not state.done()
    assert worker.submit(lambda: worker.turn_waiting, interrupts=True).result(timeout=5) is False
    with pytest.raises(Superseded):
        looked.result(timeout=5)
    assert seen == ["turn waiting"]
    gate = threading.Event()
    worker.submit(gate.wait)
    turn = worker.submit(lambda: "no view ran", TURN, interrupts=True)
    assert not worker.turn_waiting  # the running job is a turn: nothing to give way
    gate.set()
    assert turn.result(timeout=5) == "no view ran"
    worker.close()


def test_a_typed_view_gives_way_to_the_utterance() -> None:
    from kille.web.session import open_session

    session = open_session("synthetic:tabletop", open_backend, scans=1, fps=5)
    try:
        turns: list[Any] = []
        give_way = session._give_way

        def first_step_meets_a_turn() -> None:
            if not turns:  # the tutor presses Enter while the typed words are grounded
                said = lambda: session.say("Where are the objects?")  # noqa: E731
                turns.append(session.submit(said, interrupts=True))
            give_way()

        session._give_way = first_step_meets_a_turn  # type: ignore[method-assign]
        typed = "do you see the red object on the right"
        view = session.submit(lambda: session._ground(typed, final=False), VIEW)
        with pytest.raises(Superseded):
            view.result(timeout=60)
        assert turns[0].result(timeout=60)["replies"]
        session._give_way = give_way  # type: ignore[method-assign]
        looked = session.submit(session.look, VIEW).result(timeout=60)
        assert looked is not None and looked["segments"]
    finally:
        session.close()


@pytest.mark.slow  # a soak: teaching while another thread reads
def test_the_views_read_the_memory_while_a_turn_teaches() -> None:
    # what the page's views read of the object memory (the labels of the table's objects, a
    # taught noun's colours), at a high rate on a thread of their own while turns teach
    from kille.perception.learned_nouns import LearnedNouns
    from kille.web.session import _context, open_session

    session = open_session("synthetic:tabletop", open_backend, scans=1, fps=5)
    stop, errors, seen = threading.Event(), [], set()
    reads = [0]
    frame = session.camera.read()
    segmenter = session.segmenter
    table = list(segmenter.segments(segmenter.prepare(frame)))
    context = _context(segmenter, frame)

    def look() -> None:
        learned = LearnedNouns(session.agent.perception)
        while not stop.is_set():
            try:
                for segment in table:
                    seen.update(learned.scores(frame, segment))
                    views.noun_colours(context, "cup", session.agent.searches.learned)
                    reads[0] += 1
            except Exception as error:  # noqa: BLE001 (the test reports every failure)
                errors.append(repr(error))

    looker = threading.Thread(target=look)
    try:
        looker.start()
        for name in ("cup", "book", "car", "shoe", "cap", "banana"):
            session.submit(lambda n=name: session.scene("show", f"{n}-1")).result(timeout=60)  # type: ignore[misc]
            turn = session.submit(lambda n=name: session.say(f"This is a {n}.")).result(timeout=60)  # type: ignore[misc]
            assert turn is not None and turn["replies"] == [f"OK, I learned a {name}."]
    finally:
        stop.set()
        looker.join(timeout=30)
        session.close()
    assert not errors, errors[:3]
    assert reads[0] > 20 and {"cup", "book", "banana"} <= seen


def test_frames_read_while_a_turn_runs_go_with_its_reply() -> None:
    import asyncio
    from types import SimpleNamespace

    from kille.web.app import Client, _send

    sent: list[object] = []

    class Socket:
        async def send_text(self, text: str) -> None:
            sent.append(text)

        async def send_bytes(self, data: bytes) -> None:
            sent.append(data)

    async def play() -> None:
        session = SimpleNamespace(latest=None, turn_running=True, delivered=threading.Event())
        client = Client(Socket())  # type: ignore[arg-type]
        sender = asyncio.create_task(_send(client, session))  # type: ignore[arg-type]
        session.latest = SimpleNamespace(seq=2, camera=b"jpeg", depth=b"depth")
        client.wake.set()  # a frame the agent read in its turn: it waits
        await asyncio.sleep(0.05)
        assert sent == []
        session.turn_running = False
        client.push({"type": "turn"})  # the reply, then the newest frame
        for _ in range(100):
            if len(sent) == 3:
                break
            await asyncio.sleep(0.01)
        sender.cancel()
        assert sent == ['{"type": "turn"}', b"Cjpeg", b"Ddepth"]
        assert session.delivered.is_set()

    asyncio.run(play())
