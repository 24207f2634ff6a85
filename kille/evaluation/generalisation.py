"""The paper's third experiment: the final object models tested on new instances of each category.

The bundled scene holds three instances per category; the models are taught on instance 1, so
instances 2 and 3 are new, and further ones (4, ...) are made like the bundled ones: the
category's shape and texture style with another texture seed and a slightly different colour.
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

NEW_INSTANCES = 3
"""New instances tested per category, as in the paper."""

PAPER_CORRECT = {"apple": 2, "shoe-box": 3}
"""The paper: new instances recognised correctly (of 3); every other category had none."""


@dataclass(frozen=True)
class Trial:
    """One new instance queried."""

    number: int
    answer: Answer
    untaught_refused: bool | None = None
    """Whether the same presentation is refused by the models without its category (an object
    of a category never taught); None for a recogniser that never refuses."""


def generalisation_steps(setting: ObjectsSetting, instances: int = NEW_INSTANCES) -> int:
    """Dialogue turns of the protocol (teaching and the baseline included), for the progress
    bar."""
    runs = 2 if setting.baseline else 1
    return objects_steps(setting) + runs * instances * len(setting.categories)


def run_generalisation(
    setting: ObjectsSetting,
    out: Path,
    models: Path | None = None,
    instances: int = NEW_INSTANCES,
    progress: Progress | None = None,
) -> list[Trial]:
    """Run the protocol and write report.md, generalisation.csv and the plot into ``out``."""
    steps = generalisation_steps(setting, instances)
    progress = progress or Progress(steps, "generalisation", enabled=False)
    return run_with_baseline(
        setting,
        out,
        models,
        progress,
        lambda run, run_models: _trials(run, run_models, instances, progress),
        lambda run, trials, folder, baseline: write_generalisation_report(
            run, trials, instances, models, folder, baseline
        ),
    )


def _trials(
    setting: ObjectsSetting, models: Path | None, instances: int, progress: Progress
) -> list[Trial]:
    trials: list[Trial] = []
    with setting.tutor(extra_instances=setting.extra_instances(instances)) as tutor:
        prepare_models(tutor, setting, models, progress)
        perception = tutor.agent.perception
        for category in setting.categories:
            untaught = perception.memory.without(category)
            for number in range(2, 2 + instances):
                answer = tutor.ask(instance_id(category, number), category)
                refused = None
                if untaught.refuse_unknown and perception.last_observation is not None:
                    refused = not untaught.recognise(perception.last_observation).known
                trials.append(Trial(number, answer, refused))
                progress.advance()
    return trials


def confusion_counts(trials: Sequence[Trial], categories: Sequence[str]) -> NDArray[np.int64]:
    """Counts of category shown (rows) × category the reply named (columns; last: none)."""
    counts = np.zeros((len(categories), len(categories) + 1), dtype=np.int64)
    for trial in trials:
        label = trial.answer.label
        column = categories.index(label) if label in categories else len(categories)
        counts[categories.index(trial.answer.category), column] += 1
    return counts


def write_generalisation_report(
    setting: ObjectsSetting,
    trials: Sequence[Trial],
    instances: int,
    models: Path | None,
    out: Path,
    baseline: Sequence[Trial] | None = None,
) -> None:
    """report.md, generalisation.csv and generalisation.png (the baseline's trials beside
    kille's in every table when given)."""
    out.mkdir(parents=True, exist_ok=True)
    categories = list(setting.categories)
    write_csv(
        out / "generalisation.csv",
        ANSWER_COLUMNS,
        [t.answer.csv_row() for t in trials],
    )
    names = [paper_name(c) for c in categories]
    counts = confusion_counts(trials, categories)
    heat_map(
        out / "generalisation.png",
        counts.astype(np.float64),
        names,
        [*names, "none"],
        "New instances: shown × recognised as",
        digits=0,
    )
    report = Report("Generalisation to new instances")
    source = f"loaded from `{models}`" if models is not None else "run afresh"
    if setting.world == "hard":
        made = "2, 3 and 4 of the scene, each a different photograph of the category's shape"
        shared = "a shape and a size (within 8 %) and, for some categories, a colour"
    else:
        made = "2 and 3 of the bundled scene, further ones generated alike"
        shared = "a colour (within a few grey levels) and a texture style, not the texture"
    report.text(
        f"World: {WORLDS[setting.world].text}. Seed {setting.seed}; the final models of "
        f"{setting.rounds} rounds of the objects protocol ({source}, taught on instance 1 of "
        f"each category); {instances} new instances per category ({made}) queried with "
        '"What is this?". Raw results: `generalisation.csv`. Colour weight '
        f"{colour_text(setting)}: instances of a category share {shared}, so colour and size "
        "carry much of the generalisation; `--colour-weight 0` takes colour out and "
        "`--baseline` sets the paper's algorithm (SIFT alone) beside kille."
    )
    report.heading("Correct per category, beside the paper")
    theirs = None if baseline is None else confusion_counts(baseline, categories)
    rows: list[list[Cell]] = []
    for index, category in enumerate(categories):
        row: list[Cell] = [names[index], f"{int(counts[index, index])} of {instances}"]
        if theirs is not None:
            row.append(f"{int(theirs[index, index])} of {instances}")
        rows.append([*row, f"{PAPER_CORRECT.get(category, 0)} of 3"])
    total = int(np.trace(counts[:, : len(categories)]))
    last: list[Cell] = ["all", f"{total} of {len(trials)}"]
    if theirs is not None:
        last.append(f"{int(np.trace(theirs[:, : len(categories)]))} of {len(trials)}")
    rows.append([*last, f"{sum(PAPER_CORRECT.values())} of 30"])
    headers = ["category", "kille", "paper"]
    if theirs is not None:
        headers = ["category", "kille", "baseline", "paper"]
        report.text(
            "Baseline: the paper's algorithm on the same presentations (SIFT, pairwise FLANN "
            "k = 2, Lowe's ratio 0.75, no colour; its own report: `baseline/report.md`)."
        )
    report.table(headers, rows)
    report.heading("Confusion (shown × recognised as)")
    report.table(
        ["shown", *names, "none"],
        [[names[i], *(int(v) for v in counts[i])] for i in range(len(categories))],
    )
    report.image("generalisation.png", "confusion heat map")
    _hardest_section(report, trials, baseline, out)
    report.heading("Target")
    ranked = sum(t.answer.ranked_first for t in trials)
    replied = sum(t.answer.correct for t in trials)
    report.text(
        f"New instances whose highest score is their category (the paper's measure): kille "
        f"{ranked} of {len(trials)}; replies naming it: {replied} of {len(trials)} "
        f"({sum(t.answer.refused for t in trials)} refused). Target at least 20 of 30: "
        f"{'met' if ranked >= 20 else 'NOT met'} by the highest score, "
        f"{'met' if replied >= 20 else 'NOT met'} by the replies."
    )
    untaught = [t.untaught_refused for t in trials if t.untaught_refused is not None]
    if untaught:
        report.text(
            "Unknown objects in this world: the same presentations recognised by the models "
            "without the category shown (what an object of a category never taught meets): "
            f"refused {sum(untaught)} of {len(untaught)} ({sum(untaught) / len(untaught):.0%})."
        )
    if baseline is not None:
        report.text(
            ratio_sentence(
                [t.answer for t in trials], [t.answer for t in baseline], "the new instance"
            )
        )
    report.write(out / "report.md")


def _hardest_section(
    report: Report, trials: Sequence[Trial], baseline: Sequence[Trial] | None, out: Path
) -> None:
    chosen = hardest([t.answer for t in trials], 8)
    right = [t.answer for t in baseline or [] if t.answer.correct][:4]
    pictures = [(a.picture, caption(a)) for a in chosen if a.picture is not None]
    pictures += [
        (a.picture, "baseline right: " + caption(a)) for a in right if a.picture is not None
    ]
    if not pictures:
        return
    picture_sheet(out / "hardest.png", pictures)
    report.heading("The hardest cases")
    report.text(
        "What the camera saw in the newest scan of kille's wrong replies and smallest margins "
        "(segment outlined in green)"
        + (", then new instances the baseline got right." if right else ".")
    )
    report.image("hardest.png", "the hardest cases")
