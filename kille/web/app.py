"""The web server: the page, its websocket and a small HTTP interface (Starlette).

| route | what |
|---|---|
| ``GET /`` | the page (``static/index.html``; script and style under ``/static/``) |
| ``GET /api/state`` | the state message, with the last overlay and grounding |
| ``POST /api/message`` | one message as over the websocket; answers with its result |
| ``GET /camera.jpg``, ``GET /depth.jpg`` | the latest camera and depth images |
| ``WS /ws`` | JSON messages both ways; camera (``C`` + JPEG) and depth (``D`` + JPEG) as binary |

Messages to the server: ``{"type": "say", "text"}``, ``{"type": "typing", "text"}``,
``{"type": "scene", "kind", "value"}``, ``{"type": "backend", "spec"}``,
``{"type": "save", "directory"}`` (directory optional), each with an optional ``id`` the answer
carries as ``request`` (a message with no result of its own, a ``say`` or a ``scene`` step, is
answered ``{"type": "done"}`` once carried out; a ``say``'s turn went to every page before). A
message that cannot be read (:mod:`kille.web.messages`: too long, too deep, not JSON, not a
known message) gets ``{"type": "error"}`` back; nothing else happens.
"""

from __future__ import annotations

import asyncio
import contextlib
import ipaddress
import json
from collections import deque
from collections.abc import AsyncIterator, Callable
from typing import Any

import uvicorn
from starlette.applications import Starlette
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route, WebSocketRoute
from starlette.staticfiles import StaticFiles
from starlette.websockets import WebSocket, WebSocketDisconnect

from kille.backends.base import SCENE_CONTROL
from kille.errors import KilleError
from kille.web.messages import MAX_MESSAGE_BYTES, Message, MessageError, parse_json, read_message
from kille.web.session import DELIVERY_WAIT, Frames, PageSession
from kille.web.worker import VIEW

STATIC = ("kille.web", "static")
LOOK_PERIOD = 1.0
"""Seconds between looks at a live camera's segments while the agent is idle."""
DEPTH_EVERY = 2
"""Every how many camera frames a depth image is sent."""
QUEUE_LIMIT = 500
"""Messages waiting for a client beyond which it is dropped (a page that stopped reading)."""
SOCKET_MAX_BYTES = 1024 * 1024
"""The transport closes a socket sending a longer message (code 1009); messages longer than
:data:`~kille.web.messages.MAX_MESSAGE_BYTES` but within this get an error message."""


class Client:
    """One connected page: its pending messages and the last frame it was sent."""

    def __init__(self, socket: WebSocket) -> None:
        self.socket = socket
        self.messages: deque[Message] = deque()
        self.wake = asyncio.Event()
        self.frames_sent = 0
        self.overflowed = False

    def push(self, message: Message) -> None:
        """Queue a message for the page."""
        if len(self.messages) >= QUEUE_LIMIT:
            self.overflowed = True
        else:
            self.messages.append(message)
        self.wake.set()


class Hub:
    """The connected pages; thread-safe entry points for the session's worker and pump."""

    def __init__(self, session: PageSession) -> None:
        self.session = session
        self.clients: set[Client] = set()
        self.loop: asyncio.AbstractEventLoop | None = None

    def attach(self, loop: asyncio.AbstractEventLoop) -> None:
        """Route the session's messages and frames to the pages through ``loop``."""
        self.loop = loop
        self.session.emit = lambda message: self._call(self.broadcast, message)
        self.session.on_frames = lambda frames: self._call(self.frames_ready, frames)
        self.session.pump.wanted = lambda: bool(self.clients) and not self.session.turn_running
        self.session.delivery_wait = DELIVERY_WAIT

    def _call(self, function: Callable[..., None], argument: object) -> None:
        loop = self.loop
        if loop is not None and not loop.is_closed():
            with contextlib.suppress(RuntimeError):  # the loop stopped meanwhile
                loop.call_soon_threadsafe(function, argument)

    def broadcast(self, message: Message) -> None:
        """Send a message to every page (a turn with no page to go to is delivered at once)."""
        for client in self.clients:
            client.push(message)
        if message.get("type") == "turn" and not self.clients:
            self.session.delivered.set()

    def frames_ready(self, frames: Frames) -> None:
        """A new frame: wake every page's sender."""
        for client in self.clients:
            client.wake.set()


async def carry_out(session: PageSession, message: Message) -> Message | None:
    """Run a checked message on the session's worker; its result message (or None)."""
    kind = message["type"]
    request = message.get("id")
    if kind == "typing":
        session.typing(message["text"])
        return None
    jobs: dict[str, Callable[[], Message | None]] = {
        "say": lambda: session.say(message["text"].strip(), request),
        "scene": lambda: session.scene(message["kind"], message["value"]),
        "backend": lambda: session.switch_backend(message["spec"]),
        "save": lambda: session.save(message.get("directory")),
    }
    try:
        result = await asyncio.wrap_future(session.submit(jobs[kind], interrupts=True))
    except (KilleError, ValueError, TypeError, KeyError) as error:
        raise MessageError(str(error)) from error
    except OSError as error:
        raise MessageError(f"{error.strerror or error}: {error.filename or ''}") from error
    return None if result is None else result | {"request": request}


def create_app(session: PageSession) -> Starlette:
    """The application serving ``session``."""
    hub = Hub(session)

    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        hub.attach(asyncio.get_running_loop())
        session.start()
        looker = asyncio.create_task(_keep_looking(session))
        try:
            yield
        finally:
            looker.cancel()
            await asyncio.to_thread(session.close)

    async def index(request: Request) -> Response:
        return FileResponse(_static_file("index.html"), media_type="text/html")

    async def api_state(request: Request) -> Response:
        state = await asyncio.wrap_future(session.submit(session.state))
        assert state is not None
        return JSONResponse(state | {"views": session.last_views()})

    async def api_message(request: Request) -> Response:
        try:
            message = read_message(parse_json(await _bounded_body(request)))
            result = await carry_out(session, message)
        except MessageError as error:
            return JSONResponse({"type": "error", "message": str(error)}, 400)
        return JSONResponse(result or {"type": "accepted"})

    def image(which: str) -> Callable[[Request], Any]:
        async def serve(request: Request) -> Response:
            latest = session.latest
            if latest is None:
                return Response("no frame yet", 503)
            data = await _encoded(latest, which)
            return Response(data, media_type="image/jpeg", headers={"Cache-Control": "no-store"})

        return serve

    async def socket(websocket: WebSocket) -> None:
        await websocket.accept()
        client = Client(websocket)
        hub.clients.add(client)
        state = await asyncio.wrap_future(session.submit(session.state))
        first = [m for m in [state, *session.last_views()] if m is not None]
        client.messages.extendleft(reversed(first))  # before what was broadcast meanwhile
        client.wake.set()
        sender = asyncio.create_task(_send(client, session))
        try:
            await _receive(client, session)
        finally:
            hub.clients.discard(client)
            sender.cancel()

    routes = [
        Route("/", index),
        Route("/api/state", api_state),
        Route("/api/message", api_message, methods=["POST"]),
        Route("/camera.jpg", image("camera")),
        Route("/depth.jpg", image("depth")),
        WebSocketRoute("/ws", socket),
        Mount("/static", StaticFiles(packages=[STATIC]), name="static"),
    ]
    return Starlette(routes=routes, lifespan=lifespan)


def server_config(app: Starlette, host: str = "127.0.0.1", port: int = 8400) -> uvicorn.Config:
    """uvicorn's settings for the page: socket messages are not compressed (JPEG does not
    shrink, and deflating every frame costs the event loop time a reply would wait for), and a
    socket message longer than :data:`SOCKET_MAX_BYTES` closes the socket."""
    return uvicorn.Config(
        app,
        host=host,
        port=port,
        log_level="warning",
        ws_per_message_deflate=False,
        ws_max_size=SOCKET_MAX_BYTES,
    )


def exposure_warning(host: str) -> str | None:
    """A warning when ``host`` is not a loopback address (None for this machine only)."""
    try:
        if ipaddress.ip_address(host).is_loopback:
            return None
    except ValueError:
        if host == "localhost":
            return None
    return (
        f"kille web: warning: listening on {host}: anyone who can reach this address on that "
        "network can watch the camera and teach the robot (there is no login)"
    )


def _static_file(name: str) -> str:
    from importlib.resources import files

    return str(files(STATIC[0]) / STATIC[1] / name)


async def _bounded_body(request: Request) -> bytes:
    """The request's body, refused past :data:`~kille.web.messages.MAX_MESSAGE_BYTES` (read no
    further than that)."""
    body = bytearray()
    async for chunk in request.stream():
        body += chunk
        if len(body) > MAX_MESSAGE_BYTES:
            declared = request.headers.get("content-length", "")
            size = f"of {declared} bytes " if declared.isdigit() else ""
            raise MessageError(
                f"a message {size}is too long (at most {MAX_MESSAGE_BYTES} bytes)"
            )
    return bytes(body)


async def _receive(client: Client, session: PageSession) -> None:
    """Carry out the page's messages, one at a time, answering errors to it alone; a message
    with an ``id`` that has no result of its own is answered ``{"type": "done", "request"}``
    once carried out."""
    while True:
        try:
            received = await client.socket.receive()
        except (WebSocketDisconnect, RuntimeError):
            return
        if received["type"] == "websocket.disconnect":
            return
        text = received.get("text")
        if text is None:
            client.push({"type": "error", "message": "messages must be JSON text, not binary"})
            continue
        request = None
        try:
            raw = parse_json(text)
            request = raw.get("id") if isinstance(raw, dict) else None
            result = await carry_out(session, read_message(raw))
        except MessageError as error:
            client.push({"type": "error", "message": str(error), "request": request})
        else:
            if result is not None and result.get("type") != "turn":
                client.push(result)
            elif request is not None:
                client.push({"type": "done", "request": request})


async def _send(client: Client, session: PageSession) -> None:
    """Send the page its messages and each new frame (the newest only: a slow page skips).
    Images are encoded off the event loop, so a reply never waits for one; while the agent
    answers an utterance (:attr:`~kille.web.session.PageSession.turn_running`) the frames it
    reads wait, the newest going with its reply, so that neither this process nor the browser
    spends the turn's time on images."""
    socket = client.socket
    try:
        while True:
            await client.wake.wait()
            client.wake.clear()
            if client.overflowed:
                await socket.close(1008, "too many messages waiting")
                return
            await _send_messages(client, session)
            latest = session.latest
            if latest is not None and latest.seq > client.frames_sent and not session.turn_running:
                depth = latest.seq // DEPTH_EVERY > client.frames_sent // DEPTH_EVERY
                client.frames_sent = latest.seq
                for which, kind in (("camera", b"C"), ("depth", b"D"))[: 2 if depth else 1]:
                    image = await _encoded(latest, which)
                    await _send_messages(client, session)  # a reply made meanwhile goes first
                    await socket.send_bytes(kind + image)
    except (WebSocketDisconnect, RuntimeError):
        return


async def _send_messages(client: Client, session: PageSession) -> None:
    """Send the page every message waiting for it."""
    while client.messages:
        message = client.messages.popleft()
        await client.socket.send_text(json.dumps(message))
        if message.get("type") == "turn":
            session.delivered.set()


async def _encoded(frames: Frames, which: str) -> bytes:
    """The frame's camera or depth JPEG, encoded on a thread of its own when not yet done."""
    data: bytes = await asyncio.to_thread(getattr, frames, which)
    return data


async def _keep_looking(session: PageSession) -> None:
    """Segment a live camera's frames now and then while the agent is idle (a scene under the
    page's control is looked at after every change instead)."""
    looked = 0
    while True:
        await asyncio.sleep(LOOK_PERIOD)
        latest = session.latest
        live = SCENE_CONTROL not in session.camera.capabilities
        if live and session.idle and latest is not None and latest.seq > looked:
            looked = latest.seq
            session.submit(session.look, VIEW, "look")
