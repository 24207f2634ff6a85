"""Engine settings, read and checked once from the domain's and the caller's mappings."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from kille.engine.domain import SETTINGS_DEFAULTS
from kille.errors import DomainError


@dataclass(frozen=True)
class EngineSettings:
    """Typed engine settings; ``extra`` keeps settings the engine does not use itself."""

    user: str
    system: str
    none_prob: float
    prune_threshold: float
    horizon: int
    discount: float
    sample_count: int
    max_table_size: int
    seed: int
    max_updates: int
    grounding_cases: str
    extra: Mapping[str, object]

    @classmethod
    def from_mappings(cls, *mappings: Mapping[str, object] | None) -> EngineSettings:
        """Merge mappings (later ones win) over the defaults and check each known setting.

        Raises:
            DomainError: a known setting has a value of the wrong type or range.
        """
        merged: dict[str, object] = dict(SETTINGS_DEFAULTS)
        for mapping in mappings:
            merged.update(mapping or {})
        known = {
            "user": _text(merged, "user"),
            "system": _text(merged, "system"),
            "none_prob": _number(merged, "none_prob", 0.0, 1.0),
            "prune_threshold": _number(merged, "prune_threshold", 0.0, 1.0),
            "horizon": int(_number(merged, "horizon", 1, 10, integer=True)),
            "discount": _number(merged, "discount", 0.0, 1.0),
            "sample_count": int(_number(merged, "sample_count", 10, 1e7, integer=True)),
            "max_table_size": int(_number(merged, "max_table_size", 10, 1e8, integer=True)),
            "seed": int(_number(merged, "seed", 0, 2**63, integer=True)),
            "max_updates": int(_number(merged, "max_updates", 1, 1e6, integer=True)),
            "grounding_cases": _choice(merged, "grounding_cases", GROUNDING_CASES),
        }
        extra = {k: v for k, v in merged.items() if k not in known}
        return cls(**known, extra=MappingProxyType(extra))  # type: ignore[arg-type]


GROUNDING_CASES = ("first", "all")
"""Which cases' groundings a rule's output enumerates: those of its first case that holds
(kille's default), or those of all its cases, each taking the first case it satisfies
(OpenDial's ``Rule.getOutput``; OpenDial XML domains read with it)."""


def _choice(merged: Mapping[str, object], key: str, choices: tuple[str, ...]) -> str:
    value = merged[key]
    if value not in choices:
        names = " or ".join(repr(c) for c in choices)
        raise DomainError(f"setting '{key}' must be {names}, not {value!r}")
    return str(value)


def _text(merged: Mapping[str, object], key: str) -> str:
    value = merged[key]
    if not isinstance(value, str) or not value.strip():
        raise DomainError(f"setting '{key}' must be a variable name, not {value!r}")
    return value.strip()


def _number(
    merged: Mapping[str, object], key: str, low: float, high: float, integer: bool = False
) -> float:
    value = merged[key]
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise DomainError(f"setting '{key}' must be a number, not {value!r}") from None
    if not low <= number <= high or (integer and not number.is_integer()):
        kind = "a whole number" if integer else "a number"
        raise DomainError(f"setting '{key}' must be {kind} from {low:g} to {high:g}, not {value!r}")
    return number
