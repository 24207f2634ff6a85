"""How long the agent takes to answer: from the end of an utterance to its reply.

The words of each utterance are heard one by one first (parsing and starting the searches happen
while the tutor speaks); the clock runs from the end of the utterance until the reply: grounding
on the frame, the rules, the planner, the perception action with its scans, and the reply rules.
On the bundled synthetic scene (the agent is told of each scene change, as in scenarios and the
console; ``--fresh`` reads every observation's frames anew, as from a live source). Prints the
median, 90th percentile and maximum (target: median at most 250 ms).

    .venv/bin/python benchmarks/agent.py [--rounds 3] [--scans 5] [--fresh]
"""

from __future__ import annotations

import argparse
import statistics
import time
from typing import Any

from kille.agent.agent import DEFAULT_SCANS, Agent
from kille.backends.registry import open_backend
from kille.parser.incremental import words_of

SESSION = (
    ("show", "cup-1"),
    ("user", "This is a cup."),
    ("show", "book-1"),
    ("user", "This is a book."),
    ("show", "cup-2"),
    ("user", "What is this?"),
    ("user", "That is correct."),
    ("show", "shoe-box-1"),
    ("user", "This is a box."),
    ("user", "That is not what I said."),
    ("user", "This is a box."),
    ("user", "I said a shoe."),
    ("user", "Is this a cup?"),
    ("user", "Do you see a blue object?"),
    ("user", "Do you see the red object on the right?"),
    ("user", "Pick up the purple object."),
    ("user", "What colour is the tall object on the right?"),
    ("user", "Forget a shoe."),
)


def run_session(agent: Agent, backend: Any) -> list[tuple[str, float, float]]:
    """Play the session; (utterance, wall seconds, CPU seconds of this process) from the end of
    each utterance to the reply."""
    timings: list[tuple[str, float, float]] = []
    for kind, value in SESSION:
        if kind == "show":
            backend.show(value)
            agent.notice_scene_change()
            continue
        for word in words_of(value):
            agent.hear(word)
        start, cpu = time.perf_counter(), time.process_time()
        turn = agent.end_utterance(value)
        timings.append((value, time.perf_counter() - start, time.process_time() - cpu))
        assert turn.reply, value
    return timings


def main() -> None:
    """Run the session a few times on fresh agents and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--scans", type=int, default=DEFAULT_SCANS)
    parser.add_argument(
        "--fresh", action="store_true", help="read every observation's scans anew (a live source)"
    )
    args = parser.parse_args()
    timings: list[tuple[str, float, float]] = []
    with open_backend("synthetic:tabletop") as backend:
        backend.read()  # textures of the scene are made on the first frame
        for _ in range(args.rounds):
            agent = Agent(backend, scans=args.scans, told_of_changes=not args.fresh).setup()
            timings += run_session(agent, backend)
    frames = "read anew" if args.fresh else "kept while the scene is unchanged"
    print(
        f"{len(timings)} replies, {args.scans} scans per observation ({frames}), synthetic:tabletop"
    )
    print(f"end of utterance to reply, wall: {summary([t[1] for t in timings])}")
    print(f"                           CPU:  {summary([t[2] for t in timings])}")
    print("median wall time per utterance:")
    for utterance in dict.fromkeys(t[0] for t in timings):
        seconds = [t[1] for t in timings if t[0] == utterance]
        print(f"  {statistics.median(seconds) * 1000:6.0f} ms  {utterance}")


def summary(seconds: list[float]) -> str:
    """Median, 90th percentile and maximum in milliseconds."""
    ordered = sorted(seconds)
    p90 = ordered[min(len(ordered) - 1, int(0.9 * len(ordered)))]
    return (
        f"median {statistics.median(ordered) * 1000:.0f} ms, p90 {p90 * 1000:.0f} ms,"
        f" max {ordered[-1] * 1000:.0f} ms"
    )


if __name__ == "__main__":
    main()
