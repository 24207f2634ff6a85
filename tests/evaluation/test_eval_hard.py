"""The protocols in the hard world, with the paper's algorithm beside kille (miniature runs)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kille.cli import main
from kille.evaluation.relations import (
    BEHIND,
    CLOSE,
    DISAGREEING_EVALUATORS,
    LEFT,
    LOCATIONS,
    evaluators_of,
)
from kille.evaluation.reporting import read_csv

SMALL = ["--world", "hard", "--baseline", "--rounds", "1", "--categories", "2", "--scans", "1"]


@pytest.fixture(scope="module")
def hard_objects(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("hard-objects")
    folders = ["--out", str(out), "--models", str(out / "models")]
    assert main(["eval", "objects", *SMALL, *folders, "--no-progress"]) == 0
    return out


def test_objects_report_sets_the_baseline_beside_kille(hard_objects: Path) -> None:
    text = (hard_objects / "report.md").read_text(encoding="utf-8")
    assert "World: the hard world" in text
    assert "| object | own score | baseline | paper | recognised as | baseline |" in text
    assert "baseline: reply" in text and "the baseline (target: at least 1.5×)" in text
    assert (hard_objects / "hardest.png").stat().st_size > 1000
    baseline = (hard_objects / "baseline" / "report.md").read_text(encoding="utf-8")
    assert "the paper's algorithm: SIFT only, pairwise FLANN" in baseline
    assert (hard_objects / "models" / "baseline" / "objects.json").is_file()
    assert len(read_csv(hard_objects / "baseline" / "queries.csv")) == 2


def test_generalisation_on_the_worlds_own_new_instances(hard_objects: Path, tmp_path: Path) -> None:
    models = ["--models", str(hard_objects / "models"), "--instances", "3"]
    assert (
        main(["eval", "generalisation", *SMALL, *models, "--out", str(tmp_path), "--no-progress"])
        == 0
    )
    rows = read_csv(tmp_path / "generalisation.csv")
    assert [r["object"] for r in rows] == [
        f"{c}-{n}" for c in ("apple", "banana") for n in (2, 3, 4)
    ]
    assert len(read_csv(tmp_path / "baseline" / "generalisation.csv")) == 6
    text = (tmp_path / "report.md").read_text(encoding="utf-8")
    assert "| category | kille | baseline | paper |" in text
    ranked = sum(r["ranked_first"] == "1" for r in rows)
    replied = sum(r["correct"] == "1" for r in rows)
    assert f"(the paper's measure): kille {ranked} of 6; replies naming it: {replied} of 6" in text
    theirs = read_csv(tmp_path / "baseline" / "generalisation.csv")
    assert all(r["answered"] for r in theirs)  # the paper's algorithm names the closest match
    assert all((r["correct"] == "1") == (r["ranked_first"] == "1") for r in theirs)
    assert "the paper's algorithm names the closest match" in text
    assert re.search(r"without the category shown .*: refused [0-6] of 6 \(", text)
    assert "without the category shown" not in (tmp_path / "baseline" / "report.md").read_text()


def test_the_hard_world_makes_no_more_instances_than_it_has(hard_objects: Path) -> None:
    models = ["--models", str(hard_objects / "models"), "--instances", "4"]
    assert main(["eval", "generalisation", *SMALL, *models, "--no-progress"]) == 1


def test_the_hard_worlds_evaluators_disagree_on_diagonals() -> None:
    first, second = evaluators_of("hard")
    assert (first, second) == DISAGREEING_EVALUATORS
    diagonal = next(x for x in LOCATIONS if x.ring == "far" and x.direction == 45)
    assert first.accepts(diagonal, BEHIND) and not second.accepts(diagonal, BEHIND)
    assert first.accepts(diagonal, LEFT) and second.accepts(diagonal, LEFT)
    assert (
        second.judge(diagonal, BEHIND) == "Incorrect"
        and first.judge(diagonal, BEHIND) != "Incorrect"
    )
    inner = next(x for x in LOCATIONS if x.ring == "near" and x.direction == 135)
    assert second.choose(inner) == CLOSE and first.choose(inner) == BEHIND
    straight = next(x for x in LOCATIONS if x.direction == 90)
    assert first.accepts(straight, BEHIND) and second.accepts(straight, BEHIND)
    easy = evaluators_of("easy")
    assert easy[1].accepts(diagonal, BEHIND)  # the easy world's evaluators accept what holds


def test_the_command_lines_worlds_are_the_evaluations() -> None:
    from kille.commands.evaluate import WORLD_NAMES
    from kille.evaluation.tutor import WORLDS

    assert set(WORLD_NAMES) == set(WORLDS)
