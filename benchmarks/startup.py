"""How fast processes start: ``kille --help`` and ``--version``, and what the camera node loads.

Each command runs in a fresh interpreter (``python -m kille.cli``) several times; the figures are
the median wall-clock and CPU time of the child process (target: under 0.3 s each, judged on CPU
time, which a busy shared machine does not inflate), beside a bare interpreter's. The camera
node's figure is the number of kille modules ``import kille.net.camera_node`` loads (it must not
load the scenario runner, the engine, the parser or the agent).

    .venv/bin/python benchmarks/startup.py [--runs 7]
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time

COMMANDS = (
    ("kille --help", ["-m", "kille.cli", "--help"]),
    ("kille --version", ["-m", "kille.cli", "--version"]),
)
BARE = ("python -c pass", ["-c", "pass"])
TARGET = 0.3
COUNT_MODULES = (
    "import sys, kille.net.camera_node; "
    "names = sorted(m for m in sys.modules if m == 'kille' or m.startswith('kille.')); "
    "print(len(names)); print(' '.join(names))"
)


def _child_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def time_command(arguments: list[str], runs: int) -> tuple[float, float]:
    """Median wall-clock and CPU seconds of ``python ARGUMENTS``."""
    walls, cpus = [], []
    for _ in range(runs):
        cpu, start = _child_cpu(), time.perf_counter()
        subprocess.run(
            [sys.executable, *arguments],
            check=True,
            stdout=subprocess.DEVNULL,
            env=os.environ,
        )
        walls.append(time.perf_counter() - start)
        cpus.append(_child_cpu() - cpu)
    return statistics.median(walls), statistics.median(cpus)


def camera_node_modules() -> list[str]:
    """The kille modules a camera node process loads when it imports its module."""
    output = subprocess.run(
        [sys.executable, "-c", COUNT_MODULES], check=True, capture_output=True, text=True
    ).stdout.splitlines()
    return output[1].split() if len(output) > 1 else []


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7, help="runs per command (7)")
    args = parser.parse_args()
    for name, arguments in (*COMMANDS, BARE):
        wall, cpu = time_command(arguments, args.runs)
        verdict = "ok" if cpu < TARGET else f"over the {TARGET} s target"
        print(f"{name}: median {wall * 1000:.0f} ms wall, {cpu * 1000:.0f} ms CPU ({verdict})")
    modules = camera_node_modules()
    heavy = [m for m in modules if m.split(".")[1:2] in (["agent"], ["engine"], ["parser"])]
    print(f"camera node: {len(modules)} kille modules" + (f", heavy: {heavy}" if heavy else ""))


if __name__ == "__main__":
    main()
