"""How well the page follows the camera, and how fast a typed utterance shows its reply.

Serves the agent (``synthetic:tabletop``) with uvicorn on a loopback port and opens the page in
headless Chromium (Selenium, the system's chromedriver). It counts the camera frames the page
displays per second while idle and while a teaching session runs (target: at least 10), and
times each utterance from the moment it is submitted in the page until its reply is in the
page. The same session is then played through the console (``AgentConsole``) on a fresh agent,
timing ``handle(line)`` per utterance; the difference per utterance is the page's overhead
(target: the page within 100 ms of the console).

    .venv/bin/python benchmarks/web.py [--rounds 2] [--fps 15]
"""

from __future__ import annotations

import argparse
import io
import os
import shutil
import socket
import statistics
import tempfile
import threading
import time
from typing import Any

import uvicorn
from selenium import webdriver
from selenium.webdriver.chrome.service import Service

from kille.agent.agent import Agent
from kille.agent.console import AgentConsole
from kille.backends.registry import open_backend
from kille.web.app import create_app
from kille.web.camera import FramePump, SharedCamera
from kille.web.session import WebSession, open_session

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
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)


def browser(profile: str) -> Any:
    """Headless Chromium through the system's chromedriver (nothing downloaded)."""
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in (*FLAGS, f"--user-data-dir={profile}"):
        options.add_argument(flag)
    return webdriver.Chrome(
        service=Service(executable_path="/usr/bin/chromedriver"), options=options
    )


def wait(driver: Any, script: str, seconds: float = 30.0) -> Any:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = driver.execute_script(f"return {script};")
        if value:
            return value
        time.sleep(0.01)
    raise TimeoutError(script)


def page_session(driver: Any, session: WebSession, rounds: int) -> tuple[list[float], float, float]:
    """Play the session in the page: per-utterance latencies (s), fps during it, seconds.

    Like a tutor reading the reply (and the views) before typing on, each utterance waits
    until the agent's thread has made the last one's views."""
    frames = driver.execute_script("return kille.frames;")
    started = time.monotonic()
    latencies: list[float] = []
    for _ in range(rounds):
        for kind, value in SESSION:
            if kind == "show":
                done = driver.execute_script("return kille.states;")
                driver.execute_script("scene('show', arguments[0]);", value)
                wait(driver, f"kille.states > {done}")
                continue
            while not session.idle:
                time.sleep(0.01)
            count = driver.execute_script("return kille.latencies.length;")
            driver.execute_script(
                "const f = document.getElementById('utterance'); f.value = arguments[0];"
                "document.getElementById('say-form').requestSubmit();",
                value,
            )
            wait(driver, f"kille.latencies.length > {count}")
            latencies.append(driver.execute_script("return kille.latencies.at(-1);") / 1000)
    seconds = time.monotonic() - started
    shown = driver.execute_script("return kille.frames;") - frames
    return latencies, shown / seconds, seconds


def console_session(rounds: int, pump_fps: float | None = None) -> list[float]:
    """The same session through the console on a fresh agent: seconds per utterance; with
    ``pump_fps``, while a frame pump reads the camera at that rate (as the page's does)."""
    timings = []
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
                started = time.perf_counter()
                console.handle(line)
                if kind == "user":
                    timings.append(time.perf_counter() - started)
        if pump is not None:
            pump.stop()
    return timings


def ms(values: list[float]) -> str:
    """Median and maximum in milliseconds."""
    return f"median {1000 * statistics.median(values):.0f} ms, max {1000 * max(values):.0f} ms"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2, help="times the session is played")
    parser.add_argument("--fps", type=float, default=15.0, help="the frame pump's rate")
    args = parser.parse_args()
    session = open_session("synthetic:tabletop", open_backend, fps=args.fps)
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    port = listener.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(create_app(session), log_level="warning"))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [listener]}, daemon=True)
    thread.start()
    profile = tempfile.mkdtemp(prefix="kille-bench-")
    driver = browser(profile)
    try:
        driver.get(f"http://127.0.0.1:{port}/")
        wait(driver, "kille.frames > 5")
        idle_start = driver.execute_script("return kille.frames;")
        read, cpu = session.latest.seq if session.latest else 0, time.process_time()
        time.sleep(3.0)
        idle = (driver.execute_script("return kille.frames;") - idle_start) / 3.0
        cpu_share = (time.process_time() - cpu) / 3.0
        per_frame = (time.process_time() - cpu) / max(
            (session.latest.seq if session.latest else 0) - read, 1
        )
        web, busy, seconds = page_session(driver, session, args.rounds)
    finally:
        driver.quit()
        server.should_exit = True
        thread.join(timeout=10)
        shutil.rmtree(profile, ignore_errors=True)
    console = console_session(args.rounds)
    pumped = console_session(args.rounds, args.fps)
    differences = [w - c for w, c in zip(web, console, strict=True)]
    load = os.getloadavg()[0]
    print(f"load average {load:.1f} on {os.cpu_count()} cores")
    print(
        f"camera frames shown by the page: idle {idle:.1f} fps; while turns run {busy:.1f} fps "
        f"({len(web)} turns in {seconds:.1f} s; pump at {args.fps:g} fps)"
    )
    print(
        f"idle server: {1000 * per_frame:.0f} ms CPU per frame (read, encoded, sent), "
        f"{100 * cpu_share:.0f} % of a core"
    )
    print(f"utterance submitted -> reply in the page: {ms(web)}")
    print(f"the same turns through the console:       {ms(console)}")
    print(f"the console while a pump reads frames:  {ms(pumped)}")
    print(
        f"page minus console, per turn: median {1000 * statistics.median(differences):+.0f} ms, "
        f"max {1000 * max(differences):+.0f} ms (target: within 100 ms)"
    )


if __name__ == "__main__":
    main()
