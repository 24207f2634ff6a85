"""The system's replies: a module that notes when the system utterance variable was updated."""

from __future__ import annotations

from kille.engine.system import DialogueSystem
from kille.engine.values import format_value


class ReplyRecorder:
    """A module that notes whether the system utterance variable was updated.

    Rules may rework an utterance after the planner chose it (``surface.yaml`` fixes articles),
    so the reply is the variable's value once the state has settled.
    """

    def __init__(self) -> None:
        self.spoke = False

    def start(self, system: DialogueSystem) -> None:
        """Nothing said yet."""
        self.spoke = False

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """Note that the system utterance was updated."""
        if system.settings.system in updated:
            self.spoke = True

    def take(self, system: DialogueSystem) -> tuple[str, ...]:
        """The reply since the last call (none or one)."""
        spoke, self.spoke = self.spoke, False
        value = system.query(system.settings.system).best() if spoke else None
        return () if value is None else (format_value(value),)
