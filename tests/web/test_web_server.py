"""The web server through Starlette's test client: every route, the websocket, bad input."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("starlette")
pytest.importorskip("httpx2")

from starlette.testclient import TestClient  # noqa: E402

from kille.backends.registry import open_backend  # noqa: E402
from kille.web.app import create_app  # noqa: E402
from kille.web.messages import read_message  # noqa: E402
from kille.web.session import open_session  # noqa: E402

JPEG = b"\xff\xd8\xff"


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    memory = tmp_path_factory.mktemp("memory")
    session = open_session("synthetic:tabletop", open_backend, memory, scans=2, fps=10)
    with TestClient(create_app(session)) as test_client:
        yield test_client


def post(client: TestClient, message: Any) -> tuple[int, dict[str, Any]]:
    response = client.post("/api/message", content=json.dumps(message))
    return response.status_code, response.json()


def receive_until(socket: Any, kind: str, limit: int = 400) -> dict[str, Any]:
    """The next JSON message of type ``kind`` (binary frames and other messages skipped)."""
    for _ in range(limit):
        message = socket.receive()
        if message.get("text") is not None:
            data = json.loads(message["text"])
            if data["type"] == kind:
                return data
    raise AssertionError(f"no {kind} message")


def view(client: TestClient, kind: str, ready: Any = lambda v: True) -> dict[str, Any]:
    """The last ``kind`` view the server sent once ``ready`` holds for it (views are made on
    the agent's thread after the turns)."""
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        views = client.get("/api/state").json()["views"]
        found = [v for v in views if v["type"] == kind and ready(v)]
        if found:
            return found[0]
        time.sleep(0.05)
    raise AssertionError(f"no {kind} view")


def test_the_page_and_its_files_are_served(client: TestClient) -> None:
    page = client.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert '<script src="/static/app.js">' in page.text
    assert "WebSocket" in client.get("/static/app.js").text
    assert ".segment.table" in client.get("/static/style.css").text
    assert client.get("/static/nothing.js").status_code == 404


def test_images_are_jpeg(client: TestClient) -> None:
    for route in ("/camera.jpg", "/depth.jpg"):
        response = client.get(route)
        assert response.status_code == 200 and response.content.startswith(JPEG)


def test_state_holds_variables_scene_and_backend(client: TestClient) -> None:
    state = client.get("/api/state").json()
    assert state["type"] == "state" and state["backend"] == "synthetic:tabletop"
    variables = {variable["name"]: variable for variable in state["variables"]}
    assert variables["phrase(left_of)"] == {
        "name": "phrase(left_of)",
        "kind": "categorical",
        "values": [["to the left of", 1.0]],
    }
    assert {o["id"] for o in state["scene"]["objects"]} >= {"cup-1", "apple-1", "teddy-bear-1"}
    overlay = view(client, "overlay")
    assert {s["name"] for s in overlay["segments"]} >= {"apple-1", "teddy-bear-1", "book-1"}


def test_an_utterance_gets_its_reply(client: TestClient) -> None:
    status, turn = post(client, {"type": "say", "text": "Do you see the red object on the right?"})
    assert status == 200 and turn["type"] == "turn"
    assert turn["replies"] == ["Yes."] and turn["act"].startswith("AskSee(def,[red")
    assert turn["act_probability"] == 1.0
    dialogue = client.get("/api/state").json()["dialogue"]
    assert dialogue[-1] == {
        "speaker": "kille",
        "text": "Yes.",
        "act": turn["action"],
        "probability": turn["action_probability"],
    }
    grounding = view(client, "grounding", lambda v: v["text"].endswith("on the right?"))
    assert grounding["final"] and grounding["referents"] == ["car-1"]
    assert grounding["searches"][0]["candidates"][0]["name"] == "car-1"
    assert grounding["searches"][0]["saliency"].startswith("data:image/jpeg;base64,")


def test_scene_teaching_and_categories(client: TestClient) -> None:
    status, _ = post(client, {"type": "scene", "kind": "show", "value": "cup-1"})
    assert status == 200
    state = client.get("/api/state").json()
    assert state["scene"]["focus"] == "cup-1"
    overlay = view(client, "overlay", lambda v: v["focus"] == "cup-1")
    assert [s["name"] for s in overlay["segments"] if s["kind"] == "focus"] == ["cup-1"]
    _, turn = post(client, {"type": "say", "text": "This is a cup."})
    assert turn["replies"] == ["OK, I learned a cup."]
    categories = client.get("/api/state").json()["categories"]
    assert categories == [{"label": "cup", "instances": 1, "accuracy": 0.0, "margin": 0.0}]
    _, turn = post(client, {"type": "say", "text": "What is this?"})
    assert "cup" in turn["replies"][0]
    focus = view(
        client, "overlay", lambda v: any(s["kind"] == "focus" and s["label"] for s in v["segments"])
    )
    labelled = [s for s in focus["segments"] if s["kind"] == "focus"]
    assert labelled[0]["label"] == "cup" and labelled[0]["score"] > 0.5
    post(client, {"type": "scene", "kind": "show", "value": "none"})
    status, _ = post(
        client, {"type": "scene", "kind": "move", "value": {"id": "cup-1", "by": [0.05, 0, 0]}}
    )
    assert status == 200


def test_scene_errors_name_the_problem(client: TestClient) -> None:
    status, error = post(client, {"type": "scene", "kind": "show", "value": "unicorn-1"})
    assert status == 400 and "unicorn-1" in error["message"]
    status, error = post(client, {"type": "scene", "kind": "move", "value": {"by": [1, 0, 0]}})
    assert status == 400 and "{id, by: [dx, dy, dz]}" in error["message"]
    response = client.post(
        "/api/message",
        content='{"type": "scene", "kind": "place", "value": {"id": "cup-1", "x": NaN, "y": 1.4}}',
    )
    assert response.status_code == 400 and "finite" in response.json()["message"]
    status, error = post(client, {"type": "scene", "kind": "fly", "value": "cup-1"})
    assert status == 400 and "fly" in error["message"]
    status, error = post(
        client, {"type": "scene", "kind": "place", "value": {"id": "cup-1", "x": 9, "y": 9}}
    )
    assert status == 400 and "not on the table" in error["message"]


def test_save_writes_the_memory(client: TestClient, tmp_path: Path) -> None:
    status, notice = post(client, {"type": "save", "directory": str(tmp_path / "saved")})
    assert status == 200 and notice["type"] == "notice"
    assert (tmp_path / "saved" / "lexicon.yaml").exists()
    status, notice = post(client, {"type": "save"})  # the --memory folder
    assert status == 200 and "saved" in notice["message"]
    (tmp_path / "a-file").write_text("not a folder")
    status, error = post(client, {"type": "save", "directory": str(tmp_path / "a-file")})
    assert status == 400 and "a-file" in error["message"]


def test_switching_backends(client: TestClient) -> None:
    status, error = post(client, {"type": "backend", "spec": "nonsense:thing"})
    assert status == 400 and "nonsense" in error["message"]
    assert client.get("/api/state").json()["backend"] == "synthetic:tabletop"
    status, notice = post(client, {"type": "backend", "spec": "synthetic:small"})
    assert status == 200 and "synthetic:small" in notice["message"]
    state = client.get("/api/state").json()
    assert state["backend"] == "synthetic:small"
    status, _ = post(client, {"type": "backend", "spec": "synthetic:tabletop"})
    assert status == 200


@pytest.mark.parametrize(
    ("body", "says"),
    [
        ("{not json", "not JSON"),
        ("[1, 2]", "JSON object"),
        ('{"type": "dance"}', "unknown message type 'dance'"),
        ('{"type": "say"}', "needs 'text'"),
        ('{"type": "say", "text": 5}', "wrong type"),
        ('{"type": "say", "text": "' + "a" * 3000 + '"}', "too long"),
        ('{"type": "say", "text": "' + "a" * 70000 + '"}', "of 70027 bytes is too long"),
        ("[" * 50 + "]" * 50, "nested more than 8 levels"),
        ("[" * 30000 + "]" * 30000, "nested more than 8 levels"),
        (b'{"type": "say", "text": "\xff"}', "UTF-8"),
    ],
)
def test_bad_messages_are_refused(client: TestClient, body: str | bytes, says: str) -> None:
    response = client.post("/api/message", content=body)
    assert response.status_code == 400 and says in response.json()["message"]


def test_the_socket_sends_state_frames_and_turns(client: TestClient) -> None:
    with client.websocket_connect("/ws") as socket:
        assert json.loads(socket.receive_text())["type"] == "state"
        frames = set()
        for _ in range(100):
            message = socket.receive()
            if message.get("bytes"):
                frames.add(message["bytes"][:1])
                assert message["bytes"][1:4] == JPEG
            if frames == {b"C", b"D"}:
                break
        assert frames == {b"C", b"D"}
        socket.send_text(json.dumps({"type": "say", "text": "Where are the objects?", "id": 7}))
        turn = receive_until(socket, "turn")
        assert turn["request"] == 7 and turn["replies"]


def test_malformed_socket_messages_get_errors_and_the_agent_goes_on(client: TestClient) -> None:
    with client.websocket_connect("/ws") as socket:
        socket.send_text("{broken")
        assert "not JSON" in receive_until(socket, "error")["message"]
        socket.send_bytes(b"\x00\x01")
        assert "JSON text" in receive_until(socket, "error")["message"]
        socket.send_text(json.dumps({"type": "scene", "kind": "show", "value": 3, "id": 4}))
        error = receive_until(socket, "error")
        assert error["request"] == 4 and "wrong type" in error["message"]
        socket.send_text(json.dumps({"type": "say", "text": "x" * 70000}))
        assert "70027 bytes is too long" in receive_until(socket, "error")["message"]
        socket.send_text('{"type": "say", "text": ' + "[" * 20000 + "]" * 20000 + "}")
        assert "nested more than 8 levels" in receive_until(socket, "error")["message"]
        socket.send_text(json.dumps({"type": "say", "text": "Do you see a red object?", "id": 5}))
        assert receive_until(socket, "turn")["replies"] == ["Yes."]
        assert receive_until(socket, "done")["request"] == 5


def test_a_scene_step_is_answered_done(client: TestClient) -> None:
    with client.websocket_connect("/ws") as socket:
        socket.send_text(json.dumps({"type": "scene", "kind": "show", "value": "none", "id": 9}))
        assert receive_until(socket, "done")["request"] == 9


def test_an_nbest_list_is_heard_as_the_console_hears_it(client: TestClient) -> None:
    status, turn = post(
        client, {"type": "say", "text": "do you see a red object (0.7) ; do you see a boat (0.2)"}
    )
    assert status == 200 and turn["user"] == "do you see a red object"
    assert turn["nbest"] == [["do you see a red object", 0.7], ["do you see a boat", 0.2]]
    assert turn["replies"] == ["Yes."]
    user = client.get("/api/state").json()["dialogue"][-2]
    assert user["speaker"] == "user" and user["nbest"] == turn["nbest"]
    status, error = post(client, {"type": "say", "text": "a cup (0.7) ; a car (0.6)"})
    assert status == 400 and "add up to 1.3" in error["message"]


def test_typing_grounds_the_words_so_far(client: TestClient) -> None:
    with client.websocket_connect("/ws") as socket:
        socket.send_text(json.dumps({"type": "typing", "text": "do you see the red"}))
        grounding = receive_until(socket, "grounding")
        while grounding["final"]:  # the last utterance's, sent on connecting
            grounding = receive_until(socket, "grounding")
        assert grounding["words"] == ["do", "you", "see", "the", "red"]
        search = grounding["searches"][0]
        assert search["words"] == ["red"] and search["noun"] is None
        assert {c["name"] for c in search["candidates"]} == {"apple-1", "car-1"}


def test_read_message_accepts_what_the_page_sends() -> None:
    assert read_message({"type": "save"}) == {"type": "save"}
    assert read_message({"type": "scene", "kind": "show", "value": None, "id": 3})["id"] == 3


def test_typing_an_nbest_list_grounds_its_first_hypothesis(client: TestClient) -> None:
    with client.websocket_connect("/ws") as socket:
        typed = "do you see the red object (0.6) ; do you"
        socket.send_text(json.dumps({"type": "typing", "text": typed}))
        grounding = receive_until(socket, "grounding")
        while grounding["final"] or grounding["text"] != "do you see the red object ":
            grounding = receive_until(socket, "grounding")  # the views sent on connecting
        assert grounding["words"] == ["do", "you", "see", "the", "red", "object"]
        assert {c["name"] for c in grounding["searches"][0]["candidates"]} == {"apple-1", "car-1"}
