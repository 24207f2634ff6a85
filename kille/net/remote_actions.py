"""The agent's actions carried out by the perception node: the dialogue process's stand-in for
:class:`~kille.agent.actions.PerceptionActions`.

It takes the same place among the dialogue engine's modules: when the planner sets ``a_m`` to an
action perception carries out (``Learn(cup)``), the action goes to the perception node as an
``act`` command, where the very same :class:`~kille.agent.actions.PerceptionActions` runs it, and
the facts that come back are written into the state. No reply from perception becomes the fact
``percept: Failed(<action>)``, as a failed perception call does in process.
"""

from __future__ import annotations

from kille.agent.actions import ACTION_VARIABLE, Action, Facts, chosen_action, write_facts
from kille.engine import DialogueSystem
from kille.errors import KilleError
from kille.net.perception_client import PerceptionClient
from kille.net.perception_commands import decode_facts


class RemoteActions:
    """Runs perception actions on the perception node.

    Args:
        client: The connection to the perception node.
        actions: The action names perception carries out (``PerceptionActions.actions``).
    """

    def __init__(self, client: PerceptionClient, actions: tuple[str, ...]) -> None:
        self.client = client
        self.actions = actions

    def start(self, system: DialogueSystem) -> None:
        """Nothing to prepare."""

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """Run the action the planner chose, if ``a_m`` was updated and names one."""
        action = chosen_action(system, updated, self.actions)
        if action is not None:
            write_facts(system, self.run(action, str(system.query(ACTION_VARIABLE).best())))

    def run(self, action: Action, text: str) -> Facts:
        """The facts of one action run remotely."""
        try:
            result = self.client.request("act", action=text)
            if result.get("ok"):
                return decode_facts(result.get("facts"))
        except KilleError:
            pass
        return {"percept": f"Failed({action.name})"}
