"""The page served on a free loopback port and opened in Debian's headless Chromium (Selenium,
the system's chromedriver: nothing is downloaded; or, for timing, Chromium alone, as a tutor's
browser runs without a driver attached). Shared by tests/web and benchmarks/web.py."""

from __future__ import annotations

import contextlib
import os
import shutil
import socket
import subprocess
import tempfile
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import uvicorn
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from starlette.routing import BaseRoute

from kille.web.app import create_app, server_config
from kille.web.session import WebSession

CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--window-size=1700,1100",
)


def installed() -> bool:
    """Whether Debian's chromium and chromium-driver are installed."""
    return CHROMIUM.exists() and CHROMEDRIVER.exists()


@contextlib.contextmanager
def served(session: WebSession, routes: tuple[BaseRoute, ...] = ()) -> Iterator[str]:
    """Serve ``session`` with uvicorn on a free loopback port (with ``routes`` besides the
    page's); yields the page's URL."""
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    port = listener.getsockname()[1]
    app = create_app(session)
    app.router.routes.extend(routes)
    server = uvicorn.Server(server_config(app, port=port))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [listener]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 60
    while not server.started and thread.is_alive() and time.monotonic() < deadline:
        time.sleep(0.02)
    try:
        if not server.started:
            raise RuntimeError("the web server did not start")
        yield f"http://127.0.0.1:{port}/"
    finally:
        server.should_exit = True
        thread.join(timeout=10)
        listener.close()


@contextlib.contextmanager
def browser() -> Iterator[Any]:
    """Headless Chromium with a fresh profile, removed afterwards."""
    os.environ.setdefault("SE_OFFLINE", "true")  # Selenium Manager must not go online
    profile = tempfile.mkdtemp(prefix="kille-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for flag in (*FLAGS, f"--user-data-dir={profile}"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(executable_path=str(CHROMEDRIVER)), options=options)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


@contextlib.contextmanager
def plain_chromium(url: str) -> Iterator[subprocess.Popen[bytes]]:
    """Headless Chromium on ``url`` with a fresh profile and no driver: no DevTools session,
    which with Selenium costs the browser about 25 ms of CPU per websocket message."""
    profile = tempfile.mkdtemp(prefix="kille-chromium-")
    command = [str(CHROMIUM), *FLAGS, f"--user-data-dir={profile}", url]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        yield process
    finally:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
        shutil.rmtree(profile, ignore_errors=True)
