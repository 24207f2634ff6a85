"""The second paper's experiment: language-steered attention vs. one search over all objects.

Procedural (seeded) synthetic table-top scenes of 5, 10 and 20 objects; in each scene five objects
get a uniquely identifying description ("Do you see the tall red object on the left?"), chosen
from what perception itself measures; each description is grounded in 10 frames (10 repetitions,
other sensor noise each) with attention (saliency-seeded clustering, most salient first) and
without (clusters in row order from the top, checked in random order). The time to identify the
target is the CPU time of the search until the target is judged (`SearchToken.seconds`; the
support plane, shared by all searches of a frame, is not counted). ``benchmarks/attention.py``
prints the figures; ``kille eval attention`` writes them as a report.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from kille.agent.grounding import Grounder
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene import bundled_scene_path
from kille.backends.synthetic.scene_reader import parse_scene
from kille.evaluation.progress import Progress
from kille.evaluation.reporting import Cell, Report, bar_chart, write_csv
from kille.frame import RGBDFrame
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


HARD_SECTIONS = ("sensor", "lights")
"""What the hard world lends an attention scene: its sensor faults (Kinect v1 projector shadows
and edge holes, auto-exposure and white-balance drift, colour noise) and its light (highlights,
shadows cast on the table). Its objects are the attention scene's own, of one colour each, so
that colour words can single them out."""


def scene_document(count: int, seed: int, world: str = "easy") -> dict[str, Any]:
    """A scene of ``count`` objects on a jittered grid over the table (docs/scenes.md format),
    with the sensor and light of the hard world's scene when ``world`` is ``hard``."""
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
    document: dict[str, Any] = {"version": 1, "seed": seed, "objects": objects}
    if world == "hard":
        hard = yaml.safe_load(bundled_scene_path("tabletop-hard").read_text(encoding="utf-8"))
        document.update({section: hard[section] for section in HARD_SECTIONS})
    return document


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


def prepare_shared(frame: RGBDFrame, target: Target) -> None:
    """Compute, untimed, what every search of ``frame`` shares and kille keeps per frame (the
    light estimate of the colour words): as the support plane, which each search measures
    apart, it is not the search's own work, and the first search timed would pay it alone."""
    Grounder(SearchManager(attention=True)).ground(target.utterance, frame)


@dataclass
class Trials:
    """Times of one scene size: [scene][target] → list of seconds per mode."""

    attention: list[list[list[float]]]
    plain: list[list[list[float]]]
    misses: int = 0
    first: dict[bool, int] = field(default_factory=lambda: {True: 0, False: 0})


def run_size(
    count: int,
    repetitions: int,
    first_seed: int,
    scenes: int = SCENES,
    on_scene: Callable[[], None] | None = None,
    world: str = "easy",
) -> tuple[Trials, list[list[Target]]]:
    """All trials of one scene size (``on_scene`` is called after each scene)."""
    trials = Trials([], [])
    described: list[list[Target]] = []
    seed = first_seed
    while len(described) < scenes:
        seed += 1
        document = scene_document(count, seed, world)
        frames = frames_of(document, repetitions)
        targets = unique_targets(frames)[:TARGETS]
        if len(targets) < TARGETS:
            continue
        described.append(targets)
        trials.attention.append([])
        trials.plain.append([])
        for frame in frames:
            prepare_shared(frame, targets[0])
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
        if on_scene is not None:
            on_scene()
    return trials, described


# ---------------------------------------------------------------------------- report

SIZES = (5, 10, 20)
"""Objects per scene (the paper: 5)."""
REPETITIONS = 10
"""Frames each description is grounded in (the paper: 10 runs)."""
PAPER_RATIO = 2.0
"""The paper: without attention, detection took "roughly twice" as long (5 objects)."""


@dataclass(frozen=True)
class AttentionSetting:
    """What an attention run does.

    Attributes:
        seed: Offsets the scene seeds (size × 1000 + seed, as in the benchmark for seed 0).
        sizes: Objects per scene.
        repetitions: Frames per description.
        scenes: Scenes per size.
        world: ``easy``, or ``hard``: the hard world's sensor faults and light
            (:data:`HARD_SECTIONS`).
    """

    seed: int = 0
    sizes: tuple[int, ...] = SIZES
    repetitions: int = REPETITIONS
    scenes: int = SCENES
    world: str = "easy"


def run_attention(
    setting: AttentionSetting, out: Path, progress: Progress | None = None
) -> dict[int, tuple[Trials, list[list[Target]]]]:
    """Run the experiment for every size; write report.md, times.csv and the plots."""
    steps = len(setting.sizes) * setting.scenes
    progress = progress or Progress(steps, "attention", enabled=False)
    out.mkdir(parents=True, exist_ok=True)
    results = {
        count: run_size(
            count,
            setting.repetitions,
            first_seed=count * 1000 + setting.seed,
            scenes=setting.scenes,
            on_scene=progress.advance,
            world=setting.world,
        )
        for count in setting.sizes
    }
    progress.close()
    write_attention_report(setting, results, out)
    return results


def time_rows(results: dict[int, tuple[Trials, list[list[Target]]]]) -> list[list[Cell]]:
    """One row per measured time: size, scene, object, description, attention, seconds."""
    rows: list[list[Cell]] = []
    for count, (trials, described) in results.items():
        for mode, times in ((1, trials.attention), (0, trials.plain)):
            for scene, per_target in enumerate(times):
                for index, seconds in enumerate(per_target):
                    utterance = described[scene][index].utterance
                    rows.extend(
                        [count, scene + 1, f"O{index + 1}", utterance, mode, value]
                        for value in seconds
                    )
    return rows


def mean_ms(values: Sequence[float]) -> tuple[float | None, float | None]:
    """Mean and standard deviation in milliseconds (None, None for no values)."""
    if not values:
        return None, None
    array = np.asarray(values) * 1e3
    return float(array.mean()), float(array.std(ddof=1)) if len(array) > 1 else 0.0


def write_attention_report(
    setting: AttentionSetting, results: dict[int, tuple[Trials, list[list[Target]]]], out: Path
) -> None:
    """report.md, times.csv and one bar chart per size and grouping."""
    write_csv(
        out / "times.csv", ["size", "scene", "object", "utterance", "attention", "seconds"],
        time_rows(results),
    )  # fmt: skip
    report = Report("Language-steered attention: time to identify the referent")
    report.text(
        f"{_world_text(setting.world)}Seed {setting.seed}; {setting.scenes} scenes per size, "
        f"{TARGETS} uniquely described "
        f"objects per scene, each description grounded in {setting.repetitions} frames with and "
        "without attention. Times are the searching thread's CPU time until the target is "
        "judged, in milliseconds (mean ± standard deviation). Raw times: `times.csv`. The "
        "paper (5 objects per scene, its Figure 4): without attention roughly twice as long; "
        "with attention the target is usually the first found, without it the 2.5th on average."
    )
    summary: list[list[Cell]] = []
    for count, (trials, described) in results.items():
        summary.append(_size_section(report, count, trials, described, out))
    report.heading("Summary")
    report.table(
        ["objects", "with attention (ms)", "without (ms)", "ratio", "paper ratio",
         "first with", "first without", "misses"],
        summary,
        digits=2,
    )  # fmt: skip
    report.write(out / "report.md")


def _size_section(
    report: Report, count: int, trials: Trials, described: list[list[Target]], out: Path
) -> list[Cell]:
    report.heading(f"{count} objects per scene")
    groups: dict[str, tuple[list[float], list[float]]] = {}
    for scene, (with_a, without) in enumerate(zip(trials.attention, trials.plain, strict=True)):
        groups[f"scene {scene + 1}"] = (_flat(with_a), _flat(without))
    for index in range(TARGETS):
        groups[f"O{index + 1}"] = (
            [t for scene in trials.attention for t in scene[index]],
            [t for scene in trials.plain for t in scene[index]],
        )
    groups["all"] = (_flat(sum(trials.attention, [])), _flat(sum(trials.plain, [])))
    rows: list[list[Cell]] = []
    for name, (a, b) in groups.items():
        (mean_a, sd_a), (mean_b, sd_b) = mean_ms(a), mean_ms(b)
        ratio = mean_b / mean_a if mean_a and mean_b else None
        rows.append([name, _pm(mean_a, sd_a), _pm(mean_b, sd_b), ratio])
    report.table(["", "with attention (ms)", "without (ms)", "ratio"], rows, digits=2)
    for kind in ("scene", "O"):
        names = [n for n in groups if n.startswith(kind)]
        file_name = f"times_{count}_{'scenes' if kind == 'scene' else 'objects'}.png"
        bar_chart(
            out / file_name,
            names,
            {m: [mean_ms(groups[n][i])[0] or 0.0 for n in names]
             for i, m in enumerate(("with attention", "without"))},
            f"{count} objects: time to identify the target",
            "ms CPU",
            {m: [mean_ms(groups[n][i])[1] or 0.0 for n in names]
             for i, m in enumerate(("with attention", "without"))},
        )  # fmt: skip
        report.image(file_name, f"times per {kind}")
    report.text("Descriptions of scene 1: " + "; ".join(t.utterance for t in described[0]))
    every_a, every_b = groups["all"]
    (mean_a, _), (mean_b, _) = mean_ms(every_a), mean_ms(every_b)
    first_a = trials.first[True] / max(len(every_a), 1)
    first_b = trials.first[False] / max(len(every_b), 1)
    ratio = mean_b / mean_a if mean_a and mean_b else None
    paper = PAPER_RATIO if count == 5 else None
    return [count, mean_a, mean_b, ratio, paper, first_a, first_b, trials.misses]


def _flat(nested: Sequence[Sequence[float]]) -> list[float]:
    return [value for inner in nested for value in inner]


def _pm(mean: float | None, spread: float | None) -> str:
    return "–" if mean is None else f"{mean:.2f} ± {spread or 0.0:.2f}"


def _world_text(world: str) -> str:
    if world != "hard":
        return ""
    return (
        "World: the hard world's sensor and light (scene `tabletop-hard`'s `sensor` and "
        "`lights`: Kinect v1 projector shadows and holes at depth edges, auto-exposure and "
        "white-balance drift, colour noise, specular highlights and shadows cast on the table) "
        "over the attention scenes' plain-coloured objects. "
    )
