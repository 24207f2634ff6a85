"""Every ``kille ...`` command line in the README's and the docs' code blocks runs: exit 0 (or
1 where the doc shows an error right after it), sensible output, no traceback. The lines of one
page run in order in one folder, so a page can teach a memory and then use it."""

from __future__ import annotations

import io
import re
import shlex
import shutil
import sys
from pathlib import Path

import pytest

from kille.cli import main

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "tests/engine/data/opendial_repository/domains/examples"
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
ELSEWHERE = {
    "kinect": "needs a Kinect (tests/backends/test_kinect.py runs the backend through fakenect)",
    "--connect": "a process of the distributed mode (tests/net/test_net_docs.py starts them)",
    "--config": "a process of the distributed mode (tests/net/test_net_docs.py starts them)",
    "kille node": "a process of the distributed mode (tests/net/test_net_docs.py starts them)",
    "router": "a process of the distributed mode (tests/net/test_net_docs.py starts them)",
    "kille eval": "minutes of evaluation (tests/evaluation/test_eval_docs.py runs it)",
    "broken.yaml": "a file the page shows only in part (its docs test writes it)",
    "moved.yaml": "a file the page shows only in part (its docs test writes it)",
    "my-scene.yaml": "a file the page shows only in part (its docs test writes it)",
    "pip install": "installs kille",
    "kille web": "a server that runs until stopped (tests/web/ start it)",
    "--microphone": "a sound device (tests/speech/test_microphone.py: a recording)",
    "--speech": "WAV files of the tutor's own (tests/speech/ synthesise and play them)",
}
SHOWN_DAMAGED = {
    "model-format.md": "shows a damaged memory (tests/agent/test_memory_safety.py damages one)",
}


def _commands(page: Path) -> list[tuple[str, str | None, bool]]:
    """(command line, text piped in, whether the page shows an error after it) of a page."""
    found = []
    for block in re.findall(r"```[a-z]*\n(.*?)```", page.read_text(encoding="utf-8"), re.S):
        lines = block.splitlines()
        for index, line in enumerate(lines):
            text = re.sub(r"^\$ ", "", line.strip())
            text = re.sub(r"\s+#.*$", "", text).removesuffix(";").split("; echo")[0]
            piped = None
            if " | kille " in text and text.startswith("printf "):
                printed, text = text.split(" | ", 1)
                piped = shlex.split(printed)[1].encode().decode("unicode_escape")
            if not text.startswith("kille ") or text.endswith("\\"):
                continue
            after = lines[index + 1].strip() if index + 1 < len(lines) else ""
            found.append((text, piped, after.startswith("kille: error:")))
    return found


CASES = [
    pytest.param(page, command, id=f"{page.name}:{command[0][:60]}")
    for page in PAGES
    for command in _commands(page)
]


def test_the_pages_hold_command_lines() -> None:
    assert len(CASES) > 25
    assert any("kille parse" in c.values[1][0] for c in CASES)  # type: ignore[index]


@pytest.fixture(scope="module")
def folders(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """One working folder per page, holding what its commands read."""
    made = {}
    for page in PAGES:
        folder = tmp_path_factory.mktemp(page.stem)
        shutil.copytree(ROOT / "scenarios", folder / "scenarios")
        shutil.copy(
            ROOT / "tests/engine/data/opendial/example-step-by-step_fixed.xml",
            folder / "example-step-by-step.xml",
        )
        for example in ("example-step-by-step_params.xml", "example-simulator.xml"):
            shutil.copy(EXAMPLES / example, folder / example)
        made[page.name] = folder
    return made


@pytest.mark.parametrize(("page", "command"), CASES)
def test_a_documented_command_runs(
    page: Path,
    command: tuple[str, str | None, bool],
    folders: dict[str, Path],
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    line, piped, shows_error = command
    reason = next((why for key, why in ELSEWHERE.items() if key in line), None)
    if shows_error and page.name in SHOWN_DAMAGED:
        reason = SHOWN_DAMAGED[page.name]
    if reason is not None:
        pytest.skip(reason)
    monkeypatch.chdir(folders[page.name])
    monkeypatch.setattr(sys, "stdin", io.StringIO(piped or ""))
    code = main(shlex.split(line)[1:])
    out, err = capsys.readouterr()
    assert code == (1 if shows_error else 0), f"{line}\n{out}\n{err}"
    assert "Traceback" not in err
    assert out.strip() or err.strip() or line.startswith("kille console")
    if "kille parse" in line or "kille ground" in line:
        assert "NotUnderstood" not in out, out
