"""Engine benchmark: per-turn latency on OpenDial's example domains (step-by-step, flight
booking, pizzas) with their scripted users, an update firing 10 / 100 / 1,000 rules, and memory
over a long dialogue; Java OpenDial measured in the same run, at steady state, when ``javac`` and
``java`` are here (see ``benchmarks/opendial_java.py``).

Run: ``python benchmarks/engine.py`` (``--quick`` for a short run, ``--no-java`` without Java,
``--cpu`` to time kille by CPU time on a loaded machine).
"""

from __future__ import annotations

import argparse
import gc
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import opendial_java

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

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "engine"))
from opendial_reference import (  # noqa: E402 - the scripted users live with the tests
    EXAMPLE_DIALOGUES,
    EXAMPLES,
    SCRIPTS,
    example_system,
    nbest,
    script,
)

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


CLOCK = [time.perf_counter]
"""How kille's figures are timed: wall clock, or with ``--cpu`` the process's CPU time (fair
on a loaded machine; Java's figures stay wall clock)."""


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
        start = CLOCK[0]()
        system.add_user_input({f"say word{i % count} now": 0.7, "something else": 0.2})
        times.append((CLOCK[0]() - start) * 1000)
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


def example_turns(name: str, turns: int) -> list[float]:
    """Milliseconds per user turn of a scripted example dialogue, replayed on fresh systems
    until ``turns`` turns are timed (after one warm-up pass)."""
    inputs = [nbest(turn) for turn in script(name)]
    times: list[float] = []
    passes = 0
    while len(times) < turns:
        system = example_system(EXAMPLES / EXAMPLE_DIALOGUES[name])
        for turn in inputs:
            start = CLOCK[0]()
            system.add_user_input(turn)
            if passes:
                times.append((CLOCK[0]() - start) * 1000)
        passes += 1
    return times


def java_figures(java: opendial_java.JavaOpenDial | None, *arguments: str) -> tuple[float, float]:
    """Median and p90 milliseconds from the Java driver, or NaN when Java is absent."""
    if java is None:
        return float("nan"), float("nan")
    try:
        words = java.run(*arguments, timeout=1800).split()
    except subprocess.TimeoutExpired:
        print(f"  (Java OpenDial took more than 30 minutes for {' '.join(arguments[:2])})")
        return float("nan"), float("nan")
    return float(words[1]), float(words[3])


def median_p90(times: list[float]) -> tuple[float, float]:
    """The median and 90th percentile."""
    ordered = sorted(times)
    return statistics.median(ordered), ordered[int(0.9 * (len(ordered) - 1))]


def compare_examples(java: opendial_java.JavaOpenDial | None, turns: int, warm: int) -> None:
    """Print per-turn figures of kille and Java OpenDial on every example dialogue."""
    print(f"per user turn, planner attached ({turns} turns timed; Java after {warm} warm-up turns)")
    print(f"  {'domain':14s} {'kille median / p90':>21s} {'Java median / p90':>21s}  speed-up")
    for name, domain in EXAMPLE_DIALOGUES.items():
        median, p90 = median_p90(example_turns(name, turns))
        files = (str(EXAMPLES / domain), str(SCRIPTS / f"{name}.txt"))
        theirs, their_p90 = java_figures(java, "bench", *files, str(warm), str(turns))
        kille_text = f"{median:8.2f} / {p90:6.2f} ms"
        java_text = f"{theirs:8.2f} / {their_p90:6.2f} ms"
        print(f"  {name:14s} {kille_text:>21s} {java_text:>21s}  {theirs / median:7.1f}x")


def compare_rules(java: opendial_java.JavaOpenDial | None) -> None:
    """Print the time of one update firing 10, 100 and 1,000 rules, kille and Java."""
    print("one update firing N rules (median)")
    for count in (10, 100, 1000):
        ours = time_per_update(count, repeats=20)
        warm, runs = {10: ("200", "20"), 100: ("20", "10")}.get(count, ("3", "3"))
        theirs, _ = java_figures(java, "rules", str(count), warm, runs)
        print(
            f"  {count:5d} rules: kille {ours:8.2f} ms   Java {theirs:8.2f} ms"
            f"   {theirs / ours:6.1f}x"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    parser.add_argument("--no-java", action="store_true", help="do not measure Java OpenDial")
    parser.add_argument(
        "--cpu", action="store_true", help="time kille by CPU time (for a loaded machine)"
    )
    args = parser.parse_args()
    if args.cpu:
        CLOCK[0] = time.process_time
        print("kille's figures are CPU time")
    turns, warm, memory_turns = (200, 1000, 2_000) if args.quick else (1000, 3000, 10_000)
    with tempfile.TemporaryDirectory(prefix="opendial-") as directory:
        reason = "--no-java" if args.no_java else opendial_java.unavailable()
        java = None if reason else opendial_java.build(Path(directory))
        if java is None:
            print(f"Java OpenDial not measured ({reason}): its columns are nan")
        compare_examples(java, turns, warm)
        compare_rules(java)
    early, late = memory_growth(memory_turns)
    print(
        f"memory over {memory_turns} step-by-step turns: {early:.0f} KiB after 1,000, "
        f"{late:.0f} KiB at the end (growth {late - early:+.0f} KiB)"
    )


if __name__ == "__main__":
    main()
