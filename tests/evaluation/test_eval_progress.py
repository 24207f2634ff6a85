"""The progress bar and the simulated tutor's small pieces."""

from __future__ import annotations

import io

import pytest

from kille.evaluation.progress import Progress
from kille.evaluation.reporting import markdown_table
from kille.evaluation.tutor import Answer, answered_label, evaluation_scene, instance_id


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_plain_stream_gets_a_line_per_tenth() -> None:
    stream = io.StringIO()
    progress = Progress(40, "objects", stream)
    for _ in range(40):
        progress.advance()
    progress.close()
    lines = stream.getvalue().splitlines()
    assert lines[0] == "objects: 1/40 (2%)"
    assert lines[-1] == "objects: 40/40 (100%)"
    assert len(lines) == 11


def test_terminal_gets_a_bar_redrawn_in_place() -> None:
    stream = _Terminal()
    progress = Progress(2, "rotation", stream)
    progress.advance()
    progress.advance()
    progress.close()
    text = stream.getvalue()
    assert text.count("\r") == 2 and text.endswith("] 2/2\n")
    assert "#" * 30 in text


def test_disabled_progress_writes_nothing() -> None:
    stream = io.StringIO()
    Progress(3, "x", stream, enabled=False).advance(3)
    assert stream.getvalue() == ""


@pytest.mark.parametrize(
    ("reply", "label"),
    [
        ("This is a cup.", "cup"),
        ("I think this is a teddy bear, but I cannot recognise a teddy bear reliably yet.",
         "teddy bear"),
        ("The object is thought to be a shoe-box, but it might also be a car.", "shoe-box"),
        ("I do not know what this is. What is it?", None),
    ],
)  # fmt: skip
def test_answered_label(reply: str, label: str | None) -> None:
    assert answered_label(reply) == label


def test_correct_next_incorrect() -> None:
    answer = Answer("cup-1", "cup", "This is a cup.", "cup", (("cup", 0.5), ("book", 0.2)))
    assert answer.correct and answer.correct_next_incorrect == pytest.approx(0.3)
    wrong = Answer("cap-1", "cap", "This is a banana.", "banana", (("banana", 0.3), ("cap", 0.1)))
    assert not wrong.correct and wrong.correct_next_incorrect == pytest.approx(-0.2)


def test_evaluation_scene_empties_the_table_and_adds_instances() -> None:
    scene = evaluation_scene(5, extra_instances=1)
    assert scene.seed == 5 and all(o.place is None for o in scene.objects)
    extra = scene.object(instance_id("paint can", 4))
    first = scene.object("paint-can-1")
    assert extra.shape == first.shape and extra.texture.style == first.texture.style
    assert extra.texture.seed != first.texture.seed


def test_markdown_table() -> None:
    assert markdown_table(["a", "b"], [[1, 0.5], [None, "x"]]) == (
        "| a | b |\n|---|---|\n| 1 | 0.500 |\n| – | x |"
    )
