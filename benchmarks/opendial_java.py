"""Java OpenDial, built from its repository with ``javac`` alone, driven by our KilleDriver.

OpenDial's own sources are never part of kille: they are read from a git directory of
plison/opendial (``OPENDIAL_GIT``, default the mirror this machine keeps) and of fasseg/exp4j
(``EXP4J_GIT``, tag ``exp4j-0.4.7``), extracted under a temporary directory and compiled without
OpenDial's GUI and plugins (``benchmarks/opendial/stubs`` stand in for the three GUI and audio
classes the core refers to).

Run ``python benchmarks/opendial_java.py transcripts`` to write the reference transcripts of
``tests/engine/data/opendial_transcripts/`` (several runs each: OpenDial samples), the dialogues
with OpenDial's simulated user included (``simulator.*.txt``: every run differs).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import tarfile
import tempfile
from dataclasses import dataclass
from io import BytesIO
from pathlib import Path

HERE = Path(__file__).resolve().parent
DRIVER = HERE / "opendial"
OPENDIAL_GIT = Path(os.environ.get("OPENDIAL_GIT", "/work/.mirror/plison+opendial/repo"))
OPENDIAL_REF = os.environ.get("OPENDIAL_REF", "HEAD")
EXP4J_GIT = Path(os.environ.get("EXP4J_GIT", "/work/.mirror/fasseg+exp4j/repo"))
EXP4J_REF = "exp4j-0.4.7"
_LEFT_OUT = ("src/opendial/gui/", "src/opendial/plugins/")
_REPLACED = (
    "src/opendial/modules/AudioModule.java",
    "src/opendial/modules/examples/WizardControl.java",
)
TRANSCRIPTS = HERE.parent / "tests/engine/data/opendial_transcripts"
EXAMPLES = HERE.parent / "tests/engine/data/opendial_repository/domains/examples"
SCRIPTS = HERE.parent / "tests/engine/data/opendial_scripts"


@dataclass
class JavaOpenDial:
    """A compiled OpenDial: run ``KilleDriver`` commands in its source directory."""

    root: Path
    classes: Path

    def run(self, *arguments: str, timeout: float = 600) -> str:
        """The driver's standard output for one command."""
        command = ["java", "-Xss8m", "-cp", str(self.classes), "KilleDriver", *arguments]
        done = subprocess.run(
            command, cwd=self.root, capture_output=True, text=True, timeout=timeout, check=False
        )
        if done.returncode != 0:
            raise RuntimeError(f"KilleDriver {' '.join(arguments)} failed:\n{done.stderr[-2000:]}")
        return done.stdout


def unavailable() -> str | None:
    """Why Java OpenDial cannot be built here, or None when it can."""
    for tool in ("javac", "java", "git"):
        if shutil.which(tool) is None:
            return f"no '{tool}' on this machine"
    for git_dir in (OPENDIAL_GIT, EXP4J_GIT):
        if not git_dir.is_dir():
            return f"no git directory {git_dir} (set OPENDIAL_GIT / EXP4J_GIT)"
    return None


def build(directory: Path) -> JavaOpenDial:
    """Extract and compile OpenDial, exp4j 0.4.7 and the driver under ``directory``."""
    root = directory / "opendial"
    _extract(OPENDIAL_GIT, OPENDIAL_REF, root)
    _extract(EXP4J_GIT, EXP4J_REF, directory / "exp4j")
    sources = [
        path
        for path in sorted((root / "src").rglob("*.java"))
        if not str(path.relative_to(root)).startswith(_LEFT_OUT)
        and str(path.relative_to(root)) not in _REPLACED
    ]
    sources.append(root / "src/opendial/gui/TextOnlyInterface.java")
    sources += sorted((directory / "exp4j/src/main").rglob("*.java"))
    sources += sorted(DRIVER.rglob("*.java"))
    classes = directory / "classes"
    classes.mkdir(exist_ok=True)
    listing = directory / "sources.txt"
    listing.write_text("\n".join(str(p) for p in sources), encoding="utf-8")
    command = ["javac", "-nowarn", "-encoding", "UTF-8", "-d", str(classes), f"@{listing}"]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"javac failed:\n{done.stderr[-3000:]}")
    return JavaOpenDial(root, classes)


def _extract(git_dir: Path, ref: str, target: Path) -> None:
    archive = subprocess.run(
        ["git", "-C", str(git_dir), "archive", ref], capture_output=True, check=True
    ).stdout
    target.mkdir(parents=True, exist_ok=True)
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(target, filter="data")


EXAMPLE_DIALOGUES = {
    "step-by-step": "example-step-by-step_fixed.xml",
    "flightbooking": "example-flightbooking.xml",
    "pizzas": "example-pizzas.xml",
    "pizzas-v2": "example-pizzas-v2.xml",
}
"""The scripted example dialogues: script name -> domain of ``domains/examples``."""
SIMULATED_DIALOGUES = {"simulator": ("example-step-by-step_params.xml", "example-simulator.xml")}
"""Dialogues with OpenDial's simulated user: name -> (system domain, user domain)."""
SIMULATED_TURNS = 20
SIMULATED_RUNS = 4


def write_transcripts(java: JavaOpenDial, runs: int) -> None:
    """Play every scripted dialogue ``runs`` times; keep each distinct transcript once."""
    TRANSCRIPTS.mkdir(parents=True, exist_ok=True)
    for name, domain in EXAMPLE_DIALOGUES.items():
        script = SCRIPTS / f"{name}.txt"
        seen: list[str] = []
        for _ in range(runs):
            text = java.run("run", str(EXAMPLES / domain), str(script))
            if text not in seen:
                seen.append(text)
        for stale in TRANSCRIPTS.glob(f"{name}.*.txt"):
            stale.unlink()
        for index, text in enumerate(seen, 1):
            (TRANSCRIPTS / f"{name}.{index}.txt").write_text(text, encoding="utf-8")
        print(f"{name}: {len(seen)} distinct transcript(s) in {runs} runs")
    for name, (domain, user) in SIMULATED_DIALOGUES.items():
        for stale in TRANSCRIPTS.glob(f"{name}.*.txt"):
            stale.unlink()
        for index in range(1, SIMULATED_RUNS + 1):  # each differs: OpenDial's user samples
            text = java.run(
                "simulate", str(EXAMPLES / domain), str(EXAMPLES / user), str(SIMULATED_TURNS)
            )
            (TRANSCRIPTS / f"{name}.{index}.txt").write_text(text, encoding="utf-8")
        print(f"{name}: {SIMULATED_RUNS} simulated dialogues of {SIMULATED_TURNS} turns")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("command", choices=["transcripts", "check"])
    parser.add_argument("--runs", type=int, default=10, help="runs of each dialogue")
    args = parser.parse_args()
    reason = unavailable()
    if reason:
        raise SystemExit(f"cannot build Java OpenDial: {reason}")
    with tempfile.TemporaryDirectory(prefix="opendial-") as directory:
        java = build(Path(directory))
        if args.command == "transcripts":
            write_transcripts(java, args.runs)
        else:
            repository = HERE.parent / "tests/engine/data/opendial_repository"
            files = sorted(str(p) for p in repository.rglob("*.xml"))
            print(java.run("check", *files), end="")


if __name__ == "__main__":
    main()
