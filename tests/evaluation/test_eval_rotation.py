"""kille eval rotation and generalisation on the models of a reduced objects run."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from eval_tables import is_png, report_table

from kille.cli import main
from kille.evaluation.objects import ObjectsSetting, prepare_models
from kille.evaluation.progress import Progress
from kille.evaluation.reporting import read_csv
from kille.evaluation.tutor import CATEGORIES, SimulatedTutor, evaluation_scene, paper_name

CATEGORIES_RUN = list(CATEGORIES[:3])
REDUCED = ["--rounds", "2", "--categories", "3", "--scans", "3", "--seed", "1", "--no-progress"]


def test_rotation_table_and_counts_follow_the_raw_results(
    objects_run: Path, tmp_path: Path
) -> None:
    arguments = ["--models", str(objects_run / "models"), "--angles", "0", "45", "180"]
    assert main(["eval", "rotation", *REDUCED, *arguments, "--out", str(tmp_path)]) == 0
    rows = read_csv(tmp_path / "rotation.csv")
    assert sorted((int(r["angle"]), r["category"]) for r in rows) == sorted(
        (a, c) for a in (0, 45, 180) for c in CATEGORIES_RUN
    )
    assert is_png(tmp_path / "rotation.png")
    table = report_table(tmp_path / "report.md", "Recognised as")
    assert table[0] == ["object", "0°", "45°", "180°"]
    for line in table[1:]:
        for angle, cell in zip((0, 45, 180), line[1:], strict=True):
            row = next(
                r for r in rows if int(r["angle"]) == angle and paper_name(r["category"]) == line[0]
            )
            assert cell.startswith(paper_name(row["answered"]) if row["answered"] else "?")
            assert f"{float(row['own_score']):.3f}" in cell
            assert cell.endswith("✗") == (row["correct"] == "0")
    wrong = report_table(tmp_path / "report.md", "Misrecognised")
    assert [line[0] for line in wrong[1:4]] == [
        "kille: reply", "kille: refused", "kille: highest score",
    ]  # fmt: skip
    for column, angle in enumerate((0, 45, 180), start=1):
        at = [r for r in rows if int(r["angle"]) == angle]
        assert int(wrong[1][column]) == sum(r["correct"] == "0" for r in at)
        assert int(wrong[2][column]) == sum(not r["answered"] for r in at)
        assert int(wrong[3][column]) == sum(r["ranked_first"] == "0" for r in at)
    assert "At 45°:" in (tmp_path / "report.md").read_text(encoding="utf-8")


def test_generalisation_counts_follow_the_raw_results(objects_run: Path, tmp_path: Path) -> None:
    arguments = ["--models", str(objects_run / "models")]
    assert main(["eval", "generalisation", *REDUCED, *arguments, "--out", str(tmp_path)]) == 0
    rows = read_csv(tmp_path / "generalisation.csv")
    assert sorted(r["object"] for r in rows) == sorted(
        f"{c.replace(' ', '-')}-{n}" for c in CATEGORIES_RUN for n in (2, 3, 4)
    )
    assert is_png(tmp_path / "generalisation.png")
    confusion = report_table(tmp_path / "report.md", "Confusion")
    columns = confusion[0][1:]
    for line in confusion[1:]:
        shown = [r for r in rows if paper_name(r["category"]) == line[0]]
        for column, cell in zip(columns, line[1:], strict=True):
            named = [r for r in shown if paper_name(r["answered"] or "none") == column]
            assert int(cell) == len(named)
    correct = report_table(tmp_path / "report.md", "Correct per category")
    total = correct[-1]
    assert total[1] == f"{sum(r['correct'] == '1' for r in rows)} of {len(rows)}"
    assert np.all([line[2].endswith("of 3") for line in correct[1:-1]])


def test_models_folder_without_objects_is_an_error(tmp_path: Path, capsys: object) -> None:
    arguments = ["--models", str(tmp_path / "nothing"), "--out", str(tmp_path / "out")]
    assert main(["eval", "rotation", *REDUCED, *arguments]) == 1
    assert "nothing" in capsys.readouterr().err  # type: ignore[attr-defined]


def test_models_run_afresh_are_those_an_objects_run_saves(
    objects_run: Path, tmp_path: Path
) -> None:
    setting = ObjectsSetting(seed=1, rounds=2, categories=tuple(CATEGORIES_RUN), scans=3)
    with SimulatedTutor(evaluation_scene(1), 1, scans=3) as tutor:
        prepare_models(tutor, setting, None, Progress(1, "test", enabled=False))
        tutor.agent.save_to(tmp_path)
    saved = (objects_run / "models" / "objects.json").read_text(encoding="utf-8")
    assert (tmp_path / "objects.json").read_text(encoding="utf-8") == saved
