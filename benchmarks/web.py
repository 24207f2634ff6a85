"""How well the page follows the camera, and how fast a typed utterance shows its reply.

Serves the agent (``synthetic:tabletop``) with uvicorn on a loopback port and opens the page in
headless Chromium. It counts the camera frames the page displays per second while idle and while
a teaching session runs (target: at least 10), and times each utterance from the moment it is
submitted in the page until its reply is in the page, split into the agent's own time in the
turn and the rest (socket, queue, page). The same session is then played through the console
(``AgentConsole``) on a fresh agent, timing ``handle(line)`` per utterance (wall clock and the
thread's CPU time); the difference per utterance is the page's overhead (target: every turn
within 100 ms of the console).

The page plays the session itself (a script served beside it, :data:`DRIVER`), in Chromium
started without a driver: a tutor's browser has no DevTools session attached, and Selenium's
costs Chromium about 25 ms of CPU per websocket message (a third of a core at 15 frames a
second), which this 2-core machine would take from the server. ``--selenium`` drives the page
through Selenium as the tests do. Server and browser start as in the tests
(``tests/web/headless_chromium.py``).

    .venv/bin/python benchmarks/web.py [--rounds 2] [--fps 15] [--selenium] [--typing 0.3]
"""

from __future__ import annotations

import argparse
import io
import json
import os
import statistics
import sys
import threading
import time
from importlib.resources import files
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "web"))

from headless_chromium import browser, plain_chromium, served  # noqa: E402
from starlette.requests import Request  # noqa: E402
from starlette.responses import HTMLResponse, JSONResponse, Response  # noqa: E402
from starlette.routing import Route  # noqa: E402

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
TYPING = 0.3
"""Seconds between the words typed in the page by default: 200 words a minute, faster than all
but record typists (``--typing``; sessions 3-4 measured at 0.15, faster than anyone types). The
last word and Enter follow at once, so with fast typing the utterance arrives while the word
before it is still being grounded."""
IDLE = 3.0
"""Seconds the idle frame rate is counted over."""
TARGET = 0.1
"""Seconds a turn's reply may take in the page beyond the console's time for the same turn."""

DRIVER = """
// The benchmark's session, played by the page itself (as page_session does through Selenium).
(async () => {
  const plan = await (await fetch("/bench/plan")).json();
  const sleep = (ms) => new Promise((done) => setTimeout(done, ms));
  const until = async (ready) => { while (!ready()) await sleep(10); };
  const mark = (name) => fetch("/bench/mark", { method: "POST", body: name });
  await until(() => kille.frames > 5);
  await mark("idle");
  const idleFrames = kille.frames;
  await sleep(plan.idle * 1000);
  const idle = (kille.frames - idleFrames) / plan.idle;
  await mark("busy");
  const out = { idle, latencies: [], agent: [], cpu: [] };
  const started = performance.now(), frames = kille.frames;
  for (let round = 0; round < plan.rounds; round++) {
    for (const [kind, value] of plan.session) {
      if (kind === "show") {
        const request = send({ type: "scene", kind: "show", value });
        await until(() => kille.answered.includes(request));
        continue;
      }
      while (!(await (await fetch("/bench/idle")).json())) await sleep(10);
      const words = value.split(" "), field = $("utterance");
      for (let end = 1; end < words.length; end++) { // word by word: each grounded as it comes
        field.value = words.slice(0, end).join(" ") + " ";
        field.dispatchEvent(new Event("input"));
        await sleep(plan.typing * 1000);
      }
      const count = kille.latencies.length;
      field.value = value;
      $("say-form").requestSubmit();
      await until(() => kille.latencies.length > count);
      out.latencies.push(kille.latencies.at(-1) / 1000);
      out.agent.push(kille.turns.at(-1).seconds);
      out.cpu.push(kille.turns.at(-1).cpu_seconds);
    }
  }
  out.seconds = (performance.now() - started) / 1000;
  out.fps = (kille.frames - frames) / out.seconds;
  await fetch("/bench/result", { method: "POST", body: JSON.stringify(out) });
})();
"""


def wait(driver: Any, script: str, seconds: float = 30.0) -> Any:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = driver.execute_script(f"return {script};")
        if value:
            return value
        time.sleep(0.01)
    raise TimeoutError(script)


class Figures:
    """What one run of the page gave: per-utterance latencies, the agent's own time in each
    turn and its thread's CPU time (s); frames per second idle and during the session; the
    server's CPU time per frame and share of a core while idle."""

    def __init__(self) -> None:
        self.latencies: list[float] = []
        self.agent: list[float] = []
        self.cpu: list[float] = []
        self.idle = self.fps = self.seconds = 0.0
        self.cpu_per_frame = self.cpu_share = self.busy_share = 0.0


def _seq(session: WebSession) -> int:
    """How many frames the session read so far."""
    return session.latest.seq if session.latest else 0


def played_by_the_page(session: WebSession, rounds: int, typing: float) -> Figures:
    """The session played by the page's own script, in Chromium without a driver."""
    figures, done = Figures(), threading.Event()
    marks: dict[str, tuple[float, float, int]] = {}
    page = (files("kille.web") / "static" / "index.html").read_text(encoding="utf-8")
    page = page.replace("</body>", '<script src="/bench.js"></script>\n</body>')

    async def mark(request: Request) -> Response:
        name = (await request.body()).decode()
        marks[name] = (time.process_time(), time.monotonic(), _seq(session))
        return Response("")

    async def result(request: Request) -> Response:
        out = json.loads(await request.body())
        marks["end"] = (time.process_time(), time.monotonic(), 0)
        figures.latencies, figures.agent, figures.cpu = out["latencies"], out["agent"], out["cpu"]
        figures.idle, figures.fps, figures.seconds = out["idle"], out["fps"], out["seconds"]
        done.set()
        return Response("")

    plan = {"session": SESSION, "rounds": rounds, "typing": typing, "idle": IDLE}
    routes = (
        Route("/bench", lambda request: HTMLResponse(page)),
        Route("/bench.js", lambda request: Response(DRIVER, media_type="text/javascript")),
        Route("/bench/plan", lambda request: JSONResponse(plan)),
        Route("/bench/idle", lambda request: JSONResponse(session.idle)),
        Route("/bench/mark", mark, methods=["POST"]),
        Route("/bench/result", result, methods=["POST"]),
    )
    with served(session, routes) as url, plain_chromium(url + "bench") as chromium:
        while not done.wait(1.0):
            if chromium.poll() is not None:
                raise RuntimeError(f"Chromium ended ({chromium.returncode}) before the session")
    (cpu0, t0, seq0), (cpu1, t1, seq1) = marks["idle"], marks["busy"]
    figures.cpu_per_frame = (cpu1 - cpu0) / max(seq1 - seq0, 1)
    figures.cpu_share = (cpu1 - cpu0) / (t1 - t0)
    figures.busy_share = (marks["end"][0] - cpu1) / (marks["end"][1] - t1)
    return figures


def played_through_selenium(session: WebSession, rounds: int, typing: float) -> Figures:
    """The session played through Selenium, as the tests drive the page."""
    figures = Figures()
    with served(session) as url, browser() as driver:
        driver.get(url)
        wait(driver, "kille.frames > 5")
        idle_start = driver.execute_script("return kille.frames;")
        read, cpu, started = _seq(session), time.process_time(), time.monotonic()
        time.sleep(IDLE)
        figures.idle = (driver.execute_script("return kille.frames;") - idle_start) / IDLE
        figures.cpu_share = (time.process_time() - cpu) / (time.monotonic() - started)
        figures.cpu_per_frame = (time.process_time() - cpu) / max(_seq(session) - read, 1)
        cpu = time.process_time()
        page_session(driver, session, rounds, figures, typing)
        figures.busy_share = (time.process_time() - cpu) / figures.seconds
    return figures


def page_session(
    driver: Any, session: WebSession, rounds: int, figures: Figures, typing: float
) -> None:
    """Play the session in the page through Selenium.

    Like a tutor reading the reply (and the views) before typing on, each utterance waits
    until the scene step before it is done and the agent's thread has made the last one's
    views; then it is typed word by word (each word grounded in the page as it comes) and
    submitted, its time taken from the submission."""
    frames = driver.execute_script("return kille.frames;")
    started = time.monotonic()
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
                time.sleep(typing)
            count = driver.execute_script("return kille.latencies.length;")
            driver.execute_script(
                "const f = document.getElementById('utterance'); f.value = arguments[0];"
                "document.getElementById('say-form').requestSubmit();",
                value,
            )
            wait(driver, f"kille.latencies.length > {count}")
            figures.latencies.append(driver.execute_script("return kille.latencies.at(-1);") / 1000)
            figures.agent.append(driver.execute_script("return kille.turns.at(-1).seconds;"))
            figures.cpu.append(driver.execute_script("return kille.turns.at(-1).cpu_seconds;"))
    figures.seconds = time.monotonic() - started
    figures.fps = (driver.execute_script("return kille.frames;") - frames) / figures.seconds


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
    parser.add_argument(
        "--selenium", action="store_true", help="drive the page through Selenium (as the tests)"
    )
    parser.add_argument(
        "--typing", type=float, default=TYPING, help="seconds between the words typed"
    )
    args = parser.parse_args()
    session = open_session("synthetic:tabletop", open_backend, fps=args.fps)
    play = played_through_selenium if args.selenium else played_by_the_page
    page = play(session, args.rounds, args.typing)
    load = os.getloadavg()
    console, console_cpu = console_session(args.rounds)
    pumped, _ = console_session(args.rounds, args.fps)
    web, agent = page.latencies, page.agent
    differences = [w - c for w, c in zip(web, console, strict=True)]
    overheads = [w - a for w, a in zip(web, agent, strict=True)]
    driven = "Selenium" if args.selenium else "the page's own script, no driver"
    print(f"load average {load[0]:.1f} {load[1]:.1f} {load[2]:.1f} on {os.cpu_count()} cores")
    print(
        f"camera frames shown by the page: idle {page.idle:.1f} fps; while turns run "
        f"{page.fps:.1f} fps ({len(web)} turns in {page.seconds:.1f} s; pump at {args.fps:g} fps;"
        f" played by {driven})"
    )
    print(
        f"server: {1000 * page.cpu_per_frame:.0f} ms CPU per frame idle (read, encoded, sent), "
        f"{100 * page.cpu_share:.0f} % of a core idle, {100 * page.busy_share:.0f} % while turns "
        "run"
    )
    print(f"utterance submitted -> reply in the page: {ms(web)}")
    print(f"  of which the agent answering:           {ms(agent)}")
    print(f"  of which socket, queue and page:        {ms(overheads)}")
    print(f"the same turns through the console:       {ms(console)}")
    cpu_differences = [w - c for w, c in zip(page.cpu, console_cpu, strict=True)]
    print(
        f"the agent's CPU time per turn: page {ms(page.cpu)}; console {ms(console_cpu)}; "
        f"page minus console median {1000 * statistics.median(cpu_differences):+.0f} ms, "
        f"max {1000 * max(cpu_differences):+.0f} ms"
    )
    print(f"the console while a pump reads frames:    {ms(pumped)}")
    over = sum(difference > TARGET for difference in differences)
    utterances = [value for kind, value in SESSION if kind == "user"] * args.rounds
    worst = utterances[differences.index(max(differences))]
    print(
        f"page minus console, per turn: median {1000 * statistics.median(differences):+.0f} ms, "
        f"max {1000 * max(differences):+.0f} ms ({worst!r}); {over} of {len(differences)} turns "
        f"over {1000 * TARGET:.0f} ms (target: none)"
    )


if __name__ == "__main__":
    main()
