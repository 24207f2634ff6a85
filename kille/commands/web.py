"""``kille web``: serve a live view of the agent to a browser (needs ``kille[web]``)."""

from __future__ import annotations

import argparse
import ipaddress
import sys
from pathlib import Path

from kille.agent import DEFAULT_SCANS, RULES

LOOPBACK = "127.0.0.1"


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``kille web``."""
    import uvicorn  # noqa: F401 - the extra is installed (cli registers a hint otherwise)

    parser = subparsers.add_parser(
        "web", help="a live browser view of the agent: camera, segments, searches, dialogue, state"
    )
    parser.add_argument("--backend", default="synthetic:tabletop", help="the agent's camera")
    parser.add_argument("--memory", type=Path, help="load learned models from and save them to DIR")
    parser.add_argument("--rules", type=Path, default=RULES, help="the agent's dialogue rules")
    parser.add_argument("--scans", type=int, default=DEFAULT_SCANS, help="scans per observation")
    parser.add_argument(
        "--host", default=LOOPBACK, help=f"address to listen on (default {LOOPBACK}: this machine)"
    )
    parser.add_argument("--port", type=int, default=8400, help="port (default 8400)")
    parser.add_argument("--fps", type=float, default=15.0, help="camera frames per second")
    parser.set_defaults(handler=run_web)


def run_web(args: argparse.Namespace) -> int:
    """Serve until interrupted."""
    import uvicorn

    from kille.backends.registry import open_backend
    from kille.web.app import create_app
    from kille.web.session import open_session

    warning = exposure_warning(args.host)
    if warning:
        print(warning, file=sys.stderr)
    session = open_session(
        args.backend, open_backend, args.memory, args.rules, args.scans, args.fps
    )
    print(f"kille web: http://{args.host}:{args.port}/", file=sys.stderr)
    uvicorn.run(create_app(session), host=args.host, port=args.port, log_level="warning")
    return 0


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
