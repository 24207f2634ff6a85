"""The evaluation docs: every command they show parses, every report they link exists."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from kille.cli import build_parser

DOCS = Path(__file__).resolve().parents[2] / "docs"
COMMAND = re.compile(r"`kille (eval [^`]+)`")


def _commands(name: str) -> list[str]:
    return COMMAND.findall((DOCS / name).read_text(encoding="utf-8"))


@pytest.mark.parametrize("name", ["evaluation.md", "results/README.md"])
def test_documented_commands_parse(name: str) -> None:
    commands = [c for c in _commands(name) if "PROTOCOL" not in c and "…" not in c]
    assert commands
    for command in commands:
        args = build_parser().parse_args(shlex.split(command))
        assert callable(args.handler), command


def test_results_readme_links_every_report() -> None:
    readme = (DOCS / "results" / "README.md").read_text(encoding="utf-8")
    links = re.findall(r"\]\(([\w-]+/report\.md)\)", readme)
    assert {"objects/report.md", "relations/report.md", "attention/report.md"} <= set(links)
    for link in links:
        assert (DOCS / "results" / link).is_file(), link
    for command in _commands("results/README.md"):
        out = shlex.split(command)[shlex.split(command).index("--out") + 1]
        assert (DOCS.parent / out / "report.md").is_file(), command
