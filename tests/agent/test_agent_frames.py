"""Which frame an utterance is grounded in: fresh from a live source, the last one read from a
scripted scene that has not changed."""

from __future__ import annotations

from agent_helpers import CountingCamera

from kille.agent.agent import Agent
from kille.backends.base import SCENE_CONTROL, FunctionBackend


def agent_on(capabilities: frozenset[str], told: bool = True) -> tuple[Agent, CountingCamera]:
    camera = CountingCamera()
    backend = FunctionBackend(camera, capabilities).open()
    return Agent(backend, scans=2, told_of_changes=told).setup(), camera


def test_a_live_source_is_read_for_every_utterance_that_refers() -> None:
    agent, camera = agent_on(frozenset({"live"}))
    agent.say("Do you see a red object?")
    agent.say("Do you see a blue object?")
    assert camera.reads == 2
    agent.say("Yes.")  # refers to nothing: no frame needed
    assert camera.reads == 2


def test_a_scripted_scene_is_read_again_only_after_it_changed() -> None:
    agent, camera = agent_on(frozenset({SCENE_CONTROL}))
    agent.say("Do you see a red object?")
    agent.say("Do you see a blue object?")
    assert camera.reads == 1
    agent.notice_scene_change()  # the agent observes the new scene: two scans
    assert camera.reads == 3
    agent.say("Do you see a red object?")
    assert camera.reads == 3


def test_observations_of_an_unchanged_scripted_scene_use_the_frames_already_read() -> None:
    agent, camera = agent_on(frozenset({SCENE_CONTROL}))
    agent.notice_scene_change()  # observes: two scans
    agent.say("This is a cup.")  # nothing in focus, but the two scans are there already
    assert camera.reads == 2
    agent.actions.scans = 4
    agent.say("What is this?")
    assert camera.reads == 4
    agent.notice_scene_change()
    assert camera.reads == 8


def test_a_live_source_is_read_for_every_observation() -> None:
    agent, camera = agent_on(frozenset({"live"}))
    agent.say("This is a cup.")
    agent.say("What is this?")
    assert camera.reads == 2 + 2 + 2  # each utterance's frame and two scans


def test_an_agent_not_told_of_changes_reads_every_observation_anew() -> None:
    agent, camera = agent_on(frozenset({SCENE_CONTROL}), told=False)
    agent.say("This is a cup.")
    agent.say("What is this?")
    assert camera.reads == 2 + 2 + 2
