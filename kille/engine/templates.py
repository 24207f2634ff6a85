"""String templates with slots, wildcards, alternatives and optional parts (OpenDial syntax).

- ``{X}`` is a slot: it matches any non-empty text and binds it to ``X``;
- ``*`` matches any text (a ``*`` between spaces may also match nothing, spaces included);
- ``(a|b)`` matches one of the alternatives, ``(x)?`` matches ``x`` or nothing;
- other characters, parentheses of ``Ask(A)`` included, match themselves.

Matching ignores case. A full match is anchored at both ends; a partial match (``find``) looks for
occurrences that start and end on word boundaries.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property, lru_cache

from kille.engine.values import Value, balanced, format_value
from kille.errors import TemplateError

_SLOT = re.compile(r"\{([^{}]+)\}")
MAX_LENGTH = 10_000
"""Characters a template may have."""
MAX_SLOTS = 100
"""Slots and wildcards a template may have (each is a group of its regular expression)."""
_DELIMITERS = " \t\n,.;:!?'\"()[]{}"


@dataclass(frozen=True)
class Template:
    """A parsed template. Build it with :func:`template` (cached)."""

    raw: str
    slots: tuple[str, ...]
    underspecified: bool
    _variants: tuple[str, ...] = field(repr=False, compare=False)
    _groups: tuple[str, ...] = field(repr=False, compare=False)

    @cached_property
    def _full(self) -> tuple[re.Pattern[str], ...]:
        return tuple(re.compile(v, re.IGNORECASE | re.DOTALL) for v in self._variants)

    @cached_property
    def _partial(self) -> tuple[re.Pattern[str], ...]:
        delims = re.escape(_DELIMITERS)
        return tuple(
            re.compile(
                rf"(?:^|(?<=[{delims}])|(?=[{delims}]))(?:{v})(?:$|(?=[{delims}])|(?<=[{delims}]))",
                re.IGNORECASE | re.DOTALL,
            )
            for v in self._variants
        )

    def match(self, text: str) -> dict[str, str] | None:
        """Bindings of a full, case-insensitive match of ``text``, or None."""
        text = text.strip()
        if not self.underspecified:
            return {} if text.lower() == self.raw.lower() else None
        fallback = None
        for pattern in self._full:
            found = pattern.fullmatch(text)
            if found is None:
                return None
            if not self._groups:  # alternatives, optional parts, wildcards: nothing to bind
                return {}
            bindings = self._bindings(found)
            if all(balanced(value) for value in bindings.values()):
                return bindings
            fallback = fallback or bindings
        return fallback

    def find(self, text: str) -> list[dict[str, str]]:
        """Bindings of every word-delimited occurrence of the template in ``text``."""
        text = text.strip()
        fallback: list[dict[str, str]] = []
        for pattern in self._partial:
            results = [self._bindings(found) for found in pattern.finditer(text)]
            if not results or all(balanced(v) for result in results for v in result.values()):
                return results
            fallback = fallback or results
        return fallback

    @cached_property
    def required_slots(self) -> frozenset[str]:
        """The slots with an occurrence outside optional parts and alternatives: the text a
        match gives one of them is in every match."""
        groups = [(i, _group_kind(self.raw, i)) for i, c in enumerate(self.raw) if c == "("]
        spans = [(start, end) for start, (kind, end) in groups if kind != "literal"]
        return frozenset(
            found.group(1)
            for found in _SLOT.finditer(self.raw)
            if not any(start < found.start() < end for start, end in spans)
        )

    @cached_property
    def _slot_order(self) -> tuple[str, ...]:
        return tuple(_slot_order(self.raw))

    @cached_property
    def _pieces(self) -> tuple[tuple[str, str | None], ...]:
        """The raw text as (literal text, slot name or None) pieces, for :meth:`fill`."""
        pieces: list[tuple[str, str | None]] = []
        start = 0
        for found in _SLOT.finditer(self.raw):
            pieces.append((self.raw[start : found.start()], found.group(1)))
            start = found.end()
        pieces.append((self.raw[start:], None))
        return tuple(pieces)

    def _bindings(self, found: re.Match[str]) -> dict[str, str]:
        bindings: dict[str, str] = {}
        for group, slot in zip(self._groups, self._slot_order, strict=True):
            value = found.group(group)
            if value is not None and slot not in bindings:
                bindings[slot] = value.strip()
        return bindings

    def fill(self, bindings: Mapping[str, Value]) -> str:
        """The raw string with each bound slot replaced by its value (unbound slots stay; a slot
        bound to None reads ``None``, as in OpenDial)."""
        if not self.slots:
            return self.raw
        parts: list[str] = []
        for text, name in self._pieces:
            parts.append(text)
            if name is not None:
                parts.append(format_value(bindings[name]) if name in bindings else f"{{{name}}}")
        return "".join(parts)

    def is_filled_by(self, bindings: Mapping[str, Value]) -> bool:
        """Whether every slot has a (non-None) binding."""
        return all(bindings.get(slot) is not None for slot in self.slots)

    def __str__(self) -> str:
        return self.raw


def _slot_order(raw: str) -> list[str]:
    return [found.group(1) for found in _SLOT.finditer(raw)]


@lru_cache(maxsize=8192)
def template(raw: str) -> Template:
    """Parse ``raw`` into a :class:`Template`.

    Raises:
        TemplateError: when braces do not balance or the template cannot be compiled.
    """
    raw = raw.strip()
    if len(raw) > MAX_LENGTH:
        raise TemplateError(f"a template of more than {MAX_LENGTH:,} characters")
    if raw.count("{") + raw.count("*") > MAX_SLOTS:
        raise TemplateError(f"a template with more than {MAX_SLOTS} slots and wildcards")
    _check_balance(raw)
    slots = tuple(dict.fromkeys(_slot_order(raw)))
    underspecified = bool(slots) or "*" in raw or _has_complex(raw)
    groups: list[str] = []
    regex = _compile_part(raw, groups) if underspecified else re.escape(raw)
    variants = (regex, regex.replace(">.+)", ">.+?)")) if slots else (regex,)
    result = Template(raw, slots, underspecified, variants, tuple(groups))
    if underspecified:
        try:
            result._full  # noqa: B018 - compile now, so a bad template fails at load time
        except re.error as error:
            raise TemplateError(f"cannot read template '{raw}': {error}") from None
    return result


def _check_balance(raw: str) -> None:
    depth = 0
    for char in raw:
        if char == "{":
            depth += 1
            if depth > 1:
                raise TemplateError(f"nested braces in template '{raw}'")
        elif char == "}":
            depth -= 1
            if depth < 0:
                raise TemplateError(f"unbalanced '}}' in template '{raw}'")
    if depth:
        raise TemplateError(f"unclosed '{{' in template '{raw}'")


def _has_complex(raw: str) -> bool:
    return any(_group_kind(raw, i)[0] != "literal" for i, c in enumerate(raw) if c == "(")


def _closing(raw: str, start: int) -> int:
    depth = 0
    for index in range(start, len(raw)):
        if raw[index] == "(":
            depth += 1
        elif raw[index] == ")":
            depth -= 1
            if depth == 0:
                return index
    return -1


def _group_kind(raw: str, start: int) -> tuple[str, int]:
    """Whether the parenthesis at ``start`` opens alternatives, an optional part or a literal."""
    end = _closing(raw, start)
    if end < 0:
        return "literal", -1
    inner = raw[start + 1 : end]
    if end + 1 < len(raw) and raw[end + 1] == "?":
        return "optional", end
    if "|" in _top_level_text(inner):
        return "alternatives", end
    return "literal", end


def _top_level_text(inner: str) -> str:
    depth = 0
    kept = []
    for char in inner:
        if char == "(":
            depth += 1
        elif char == ")":
            depth -= 1
        elif depth == 0:
            kept.append(char)
    return "".join(kept)


def _compile_part(raw: str, groups: list[str]) -> str:
    out: list[str] = []
    index = 0
    while index < len(raw):
        char = raw[index]
        if char == "{":
            close = raw.index("}", index)
            name = f"s{len(groups)}"
            groups.append(name)
            out.append(f"(?P<{name}>.+)")
            index = close + 1
        elif char == "*":
            out.append(_star(raw, index, out))
            index += 2 if _spaced_after(raw, index) and index == 0 else 1
        elif char == "(":
            kind, end = _group_kind(raw, index)
            if kind == "literal":
                out.append(re.escape(char))
                index += 1
                continue
            inner = raw[index + 1 : end]
            alternatives = "|".join(
                _compile_part(part, groups) for part in _split_alternatives(inner)
            )
            if kind == "optional":
                index = _optional(raw, index, end, alternatives, out)
            else:
                out.append(f"(?:{alternatives})")
                index = end + 1
        elif char == "|":
            out.append(r"\|")
            index += 1
        else:
            out.append(re.escape(char))
            index += 1
    return "".join(out)


def _spaced_after(raw: str, index: int) -> bool:
    return index + 1 < len(raw) and raw[index + 1] == " "


def _star(raw: str, index: int, out: list[str]) -> str:
    spaced_before = index > 0 and raw[index - 1] == " "
    if index == 0 and _spaced_after(raw, index):
        return "(?:.+ |)"
    if spaced_before and _spaced_after(raw, index):
        out.pop()  # as OpenDial: the space before the star goes, "a * b" matches "an b"
        return "(?:.+|)"
    if spaced_before and index == len(raw) - 1:
        out.pop()
        return "(?: .+|)"
    return "(?:.*)"


def _optional(raw: str, start: int, end: int, alternatives: str, out: list[str]) -> int:
    after = end + 2
    if after < len(raw) and raw[after] == " ":
        out.append(f"(?:(?:{alternatives}) )?")
        return after + 1
    if after >= len(raw) and start > 0 and raw[start - 1] == " ":
        out.pop()
        out.append(f"(?: (?:{alternatives}))?")
        return after
    out.append(f"(?:{alternatives})?")
    return after


def _split_alternatives(inner: str) -> list[str]:
    parts: list[str] = []
    current: list[str] = []
    depth = 0
    for char in inner:
        if char == "(":
            depth += 1
        elif char == ")":
            depth -= 1
        if char == "|" and depth == 0:
            parts.append("".join(current))
            current = []
        else:
            current.append(char)
    parts.append("".join(current))
    return parts
