"""The spoken scenario of docs/speech.md passes; its voice specs and options exist."""

from __future__ import annotations

import re
from pathlib import Path

from kille.agent.scenario import run_scenario
from kille.cli import build_parser
from kille.speech.synthesis import voice

DOC = (Path(__file__).resolve().parents[2] / "docs" / "speech.md").read_text("utf-8")


def test_the_documented_spoken_scenario_passes(tmp_path: Path) -> None:
    (block,) = re.findall(r"```yaml\n(.*?)```", DOC, re.DOTALL)
    path = tmp_path / "spoken.yaml"
    path.write_text(block, "utf-8")
    outcome = run_scenario(path)
    assert outcome.passed, outcome.failure
    assert [t.text for t in outcome.transcript if t.speaker == "heard"] == [
        "this is a cup",
        "what is this",
    ]


def test_documented_voices_and_options() -> None:
    for spec in set(re.findall(r"`((?:espeak|festival):[\w+@-]+)`", DOC)):
        voice(spec)
    options = ["--speech", "a.wav", "--microphone", "--voice", "espeak:en-us", "--say-to", "d"]
    for command in (["console"], ["node", "speech"]):
        args = build_parser().parse_args([*command, *options, "--stock-model"])
        assert (args.speech, args.microphone, args.voice) == ([Path("a.wav")], True, "espeak:en-us")
        assert (args.say_to, args.stock_model) == (Path("d"), True)
    for option in options[::2]:
        assert f"`{option}" in DOC
