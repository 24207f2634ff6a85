"""Scenario files against nodes (what ``kille run --connect`` does), and scene steps sent to the
camera node; over the in-process session."""

from __future__ import annotations

import json
import threading
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import pytest
from net_helpers import streaming_camera

from kille.agent.scenario import Step, load_scenario
from kille.backends.registry import open_backend
from kille.errors import KilleError, NetConfigError, ScenarioError
from kille.frame import RGBDFrame
from kille.net.camera_node import CameraNode
from kille.net.dialogue_node import DialogueNode
from kille.net.perception_client import PerceptionClient
from kille.net.perception_node import PerceptionNode
from kille.net.remote_scenario import RemoteScenarioRunner, SceneClient, run_remote
from kille.net.session import InProcessBus, InProcessSession
from kille.net.topics import PERCEPTION_RELATIONS, STRING

SCENARIO = """\
backend: synthetic:small
steps:
  - show: cup-1
  - user: This is a cup.
  - expect: OK, I learned a cup.
  - user: What is this?
  - expect: this is a cup
"""


class Nodes:
    """Camera (streaming a synthetic scene), perception and dialogue on one bus."""

    def __init__(self, bus: InProcessBus, memory: Path) -> None:
        self.bus = bus
        self.backend = open_backend("synthetic:small")
        self.camera = CameraNode(InProcessSession(bus, "camera"), self.backend, rate=15)
        self.perception = PerceptionNode(InProcessSession(bus, "perception"), memory, scans=3)
        self.dialogue = DialogueNode(InProcessSession(bus, "dialogue"))
        self.stop = threading.Event()
        self.streaming = threading.Thread(target=self.camera.run, args=(self.stop,), daemon=True)

    def start(self) -> None:
        self.perception.start()
        self.dialogue.start()
        self.streaming.start()

    def close(self) -> None:
        self.stop.set()
        self.streaming.join()
        self.dialogue.stop()
        self.perception.stop()
        self.camera.close()
        self.backend.close()


@pytest.fixture
def nodes(tmp_path: Path) -> Iterator[Nodes]:
    running = Nodes(InProcessBus(), tmp_path / "memory")
    running.start()
    try:
        yield running
    finally:
        running.close()


@pytest.fixture
def bus(nodes: Nodes) -> InProcessBus:
    return nodes.bus


def scenario_file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "scenario.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_scenario_plays_against_the_nodes(bus: InProcessBus, tmp_path: Path) -> None:
    scenario = load_scenario(scenario_file(tmp_path, SCENARIO))
    lines: list[str] = []
    runner = RemoteScenarioRunner(
        scenario, InProcessSession(bus, "runner"), lambda line: lines.append(line.text)
    )
    outcome = runner.run()
    assert outcome.passed, outcome.failure
    assert lines[:2] == ["This is a cup.", "OK, I learned a cup."]


def test_a_failed_expectation_names_the_line(bus: InProcessBus, tmp_path: Path) -> None:
    text = SCENARIO.replace("expect: this is a cup", "expect: this is a banana")
    path = scenario_file(tmp_path, text)
    outcome = RemoteScenarioRunner(load_scenario(path), InProcessSession(bus, "runner")).run()
    assert outcome.failure is not None and f"{path}:7: expected /this is a banana/" in (
        outcome.failure
    )


def test_backend_steps_switch_the_cameras_source(nodes: Nodes, tmp_path: Path) -> None:
    switch = "  - backend: synthetic:tabletop\n  - show: car-2\n"
    text = SCENARIO.replace("  - show: cup-1\n", switch).replace("a cup", "a car")
    path = scenario_file(tmp_path, text)
    outcome = RemoteScenarioRunner(load_scenario(path), InProcessSession(nodes.bus, "r")).run()
    assert outcome.passed, outcome.failure
    assert nodes.camera.backend is not nodes.backend and nodes.backend.is_open
    scene = nodes.camera.backend.scene  # type: ignore[attr-defined]
    assert "car-2" in {item.id for item in scene.objects}


def test_a_backend_that_cannot_be_opened_keeps_the_old_one(nodes: Nodes, tmp_path: Path) -> None:
    text = SCENARIO.replace("  - show: cup-1\n", "  - backend: replay:no-such-recording\n")
    path = scenario_file(tmp_path, text)
    runner = RemoteScenarioRunner(load_scenario(path), InProcessSession(nodes.bus, "runner"))
    with pytest.raises(ScenarioError, match="no such recording") as caught:
        runner.run()
    assert caught.value.line == 3 and str(tmp_path / "no-such-recording") in str(caught.value)
    assert nodes.camera.backend is nodes.backend
    scene = SceneClient(InProcessSession(nodes.bus, "runner"))
    scene.apply(Step("show", "cup-1", 0))


def test_recogniser_n_best_lists_reach_the_dialogue_node(bus: InProcessBus) -> None:
    path = Path(__file__).parents[2] / "scenarios" / "recogniser-nbest.yaml"
    scenario = load_scenario(path)
    scenario = replace(scenario, steps=scenario.steps[:3])  # the book; "small" has no shoe box
    lines: list[str] = []
    runner = RemoteScenarioRunner(
        scenario, InProcessSession(bus, "runner"), lambda line: lines.append(line.text)
    )
    outcome = runner.run()
    assert outcome.passed, outcome.failure
    assert lines[1] == "OK, I learned a book."


def test_unknown_object_is_an_error_of_the_step(bus: InProcessBus) -> None:
    scene = SceneClient(InProcessSession(bus, "runner"))
    scene.apply(Step("show", "cup-2", 0))
    with pytest.raises(KilleError):
        scene.apply(Step("show", "unicorn-1", 0))
    with pytest.raises(KilleError, match="unknown scene step 'fly'"):
        scene.apply(Step("fly", None, 0))


def test_a_camera_without_scene_control_says_so(cup_frames: list[RGBDFrame]) -> None:
    bus = InProcessBus()
    with streaming_camera(bus, cup_frames):
        scene = SceneClient(InProcessSession(bus, "runner"), timeout=5)
        with pytest.raises(KilleError, match="cannot change its scene"):
            scene.apply(Step("show", "cup-1", 0))


def test_relations_learned_and_described_over_topics(bus: InProcessBus) -> None:
    session = InProcessSession(bus, "tutor")
    scene, perception = SceneClient(session), PerceptionClient(session, timeout=30)
    estimates: list[dict[str, object]] = []
    session.subscribe(
        PERCEPTION_RELATIONS.name,
        STRING,
        lambda received: estimates.append(json.loads(received.message.data)),
    )
    scene.apply(Step("show", "cup-1", 0))
    assert perception.request("learn", label="cup")["ok"]
    scene.apply(Step("show", "book-1", 0))
    assert perception.request("learn", label="book")["ok"]
    scene.apply(Step("show", "none", 0))
    scene.apply(Step("move", {"id": "book-1", "to": [-0.13, 0.82, 0.17]}, 0))
    scene.apply(Step("move", {"id": "cup-1", "to": [0.13, 0.82, 0.17]}, 0))
    taught = perception.request(
        "learn-relation", relation="to the left of", target="book", landmark="cup"
    )
    assert taught["ok"], taught
    assert taught["examples"] == 1
    described = perception.request("describe-relation", target="book", landmark="cup")
    assert described["ok"] and described["relations"] == {"to the left of": 1.0}
    assert estimates == [
        {"target": "book", "landmark": "cup", "relations": {"to the left of": 1.0}}
    ]
    acted = perception.request("act", action="DescribeRelations")
    assert acted["ok"] and len(estimates) == 2
    assert {estimates[1]["target"], estimates[1]["landmark"]} == {"book", "cup"}


def test_playing_remotely_needs_an_endpoint(tmp_path: Path) -> None:
    settings = tmp_path / "net.yaml"
    settings.write_text("shared_memory: false\n", encoding="utf-8")
    scenario = load_scenario(scenario_file(tmp_path, SCENARIO))
    with pytest.raises(NetConfigError, match="no endpoint to connect to"):
        run_remote(scenario, [], settings=settings)
    settings.write_text("shared_memory: maybe\n", encoding="utf-8")
    with pytest.raises(NetConfigError, match="shared_memory must be of type bool") as caught:
        run_remote(scenario, ["tcp/127.0.0.1:1"], settings=settings)
    assert caught.value.path == str(settings)


def test_visual_search_over_topics(bus: InProcessBus) -> None:
    perception = PerceptionClient(InProcessSession(bus, "tutor"), timeout=30)
    found = perception.request("search", text="Is there an object on the left?")
    assert found["ok"] and found["outcome"] == "found", found
    assert found["act"] == "AskExists(indef,[left],object)"
    assert found["reply"] == "Yes, I see the object on the left."
    (book,) = found["objects"]  # book-1, the only object left of the image's centre
    assert book["centroid"][0] < -0.05 and 0.5 < book["centroid"][2] < 2.0 and book["box"][2] > 0
    assert 0 < book["confidence"] <= 1
    missing = perception.request("search", text="Is there a red object?")
    assert missing["outcome"] == "not-found" and missing["objects"] == []
    empty = perception.request("search", text=" ")
    assert not empty["ok"] and "needs a text field 'text'" in empty["error"]


def test_taught_nouns_scenario_plays_against_the_nodes(bus: InProcessBus) -> None:
    """The dialogue node's searches ask perception to rank the objects on the table."""
    scenario = load_scenario(Path(__file__).parents[2] / "scenarios" / "taught-nouns.yaml")
    switch = Step("backend", "synthetic:tabletop", 1)
    scenario = replace(scenario, steps=(switch, *scenario.steps))
    outcome = RemoteScenarioRunner(scenario, InProcessSession(bus, "runner")).run()
    assert outcome.passed, outcome.failure
