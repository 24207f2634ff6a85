"""Engine benchmark: per-turn latency on OpenDial's step-by-step domain, scaling with the number
of triggered rules, and memory over a long dialogue.

Run: ``python benchmarks/engine.py`` (add ``--quick`` for a short run).
"""

from __future__ import annotations

import argparse
import gc
import statistics
import time
import tracemalloc
from pathlib import Path

from kille.engine import DialogueSystem, load_domain
from kille.engine.distributions import Categorical
from kille.engine.domain import (
    TRUE,
    BasicCondition,
    BasicEffect,
    Case,
    Domain,
    EffectMode,
    Model,
    Outcome,
    Relation,
    Rule,
    RuleKind,
    VariableSpec,
)
from kille.engine.expressions import Number

STEP_BY_STEP = (
    Path(__file__).resolve().parent.parent
    / "tests/engine/data/opendial/example-step-by-step_fixed.xml"
)
TURNS: list[dict[str, float]] = [
    {"move a little bit left": 0.4, "please move a little right": 0.3},
    {"move a little bit left": 0.5, "please move a little left": 0.2},
    {"now move right please": 0.8},
    {"move left": 0.7},
    {"turn left": 0.32, "move left again": 0.3},
    {"and do that again": 0.0},
    {"turn left": 1.0},
    {"turn right": 0.4},
    {"please turn right": 0.8},
    {"and turn a bit left": 0.3, "move a bit left": 0.3},
]


def per_turn(systems: int, warmup: int) -> list[float]:
    """Milliseconds per user turn, planner attached, over fresh systems after a warm-up."""
    domain = load_domain(STEP_BY_STEP)
    times: list[float] = []
    for index in range(warmup + systems):
        system = DialogueSystem(domain, planner=True)
        system.start()
        for turn in TURNS:
            start = time.perf_counter()
            system.add_user_input(turn)
            elapsed = (time.perf_counter() - start) * 1000
            if index >= warmup:
                times.append(elapsed)
    return times


def many_rules(count: int) -> Domain:
    """A domain whose one model holds ``count`` rules, all triggered by ``u_u``."""
    rules = tuple(
        Rule(
            id=f"r{i}",
            kind=RuleKind.PROBABILITY,
            cases=(
                Case(
                    BasicCondition("u_u", Relation.CONTAINS, f"word{i}"),
                    (outcome(i, "yes", 0.9),),
                ),
                Case(TRUE, (outcome(i, "no", 1.0),)),
            ),
        )
        for i in range(count)
    )
    initial = (VariableSpec("u_u", Categorical((("start", 1.0),))),)
    models = (Model("m", ("u_u",), rules),)
    return Domain(name=f"rules-{count}", initial_state=initial, models=models)


def outcome(index: int, value: str, probability: float) -> Outcome:
    """``out<index>`` takes ``value`` with that probability."""
    effect = BasicEffect(f"out{index}", EffectMode.SET, value)
    return Outcome((effect,), Number(probability), str(probability))


def time_per_update(count: int, repeats: int) -> float:
    """Milliseconds for one update that fires ``count`` rules."""
    system = DialogueSystem(many_rules(count), planner=False)
    system.start()
    times = []
    for i in range(repeats):
        start = time.perf_counter()
        system.add_user_input({f"say word{i % count} now": 0.7, "something else": 0.2})
        times.append((time.perf_counter() - start) * 1000)
    return statistics.median(times)


def memory_growth(turns: int) -> tuple[float, float]:
    """Traced memory (KiB) after the first 1,000 turns and after ``turns`` turns of one dialogue."""
    system = DialogueSystem(load_domain(STEP_BY_STEP), planner=True)
    system.start()
    tracemalloc.start()
    early = 0.0
    for index in range(turns):
        system.add_user_input(TURNS[index % len(TURNS)])
        if index == 999:
            gc.collect()
            early = tracemalloc.get_traced_memory()[0] / 1024
    gc.collect()
    late = tracemalloc.get_traced_memory()[0] / 1024
    tracemalloc.stop()
    return early, late


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    args = parser.parse_args()
    systems, turns = (5, 2_000) if args.quick else (20, 10_000)
    times = sorted(per_turn(systems, warmup=5))
    p90 = times[int(0.9 * (len(times) - 1))]
    print(f"step-by-step domain, {systems} fresh systems x {len(TURNS)} turns, planner attached")
    print(
        f"  per turn: median {statistics.median(times):.2f} ms, p90 {p90:.2f} ms, "
        f"max {times[-1]:.2f} ms   (target: median <= 2 ms, p90 <= 5 ms)"
    )
    print("time per update by number of triggered rules")
    for count in (10, 100, 1000):
        print(f"  {count:5d} rules: {time_per_update(count, repeats=20):8.2f} ms")
    early, late = memory_growth(turns)
    print(
        f"memory over {turns} turns: {early:.0f} KiB after 1,000, {late:.0f} KiB at the end "
        f"(growth {late - early:+.0f} KiB)"
    )


if __name__ == "__main__":
    main()
