"""Language-steered attention vs. one search over all objects (Schlangen et al.'s experiment).

Procedural (seeded) synthetic table-top scenes of 5, 10 and 20 objects; in each scene five objects
get a uniquely identifying description ("Do you see the tall red object on the left?"), chosen
from what perception itself measures; each description is grounded in 10 frames (10 repetitions,
other sensor noise each) with attention (saliency-seeded clustering, most salient first) and
without (clusters in row order from the top, checked in random order). The time to identify the
target is the CPU time of the search until the target is judged (`SearchToken.seconds`; the
support plane, shared by all searches of a frame, is not counted). Printed: mean and standard
deviation per scene and per object (O1..O5 across scenes), and the ratio without / with.

Usage: .venv/bin/python benchmarks/attention.py [--sizes 5 10 20] [--repetitions 10]
"""

from __future__ import annotations

import argparse
import itertools
import statistics
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import yaml

from kille.backends.frame import RGBDFrame
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.grounding import Grounder
from kille.perception.visual_search import SearchManager

SCENES = 5
TARGETS = 5
COLOURS = {
    "red": (200, 35, 30),
    "green": (45, 150, 60),
    "blue": (40, 70, 170),
    "yellow": (230, 205, 55),
    "white": (235, 235, 230),
    "black": (30, 30, 32),
    "orange": (235, 125, 35),
    "purple": (130, 60, 150),
}
DESCRIPTION_WORDS = (*COLOURS, "tall", "short", "left", "right")
LOCATION_WORDS = {"left": "on the left", "right": "on the right"}


@dataclass(frozen=True)
class Target:
    """One object of a scene and the words that single it out."""

    label: str
    words: tuple[str, ...]

    @property
    def utterance(self) -> str:
        """The question the tutor asks about it."""
        adjectives = sorted(
            (w for w in self.words if w not in LOCATION_WORDS),
            key=lambda word: word not in ("tall", "short"),  # "tall red", not "red tall"
        )
        places = [LOCATION_WORDS[w] for w in self.words if w in LOCATION_WORDS]
        return " ".join(["Do you see the", *adjectives, "object", *places]) + "?"


def scene_document(count: int, seed: int) -> dict[str, Any]:
    """A scene of ``count`` objects on a jittered grid over the table (docs/scenes.md format)."""
    rng = np.random.default_rng(seed)
    columns = 5 if count > 10 else 4
    rows = -(-count // columns)
    cells = rng.permutation(columns * rows)[:count]
    objects = []
    for index, cell in enumerate(cells):
        row, column = divmod(int(cell), columns)
        colour = list(COLOURS.values())[int(rng.integers(len(COLOURS)))]
        tall = bool(rng.random() < 0.4)
        height = float(rng.uniform(0.17, 0.25) if tall else rng.uniform(0.04, 0.08))
        width = float(rng.uniform(0.05, 0.08))
        x = -0.5 + (column + 0.5 + rng.uniform(-0.2, 0.2)) * 1.0 / columns
        y = 1.2 + (row + 0.5 + rng.uniform(-0.2, 0.2)) * 0.6 / rows
        objects.append(
            {
                "id": f"o{index + 1}",
                "category": "thing",
                "shape": "cylinder" if rng.random() < 0.5 else "box",
                "size": [width, width, height],
                "colour": list(colour),
                "texture": {"style": "plain", "seed": index},
                "place": {"x": round(x, 3), "y": round(y, 3), "yaw": float(rng.uniform(0, 90))},
            }
        )
    return {"version": 1, "seed": seed, "objects": objects}


def frames_of(document: dict[str, Any], count: int) -> list[RGBDFrame]:
    """``count`` frames of the scene (the sensor noise differs from frame to frame)."""
    with SyntheticBackend(parse_scene(yaml.safe_dump(document))) as backend:
        return [backend.read() for _ in range(count)]


def satisfying(frame: RGBDFrame) -> dict[str, set[str]]:
    """Word → labels of the objects perception judges to satisfy it in the frame."""
    manager = SearchManager(attention=False)
    searches = {word: manager.start_search() for word in DESCRIPTION_WORDS}
    for word, search in searches.items():
        manager.add_constraint(search, word)
    manager.process(frame)
    return {
        word: {str(t.label) for t in manager.tokens(search) if t.label is not None}
        for word, search in searches.items()
    }


def unique_targets(frames: Sequence[RGBDFrame]) -> list[Target]:
    """Objects with a shortest description that picks out only them in every frame."""
    judgements = [satisfying(frame) for frame in frames[:3]]
    labels = sorted(set().union(*judgements[0].values()), key=lambda label: int(label[1:]))
    targets = []
    for label in labels:
        for size in (1, 2, 3):
            words = next(
                (
                    combination
                    for combination in itertools.combinations(DESCRIPTION_WORDS, size)
                    if all(_picks_out(j, combination) == {label} for j in judgements)
                ),
                None,
            )
            if words is not None:
                targets.append(Target(label, words))
                break
    return targets


def _picks_out(judgement: dict[str, set[str]], words: Sequence[str]) -> set[str]:
    found = set.intersection(*(judgement[word] for word in words))
    return found


def time_to_target(
    target: Target, frame: RGBDFrame, attention: bool, seed: int
) -> tuple[float, int] | None:
    """CPU seconds until the search judged the target, and its position in the judging order
    (None if it was not identified)."""
    grounder = Grounder(SearchManager(attention=attention, random_state=seed))
    result = grounder.ground(target.utterance, frame)
    found = [(t.seconds, t.order) for t in result.tokens if t.label == target.label]
    return found[0] if found else None


@dataclass
class Trials:
    """Times of one scene size: [scene][target] → list of seconds per mode."""

    attention: list[list[list[float]]]
    plain: list[list[list[float]]]
    misses: int = 0
    first: dict[bool, int] = field(default_factory=lambda: {True: 0, False: 0})


def run_size(count: int, repetitions: int, first_seed: int) -> tuple[Trials, list[list[Target]]]:
    """All trials of one scene size."""
    trials = Trials([], [])
    described: list[list[Target]] = []
    seed = first_seed
    while len(described) < SCENES:
        seed += 1
        document = scene_document(count, seed)
        frames = frames_of(document, repetitions)
        targets = unique_targets(frames)[:TARGETS]
        if len(targets) < TARGETS:
            continue
        described.append(targets)
        trials.attention.append([])
        trials.plain.append([])
        for target in targets:
            times: dict[bool, list[float]] = {True: [], False: []}
            for repetition, frame in enumerate(frames):
                for attention in (True, False):
                    found = time_to_target(target, frame, attention, seed * 100 + repetition)
                    if found is None:
                        trials.misses += 1
                        continue
                    times[attention].append(found[0])
                    trials.first[attention] += found[1] == 1
            trials.attention[-1].append(times[True])
            trials.plain[-1].append(times[False])
    return trials, described


def _stats(values: Sequence[float]) -> str:
    if not values:
        return "      -          "
    spread = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{statistics.mean(values) * 1e3:7.1f} ± {spread * 1e3:5.1f}"


def report(count: int, trials: Trials, described: list[list[Target]]) -> float:
    """Print the tables of one scene size; return the overall ratio without / with attention."""
    print(f"\n== {count} objects per scene: {SCENES} scenes x {TARGETS} targets (ms CPU) ==")
    print(f"{'':10} {'with attention':>17} {'without':>17} {'ratio':>6}")
    for index, (with_a, without) in enumerate(zip(trials.attention, trials.plain, strict=True)):
        a = [t for times in with_a for t in times]
        b = [t for times in without for t in times]
        print(f"scene {index + 1:<4} {_stats(a):>17} {_stats(b):>17} {_ratio(a, b):>6}")
    for target_index in range(TARGETS):
        a = [t for scene in trials.attention for t in scene[target_index]]
        b = [t for scene in trials.plain for t in scene[target_index]]
        print(f"object O{target_index + 1:<2} {_stats(a):>17} {_stats(b):>17} {_ratio(a, b):>6}")
    every_a = [t for scene in trials.attention for times in scene for t in times]
    every_b = [t for scene in trials.plain for times in scene for t in times]
    ratio = statistics.mean(every_b) / statistics.mean(every_a)
    print(f"{'all':10} {_stats(every_a):>17} {_stats(every_b):>17} {ratio:6.2f}")
    total = len(every_a) + len(every_b)
    print(f"misses (target not identified): {trials.misses} of {total + trials.misses}")
    print(
        f"target judged first: with attention {trials.first[True] / len(every_a):.0%},"
        f" without {trials.first[False] / len(every_b):.0%}"
    )
    print("descriptions: " + "; ".join(t.utterance for t in described[0]) + " ...")
    return ratio


def _ratio(with_attention: Sequence[float], without: Sequence[float]) -> str:
    if not with_attention or not without:
        return "-"
    return f"{statistics.mean(without) / statistics.mean(with_attention):.2f}"


def main(argv: Sequence[str] | None = None) -> None:
    """Run the experiment for each scene size and print the ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[5, 10, 20])
    parser.add_argument("--repetitions", type=int, default=10)
    args = parser.parse_args(argv)
    ratios = {}
    for count in args.sizes:
        trials, described = run_size(count, args.repetitions, first_seed=count * 1000)
        ratios[count] = report(count, trials, described)
    print(
        "\nratio without / with attention: "
        + ", ".join(f"{count} objects {ratio:.2f}" for count, ratio in ratios.items())
    )


if __name__ == "__main__":
    main()
