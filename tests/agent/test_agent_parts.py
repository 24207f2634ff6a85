"""The agent's parts are passed in; building it reads no file, setup() does."""

from __future__ import annotations

from pathlib import Path

import pytest
from agent_helpers import CountingCamera

from kille.agent.actions import ACTIONS, Action, chosen_action, write_facts
from kille.agent.agent import Agent
from kille.backends.base import FunctionBackend
from kille.engine import DialogueSystem
from kille.errors import DomainError
from kille.parser.lexicon import Lexicon


class ScriptedActions:
    """An actions module that answers every Learn with a fixed fact and records the calls."""

    def __init__(self) -> None:
        self.ran: list[str] = []

    def start(self, system: DialogueSystem) -> None:
        """Nothing to prepare."""

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        action = chosen_action(system, updated, ACTIONS)
        if action is not None:
            self.ran.append(action.name)
            write_facts(system, self._facts(action))

    def _facts(self, action: Action) -> dict[str, object]:
        return {"percept": f"Failed({action.name})"}


def _backend() -> FunctionBackend:
    return FunctionBackend(CountingCamera()).open()


def test_building_an_agent_reads_no_file(tmp_path: Path) -> None:
    agent = Agent(_backend(), rules=tmp_path / "missing.yaml", memory=tmp_path / "nowhere")
    with pytest.raises(DomainError, match="missing.yaml"):
        agent.setup()


def test_the_actions_module_passed_in_runs_the_planner_s_actions() -> None:
    actions = ScriptedActions()
    agent = Agent(_backend(), actions=actions).setup()
    assert agent.system.modules[0] is actions
    reply = agent.say("This is a cup.").reply
    assert actions.ran == ["Learn"]
    assert reply == "Sorry, I could not do that."


def test_the_lexicon_passed_in_is_the_parser_s() -> None:
    lexicon = Lexicon.default()
    lexicon.add_noun("zorb")
    agent = Agent(_backend(), lexicon=lexicon).setup()
    assert agent.parser.lexicon is lexicon
    assert agent.say("What is a zorb?").act != agent.say("What is a blicket?").act
