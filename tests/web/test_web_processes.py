"""``kille web --connect ENDPOINT --dialogue`` as a process beside the distributed processes over
Zenoh (router, camera, perception, dialogue): a page's utterance gets the dialogue node's turn."""

from __future__ import annotations

import json
import socket
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("zenoh")
pytest.importorskip("uvicorn")

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "net"))

from test_net_processes import (  # noqa: E402
    Processes,
    free_endpoint,
    network_flags,
    start_all,
    start_dialogue,
)

pytestmark = pytest.mark.slow  # kille processes


def request(url: str, body: dict[str, Any] | None = None) -> dict[str, Any]:
    data = None if body is None else json.dumps(body).encode()
    with urllib.request.urlopen(urllib.request.Request(url, data), timeout=60) as response:
        answer: dict[str, Any] = json.loads(response.read())
    return answer


def test_kille_web_talks_to_a_dialogue_node_over_zenoh(tmp_path: Path) -> None:
    processes = Processes(tmp_path)
    try:
        endpoint = free_endpoint()
        flags = network_flags(endpoint, shared_memory=False)
        start_dialogue(processes, flags)
        start_all(processes, endpoint, flags, tmp_path / "memory")
        processes.wait_ready("dialogue")
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            port = probe.getsockname()[1]
        processes.start("web", "web", "--connect", endpoint, "--dialogue", "--port", str(port))
        url = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 60
        while True:
            try:
                state = request(f"{url}/api/state")
                break
            except (urllib.error.URLError, ConnectionError):
                if time.monotonic() > deadline:
                    raise AssertionError((tmp_path / "web.log").read_text()) from None
                time.sleep(0.2)
        assert state["backend"].startswith("dialogue node") and state["dialogue"] == []
        turn = request(f"{url}/api/message", {"type": "say", "text": "This is a cup."})
        assert turn["type"] == "turn" and turn["replies"] == ["OK, I learned a cup."]
        assert turn["act"] == "Teach(cup)"
        state = request(f"{url}/api/state")
        assert [line["text"] for line in state["dialogue"]] == [
            "This is a cup.",
            "OK, I learned a cup.",
        ]
        deadline = time.monotonic() + 10  # the state follows the turn on a topic of its own
        while not state["variables"] and time.monotonic() < deadline:
            time.sleep(0.1)
            state = request(f"{url}/api/state")
        assert "a_u" in {variable["name"] for variable in state["variables"]}
    finally:
        processes.stop_all()
