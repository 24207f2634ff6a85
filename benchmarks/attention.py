"""Language-steered attention vs. one search over all objects (Schlangen et al.'s experiment).

Procedural (seeded) synthetic table-top scenes of 5, 10 and 20 objects; in each scene five objects
get a uniquely identifying description ("Do you see the tall red object on the left?"), chosen
from what perception itself measures; each description is grounded in 10 frames (10 repetitions,
other sensor noise each) with attention (saliency-seeded clustering, most salient first) and
without (clusters in row order from the top, checked in random order). The time to identify the
target is the CPU time of the search until the target is judged (`SearchToken.seconds`; the
support plane, shared by all searches of a frame, is not counted). The experiment lives in
kille/evaluation/attention.py (also `kille eval attention`, a report). Printed: mean and standard
deviation per scene and per object (O1..O5 across scenes), and the ratio without / with.

Usage: .venv/bin/python benchmarks/attention.py [--sizes 5 10 20] [--repetitions 10]
"""

from __future__ import annotations

import argparse
import statistics
from collections.abc import Sequence

from kille.evaluation.attention import SCENES, TARGETS, Target, Trials, run_size


def _stats(values: Sequence[float]) -> str:
    if not values:
        return "      -          "
    spread = statistics.stdev(values) if len(values) > 1 else 0.0
    return f"{statistics.mean(values) * 1e3:7.1f} ± {spread * 1e3:5.1f}"


def report(count: int, trials: Trials, described: list[list[Target]]) -> float:
    """Print the tables of one scene size; return the overall ratio without / with attention."""
    print(f"\n== {count} objects per scene: {SCENES} scenes x {TARGETS} targets (ms CPU) ==")
    print(f"{'':10} {'with attention':>17} {'without':>17} {'ratio':>6}")
    for index, (with_a, without) in enumerate(zip(trials.attention, trials.plain, strict=True)):
        a = [t for times in with_a for t in times]
        b = [t for times in without for t in times]
        print(f"scene {index + 1:<4} {_stats(a):>17} {_stats(b):>17} {_ratio(a, b):>6}")
    for target_index in range(TARGETS):
        a = [t for scene in trials.attention for t in scene[target_index]]
        b = [t for scene in trials.plain for t in scene[target_index]]
        print(f"object O{target_index + 1:<2} {_stats(a):>17} {_stats(b):>17} {_ratio(a, b):>6}")
    every_a = [t for scene in trials.attention for times in scene for t in times]
    every_b = [t for scene in trials.plain for times in scene for t in times]
    ratio = statistics.mean(every_b) / statistics.mean(every_a)
    print(f"{'all':10} {_stats(every_a):>17} {_stats(every_b):>17} {ratio:6.2f}")
    total = len(every_a) + len(every_b)
    print(f"misses (target not identified): {trials.misses} of {total + trials.misses}")
    print(
        f"target judged first: with attention {trials.first[True] / len(every_a):.0%},"
        f" without {trials.first[False] / len(every_b):.0%}"
    )
    print("descriptions: " + "; ".join(t.utterance for t in described[0]) + " ...")
    return ratio


def _ratio(with_attention: Sequence[float], without: Sequence[float]) -> str:
    if not with_attention or not without:
        return "-"
    return f"{statistics.mean(without) / statistics.mean(with_attention):.2f}"


def main(argv: Sequence[str] | None = None) -> None:
    """Run the experiment for each scene size and print the ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[5, 10, 20])
    parser.add_argument("--repetitions", type=int, default=10)
    args = parser.parse_args(argv)
    ratios = {}
    for count in args.sizes:
        trials, described = run_size(count, args.repetitions, first_seed=count * 1000)
        ratios[count] = report(count, trials, described)
    print(
        "\nratio without / with attention: "
        + ", ".join(f"{count} objects {ratio:.2f}" for count, ratio in ratios.items())
    )


if __name__ == "__main__":
    main()
