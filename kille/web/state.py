"""What was learned, summarised for the page: categories with their reliability, relation
examples (the information state's summaries are :mod:`kille.engine.summary`'s)."""

from __future__ import annotations

from typing import Any

from kille.errors import PerceptionError
from kille.perception.perceiver import Perception


def categories(perception: Perception) -> list[dict[str, Any]]:
    """Every learned category: instances, leave-one-out accuracy and margin."""
    rows = []
    for label in perception.memory.labels:
        try:
            reliability = perception.reliability(label)
        except PerceptionError:  # forgotten meanwhile
            continue
        rows.append(
            {
                "label": label,
                "instances": reliability.instances,
                "accuracy": round(reliability.accuracy, 3),
                "margin": round(reliability.margin, 3),
            }
        )
    return rows


def relations(perception: Perception) -> list[dict[str, Any]]:
    """The relation examples: description and offset (x across, z away from the camera)."""
    return [
        {"description": e.description, "offset": [round(float(c), 4) for c in e.offset]}
        for e in perception.relations.examples_
    ]
