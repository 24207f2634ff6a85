"""Hostile domain files (the cases of ``tests/engine/test_hostile_domains.py``): how long
refusing each takes and how much memory it needs, each in a fresh process (target: under 1 s
and a few hundred MB; the peak includes kille's own imports, about 200 MB).

Run: ``python benchmarks/hostile_domains.py``.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "engine"))
from test_hostile_domains import HOSTILE  # noqa: E402

PROBE = """
import json, resource, sys, time
from kille.engine.readers.loader import load_domain
from kille.errors import DomainError
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
start = time.perf_counter()
try:
    load_domain(sys.argv[1])
    outcome = "loaded"
except DomainError:
    outcome = "refused"
seconds = time.perf_counter() - start
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(json.dumps({"outcome": outcome, "seconds": seconds, "before": before, "peak": peak}))
"""


def measure(name: str, text: str, folder: Path) -> dict[str, Any]:
    """Refuse one file in a fresh process: outcome, seconds, peak memory in KB."""
    path = folder / name
    path.write_text(text, encoding="utf-8")
    done = subprocess.run(
        [sys.executable, "-c", PROBE, str(path)], capture_output=True, text=True, check=True
    )
    return dict(json.loads(done.stdout))


def main() -> None:
    print(f"{'file':<26} {'outcome':<8} {'time':>9} {'peak MB':>8} {'+MB':>6}")
    with tempfile.TemporaryDirectory() as folder:
        for name, (text, _) in sorted(HOSTILE.items()):
            r = measure(name, text, Path(folder))
            grown = (r["peak"] - r["before"]) / 1024
            print(
                f"{name:<26} {r['outcome']:<8} {r['seconds'] * 1000:7.0f} ms"
                f" {r['peak'] / 1024:8.0f} {grown:6.0f}"
            )


if __name__ == "__main__":
    main()
