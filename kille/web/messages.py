"""Messages from a page: read within bounds of size and depth, then checked field by field.

A message is JSON text of at most :data:`MAX_MESSAGE_BYTES` bytes, nested at most
:data:`MAX_DEPTH` levels, an object whose ``type`` is one of :data:`MESSAGE_FIELDS` with the
fields that type needs. Anything else raises :class:`MessageError` saying what is wrong; the
server answers it to the page that sent it and nothing else happens.
"""

from __future__ import annotations

import json
from typing import Any

Message = dict[str, Any]

MAX_MESSAGE_BYTES = 64 * 1024
"""The longest message read (an utterance is at most 2,000 characters; a scene step is small)."""
MAX_DEPTH = 8
"""The deepest nesting of arrays and objects read (a scene step's value has 3 levels)."""
MESSAGE_FIELDS: dict[str, dict[str, tuple[type | tuple[type, ...], bool]]] = {
    "say": {"text": (str, True)},
    "typing": {"text": (str, True)},
    "scene": {"kind": (str, True), "value": ((str, dict, type(None)), True)},
    "backend": {"spec": (str, True)},
    "save": {"directory": ((str, type(None)), False)},
}
"""Each message type's fields: name → (allowed JSON types, required)."""


class MessageError(ValueError):
    """A message from a page that cannot be carried out as it is."""


def parse_json(data: str | bytes) -> Any:
    """The JSON value of ``data``, refused when longer or deeper than the bounds.

    Raises:
        MessageError: Too long, not UTF-8, not JSON, or nested too deeply.
    """
    size = len(data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data)
    if size > MAX_MESSAGE_BYTES:
        raise MessageError(
            f"a message of {size} bytes is too long (at most {MAX_MESSAGE_BYTES} bytes)"
        )
    try:
        value = json.loads(data)
    except UnicodeDecodeError as error:
        raise MessageError(f"a message must be UTF-8 text: {error}") from None
    except json.JSONDecodeError as error:
        raise MessageError(f"not JSON: {error}") from None
    except RecursionError:
        value = None  # deeper than the parser goes: refused below
    else:
        if _depth(value) <= MAX_DEPTH:
            return value
    raise MessageError(f"a message nested more than {MAX_DEPTH} levels deep is refused")


def read_message(raw: Any) -> Message:
    """Check a parsed message; raises :class:`MessageError` naming what is wrong."""
    if not isinstance(raw, dict):
        raise MessageError("a message must be a JSON object with a 'type'")
    kind = raw.get("type")
    fields = MESSAGE_FIELDS.get(kind, {}) if isinstance(kind, str) else {}
    if not fields:
        known = ", ".join(MESSAGE_FIELDS)
        raise MessageError(f"unknown message type {kind!r} (one of {known})")
    for name, (types, required) in fields.items():
        if name not in raw:
            if required:
                raise MessageError(f"a '{kind}' message needs '{name}'")
            continue
        if not isinstance(raw[name], types):
            raise MessageError(f"'{name}' of a '{kind}' message has the wrong type")
    return raw


def _depth(value: Any) -> int:
    """How deep arrays and objects nest in a JSON value (a scalar: 0), counted without
    recursion and stopping once past :data:`MAX_DEPTH`."""
    deepest, level = 0, [(value, 1)]
    while level:
        item, depth = level.pop()
        if not isinstance(item, dict | list):
            continue
        deepest = max(deepest, depth)
        if deepest > MAX_DEPTH:
            return deepest
        children = item.values() if isinstance(item, dict) else item
        level.extend((child, depth + 1) for child in children)
    return deepest
