"""Inference: exact tables by default; seeded sampling when tables grow, the same answer on
every run whatever Python's hash seed."""

import os
import subprocess
import sys
from pathlib import Path

import pytest
from engine_helpers import make_system

WIDE = """
initial_state:
  a: {a1: 0.2, a2: 0.2, a3: 0.2, a4: 0.2, a5: 0.2}
  b: {b1: 0.2, b2: 0.2, b3: 0.2, b4: 0.2, b5: 0.2}
  c: {c1: 0.2, c2: 0.2, c3: 0.2, c4: 0.2, c5: 0.2}
  s: {"[x, y]": 0.5, "[y, z]": 0.5}
models:
  - id: m
    trigger: [a, b, c]
    rules:
      - id: all_first
        cases:
          - if: [{var: a, equals: a1}, {var: s, contains: x}]
            then: {set: {hit: "yes"}}
          - if: {any: [{var: b, equals: b1}, {var: c, equals: c1}]}
            then: {set: {hit: "maybe"}}
"""


def exact(tmp_path: Path) -> dict[str, float]:
    system = make_system(WIDE, tmp_path, prune_threshold=0.0)
    return {v: system.query("hit").prob(v) for v in ("yes", "maybe", "None")}


def test_exact_inference(tmp_path: Path) -> None:
    result = exact(tmp_path)
    assert result["yes"] == pytest.approx(0.1)
    assert result["maybe"] == pytest.approx(0.9 * 0.36)


def test_large_tables_are_sampled_deterministically(tmp_path: Path) -> None:
    settings = {"max_table_size": 60, "sample_count": 3000, "prune_threshold": 0.0}
    first = make_system(WIDE, tmp_path, **settings).query("hit").items()
    second = make_system(WIDE, tmp_path, **settings).query("hit").items()
    assert first == second
    sampled = dict(first)
    for value, probability in exact(tmp_path).items():
        assert sampled.get(value if value != "None" else None, 0.0) == pytest.approx(
            probability, abs=0.03
        )
    other_seed = make_system(WIDE, tmp_path, seed=7, **settings).query("hit").items()
    assert other_seed != first


SCRIPT = """
import sys
from pathlib import Path
sys.path.insert(0, {tests!r})
from engine_helpers import make_system
from test_inference import WIDE
from kille.engine.values import format_value
system = make_system(WIDE, Path({directory!r}), max_table_size=60, sample_count=500)
for name in ("hit", "s"):
    print([(format_value(v), repr(p)) for v, p in system.query(name).items()])
"""


def test_answers_do_not_depend_on_the_hash_seed(tmp_path: Path) -> None:
    script = SCRIPT.format(tests=str(Path(__file__).parent), directory=str(tmp_path))
    outputs = set()
    for seed in ("1", "2", "3"):
        environment = {**os.environ, "PYTHONHASHSEED": seed}
        done = subprocess.run(
            [sys.executable, "-c", script],
            capture_output=True,
            text=True,
            env=environment,
            check=True,
        )
        outputs.add(done.stdout)
    assert len(outputs) == 1
