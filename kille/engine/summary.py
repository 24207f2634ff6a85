"""The information state summarised for a viewer: per variable, bars or a histogram.

A variable's distribution becomes at most :data:`TOP_VALUES` bars (the rest summed as "other");
a continuous or sampled distribution (a density, or many numeric values) becomes its mean,
standard deviation, range and a histogram, never its samples. The web page draws these, and
the distributed dialogue node publishes them after every turn.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kille.engine.state import Marginal
from kille.engine.system import DialogueSystem
from kille.engine.values import format_value

TOP_VALUES = 6
"""Bars shown per variable."""
HISTOGRAM_BINS = 12
SAMPLED = 12
"""A numeric variable with more distinct values than this is summarised as sampled."""


def variables(system: DialogueSystem) -> list[dict[str, Any]]:
    """Every variable of the state, summarised."""
    return [summarise(name, system.query(name)) for name in system.variables()]


def summarise(name: str, marginal: Marginal) -> dict[str, Any]:
    """One variable: ``{"name", "kind": "categorical", "values": [[text, p], ...]}`` or
    ``{"name", "kind": "continuous", "mean", "sd", "min", "max", "histogram", "describe"}``."""
    items = marginal.items()
    numeric = [(float(v), p) for v, p in items if isinstance(v, int | float)]
    if marginal.density is not None or (len(numeric) > SAMPLED and len(numeric) == len(items)):
        return _continuous(name, marginal, numeric)
    shown = [[format_value(value), round(p, 4)] for value, p in items[:TOP_VALUES]]
    rest = sum(p for _, p in items[TOP_VALUES:])
    if rest > 0:
        shown.append([f"other ({len(items) - TOP_VALUES})", round(rest, 4)])
    return {"name": name, "kind": "categorical", "values": shown or [["None", 1.0]]}


def _continuous(
    name: str, marginal: Marginal, numeric: list[tuple[float, float]]
) -> dict[str, Any]:
    summary: dict[str, Any] = {"name": name, "kind": "continuous"}
    if marginal.density is not None:
        summary["describe"] = marginal.density.describe()
    if numeric:
        values = np.asarray([v for v, _ in numeric])
        weights = np.asarray([p for _, p in numeric])
        weights = weights / weights.sum()
        mean = float(weights @ values)
        counts, edges = np.histogram(values, bins=HISTOGRAM_BINS, weights=weights)
        summary |= {
            "mean": mean,
            "sd": float(np.sqrt(weights @ (values - mean) ** 2)),
            "min": float(values.min()),
            "max": float(values.max()),
            "samples": len(numeric),
            "histogram": [
                [float(e), round(float(c), 4)] for e, c in zip(edges[:-1], counts, strict=True)
            ],
        }
    else:
        expected = marginal.mean()
        summary["mean"] = expected if isinstance(expected, float) else None
    return summary


def most_likely(system: DialogueSystem, name: str) -> tuple[str | None, float | None]:
    """The most likely value of a variable, as text, with its probability ((None, None) when
    the variable is empty or None is likeliest)."""
    items = system.query(name).items()
    if not items or items[0][0] is None:
        return None, None
    return format_value(items[0][0]), round(items[0][1], 4)
