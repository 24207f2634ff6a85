"""kille eval attention: the summary recomputed from times.csv."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from eval_tables import is_png, number, report_table

from kille.cli import main
from kille.evaluation.reporting import read_csv


def test_summary_follows_the_raw_times(tmp_path: Path) -> None:
    arguments = ["--sizes", "5", "--repetitions", "1", "--scenes", "1", "--no-progress"]
    assert main(["eval", "attention", *arguments, "--out", str(tmp_path)]) == 0
    rows = read_csv(tmp_path / "times.csv")
    assert {r["object"] for r in rows} == {f"O{i}" for i in range(1, 6)}
    with_attention = [float(r["seconds"]) * 1e3 for r in rows if r["attention"] == "1"]
    without = [float(r["seconds"]) * 1e3 for r in rows if r["attention"] == "0"]
    summary = report_table(tmp_path / "report.md", "Summary")
    line = summary[1]
    assert line[0] == "5"
    assert number(line[1]) == pytest.approx(np.mean(with_attention), abs=0.01)
    assert number(line[2]) == pytest.approx(np.mean(without), abs=0.01)
    assert number(line[3]) == pytest.approx(np.mean(without) / np.mean(with_attention), abs=0.01)
    assert is_png(tmp_path / "times_5_scenes.png")
    assert is_png(tmp_path / "times_5_objects.png")


def test_the_hard_world_lends_its_sensor_faults_and_light() -> None:
    from kille.evaluation.attention import frames_of, scene_document

    easy, hard = scene_document(5, 7), scene_document(5, 7, "hard")
    assert easy["objects"] == hard["objects"]
    assert hard["sensor"]["depth_shadows"] and hard["lights"]["specular"] > 0
    easy_frame, hard_frame = frames_of(easy, 1)[0], frames_of(hard, 1)[0]
    holes = [int(np.isnan(f.depth).sum()) for f in (easy_frame, hard_frame)]
    assert holes[1] > 1.5 * holes[0]  # projector shadows and edge holes


def test_attention_runs_in_the_hard_world(tmp_path: Path) -> None:
    arguments = ["--sizes", "5", "--repetitions", "1", "--scenes", "1", "--no-progress"]
    assert main(["eval", "attention", "--world", "hard", *arguments, "--out", str(tmp_path)]) == 0
    assert "World: the hard world's sensor and light" in (tmp_path / "report.md").read_text()
    assert len(read_csv(tmp_path / "times.csv")) == 10
