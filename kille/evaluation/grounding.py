"""``kille eval grounding``: referring expressions grounded against the scene author's answers.

Two parts (docs/evaluation.md):

- **the paper's experiment** (Schlangen et al.): 5 scenes of 5 objects, five utterances each
  singling out a different object by colour, height and location ("Do you see the tall green
  object on the right?"), each grounded in 10 frames under lighting drawn afresh;
- **the generated suite**: seeded scenes of 0–20 objects (:mod:`kille.evaluation.grounding_scenes`)
  and expressions from a grammar over colour, size, height, location, the relations, the table,
  the determiners and the papers' questions and instructions
  (:mod:`kille.evaluation.grounding_cases`).

Every expected answer comes from the scene definition. A case is right when the reply does what
the determiner asks: the one referent, any of the set, all of it, nothing, or — for "the" with
several candidates — asking which instead of picking one.
"""

from __future__ import annotations

import math
import time
import traceback
from collections import Counter, defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
import yaml

from kille.agent.agent import RULES
from kille.agent.grounding import Grounder, GroundingResult, rules_reply
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene_reader import parse_scene
from kille.evaluation.grounding_cases import (
    KINDS,
    Case,
    Description,
    View,
    fitting,
    generate_cases,
    indefinite,
    quota_cases,
)
from kille.evaluation.grounding_scenes import GeneratedScene, generate_scene, light_temperature
from kille.evaluation.progress import Progress
from kille.evaluation.reporting import Cell, Report, write_csv
from kille.evaluation.unknown import UnknownResults, run_unknown
from kille.frame import RGBDFrame
from kille.parser.incremental import IncrementalParser
from kille.perception.visual_search import SearchManager

SCENES = 12
EXPRESSIONS = 12
PAPER_SCENES = 5
PAPER_TARGETS = 5
REPETITIONS = 10
PICTURES = 40
"""Failure pictures written at most."""
KIND_QUOTA = 0.5
"""Cases of each kind of expression per scene a run keeps up with (30 in 60 scenes), topping up
the grammar's draws with cases of the kinds that fall behind (:func:`quota_cases`)."""
UNKNOWN_SCANS = 3
TARGET_OVERALL, TARGET_KIND, TARGET_REFUSED = 0.95, 0.90, 0.90
PAPER_SUCCESS = 1.0
"""The paper reports no missed target: its times average over every run."""


@dataclass(frozen=True)
class GroundingSetting:
    """What a grounding run does.

    Attributes:
        seed: Seed of the generated suite's scenes and expressions.
        scenes: Generated scenes.
        expressions: Expressions per generated scene.
        paper_scenes: Scenes of the paper's experiment (0: skip it).
        repetitions: Frames per utterance in the paper's experiment.
        unknown_scans: Scans per observation in the unknown-objects part (0: skip it).
    """

    seed: int = 0
    scenes: int = SCENES
    expressions: int = EXPRESSIONS
    paper_scenes: int = PAPER_SCENES
    repetitions: int = REPETITIONS
    unknown_scans: int = UNKNOWN_SCANS


@dataclass(frozen=True)
class Outcome:
    """One grounded case: what was expected, what came back, how long it took (the reply is the
    dialogue rules' wording, kept for failures only)."""

    case: Case
    got: str
    chosen: tuple[str, ...]
    reply: str
    correct: bool
    seconds: float
    error: str = ""


@dataclass
class Results:
    """Everything a run measured."""

    generated: list[Outcome] = field(default_factory=list)
    paper: list[Outcome] = field(default_factory=list)
    properties: dict[str, tuple[str, ...]] = field(default_factory=dict)
    unknown: UnknownResults | None = None


def render(scene: GeneratedScene) -> SyntheticBackend:
    """The scene's synthetic backend (the caller closes it)."""
    return SyntheticBackend(parse_scene(yaml.safe_dump(scene.document, sort_keys=False)))


def view_of(scene: GeneratedScene, frame: RGBDFrame) -> View:
    """Visible pixels, share in view and horizontal image position of each object, from the
    renderer's masks and the objects' sizes (the share is against the area the object would
    cover unoccluded at its distance: its front face and a third of its top)."""
    masks = frame.ground_truth.get("masks", {})
    centres = frame.ground_truth.get("centres", {})
    assert isinstance(masks, dict) and isinstance(centres, dict)
    pixels, visible, across = {}, {}, {}
    width = frame.shape[1]
    focal = frame.intrinsics.fx
    for item in scene.objects:
        mask = masks.get(item.id)
        columns = np.nonzero(mask)[1] if mask is not None else np.zeros(0, dtype=np.intp)
        pixels[item.id] = int(columns.size)
        across[item.id] = float(columns.mean() / max(width - 1, 1)) if columns.size else 0.5
        depth = float(centres[item.id][2]) if item.id in centres else 1.5
        w, d, h = item.size
        if item.shape in ("cylinder", "sphere"):
            w, d = 0.8 * w, 0.8 * d
        unoccluded = (focal / depth) ** 2 * w * (h + d / 3.0)
        visible[item.id] = min(columns.size / unoccluded, 1.0) if unoccluded > 0 else 0.0
    return View(pixels, visible, across)


def got_kind(result: GroundingResult) -> str:
    """What the reply did: ``one``, ``several``, ``none``, ``ambiguous`` or ``not understood``."""
    if result.outcome == "found":
        return "one" if len(result.referents) == 1 else "several"
    if result.outcome == "not-found":
        return "none"
    return "ambiguous" if result.outcome == "ambiguous" else "not understood"


def is_correct(case: Case, result: GroundingResult) -> bool:
    """Whether the reply does what the case's determiner asks of the scene."""
    chosen = result.referents
    if case.expected == "none":
        return result.outcome == "not-found"
    if case.expected == "ambiguous":
        return result.outcome == "ambiguous"
    if result.outcome != "found" or len(set(chosen)) != len(chosen):
        return False
    if case.expected == "one":
        right = chosen == case.referents
        return right and (case.colour is None or result.attribute == (case.colour,))
    if case.expected == "any":
        return bool(chosen) and set(chosen) <= set(case.referents)
    return sorted(chosen) == sorted(case.referents)


def ground_case(case: Case, frame: RGBDFrame, parser: IncrementalParser) -> Outcome:
    """Ground one case on a frame (a crash is recorded, not raised)."""
    grounder = Grounder(SearchManager(), parser)
    start = time.thread_time()
    try:
        result = grounder.ground(case.utterance, frame)
    except Exception as error:  # noqa: BLE001 - a crash is a benchmark result
        seconds = time.thread_time() - start
        text = "".join(traceback.format_exception_only(type(error), error)).strip()
        return Outcome(case, "crash", (), "", False, seconds, text)
    seconds = time.thread_time() - start
    correct = is_correct(case, result)
    reply = "" if correct else rules_reply(grounder.facts(result), result.act, RULES) or ""
    return Outcome(case, got_kind(result), result.referents, reply, correct, seconds)


def run_generated(
    setting: GroundingSetting, results: Results, out: Path, progress: Progress
) -> None:
    """The generated suite: each scene rendered once, its cases grounded on that frame."""
    rng = np.random.default_rng(setting.seed)
    quota_rng = np.random.default_rng(setting.seed + 2)
    parser = IncrementalParser()
    pictures = 0
    counts: Counter[str] = Counter()
    for index in range(setting.scenes):
        seed = int(rng.integers(2**31))
        scene = generate_scene(seed, count=0 if index == 0 else None, name=f"s{index + 1}")
        with render(scene) as backend:
            frame = backend.read()
        results.properties[scene.name] = scene.properties
        view = view_of(scene, frame)
        cases = generate_cases(scene, view, setting.expressions, rng)
        counts.update(case.kind for case in cases)
        wanted = {kind: math.ceil(KIND_QUOTA * (index + 1)) - counts[kind] for kind in KINDS}
        short = {kind: count for kind, count in wanted.items() if count > 0}
        extra = quota_cases(scene, view, short, {c.utterance for c in cases}, quota_rng)
        counts.update(case.kind for case in extra)
        for case in [*cases, *extra]:
            outcome = ground_case(case, frame, parser)
            results.generated.append(outcome)
            if not outcome.correct and pictures < PICTURES:
                pictures += 1
                failure_picture(out / "failures" / f"{pictures:03d}.png", frame, outcome)
        progress.advance()


def paper_scene(seed: int) -> tuple[GeneratedScene, list[tuple[str, Description]]] | None:
    """Five objects, each singled out by a shortest description over colour, height, location
    (None when some object has none)."""
    scene = generate_scene(seed, count=PAPER_TARGETS)
    with render(scene) as backend:
        view = view_of(scene, backend.read())
    targets = []
    for item in scene.objects:
        height = "tall" if item.body == "tall" else "short"
        options = [Description(colour=item.colour), Description(colour=item.colour, height=height)]
        options += [
            Description(colour=item.colour, height=height, location=side)
            for side in ("left", "right")
        ]
        description = next((d for d in options if _singles_out(scene, view, d, item.id)), None)
        if description is None:
            return None
        targets.append((item.id, description))
    return scene, targets


def _singles_out(scene: GeneratedScene, view: View, description: Description, target: str) -> bool:
    """Whether the description fits the target alone, its location word read in the image and
    among the candidates alike."""
    readings = (False, True)
    return all(fitting(scene, view, description, relative) == [target] for relative in readings)


def run_paper(setting: GroundingSetting, results: Results, progress: Progress) -> None:
    """The paper's experiment: each utterance grounded in ``repetitions`` frames, the light
    drawn afresh for each (ambient 0.2–0.7, intensity 0.3–1.1, any direction from above, colour
    temperature 2700–8000 K)."""
    rng = np.random.default_rng(setting.seed + 1)
    parser = IncrementalParser()
    made = 0
    while made < setting.paper_scenes:
        found = paper_scene(int(rng.integers(2**31)))
        if found is None:
            continue
        made += 1
        scene, targets = found
        name = f"paper-{made}"
        frames = []
        with render(scene) as backend:
            for _ in range(setting.repetitions):
                backend.relight(
                    intensity=float(rng.uniform(0.3, 1.1)),
                    ambient=float(rng.uniform(0.2, 0.7)),
                    direction=(*rng.uniform(-0.8, 0.8, 2), 1.0),
                    temperature=light_temperature(rng),
                )
                frames.append(backend.read())
        for number, (target, description) in enumerate(targets, start=1):
            determiner = "a" if number == 2 else "the"
            words = description.words()
            article = indefinite(words) if determiner == "a" else determiner
            utterance = f"Do you see {article} {words}?"
            case = Case(name, utterance, f"O{number}", determiner, "AskSee",
                        "one" if determiner == "the" else "any", (target,))  # fmt: skip
            for frame in frames:
                results.paper.append(ground_case(case, frame, parser))
        progress.advance()


def failure_picture(path: Path, frame: RGBDFrame, outcome: Outcome) -> None:
    """The frame with the expected referents outlined in green and the chosen ones in red."""
    path.parent.mkdir(parents=True, exist_ok=True)
    image = cv2.cvtColor(np.ascontiguousarray(frame.rgb), cv2.COLOR_RGB2BGR)
    masks = frame.ground_truth.get("masks", {})
    assert isinstance(masks, dict)
    for ids, colour in ((outcome.case.referents, (60, 220, 60)), (outcome.chosen, (40, 40, 235))):
        for object_id in ids:
            mask = masks.get(object_id)
            if mask is None:
                continue
            contours, _ = cv2.findContours(
                mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE
            )
            cv2.drawContours(image, contours, -1, colour, 2)
    lines = [outcome.case.utterance, f"expected {outcome.case.expected}: "
             f"{', '.join(outcome.case.referents) or '-'}", f"got {outcome.got}: "
             f"{', '.join(outcome.chosen) or '-'}", outcome.reply or outcome.error]  # fmt: skip
    for row, line in enumerate(lines):
        position = (6, 18 + 18 * row)
        cv2.putText(image, line[:90], position, cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 3)
        cv2.putText(image, line[:90], position, cv2.FONT_HERSHEY_SIMPLEX, 0.45, (255, 255, 255), 1)
    cv2.imwrite(str(path), image)


def run_grounding(
    setting: GroundingSetting, out: Path, progress: Progress | None = None
) -> Results:
    """Run both parts; write report.md, cases.csv, paper.csv and failures/*.png."""
    progress = progress or Progress(grounding_steps(setting), "grounding", enabled=False)
    out.mkdir(parents=True, exist_ok=True)
    for old in (out / "failures").glob("*.png"):
        old.unlink()
    results = Results()
    run_paper(setting, results, progress)
    run_generated(setting, results, out, progress)
    if setting.unknown_scans:
        results.unknown = run_unknown(setting.seed, setting.unknown_scans, progress.advance)
        progress.advance()
    progress.close()
    write_grounding_report(setting, results, out)
    return results


def grounding_steps(setting: GroundingSetting) -> int:
    """Progress steps: one per scene of either part, two for the unknown objects."""
    return setting.scenes + setting.paper_scenes + (2 if setting.unknown_scans else 0)


# ---------------------------------------------------------------------------- report

OUTCOMES = ("one", "any", "all", "none", "ambiguous")
GOT = ("one", "several", "none", "ambiguous", "not understood", "crash")


def accuracy_rows(outcomes: Sequence[Outcome], key: str) -> list[list[Cell]]:
    """Per value of a case attribute: cases, right, accuracy, mean CPU ms."""
    groups: dict[str, list[Outcome]] = defaultdict(list)
    for outcome in outcomes:
        groups[str(getattr(outcome.case, key))].append(outcome)
    return [_row(name, groups[name]) for name in sorted(groups)]


def _row(name: str, outcomes: Sequence[Outcome]) -> list[Cell]:
    right = sum(o.correct for o in outcomes)
    milliseconds = 1e3 * float(np.mean([o.seconds for o in outcomes])) if outcomes else None
    return [name, len(outcomes), right, right / len(outcomes) if outcomes else None, milliseconds]


def property_rows(results: Results) -> list[list[Cell]]:
    """Accuracy per scene property (a case counts for every property of its scene)."""
    groups: dict[str, list[Outcome]] = defaultdict(list)
    for outcome in results.generated:
        for name in results.properties.get(outcome.case.scene, ()):
            groups[name].append(outcome)
    return [_row(name, groups[name]) for name in sorted(groups)]


def confusion_rows(outcomes: Sequence[Outcome]) -> list[list[Cell]]:
    """Expected kind of answer × what the reply did."""
    counts = Counter((o.case.expected, o.got) for o in outcomes)
    return [[expected, *(counts[(expected, got)] for got in GOT)] for expected in OUTCOMES]


def summary(outcomes: Sequence[Outcome]) -> tuple[float, float, int]:
    """Overall accuracy, the worst kind's accuracy and the crashes."""
    if not outcomes:
        return 0.0, 0.0, 0
    overall = sum(o.correct for o in outcomes) / len(outcomes)
    kinds = accuracy_rows(outcomes, "kind")
    worst = min(float(row[3] or 0.0) for row in kinds)
    return overall, worst, sum(o.got == "crash" for o in outcomes)


def write_grounding_report(setting: GroundingSetting, results: Results, out: Path) -> None:
    """report.md, cases.csv and paper.csv."""
    headers = ["scene", "utterance", "kind", "determiner", "act", "expected", "expected_ids",
               "got", "chosen_ids", "correct", "ms", "reply"]  # fmt: skip
    for name, outcomes in (("cases.csv", results.generated), ("paper.csv", results.paper)):
        write_csv(out / name, headers, [_csv_row(o) for o in outcomes])
    report = Report("Grounding referring expressions against the scene author's answers")
    report.text(
        f"Seed {setting.seed}: {setting.scenes} generated scenes (0–20 objects; the first is "
        f"empty), up to {setting.expressions} expressions each; the paper's experiment: "
        f"{setting.paper_scenes} scenes × {PAPER_TARGETS} objects × {setting.repetitions} frames "
        "under lighting drawn afresh. Expected answers come from the scene definitions (the "
        "colour each object was painted, its size and place; docs/evaluation.md gives the "
        "semantics). Times are the grounding thread's CPU time per expression (parsing, the "
        "frame's preparation and the searches). Every case: `cases.csv`, `paper.csv`."
    )
    overall, worst, crashes = summary(results.generated)
    paper = sum(o.correct for o in results.paper) / len(results.paper) if results.paper else None
    report.heading("Against the targets")
    rows: list[list[Cell]] = [
        ["generated suite: grounded right", overall, TARGET_OVERALL,
         _met(overall >= TARGET_OVERALL)],
        ["worst kind of expression", worst, TARGET_KIND, _met(worst >= TARGET_KIND)],
        ["crashes", crashes, 0, _met(crashes == 0)],
        ["paper's experiment: target identified", paper, PAPER_SUCCESS,
         _met(paper is not None and paper >= PAPER_SUCCESS)],
    ]  # fmt: skip
    unknown = results.unknown
    if unknown is not None:
        rows.append(["unknown objects refused", unknown.refused, TARGET_REFUSED,
                     _met(unknown.refused >= TARGET_REFUSED)])  # fmt: skip
        rows.append(["taught objects still recognised", unknown.recognised, 1.0,
                     _met(unknown.recognised >= 1.0)])  # fmt: skip
    report.table(["measure", "kille", "target", "met"], rows)
    columns = ["", "cases", "right", "accuracy", "ms per expression"]
    for title, key in (
        ("kind of expression", "kind"),
        ("determiner", "determiner"),
        ("question or instruction", "act"),
        ("expected answer", "expected"),
    ):
        report.heading(f"Generated suite: accuracy per {title}")
        report.table(columns, accuracy_rows(results.generated, key), digits=2)  # fmt: skip
    report.heading("Generated suite: accuracy per scene property")
    report.table(columns, property_rows(results), digits=2)
    report.heading("Generated suite: confusion (expected answer × what the reply did)")
    report.table(["expected", *GOT], confusion_rows(results.generated))
    if results.paper:
        report.heading("The paper's experiment: per object")
        report.table(columns, accuracy_rows(results.paper, "kind"), digits=2)
        report.table(columns, accuracy_rows(results.paper, "scene"), digits=2)
    if unknown is not None:
        report.heading("Unknown objects")
        report.text(
            f"Taught: {', '.join(a.category for a in unknown.known[::2])} (instance 1, twice "
            f'each; {setting.unknown_scans} scans per observation); then asked "What is '
            'this?" about each taught object twice and about every instance of the categories '
            'never taught. A reply refuses when it says "I do not know".'
        )
        report.table(
            ["object", "taught", "reply", "best label", "score"],
            [[a.object_id, "yes" if a in unknown.known else "no", a.reply,
              a.ranking[0][0] if a.ranking else "-", a.ranking[0][1] if a.ranking else None]
             for a in (*unknown.known, *unknown.unknown)],
        )  # fmt: skip
    failures = [o for o in results.generated if not o.correct]
    report.heading(f"Failures ({len(failures)})")
    pictures = sorted((out / "failures").glob("*.png"))
    report.text(
        f"The first {len(pictures)} are drawn in `failures/` (expected referents outlined "
        "green, chosen ones red)."
    )
    report.table(
        ["#", "utterance", "expected", "got", "reply"],
        [[i + 1, o.case.utterance, f"{o.case.expected}: {' '.join(o.case.referents)}",
          f"{o.got}: {' '.join(o.chosen)}", o.reply or o.error]
         for i, o in enumerate(failures[:PICTURES])],
    )  # fmt: skip
    report.write(out / "report.md")


def _met(value: bool) -> str:
    return "yes" if value else "no"


def _csv_row(outcome: Outcome) -> list[Cell]:
    case = outcome.case
    return [case.scene, case.utterance, case.kind, case.determiner, case.act, case.expected,
            " ".join(case.referents), outcome.got, " ".join(outcome.chosen), int(outcome.correct),
            round(outcome.seconds * 1e3, 2), outcome.reply or outcome.error]  # fmt: skip
