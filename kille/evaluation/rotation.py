"""The paper's second experiment: the final object models tested at 45° steps of rotation.

The agent's models are those after the last round of the objects protocol (saved by an objects
run with ``--models``, or the objects protocol run afresh with the same setting). The tutor then
presents each object turned clockwise by 0°, 45°, … 315° about its vertical axis and asks "What
is this?".
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from kille.evaluation.objects import (
    ObjectsSetting,
    caption,
    colour_text,
    hardest,
    objects_steps,
    prepare_models,
    ratio_sentence,
    run_with_baseline,
)
from kille.evaluation.progress import Progress
from kille.evaluation.reporting import Cell, Report, heat_map, picture_sheet, write_csv
from kille.evaluation.tutor import ANSWER_COLUMNS, WORLDS, Answer, instance_id, paper_name

ANGLES = (0, 45, 90, 135, 180, 225, 270, 315)
"""Degrees of clockwise rotation tested (0° is the side the models were taught)."""

PAPER_WRONG_AT_45 = 6
"""The paper: objects of ten misrecognised at 45°."""


@dataclass(frozen=True)
class Trial:
    """One object at one angle."""

    angle: int
    answer: Answer


def rotation_steps(setting: ObjectsSetting, angles: Sequence[int] = ANGLES) -> int:
    """Dialogue turns of the protocol (teaching and the baseline included), for the progress
    bar."""
    runs = 2 if setting.baseline else 1
    return objects_steps(setting) + runs * len(angles) * len(setting.categories)


def run_rotation(
    setting: ObjectsSetting,
    out: Path,
    models: Path | None = None,
    angles: Sequence[int] = ANGLES,
    progress: Progress | None = None,
) -> list[Trial]:
    """Run the protocol and write report.md, rotation.csv and the plot into ``out``."""
    progress = progress or Progress(rotation_steps(setting, angles), "rotation", enabled=False)
    return run_with_baseline(
        setting,
        out,
        models,
        progress,
        lambda run, run_models: _trials(run, run_models, angles, progress),
        lambda run, trials, folder, baseline: write_rotation_report(
            run, trials, angles, models, folder, baseline
        ),
    )


def _trials(
    setting: ObjectsSetting, models: Path | None, angles: Sequence[int], progress: Progress
) -> list[Trial]:
    trials: list[Trial] = []
    with setting.tutor() as tutor:
        prepare_models(tutor, setting, models, progress)
        for angle in angles:
            for category in setting.categories:
                answer = tutor.ask(instance_id(category, 1), category, degrees=angle)
                trials.append(Trial(angle, answer))
                progress.advance()
    return trials


def own_score_matrix(
    trials: Sequence[Trial], categories: Sequence[str], angles: Sequence[int]
) -> NDArray[np.float64]:
    """The score of each object's own category (rows) at each angle (columns)."""
    matrix = np.zeros((len(categories), len(angles)))
    for trial in trials:
        row, column = categories.index(trial.answer.category), list(angles).index(trial.angle)
        matrix[row, column] = trial.answer.score(trial.answer.category)
    return matrix


def wrong_at(trials: Sequence[Trial], angle: int) -> int:
    """How many objects the reply misrecognised at ``angle``."""
    return sum(not t.answer.correct for t in trials if t.angle == angle)


def refused_at(trials: Sequence[Trial], angle: int) -> int:
    """How many objects the reply refused ("I do not know what this is.") at ``angle``."""
    return sum(t.answer.refused for t in trials if t.angle == angle)


def misranked_at(trials: Sequence[Trial], angle: int) -> int:
    """How many objects' highest score was another category at ``angle`` (the paper's
    measure)."""
    return sum(not t.answer.ranked_first for t in trials if t.angle == angle)


def write_rotation_report(
    setting: ObjectsSetting,
    trials: Sequence[Trial],
    angles: Sequence[int],
    models: Path | None,
    out: Path,
    baseline: Sequence[Trial] | None = None,
) -> None:
    """report.md, rotation.csv and rotation.png (the baseline's trials beside kille's in every
    table when given)."""
    out.mkdir(parents=True, exist_ok=True)
    categories = list(setting.categories)
    write_csv(
        out / "rotation.csv",
        ["angle", *ANSWER_COLUMNS],
        [[t.angle, *t.answer.csv_row()] for t in trials],
    )
    names = [paper_name(c) for c in categories]
    columns = [f"{a}°" for a in angles]
    matrix = own_score_matrix(trials, categories, angles)
    heat_map(out / "rotation.png", matrix, names, columns, "Own-category score by rotation")
    report = Report("Recognition under rotation")
    source = f"loaded from `{models}`" if models is not None else "run afresh"
    report.text(
        f"World: {WORLDS[setting.world].text}. Seed {setting.seed}; the final models of "
        f"{setting.rounds} rounds of the objects protocol ({source}); each object presented "
        'turned clockwise by each angle and queried with "What is this?" (presentation '
        "jitter, light and sensor noise as in the "
        "objects protocol). A cell is what the reply named and the score of the object's own "
        'category; ✗ marks a misrecognition, ? a reply that named no category ("I do not know '
        "what this is.\", the rules' answer when the best score is below 0.02). Raw results: "
        "`rotation.csv`.\n\n"
        f"Colour weight {colour_text(setting)}: an instance's score blends SIFT matching with "
        "colour-histogram similarity, and colour does not change when an object turns, so where "
        "the SIFT matches of the taught side vanish the colour term alone (at most "
        f"{setting.effective_colour_weight}) can still rank the right category first. The "
        "paper's SIFT had no colour; `--colour-weight 0` measures SIFT alone."
    )
    report.heading("Recognised as, by angle")
    report.table(["object", *columns], _label_rows(trials, categories, angles))
    if baseline is not None:
        report.text(
            "The baseline (the paper's algorithm: SIFT, pairwise FLANN k = 2, Lowe's ratio "
            "0.75, no colour; its own report: `baseline/report.md`) on the same presentations:"
        )
        report.table(["object", *columns], _label_rows(baseline, categories, angles))
    report.image("rotation.png", "own-category score by angle")
    report.heading("Misrecognised objects per angle")
    rows: list[list[Cell]] = [
        ["kille: reply", *(wrong_at(trials, a) for a in angles)],
        ["kille: refused", *(refused_at(trials, a) for a in angles)],
        ["kille: highest score", *(misranked_at(trials, a) for a in angles)],
    ]
    if baseline is not None:
        rows.append(["baseline", *(wrong_at(baseline, a) for a in angles)])
    rows.append(["paper", *(PAPER_WRONG_AT_45 if a == 45 else None for a in angles)])
    report.table(["", *columns], rows)
    _hardest_section(report, trials, baseline, out)
    report.heading("Target")
    if 45 in angles:
        wrong, misranked = wrong_at(trials, 45), misranked_at(trials, 45)
        report.text(
            f"At 45°: the highest score named another category for {misranked} of "
            f"{len(categories)} (the paper's measure; paper: {PAPER_WRONG_AT_45} of 10; target: "
            f"at most 2): {'met' if misranked <= 2 else 'NOT met'}. The reply was wrong for "
            f"{wrong} ({refused_at(trials, 45)} of them refused): "
            f"{'met' if wrong <= 2 else 'NOT met'}."
        )
    if baseline is not None:
        report.text(
            "Over all angles: "
            + ratio_sentence([t.answer for t in trials], [t.answer for t in baseline], "the object")
        )
    report.write(out / "report.md")


def _hardest_section(
    report: Report, trials: Sequence[Trial], baseline: Sequence[Trial] | None, out: Path
) -> None:
    chosen = hardest([t.answer for t in trials if t.angle], 8)
    angle_of = {id(t.answer): t.angle for t in [*trials, *(baseline or [])]}
    others = [t.answer for t in baseline or [] if not t.answer.correct and t.angle][:4]
    pictures = [
        (a.picture, f"{angle_of[id(a)]}°: {caption(a)}") for a in chosen if a.picture is not None
    ]
    pictures += [
        (a.picture, f"baseline {angle_of[id(a)]}°: {caption(a)}")
        for a in others
        if a.picture is not None
    ]
    if not pictures:
        return
    picture_sheet(out / "hardest.png", pictures)
    report.heading("The hardest cases")
    report.text(
        "What the camera saw in the newest scan of kille's wrong replies and smallest margins "
        "at angles other than 0° (segment outlined in green)"
        + (", then the baseline's first wrong replies." if others else ".")
    )
    report.image("hardest.png", "the hardest cases")


def _label_rows(
    trials: Sequence[Trial], categories: Sequence[str], angles: Sequence[int]
) -> list[list[Cell]]:
    cells = {(t.answer.category, t.angle): t.answer for t in trials}
    rows: list[list[Cell]] = []
    for category in categories:
        row: list[Cell] = [paper_name(category)]
        for angle in angles:
            answer = cells[(category, angle)]
            mark = "" if answer.correct else " ✗"
            label = paper_name(answer.label) if answer.label else "?"
            row.append(f"{label} {answer.score(category):.3f}{mark}")
        rows.append(row)
    return rows
