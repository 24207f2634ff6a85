"""The perception node's commands and results: JSON objects carried in ``std_msgs/String``.

A command names what to do and, optionally, an ``id`` its result repeats::

    {"id": "1", "command": "learn", "label": "cup"}
    {"id": "2", "command": "recognise"}
    {"command": "unlearn"}                      # the most recently learned instance
    {"command": "forget", "label": "cup"}       # every instance of a label
    {"command": "rename", "label": "mug"}       # relabel the most recently learned instance
    {"command": "learn-relation", "relation": "left of", "target": "book", "landmark": "cup"}
    {"command": "describe-relation", "target": "book", "landmark": "cup"}
    {"command": "search", "text": "Is there a red object on the left?"}  # a visual search
    {"command": "rank", "stamp": "...", "box": "x,y,w,h", "mask": "..."}  # see noun_ranking
    {"command": "act", "action": "Learn(cup)"}  # an agent action; the result carries its facts

A result: ``{"id": "1", "command": "learn", "ok": true, ...}`` or ``{..., "ok": false, "error":
"..."}``; the fields of each are listed in ``docs/distributed.md``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any

from kille.errors import CommandError

LEARNING_COMMANDS = frozenset({"learn", "unlearn", "forget", "rename", "learn-relation"})
"""Commands that change what perception knows (the memory is saved after each)."""
COMMANDS: dict[str, tuple[str, ...]] = {
    "learn": ("label",),
    "unlearn": (),
    "forget": ("label",),
    "rename": ("label",),
    "learn-relation": ("relation", "target", "landmark"),
    "recognise": (),
    "describe-relation": ("target", "landmark"),
    "search": ("text",),
    "rank": ("stamp", "box", "mask"),
    "act": ("action",),
}
"""Every command and the text fields it requires."""


@dataclass(frozen=True)
class PerceptionCommand:
    """One request to the perception node.

    Attributes:
        name: One of :data:`COMMANDS`.
        arguments: The command's text fields (``label``, ``relation``, ``target``, ``landmark``).
        id: Copied into the result so the sender can match it (may be empty).
        sent_ns: The sender's wall clock when it sent the command (the sample's source
            timestamp; 0 when unknown): frames the camera stamped before it are not the
            command's to look at.
    """

    name: str
    arguments: dict[str, str] = field(default_factory=dict)
    id: str = ""
    sent_ns: int = 0

    def to_json(self) -> str:
        """The command as the JSON text sent on the wire."""
        return json.dumps({"id": self.id, "command": self.name, **self.arguments})

    @classmethod
    def from_json(cls, text: str) -> PerceptionCommand:
        """Read a command.

        Raises:
            CommandError: Not a JSON object, an unknown command, or a missing or non-text field.
        """
        try:
            document = json.loads(text)
        except json.JSONDecodeError as error:
            raise CommandError(f"command is not JSON: {error}") from None
        if not isinstance(document, dict):
            raise CommandError("a command is a JSON object")
        name = document.get("command")
        if name not in COMMANDS:
            raise CommandError(f"unknown command {name!r}; known: {', '.join(COMMANDS)}")
        arguments = {key: _text(document, key) for key in COMMANDS[name]}
        return cls(name, arguments, str(document.get("id", "")))


def _text(document: dict[str, Any], key: str) -> str:
    value = document.get(key)
    if not isinstance(value, str) or not value.strip():
        raise CommandError(f"command {document['command']!r} needs a text field {key!r}")
    return value.strip()


def result_json(command: PerceptionCommand, **fields: Any) -> str:
    """A successful result of ``command`` with ``fields``."""
    return json.dumps({"id": command.id, "command": command.name, "ok": True, **fields})


def encode_facts(facts: dict[str, object]) -> dict[str, Any]:
    """Facts as JSON values: text, numbers and None as they are, a set as ``{"set": [...]}``,
    a distribution as ``{"distribution": {...}}``."""
    return {name: _encode_value(value) for name, value in facts.items()}


def decode_facts(document: Any) -> dict[str, object]:
    """The facts :func:`encode_facts` wrote.

    Raises:
        CommandError: Not an object of encoded facts.
    """
    if not isinstance(document, dict):
        raise CommandError("facts are a JSON object")
    return {str(name): _decode_value(value) for name, value in document.items()}


def _encode_value(value: object) -> Any:
    if isinstance(value, frozenset | set):
        return {"set": sorted(str(item) for item in value)}
    if isinstance(value, dict):
        return {"distribution": {str(k): float(v) for k, v in value.items()}}
    if value is None or isinstance(value, str | int | float):
        return value
    raise CommandError(f"a fact value of type {type(value).__name__} has no JSON form")


def _decode_value(value: Any) -> object:
    if isinstance(value, dict) and set(value) == {"set"} and isinstance(value["set"], list):
        return frozenset(str(item) for item in value["set"])
    if isinstance(value, dict) and set(value) == {"distribution"}:
        return {str(k): float(v) for k, v in dict(value["distribution"]).items()}
    if value is None or isinstance(value, str | int | float) and not isinstance(value, bool):
        return float(value) if isinstance(value, int) else value
    raise CommandError(f"cannot read the fact value {value!r}")


def failure_json(command_id: str, name: str, error: str) -> str:
    """A failed result, with the reason."""
    return json.dumps({"id": command_id, "command": name, "ok": False, "error": error})
