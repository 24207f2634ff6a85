"""Values of state variables, parsed and written as in domain files.

A value is a string, a number (float), a boolean, ``None`` (the empty value), a set of values
(``frozenset``, written ``[a, b]``) or a vector of numbers (``tuple[float, ...]``, the samples of a
Dirichlet parameter). Strings are kept as written; numbers written as integers print as integers.
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from typing import TypeAlias

Value: TypeAlias = "str | float | bool | None | frozenset[Value] | tuple[float, ...]"

_TRUE = {"true"}
_FALSE = {"false"}


_NUMBER = r"[-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?"
_ARRAY = re.compile(rf"^\[(?:{_NUMBER},\s*)*{_NUMBER}\]$")


def parse_value(text: object) -> Value:
    """Read a value as written in a domain file: ``None``, ``true``, ``0.5``, ``[a, b]``, text."""
    if text is None or isinstance(text, bool | frozenset | tuple):
        return text
    if isinstance(text, int | float):
        return float(text)
    if isinstance(text, list | set):
        return frozenset(parse_value(item) for item in text)
    return _parse_text(str(text))


@lru_cache(maxsize=65536)
def _parse_text(text: str) -> Value:
    """A written value (values are immutable: one parse serves every reading)."""
    raw = text.strip()
    if raw in ("None", "none", ""):
        return None
    lowered = raw.lower()
    if lowered in _TRUE:
        return True
    if lowered in _FALSE:
        return False
    number = _parse_number(raw)
    if number is not None:
        return number
    if _ARRAY.match(raw):  # a list of numbers is a vector, in order (OpenDial's ArrayVal)
        return tuple(float(part) for part in raw[1:-1].split(","))
    if raw.startswith("[") and raw.endswith("]") and balanced(raw[1:-1]):
        inner = raw[1:-1].strip()
        if not inner:
            return frozenset()
        return frozenset(parse_value(part) for part in split_top_level(inner, ","))
    return raw


def _parse_number(raw: str) -> float | None:
    if not raw or raw[0] not in "+-.0123456789":
        return None
    try:
        number = float(raw)
    except ValueError:
        return None
    return number if math.isfinite(number) else None


def balanced(text: str) -> bool:
    """Whether parentheses and brackets in ``text`` open and close in order."""
    if "(" not in text and ")" not in text and "[" not in text and "]" not in text:
        return True
    depth = 0
    for char in text:
        if char in "([":
            depth += 1
        elif char in ")]":
            depth -= 1
            if depth < 0:
                return False
    return depth == 0


def split_top_level(text: str, separator: str) -> list[str]:
    """Split ``text`` on ``separator`` outside parentheses and brackets, stripping the parts."""
    parts: list[str] = []
    depth = 0
    current: list[str] = []
    for char in text:
        if char in "([{":
            depth += 1
        elif char in ")]}":
            depth -= 1
        if char == separator and depth == 0:
            parts.append("".join(current).strip())
            current = []
        else:
            current.append(char)
    parts.append("".join(current).strip())
    return parts


def format_value(value: Value) -> str:
    """Write a value as in domain files (sets sorted, so the text is deterministic)."""
    if isinstance(value, str):
        return value
    if value is None:
        return "None"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float | int):
        return format_number(float(value))
    if isinstance(value, frozenset):
        return "[" + ", ".join(sorted(format_value(item) for item in value)) + "]"
    if isinstance(value, tuple):
        return "[" + ",".join(format_number(item) for item in value) + "]"
    return str(value)


def format_number(number: float) -> str:
    """Integers without a decimal point, other numbers in their shortest exact form."""
    if number.is_integer() and abs(number) < 1e15:
        return str(int(number))
    return repr(number)


def sort_key(value: Value) -> tuple[int, str]:
    """A total order over values, independent of hashing (None first)."""
    return (0, "") if value is None else (1, format_value(value))


def as_number(value: Value) -> float | None:
    """The value as a float when it is (or is written as) a number, else None."""
    if isinstance(value, bool) or value is None:
        return None
    if isinstance(value, float | int):
        return float(value)
    if isinstance(value, str):
        return _parse_number(value.strip())
    return None
