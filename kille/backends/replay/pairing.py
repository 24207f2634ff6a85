"""Pairing colour and depth frames by timestamp, as TUM's ``associate.py`` does."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

TUM_MAX_DIFFERENCE = 0.02
"""Colour and depth further apart than this (seconds) are not paired."""


def pair_by_time(
    colour: Sequence[float], depth: Sequence[float], max_difference: float = TUM_MAX_DIFFERENCE
) -> list[tuple[int, int]]:
    """Pairs (colour index, depth index) of nearest timestamps, each frame used at most once.

    Candidates are each colour frame's nearest depth frames within ``max_difference``; the closest
    candidates are taken first. The pairs come back in colour order.
    """
    if not colour or not depth:
        return []
    depth_times = np.asarray(depth, dtype=np.float64)
    order = np.argsort(depth_times, kind="stable")
    sorted_times = depth_times[order]
    candidates: list[tuple[float, int, int]] = []
    for index, stamp in enumerate(colour):
        position = int(np.searchsorted(sorted_times, stamp))
        for neighbour in (position - 1, position, position + 1):
            if 0 <= neighbour < len(sorted_times):
                difference = abs(float(sorted_times[neighbour]) - stamp)
                if difference <= max_difference:
                    candidates.append((difference, index, int(order[neighbour])))
    used_colour: set[int] = set()
    used_depth: set[int] = set()
    pairs: list[tuple[int, int]] = []
    for _, colour_index, depth_index in sorted(candidates):
        if colour_index not in used_colour and depth_index not in used_depth:
            used_colour.add(colour_index)
            used_depth.add(depth_index)
            pairs.append((colour_index, depth_index))
    return sorted(pairs)
