"""kille eval objects: the report's numbers recomputed from its raw results."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from eval_tables import is_png, number, report_table

from kille.cli import main
from kille.evaluation.objects import PAPER_CNI, ObjectsSetting, matrix_cni, paper_matrix
from kille.evaluation.reporting import read_csv
from kille.evaluation.tutor import CATEGORIES, paper_name

CATEGORIES_RUN = list(CATEGORIES[:3])


def _scores(row: dict[str, str]) -> list[float]:
    return [float(row[f"score:{c}"]) for c in CATEGORIES_RUN]


def test_writes_report_csv_plots_and_models(objects_run: Path) -> None:
    for name in ("report.md", "queries.csv", "matrix.csv", "models/objects.json"):
        assert (objects_run / name).is_file(), name
    assert is_png(objects_run / "score_matrix.png")
    assert is_png(objects_run / "cni.png")
    rows = read_csv(objects_run / "queries.csv")
    assert [(r["round"], r["category"]) for r in rows] == [
        (str(n), c) for n in (1, 2) for c in CATEGORIES_RUN
    ]


def test_matrix_in_report_is_the_mean_of_the_raw_scores(objects_run: Path) -> None:
    rows = read_csv(objects_run / "queries.csv")
    expected = np.array(
        [np.mean([_scores(r) for r in rows if r["category"] == c], axis=0) for c in CATEGORIES_RUN]
    )
    table = report_table(objects_run / "report.md", "Average recognition scores")
    assert table[0][1:] == [paper_name(c) for c in CATEGORIES_RUN]
    reported = np.array([[number(cell) for cell in row[1:]] for row in table[1:]])
    np.testing.assert_allclose(reported, expected, atol=5e-4)
    stored = read_csv(objects_run / "matrix.csv")
    np.testing.assert_allclose([[float(r[c]) for c in CATEGORIES_RUN] for r in stored], expected)
    for row, values in zip(table[1:], expected, strict=True):
        bold = [i for i, cell in enumerate(row[1:]) if cell.startswith("**")]
        assert bold == [int(np.argmax(values))]


def test_cni_is_own_minus_best_other_score(objects_run: Path) -> None:
    rows = read_csv(objects_run / "queries.csv")
    table = report_table(objects_run / "report.md", "Per object")
    assert table[0] == [
        "object", "own score", "paper", "recognised as", "paper", "C-NI", "paper C-NI",
        "C-NI per query",
    ]  # fmt: skip
    for index, category in enumerate(CATEGORIES_RUN):
        scores = np.array([_scores(r) for r in rows if r["category"] == category])
        mean = scores.mean(axis=0)
        expected = mean[index] - max(v for i, v in enumerate(mean) if i != index)
        assert number(table[index + 1][5]) == pytest.approx(expected, abs=5e-4)
        per_query = [s[index] - max(v for i, v in enumerate(s) if i != index) for s in scores]
        for row, value in zip(
            (r for r in rows if r["category"] == category), per_query, strict=True
        ):
            assert float(row["cni"]) == pytest.approx(value)
        assert number(table[index + 1][7]) == pytest.approx(np.mean(per_query), abs=5e-4)


def test_accuracy_per_round_counts_the_replies(objects_run: Path) -> None:
    rows = read_csv(objects_run / "queries.csv")
    table = report_table(objects_run / "report.md", "Accuracy per round")
    for line in table[1:]:
        chosen = [r for r in rows if r["round"] == line[0]]
        assert number(line[1]) == pytest.approx(
            np.mean([int(r["correct"]) for r in chosen]), abs=5e-4
        )
        for r in chosen:
            assert (r["answered"] == r["category"]) == (r["correct"] == "1")
            assert r["category"] in r["reply"] or r["correct"] == "0"


def test_report_compares_with_the_paper(objects_run: Path) -> None:
    text = (objects_run / "report.md").read_text(encoding="utf-8")
    assert "| apple | " in text and "0.343" in text and "0.116" in text
    assert "Row maximum on the diagonal:" in text and "(paper: 9 of 10)" in text


def test_colour_weight_zero_leaves_out_colour(tmp_path: Path) -> None:
    arguments = ["--rounds", "1", "--categories", "2", "--scans", "2", "--colour-weight", "0"]
    assert main(["eval", "objects", *arguments, "--out", str(tmp_path), "--no-progress"]) == 0
    text = (tmp_path / "report.md").read_text(encoding="utf-8")
    assert "colour weight 0.0 (no colour; SIFT and size similarity" in text
    setting = ObjectsSetting(colour_weight=0.0)
    with setting.tutor() as tutor:
        assert tutor.agent.perception.memory.colour_weight == 0.0


def test_paper_table1_as_transcribed() -> None:
    matrix = paper_matrix(CATEGORIES)
    recognised = [CATEGORIES[int(np.argmax(row))] for row in matrix]
    assert recognised == [c if c != "cap" else "banana" for c in CATEGORIES]
    for category, value in zip(CATEGORIES, matrix_cni(matrix), strict=True):
        assert value == pytest.approx(PAPER_CNI[category], abs=1.5e-3)


def test_report_shows_the_papers_matrix_for_the_categories_run(objects_run: Path) -> None:
    table = report_table(objects_run / "report.md", "The paper's Table 1")
    assert table[0][1:] == [paper_name(c) for c in CATEGORIES_RUN]
    expected = paper_matrix(CATEGORIES_RUN)
    np.testing.assert_allclose([[number(c) for c in row[1:]] for row in table[1:]], expected)
