"""kille eval grounding: a tiny suite end to end, and the expected answers from the scenes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from eval_tables import is_png, number, report_table

from kille.cli import main
from kille.evaluation.grounding import render, view_of
from kille.evaluation.grounding_cases import (
    Description,
    View,
    fitting,
    generate_cases,
    indefinite,
    relation_truth,
)
from kille.evaluation.grounding_scenes import GeneratedScene, SceneObject, generate_scene
from kille.evaluation.reporting import read_csv


def test_a_tiny_suite_writes_a_report_that_follows_its_cases(tmp_path: Path) -> None:
    arguments = ["--scenes", "3", "--expressions", "6", "--paper-scenes", "1",
                 "--repetitions", "1", "--unknown-scans", "0", "--seed", "3"]  # fmt: skip
    assert main(["eval", "grounding", *arguments, "--out", str(tmp_path), "--no-progress"]) == 0
    cases = read_csv(tmp_path / "cases.csv")
    assert cases and all(r["got"] != "crash" for r in cases)
    assert {r["scene"] for r in cases} >= {"s1"}  # the empty table is asked about too
    assert all(r["expected"] == "none" for r in cases if r["scene"] == "s1")
    targets = report_table(tmp_path / "report.md", "Against the targets")
    right = np.mean([int(r["correct"]) for r in cases])
    assert number(targets[1][1]) == pytest.approx(right, abs=0.001)
    paper = read_csv(tmp_path / "paper.csv")
    assert len(paper) == 5 and all(r["expected"] in ("one", "any") for r in paper)
    asked = [r["utterance"].split()[3] for r in paper if r["determiner"] == "a"]
    assert asked and all(a in ("a", "an") for a in asked)
    assert not any(" a orange" in r["utterance"] for r in paper)
    for picture in (tmp_path / "failures").glob("*.png"):
        assert is_png(picture)


def test_the_indefinite_article_fits_the_next_word() -> None:
    assert indefinite("orange object") == "an"
    assert indefinite("red object") == "a"
    assert indefinite("") == "a"


def test_the_hard_world_is_refused_with_the_reason(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["eval", "grounding", "--world", "hard", "--no-progress"]) != 0
    assert "--world hard is not supported" in capsys.readouterr().err


def item(object_id: str, x: float, y: float, size: float = 0.06) -> SceneObject:
    return SceneObject(object_id, "red", 1.0, "small", "cylinder", (size, size, size), x, y, 0.0,
                       "plain")  # fmt: skip


def test_behind_is_judged_from_the_landmark_s_extent_and_the_angle() -> None:
    landmark = SceneObject("l", "blue", 1.0, "big", "box", (0.3, 0.1, 0.08), 0.0, 1.5, 0.0, "plain")
    assert relation_truth("behind", item("a", 0.12, 1.65), landmark) is True  # behind its end
    assert relation_truth("behind", item("b", 0.3, 1.52), landmark) is False  # beside it
    assert relation_truth("left of", item("c", -0.3, 1.52), landmark) is True
    assert relation_truth("near", item("d", 0.25, 1.5), landmark) is True
    assert relation_truth("close to", item("d", 0.25, 1.5), landmark) is not True


def test_expected_answers_come_from_the_scene_definition() -> None:
    scene = generate_scene(11, count=8)
    with render(scene) as backend:
        frame = backend.read()
    view = view_of(scene, frame)
    for colour in {o.colour for o in scene.objects}:
        fits = fitting(scene, view, Description(colour=colour))
        if fits is not None:
            painted = {o.id for o in scene.objects if o.colour == colour and view.seen(o.id)}
            assert set(fits) == painted
    cases = generate_cases(scene, view, 20, np.random.default_rng(0))
    assert cases and len({c.utterance for c in cases}) == len(cases)
    for case in cases:
        if case.expected == "ambiguous":
            assert case.determiner == "the" and len(case.referents) > 1
        if case.expected == "one":
            assert len(case.referents) == 1


def test_generated_scenes_are_lit_by_light_of_varied_colour() -> None:
    scenes = [generate_scene(seed, count=2) for seed in range(12)]
    kelvins = [scene.document["lights"]["temperature"] for scene in scenes]
    assert all(2700 <= k <= 8000 for k in kelvins) and max(kelvins) - min(kelvins) > 2000
    warmths = {p for scene in scenes for p in scene.properties if p.endswith(" light")}
    assert {"warm light", "white light"} <= warmths


def test_after_the_a_location_word_places_the_object_among_the_candidates() -> None:
    objects = (item("a", 0.1, 1.4), item("b", 0.2, 1.4), item("c", 0.3, 1.4))
    scene = GeneratedScene("s", {}, objects, ())
    every = {o.id: 1000 for o in objects}
    view = View(every, dict.fromkeys(every, 1.0), {"a": 0.55, "b": 0.72, "c": 0.9})
    left = Description(location="left")
    assert fitting(scene, view, left) == []  # none in the left of the image: "is there one …?"
    assert fitting(scene, view, left, relative=True) == ["a"]  # "the object on the left"
    assert fitting(scene, view, Description(location="right"), relative=True) == ["c"]
    middle = View(every, dict.fromkeys(every, 1.0), {"a": 0.55, "b": 0.69, "c": 0.9})
    assert fitting(scene, middle, left, relative=True) is None  # b 40 % across them: vague
    alone = View(every, dict.fromkeys(every, 1.0), {"a": 0.6, "b": 0.61, "c": 0.62})
    assert fitting(scene, alone, left, relative=True) == []  # not spread: the image counts
