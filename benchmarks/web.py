"""How well the page follows the camera, and how fast a typed utterance shows its reply.

Serves the agent (``synthetic:tabletop``) with uvicorn on a loopback port and opens the page in
headless Chromium (Selenium, the system's chromedriver). It counts the camera frames the page
displays per second while idle and while a teaching session runs (target: at least 10), and
times each utterance from the moment it is submitted in the page until its reply is in the
page, split into the agent's own time in the turn and the rest (socket, queue, page). The same
session is then played through the console (``AgentConsole``) on a fresh agent, timing
``handle(line)`` per utterance (wall clock and the thread's CPU time); the difference per
utterance is the page's overhead (target: every turn within 100 ms of the console). Server and
browser start as in the tests (``tests/web/headless_chromium.py``).

    .venv/bin/python benchmarks/web.py [--rounds 2] [--fps 15]
"""

from __future__ import annotations

import argparse
import io
import os
import statistics
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "web"))

from headless_chromium import browser, served  # noqa: E402

from kille.agent.agent import Agent  # noqa: E402
from kille.agent.console import AgentConsole  # noqa: E402
from kille.backends.registry import open_backend  # noqa: E402
from kille.web.camera import FramePump, SharedCamera  # noqa: E402
from kille.web.session import WebSession, open_session  # noqa: E402

SESSION = (
    ("show", "cup-1"),
    ("user", "This is a cup."),
    ("show", "book-1"),
    ("user", "This is a book."),
    ("show", "cup-2"),
    ("user", "What is this?"),
    ("user", "That is correct."),
    ("show", "none"),
    ("user", "Do you see a blue object?"),
    ("user", "Do you see the red object on the right?"),
    ("user", "What colour is the tall object on the right?"),
    ("user", "Where are the objects?"),
)
TYPING = 0.15
"""Seconds between the words typed in the page (a fast typist); the last word and Enter follow
at once, so the utterance often arrives while the words before it are still being grounded."""


def wait(driver: Any, script: str, seconds: float = 30.0) -> Any:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = driver.execute_script(f"return {script};")
        if value:
            return value
        time.sleep(0.01)
    raise TimeoutError(script)


def page_session(
    driver: Any, session: WebSession, rounds: int
) -> tuple[list[float], list[float], list[float], float, float]:
    """Play the session in the page: per-utterance latencies, the agent's own time in each
    turn and its thread's CPU time (s), fps during it, seconds.

    Like a tutor reading the reply (and the views) before typing on, each utterance waits
    until the scene step before it is done and the agent's thread has made the last one's
    views; then it is typed word by word (each word grounded in the page as it comes) and
    submitted, its time taken from the submission."""
    frames = driver.execute_script("return kille.frames;")
    started = time.monotonic()
    latencies: list[float] = []
    agent: list[float] = []
    cpu: list[float] = []
    for _ in range(rounds):
        for kind, value in SESSION:
            if kind == "show":
                request = driver.execute_script(
                    "return send({type: 'scene', kind: 'show', value: arguments[0]});", value
                )
                wait(driver, f"kille.answered.includes({request})")
                continue
            while not session.idle:
                time.sleep(0.01)
            words = value.split()
            for end in range(1, len(words)):  # typed word by word: each grounded as it comes
                driver.execute_script(
                    "const f = document.getElementById('utterance'); f.value = arguments[0];"
                    "f.dispatchEvent(new Event('input'));",
                    " ".join(words[:end]) + " ",
                )
                time.sleep(TYPING)
            count = driver.execute_script("return kille.latencies.length;")
            driver.execute_script(
                "const f = document.getElementById('utterance'); f.value = arguments[0];"
                "document.getElementById('say-form').requestSubmit();",
                value,
            )
            wait(driver, f"kille.latencies.length > {count}")
            latencies.append(driver.execute_script("return kille.latencies.at(-1);") / 1000)
            agent.append(driver.execute_script("return kille.turns.at(-1).seconds;"))
            cpu.append(driver.execute_script("return kille.turns.at(-1).cpu_seconds;"))
    seconds = time.monotonic() - started
    shown = driver.execute_script("return kille.frames;") - frames
    return latencies, agent, cpu, shown / seconds, seconds


def console_session(
    rounds: int, pump_fps: float | None = None
) -> tuple[list[float], list[float]]:
    """The same session through the console on a fresh agent: seconds and CPU seconds (of the
    console's thread) per utterance; with ``pump_fps``, while a frame pump reads the camera at
    that rate (as the page's does)."""
    timings, cpu = [], []
    with open_backend("synthetic:tabletop") as backend:
        camera = SharedCamera(backend)
        pump = FramePump(camera, pump_fps) if pump_fps else None
        if pump is not None:
            pump.start()
        console = AgentConsole(
            Agent(camera, told_of_changes=True).setup(), io.StringIO(), open_backend
        )
        for _ in range(rounds):
            for kind, value in SESSION:
                line = f":show {value}" if kind == "show" else value
                started, thread = time.perf_counter(), time.thread_time()
                console.handle(line)
                if kind == "user":
                    timings.append(time.perf_counter() - started)
                    cpu.append(time.thread_time() - thread)
        if pump is not None:
            pump.stop()
    return timings, cpu


def ms(values: list[float]) -> str:
    """Median and maximum in milliseconds."""
    return f"median {1000 * statistics.median(values):.0f} ms, max {1000 * max(values):.0f} ms"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2, help="times the session is played")
    parser.add_argument("--fps", type=float, default=15.0, help="the frame pump's rate")
    args = parser.parse_args()
    session = open_session("synthetic:tabletop", open_backend, fps=args.fps)
    with served(session) as url, browser() as driver:
        driver.get(url)
        wait(driver, "kille.frames > 5")
        idle_start = driver.execute_script("return kille.frames;")
        read, cpu = session.latest.seq if session.latest else 0, time.process_time()
        time.sleep(3.0)
        idle = (driver.execute_script("return kille.frames;") - idle_start) / 3.0
        cpu_share = (time.process_time() - cpu) / 3.0
        per_frame = (time.process_time() - cpu) / max(
            (session.latest.seq if session.latest else 0) - read, 1
        )
        web, agent, web_cpu, busy, seconds = page_session(driver, session, args.rounds)
    load = os.getloadavg()
    console, console_cpu = console_session(args.rounds)
    pumped, _ = console_session(args.rounds, args.fps)
    differences = [w - c for w, c in zip(web, console, strict=True)]
    overheads = [w - a for w, a in zip(web, agent, strict=True)]
    print(f"load average {load[0]:.1f} {load[1]:.1f} {load[2]:.1f} on {os.cpu_count()} cores")
    print(
        f"camera frames shown by the page: idle {idle:.1f} fps; while turns run {busy:.1f} fps "
        f"({len(web)} turns in {seconds:.1f} s; pump at {args.fps:g} fps)"
    )
    print(
        f"idle server: {1000 * per_frame:.0f} ms CPU per frame (read, encoded, sent), "
        f"{100 * cpu_share:.0f} % of a core"
    )
    print(f"utterance submitted -> reply in the page: {ms(web)}")
    print(f"  of which the agent answering:           {ms(agent)}")
    print(f"  of which socket, queue and page:        {ms(overheads)}")
    print(f"the same turns through the console:       {ms(console)}")
    cpu_differences = [w - c for w, c in zip(web_cpu, console_cpu, strict=True)]
    print(
        f"the agent's CPU time per turn: page {ms(web_cpu)}; console {ms(console_cpu)}; "
        f"page minus console median {1000 * statistics.median(cpu_differences):+.0f} ms, "
        f"max {1000 * max(cpu_differences):+.0f} ms"
    )
    print(f"the console while a pump reads frames:    {ms(pumped)}")
    print(
        f"page minus console, per turn: median {1000 * statistics.median(differences):+.0f} ms, "
        f"max {1000 * max(differences):+.0f} ms (target: within 100 ms)"
    )


if __name__ == "__main__":
    main()
