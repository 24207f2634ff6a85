"""kille eval relations: the split frame of reference, the evaluators, and the report's tables
recomputed from tests.csv and examples.csv."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from eval_tables import is_png, number, report_table
from sklearn.metrics import cohen_kappa_score

from kille.cli import main
from kille.evaluation.relations import (
    BEHIND,
    CLOSE,
    DESCRIPTIONS,
    EVALUATORS,
    FRONT,
    LEFT,
    LOCATIONS,
    NEAR,
    RIGHT,
    SHORT,
    described_relation,
)
from kille.evaluation.reporting import read_csv


@pytest.fixture(scope="module")
def relations_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("relations")
    arguments = ["--repeats", "1", "--test-repeats", "1", "--scans", "2", "--seed", "3"]
    assert main(["eval", "relations", *arguments, "--out", str(out), "--no-progress"]) == 0
    return out


def test_sixteen_locations_with_the_split_frame_of_reference() -> None:
    assert len(LOCATIONS) == 16
    by_place = {(loc.direction, loc.ring): loc for loc in LOCATIONS}
    assert by_place[(0, "far")].applicable() == (LEFT,)  # +x: the tutor's left
    assert by_place[(180, "far")].applicable() == (RIGHT,)
    assert by_place[(90, "far")].applicable() == (BEHIND,)  # away from the robot
    assert by_place[(270, "near")].applicable() == (FRONT, CLOSE, NEAR)
    assert set(by_place[(45, "near")].applicable()) == {BEHIND, LEFT, CLOSE, NEAR}
    assert by_place[(270, "far")].offset[2] < 0 < by_place[(90, "far")].offset[2]


def test_evaluators_have_their_own_preferences() -> None:
    first, second = EVALUATORS
    diagonal = next(loc for loc in LOCATIONS if loc.direction == 135 and loc.ring == "far")
    assert (first.choose(diagonal), second.choose(diagonal)) == (BEHIND, RIGHT)
    inner = next(loc for loc in LOCATIONS if loc.direction == 315 and loc.ring == "near")
    assert (first.choose(inner), second.choose(inner)) == (FRONT, CLOSE)
    assert first.judge(inner, FRONT) == "Independent"
    assert first.judge(inner, NEAR) == "Secondary"
    assert first.judge(inner, BEHIND) == "Incorrect"
    assert first.judge(inner, None) == "Incorrect"


def test_described_relation_reads_the_reply() -> None:
    assert described_relation("The book is to the left of the car.") == LEFT
    assert described_relation("The car is behind the book.") == FRONT
    assert described_relation("The car is close to the book.") == CLOSE
    assert described_relation("The cup is behind the book.") is None
    assert described_relation("I need to see two objects I know to tell where they are.") is None


def test_table2_counts_the_judgements(relations_run: Path) -> None:
    tests = read_csv(relations_run / "tests.csv")
    assert len(tests) == 16
    assert is_png(relations_run / "confusion.png")
    table = report_table(relations_run / "report.md", "Observed agreement")
    counts = {line[0]: line for line in table[1:]}
    for kind in ("Independent", "Secondary", "Incorrect"):
        first = sum(t["judgement1"] == kind for t in tests)
        second = sum(t["judgement2"] == kind for t in tests)
        assert [int(counts[kind][1]), int(counts[kind][3]), int(counts[kind][5])] == [
            first, second, first + second
        ]  # fmt: skip
        assert number(counts[kind][6]) == pytest.approx((first + second) / 32, abs=1e-4)
    for test in tests:
        for choice, judgement in ((test["evaluator1"], test["judgement1"]),
                                  (test["evaluator2"], test["judgement2"])):  # fmt: skip
            assert (judgement == "Independent") == (test["system"] == choice)


def test_table3_is_choices_against_the_system(relations_run: Path) -> None:
    tests = read_csv(relations_run / "tests.csv")
    table = report_table(relations_run / "report.md", "Evaluators (rows)")
    columns = table[0][1:-1]
    for line in table[1:-1]:
        for column, cell in zip(columns, line[1:-1], strict=True):
            expected = sum(
                (SHORT[t["evaluator1"]] == line[0]) + (SHORT[t["evaluator2"]] == line[0])
                for t in tests
                if SHORT.get(t["system"], "none") == column
            )
            assert int(cell) == expected
    assert table[-1][-1] == "32"


def test_kappas_recomputed(relations_run: Path) -> None:
    tests = read_csv(relations_run / "tests.csv")
    labels = [*DESCRIPTIONS, "none"]
    first = [t["evaluator1"] for t in tests]
    second = [t["evaluator2"] for t in tests]
    system = [t["system"] or "none" for t in tests]
    table = {line[0]: number(line[1]) for line in report_table(relations_run / "report.md",
                                                                "Cohen's kappa")[1:]}  # fmt: skip
    expected = cohen_kappa_score(first + second, system + system, labels=labels)
    assert table["evaluators and system"] == pytest.approx(expected, abs=1e-4)
    assert table["evaluators"] == pytest.approx(
        cohen_kappa_score(first, second, labels=labels), abs=1e-4
    )


def test_mean_offsets_from_the_learned_examples(relations_run: Path) -> None:
    examples = read_csv(relations_run / "examples.csv")
    lessons = read_csv(relations_run / "lessons.csv")
    assert len(lessons) == 16 and 0 < len(examples) <= 32  # each relation and its converse
    table = report_table(relations_run / "report.md", "Average x, y, z")
    for line in table[1:]:
        points = np.array(
            [[float(e[a]) for a in "xyz"] for e in examples if e["description"] == line[0]]
        )
        np.testing.assert_allclose([number(c) for c in line[1:4]], points.mean(axis=0), atol=5e-4)
        assert int(line[4]) == len(points)
    assert is_png(relations_run / "mean_offsets.png")
    assert is_png(relations_run / "templates.png")
    lefts = [float(e["x"]) for e in examples if e["description"] == LEFT]
    assert not lefts or np.mean(lefts) > 0  # the tutor's left is the camera's +x
