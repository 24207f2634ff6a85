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

from kille.evaluation.objects import ObjectsSetting, colour_text, objects_steps, prepare_models
from kille.evaluation.progress import Progress
from kille.evaluation.reporting import Cell, Report, heat_map, write_csv
from kille.evaluation.tutor import ANSWER_COLUMNS, Answer, instance_id, paper_name

NEW_INSTANCES = 3
"""New instances tested per category, as in the paper."""

PAPER_CORRECT = {"apple": 2, "shoe-box": 3}
"""The paper: new instances recognised correctly (of 3); every other category had none."""


@dataclass(frozen=True)
class Trial:
    """One new instance queried."""

    number: int
    answer: Answer


def generalisation_steps(setting: ObjectsSetting, instances: int = NEW_INSTANCES) -> int:
    """Dialogue turns of the protocol (teaching included) for the progress bar."""
    return objects_steps(setting) + instances * len(setting.categories)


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
    out.mkdir(parents=True, exist_ok=True)
    trials: list[Trial] = []
    with setting.tutor(extra_instances=max(instances - 2, 0)) as tutor:
        prepare_models(tutor, setting, models, progress)
        for category in setting.categories:
            for number in range(2, 2 + instances):
                answer = tutor.ask(instance_id(category, number), category)
                trials.append(Trial(number, answer))
                progress.advance()
    progress.close()
    write_generalisation_report(setting, trials, instances, models, out)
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
) -> None:
    """report.md, generalisation.csv and generalisation.png."""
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
    report.text(
        f"Seed {setting.seed}; the final models of {setting.rounds} rounds of the objects "
        f"protocol ({source}, taught on instance 1 of each category); {instances} new instances "
        "per category (2 and 3 of the bundled scene, further ones generated alike) queried with "
        '"What is this?". Raw results: `generalisation.csv`. Colour weight '
        f"{colour_text(setting)}: instances of a category share a colour (within a few grey "
        "levels) and a texture style, not the texture itself, so colour carries much of the "
        "generalisation; `--colour-weight 0` measures SIFT alone, as in the paper."
    )
    report.heading("Correct per category, beside the paper")
    rows: list[list[Cell]] = []
    for index, category in enumerate(categories):
        correct = int(counts[index, index])
        rows.append(
            [names[index], f"{correct} of {instances}", f"{PAPER_CORRECT.get(category, 0)} of 3"]
        )
    total = int(np.trace(counts[:, : len(categories)]))
    rows.append(["all", f"{total} of {len(trials)}", f"{sum(PAPER_CORRECT.values())} of 30"])
    report.table(["category", "kille", "paper"], rows)
    report.heading("Confusion (shown × recognised as)")
    report.table(
        ["shown", *names, "none"],
        [[names[i], *(int(v) for v in counts[i])] for i in range(len(categories))],
    )
    report.image("generalisation.png", "confusion heat map")
    report.write(out / "report.md")
