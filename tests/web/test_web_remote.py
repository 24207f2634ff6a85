"""The page's agent on a camera node's frames (the in-process bus stands in for Zenoh)."""

from __future__ import annotations

import threading

import pytest

pytest.importorskip("zenoh")

from kille.backends.registry import open_backend  # noqa: E402
from kille.net.camera_node import CameraNode  # noqa: E402
from kille.net.session import InProcessBus, InProcessSession  # noqa: E402
from kille.web.remote import CAMERA_NODE, camera_node_opener  # noqa: E402
from kille.web.session import open_session  # noqa: E402


def test_the_agent_reads_a_camera_node_and_answers() -> None:
    bus = InProcessBus()
    stop = threading.Event()
    with open_backend("synthetic:tabletop") as backend:
        node = CameraNode(InProcessSession(bus, "kille_camera"), backend, rate=20)
        publishing = threading.Thread(target=node.run, args=(stop,), daemon=True)
        publishing.start()
        opener = camera_node_opener(InProcessSession(bus, "kille_web"), open_backend)
        session = open_session(CAMERA_NODE, opener, scans=1, fps=5)
        try:
            frame = session.camera.read()
            assert frame.shape == (480, 640) and session.latest is not None
            assert "scene-control" not in session.camera.capabilities
            turn = session.submit(lambda: session.say("Do you see the red object on the right?"))
            assert turn.result(timeout=60)["replies"] == ["Yes, I see the red object on the right."]
            overlay = session.submit(session.look).result(timeout=60)
            assert len([s for s in overlay["segments"] if s["kind"] == "table"]) >= 8
            state = session.submit(session.state).result(timeout=60)
            assert state["backend"] == CAMERA_NODE and not state["scene"]["controllable"]
        finally:
            stop.set()
            publishing.join(timeout=10)
            session.close()
