"""The paper's first experiment: learning to recognise ten objects over four rounds (Table 1).

In each round the simulated tutor presents the categories in a fixed order and teaches each
("This is a cup."), then presents them again in the same order and asks "What is this?". The
reply names what the agent recognised; the recognition ranking behind it gives the score of every
known category. Reported: the average score matrix over the rounds (objects tested × categories
recognised as), the C-NI score per object, accuracy per round and every confusion.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray

from kille.agent.agent import DEFAULT_SCANS
from kille.errors import ModelFileError
from kille.evaluation.progress import Progress
from kille.evaluation.reporting import (
    Cell,
    Report,
    bar_chart,
    heat_map,
    picture_sheet,
    ratio_text,
    write_csv,
)
from kille.evaluation.tutor import (
    CATEGORIES,
    KILLE,
    PAPER_ALGORITHM,
    WORLDS,
    Answer,
    SimulatedTutor,
    evaluation_scene,
    instance_id,
    paper_name,
)
from kille.perception.memory import ObjectMemory
from kille.perception.model_files import MEMORY_FILE

PAPER_TABLE1 = {
    "apple": (0.343, 0.227, 0.076, 0.046, 0.099, 0.058, 0.126, 0.074, 0.053, 0.166),
    "banana": (0.201, 0.357, 0.058, 0.035, 0.085, 0.087, 0.148, 0.066, 0.046, 0.124),
    "teddy bear": (0.080, 0.121, 0.260, 0.074, 0.089, 0.091, 0.120, 0.099, 0.074, 0.136),
    "book": (0.142, 0.233, 0.074, 0.496, 0.114, 0.197, 0.246, 0.130, 0.085, 0.220),
    "cap": (0.122, 0.208, 0.076, 0.049, 0.146, 0.096, 0.103, 0.083, 0.061, 0.114),
    "car": (0.104, 0.183, 0.053, 0.067, 0.077, 0.414, 0.119, 0.076, 0.069, 0.149),
    "cup": (0.099, 0.145, 0.063, 0.066, 0.091, 0.052, 0.330, 0.094, 0.054, 0.120),
    "paint can": (0.119, 0.140, 0.075, 0.076, 0.083, 0.147, 0.121, 0.221, 0.062, 0.111),
    "shoe": (0.078, 0.123, 0.070, 0.056, 0.079, 0.116, 0.124, 0.076, 0.319, 0.103),
    "shoe-box": (0.190, 0.332, 0.099, 0.188, 0.145, 0.305, 0.313, 0.166, 0.111, 0.376),
}
"""The paper's Table 1: average recognition scores, rows and columns in :data:`CATEGORIES`
order."""

PAPER_CNI = {
    "apple": 0.116, "banana": 0.155, "teddy bear": 0.123, "book": 0.250, "cap": -0.062,
    "car": 0.231, "cup": 0.185, "paint can": 0.075, "shoe": 0.196, "shoe-box": 0.044,
}  # fmt: skip
"""The paper's Table 1: C-NI per object."""


def paper_matrix(categories: Sequence[str]) -> NDArray[np.float64]:
    """The paper's Table 1 restricted to ``categories`` (rows and columns in their order)."""
    columns = [CATEGORIES.index(c) for c in categories]
    return np.array([[PAPER_TABLE1[c][j] for j in columns] for c in categories])


@dataclass(frozen=True)
class ObjectsSetting:
    """What an objects run does.

    Attributes:
        seed: Seeds sensor noise, jitter and the presentation conditions.
        rounds: Rounds of teaching then querying.
        categories: The categories, in the order of presentation (instance 1 of each).
        scans: Consecutive scans per observation of the agent.
        colour_weight: The weight of colour in recognition (0: none), or
            None for the agent's default.
        world: The world of :data:`~kille.evaluation.tutor.WORLDS` the objects are shown in.
        recogniser: ``kille`` or ``paper`` (the paper's algorithm, the baseline).
        baseline: Also run the paper's algorithm and set it beside kille in every table.
    """

    seed: int = 0
    rounds: int = 4
    categories: tuple[str, ...] = CATEGORIES
    scans: int = DEFAULT_SCANS
    colour_weight: float | None = None
    world: str = "easy"
    recogniser: str = KILLE
    baseline: bool = False

    @property
    def effective_colour_weight(self) -> float:
        """The colour weight the agent recognises with."""
        if self.recogniser == PAPER_ALGORITHM:
            return 0.0
        if self.colour_weight is None:
            return ObjectMemory().colour_weight
        return self.colour_weight

    def tutor(self, extra_instances: int = 0) -> SimulatedTutor:
        """A simulated tutor with this setting's agent, in the evaluation scene."""
        scene = evaluation_scene(self.seed, extra_instances, self.world)
        return SimulatedTutor(
            scene,
            self.seed,
            scans=self.scans,
            colour_weight=self.colour_weight,
            recogniser=self.recogniser,
        )

    @property
    def paper_algorithm(self) -> ObjectsSetting:
        """The same run with the paper's algorithm as the recogniser (the baseline)."""
        return replace(self, recogniser=PAPER_ALGORITHM, colour_weight=None, baseline=False)

    def extra_instances(self, instances: int) -> int:
        """Instances to make beyond the world's own for ``instances`` new ones per category."""
        return max(instances - (WORLDS[self.world].instances - 1), 0)


@dataclass(frozen=True)
class Query:
    """One "What is this?" of a round."""

    round: int
    answer: Answer


def objects_steps(setting: ObjectsSetting) -> int:
    """Dialogue turns of the protocol (for the progress bar; the baseline's run included)."""
    return setting.rounds * len(setting.categories) * 2 * (2 if setting.baseline else 1)


def train_and_query(
    tutor: SimulatedTutor, setting: ObjectsSetting, progress: Progress
) -> list[Query]:
    """The rounds: teach every category, then ask about every one."""
    results: list[Query] = []
    for round_number in range(1, setting.rounds + 1):
        for category in setting.categories:
            tutor.teach(instance_id(category, 1), category)
            progress.advance()
        for category in setting.categories:
            answer = tutor.ask(instance_id(category, 1), category)
            results.append(Query(round_number, answer))
            progress.advance()
    return results


def prepare_models(
    tutor: SimulatedTutor, setting: ObjectsSetting, models: Path | None, progress: Progress
) -> None:
    """Give the tutor's agent the final models of an objects run: load them from ``models``
    (saved by ``kille eval objects --models DIR``), or run the objects protocol afresh when
    None (queries included, so that the models are those of an objects run with the setting).

    Raises:
        ModelFileError: ``models`` holds no object memory, or a corrupt one.
    """
    if models is not None:
        if not (models / MEMORY_FILE).is_file():
            raise ModelFileError(
                f"no learned objects here (kille eval objects --models DIR writes {MEMORY_FILE})",
                path=models,
            )
        tutor.agent.load_from(models)
        progress.advance(objects_steps(replace(setting, baseline=False)))
        return
    train_and_query(tutor, setting, progress)


BASELINE_FOLDER = "baseline"
"""Where a run with ``baseline`` writes the paper's algorithm's own report and models."""


def baseline_models(models: Path | None) -> Path | None:
    """Where the baseline's models are beside kille's (``models/baseline``)."""
    return None if models is None else models / BASELINE_FOLDER


Result = TypeVar("Result")


def run_with_baseline(
    setting: ObjectsSetting,
    out: Path,
    models: Path | None,
    progress: Progress,
    trials: Callable[[ObjectsSetting, Path | None], list[Result]],
    write: Callable[[ObjectsSetting, Sequence[Result], Path, Sequence[Result] | None], None],
) -> list[Result]:
    """Run a protocol (``trials`` of a setting with its models folder) with ``setting``, then,
    when ``setting.baseline``, with the paper's algorithm on its models (``models/baseline``)
    into its own report (``out/baseline``); close ``progress`` and ``write`` kille's report
    with the baseline's results beside it."""
    out.mkdir(parents=True, exist_ok=True)
    results = trials(setting, models)
    baseline = None
    if setting.baseline:
        paper = setting.paper_algorithm
        baseline = trials(paper, baseline_models(models))
        write(paper, baseline, out / BASELINE_FOLDER, None)
    progress.close()
    write(setting, results, out, baseline)
    return results


def run_objects(
    setting: ObjectsSetting,
    out: Path,
    models: Path | None = None,
    progress: Progress | None = None,
) -> list[Query]:
    """Run the protocol, write the report, CSV files and plots into ``out`` and the final
    models into ``models`` (when given)."""
    progress = progress or Progress(objects_steps(setting), "objects", enabled=False)
    return run_with_baseline(
        setting,
        out,
        models,
        progress,
        lambda run, run_models: _queries(run, run_models, progress),
        write_objects_report,
    )


def _queries(setting: ObjectsSetting, models: Path | None, progress: Progress) -> list[Query]:
    with setting.tutor() as tutor:
        queries = train_and_query(tutor, setting, progress)
        if models is not None:
            tutor.agent.save_to(models)
    return queries


def score_matrix(queries: Sequence[Query], categories: Sequence[str]) -> NDArray[np.float64]:
    """Mean recognition score over the rounds: row = object tested, column = category."""
    matrix = np.zeros((len(categories), len(categories)))
    counts = np.zeros(len(categories))
    for query in queries:
        row = categories.index(query.answer.category)
        matrix[row] += [query.answer.score(category) for category in categories]
        counts[row] += 1
    return matrix / np.maximum(counts, 1)[:, None]


def matrix_cni(matrix: NDArray[np.float64]) -> list[float]:
    """C-NI per object as the paper's Table 1 gives it: the object's average score for its own
    category minus its highest average score for another category."""
    return [
        float(row[i] - max((v for j, v in enumerate(row) if j != i), default=0.0))
        for i, row in enumerate(matrix)
    ]


def mean_cni(queries: Sequence[Query], category: str) -> float:
    """The object's C-NI per query (own score − best other score), averaged over its queries."""
    values = [q.answer.correct_next_incorrect for q in queries if q.answer.category == category]
    return float(np.mean(values)) if values else 0.0


def round_accuracy(queries: Sequence[Query], round_number: int) -> tuple[float, float]:
    """Fraction of a round's queries answered correctly in the reply, and by the ranking's top."""
    chosen = [q.answer for q in queries if q.round == round_number]
    if not chosen:
        return 0.0, 0.0
    replies = sum(answer.correct for answer in chosen) / len(chosen)
    top = sum(bool(a.ranking) and a.ranking[0][0] == a.category for a in chosen) / len(chosen)
    return replies, top


def write_objects_report(
    setting: ObjectsSetting,
    queries: Sequence[Query],
    out: Path,
    baseline: Sequence[Query] | None = None,
) -> None:
    """report.md, queries.csv, matrix.csv and the plots of an objects run (with the
    baseline's queries beside kille's in every table when given)."""
    out.mkdir(parents=True, exist_ok=True)
    categories = list(setting.categories)
    matrix = score_matrix(queries, categories)
    _write_raw(queries, categories, matrix, out)
    names = [paper_name(c) for c in categories]
    heat_map(out / "score_matrix.png", matrix, names, names, "Average recognition scores")
    cni = matrix_cni(matrix)
    bar_chart(
        out / "cni.png",
        names,
        {"kille": cni, "paper": [PAPER_CNI.get(c, 0.0) for c in categories]},
        "C-NI per object",
        "C-NI",
    )
    report = Report("Learning to recognise objects (Table 1)")
    report.text(_setting_text(setting, len(queries)))
    _matrix_section(report, matrix, names)
    _paper_matrix_section(report, categories)
    per_query = [mean_cni(queries, c) for c in categories]
    other = None if baseline is None else score_matrix(baseline, categories)
    _per_object_section(report, matrix, categories, cni, per_query, other)
    _rounds_section(report, queries, setting.rounds, baseline)
    _confusions_section(report, queries, baseline)
    _hardest_section(report, queries, baseline, out)
    _targets_section(report, matrix, cni, names, queries, baseline)
    report.write(out / "report.md")


def _write_raw(
    queries: Sequence[Query], categories: list[str], matrix: NDArray[np.float64], out: Path
) -> None:
    headers = ["round", "object", "category", "reply", "answered", "correct", "cni"]
    rows = [
        [
            q.round,
            q.answer.object_id,
            q.answer.category,
            q.answer.reply,
            q.answer.label,
            int(q.answer.correct),
            q.answer.correct_next_incorrect,
            *(q.answer.score(c) for c in categories),
        ]
        for q in queries
    ]
    write_csv(out / "queries.csv", headers + [f"score:{c}" for c in categories], rows)
    write_csv(
        out / "matrix.csv",
        ["object", *categories],
        [[c, *(float(v) for v in matrix[i])] for i, c in enumerate(categories)],
    )


def _setting_text(setting: ObjectsSetting, count: int) -> str:
    return (
        f"World: {WORLDS[setting.world].text}. "
        f"Seed {setting.seed}; {setting.rounds} rounds over {len(setting.categories)} categories "
        f"(instance 1 of each, this order: {', '.join(setting.categories)}); {setting.scans} "
        f"scans per observation; colour weight {colour_text(setting)}; {count} queries. Every "
        "presentation is held up in the presentation area with jitter (5 mm, 4° per frame), "
        "a few degrees of yaw, the light's intensity, ambient level and direction drawn "
        "afresh, and the sensor's depth and colour "
        'noise. The whole agent runs: the tutor says "This is a <category>." and "What is '
        "this?\", and the answer is read from the agent's reply. Scores are the agent's "
        "recognition ranking (harmonic mean of matched/model and matched/perceived keypoints per "
        "category, blended with colour similarity by the colour weight, averaged over the scans) "
        "behind that reply."
    )


def colour_text(setting: ObjectsSetting) -> str:
    """The setting's colour weight for a report."""
    if setting.recogniser == PAPER_ALGORITHM:
        return "0.0 (the paper's algorithm: SIFT only, pairwise FLANN)"
    if setting.colour_weight is None:
        return f"{ObjectMemory().colour_weight} (the agent's default)"
    if setting.colour_weight == 0:
        return "0.0 (no colour; SIFT and size similarity; the paper's algorithm is --baseline)"
    return f"{setting.colour_weight}"


def _matrix_section(report: Report, matrix: NDArray[np.float64], names: list[str]) -> None:
    report.heading("Average recognition scores (objects tested × recognised as)")
    rows = []
    for index, name in enumerate(names):
        best = int(np.argmax(matrix[index]))
        cells = [f"**{v:.3f}**" if j == best else f"{v:.3f}" for j, v in enumerate(matrix[index])]
        rows.append([name, *cells])
    report.table(["→", *names], rows)
    report.text("The row maximum is in bold. Raw scores: `queries.csv`; this matrix: `matrix.csv`.")
    report.image("score_matrix.png", "score matrix heat map")


def _paper_matrix_section(report: Report, categories: list[str]) -> None:
    report.heading("The paper's Table 1 (a human tutor, SIFT without colour)")
    matrix = paper_matrix(categories)
    rows = []
    for index, category in enumerate(categories):
        best = int(np.argmax(matrix[index]))
        cells = [f"**{v:.3f}**" if j == best else f"{v:.3f}" for j, v in enumerate(matrix[index])]
        rows.append([paper_name(category), *cells])
    report.table(["→", *(paper_name(c) for c in categories)], rows)


def _per_object_section(
    report: Report,
    matrix: NDArray[np.float64],
    categories: list[str],
    cni: list[float],
    per_query: list[float],
    baseline: NDArray[np.float64] | None = None,
) -> None:
    report.heading("Per object, beside the paper")
    rows: list[list[Cell]] = []
    report.text(
        "C-NI (Correct − Next Incorrect) is the object's average score for its own category "
        "minus its highest average score for any other category (a row of the matrix above): "
        "computed so from the paper's own Table 1 it gives the paper's C-NI column within "
        '0.001. "C-NI per query" is the stricter mean over the rounds of the same difference '
        "within each ranking. The paper's numbers are its Table 1 (a human tutor, SIFT without "
        "colour, 10 scans)."
    )
    paper = paper_matrix(CATEGORIES)
    theirs = None if baseline is None else matrix_cni(baseline)
    for index, category in enumerate(categories):
        row = CATEGORIES.index(category)
        own: list[Cell] = [float(matrix[index, index])]
        named: list[Cell] = [paper_name(categories[int(np.argmax(matrix[index]))])]
        margins: list[Cell] = [cni[index]]
        if baseline is not None and theirs is not None:
            own.append(float(baseline[index, index]))
            named.append(paper_name(categories[int(np.argmax(baseline[index]))]))
            margins.append(theirs[index])
        rows.append(
            [
                paper_name(category),
                *own,
                float(paper[row, row]),
                *named,
                paper_name(CATEGORIES[int(np.argmax(paper[row]))]),
                *margins,
                PAPER_CNI.get(category),
                per_query[index],
            ]
        )
    headers = ["object", "own score", "paper", "recognised as", "paper", "C-NI", "paper C-NI"]
    if baseline is not None:
        headers = [
            "object", "own score", "baseline", "paper", "recognised as", "baseline", "paper",
            "C-NI", "baseline C-NI", "paper C-NI",
        ]  # fmt: skip
        report.text(
            "Baseline: the paper's algorithm on the same presentations (SIFT, pairwise FLANN "
            "k = 2, Lowe's ratio 0.75, no colour; its own report: `baseline/report.md`)."
        )
    report.table([*headers, "C-NI per query"], rows)
    report.image("cni.png", "C-NI per object, kille and paper")


def _rounds_section(
    report: Report, queries: Sequence[Query], rounds: int, baseline: Sequence[Query] | None
) -> None:
    report.heading("Accuracy per round")
    rows: list[list[Cell]] = []
    for round_number in range(1, rounds + 1):
        replies, top = round_accuracy(queries, round_number)
        rows.append([round_number, replies, top])
        if baseline is not None:
            rows[-1].extend(round_accuracy(baseline, round_number))
    headers = ["round", "reply names the object", "ranking's top is the object"]
    if baseline is not None:
        headers += ["baseline: reply", "baseline: top"]
        rows.append(
            ["all", accuracy(queries), top_accuracy(queries), accuracy(baseline),
             top_accuracy(baseline)]
        )  # fmt: skip
    report.table(headers, rows)


def accuracy(queries: Sequence[Query]) -> float:
    """Fraction of the queries whose reply named the object shown."""
    return sum(q.answer.correct for q in queries) / max(len(queries), 1)


def top_accuracy(queries: Sequence[Query]) -> float:
    """Fraction of the queries whose highest score was the object's category (the paper's
    measure)."""
    return sum(q.answer.ranked_first for q in queries) / max(len(queries), 1)


def _confusions_section(
    report: Report, queries: Sequence[Query], baseline: Sequence[Query] | None
) -> None:
    report.heading("Confusions")
    wrong = [q for q in queries if not q.answer.correct]
    if baseline is not None:
        missed = sum(not q.answer.correct for q in baseline)
        report.text(f"The baseline's wrong replies: {missed} of {len(baseline)}.")
    if not wrong:
        report.text("None of kille's: every reply named the object shown.")
        return
    report.table(
        ["round", "object", "answered", "reply"],
        [[q.round, paper_name(q.answer.category), q.answer.label, q.answer.reply] for q in wrong],
    )
    report.text(
        "The paper: the cap was taken for a banana in every round; the shoe-box for a car in "
        "rounds 1 and 2 and for an apple in round 3; the apple for a banana in round 2."
    )


def _hardest_section(
    report: Report, queries: Sequence[Query], baseline: Sequence[Query] | None, out: Path
) -> None:
    """Pictures of kille's wrong replies and lowest margins (and the baseline's failures)."""
    chosen = hardest([q.answer for q in queries], 8)
    others = [] if baseline is None else [q.answer for q in baseline if not q.answer.correct][:4]
    pictures = [(a.picture, caption(a)) for a in chosen if a.picture is not None]
    pictures += [(a.picture, "baseline: " + caption(a)) for a in others if a.picture is not None]
    if not pictures:
        return
    picture_sheet(out / "hardest.png", pictures)
    report.heading("The hardest cases")
    report.text(
        "What the camera saw in the newest scan of kille's wrong replies and smallest margins "
        "(own score − best other score), the segment outlined in green"
        + (", then the baseline's first wrong replies." if others else ".")
    )
    report.image("hardest.png", "the hardest cases")


def hardest(answers: Sequence[Answer], count: int) -> list[Answer]:
    """The wrong answers first, then the smallest margins (C-NI per query)."""
    ranked = sorted(answers, key=lambda a: (a.correct, a.correct_next_incorrect))
    return list(ranked[:count])


def caption(answer: Answer) -> str:
    """A picture's caption: the object, what the reply named, the margin."""
    said = paper_name(answer.label) if answer.label else "nothing"
    return f"{answer.object_id} -> {said} (C-NI {answer.correct_next_incorrect:+.2f})"


def ratio_sentence(ours: Sequence[Answer], theirs: Sequence[Answer], what: str) -> str:
    """kille's accuracy against the baseline's, by the paper's measure (the highest score) and
    by the replies (which may refuse: "I do not know what this is."), with the 1.5× target."""
    parts = []
    for name, measure in (
        ("Highest score names " + what + " (the paper's measure)", _ranked_share),
        ("Replies naming " + what, _reply_share),
    ):
        mine, baseline = measure(ours), measure(theirs)
        verdict = "met" if mine >= 1.5 * baseline else "NOT met"
        parts.append(
            f"{name}: kille {mine:.3f}, the paper's algorithm {baseline:.3f}: "
            f"{ratio_text(mine, baseline)} the baseline (target: at least 1.5×): {verdict}."
        )
    refused = sum(a.refused for a in ours)
    parts.append(
        f'kille refused {refused} of {len(ours)} ("I do not know what this is.": the best '
        "score below its label's calibrated unknown-object threshold); the paper's algorithm "
        "names the closest match, as the paper did."
    )
    return " ".join(parts)


def _ranked_share(answers: Sequence[Answer]) -> float:
    return sum(a.ranked_first for a in answers) / max(len(answers), 1)


def _reply_share(answers: Sequence[Answer]) -> float:
    return sum(a.correct for a in answers) / max(len(answers), 1)


def _targets_section(
    report: Report,
    matrix: NDArray[np.float64],
    cni: list[float],
    names: list[str],
    queries: Sequence[Query],
    baseline: Sequence[Query] | None,
) -> None:
    report.heading("Target")
    diagonal = sum(int(np.argmax(matrix[i]) == i) for i in range(len(names)))
    positive = sum(value > 0 for value in cni)
    met = diagonal == len(names) and positive == len(names)
    report.text(
        f"Row maximum on the diagonal: {diagonal} of {len(names)} (paper: 9 of 10). "
        f"Positive C-NI: {positive} of {len(names)} (paper: 9 of 10). "
        f"Target (all on the diagonal, every C-NI positive): {'met' if met else 'NOT met'}."
    )
    if baseline is not None:
        report.text(
            ratio_sentence([q.answer for q in queries], [q.answer for q in baseline], "the object")
        )
