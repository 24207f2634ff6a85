"""``kille web``: serve a live view of the agent to a browser (needs ``kille[web]``)."""

from __future__ import annotations

import argparse
import contextlib
import sys
from pathlib import Path

LOOPBACK = "127.0.0.1"
DEFAULT_BACKEND = "synthetic:tabletop"


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``kille web``."""
    parser = subparsers.add_parser(
        "web", help="a live browser view of the agent: camera, segments, searches, dialogue, state"
    )
    parser.add_argument(
        "--backend",
        default=DEFAULT_BACKEND,
        help=f"the agent's camera (default {DEFAULT_BACKEND}; with --connect node:camera)",
    )
    parser.add_argument("--memory", type=Path, help="load learned models from and save them to DIR")
    parser.add_argument(
        "--rules", type=Path, help="the agent's dialogue rules (default: the bundled kille.yaml)"
    )
    parser.add_argument("--scans", type=int, help="scans per observation (default 5)")
    parser.add_argument(
        "--host", default=LOOPBACK, help=f"address to listen on (default {LOOPBACK}: this machine)"
    )
    parser.add_argument("--port", type=int, default=8400, help="port (default 8400)")
    parser.add_argument("--fps", type=float, default=15.0, help="camera frames per second")
    parser.add_argument(
        "--connect",
        action="append",
        metavar="ENDPOINT",
        help="read frames from a camera node reached here (backend node:camera; needs kille[net])",
    )
    parser.add_argument(
        "--dialogue",
        action="store_true",
        help="with --connect: run no agent here; watch and talk to the dialogue node reached",
    )
    parser.add_argument(
        "--net-config", type=Path, metavar="FILE", help="network settings (docs/distributed.md)"
    )
    parser.set_defaults(handler=run_web)


def run_web(args: argparse.Namespace) -> int:
    """Serve until interrupted."""
    from collections.abc import Callable

    from kille.errors import KilleError

    try:
        import uvicorn

        from kille.web.app import create_app, exposure_warning, server_config
    except ModuleNotFoundError as error:
        raise KilleError(
            f"'kille web' needs the optional packages of kille[web] (missing module "
            f"'{error.name}'): pip install 'kille[web]'"
        ) from None
    from kille.backends.base import Backend
    from kille.backends.registry import open_backend
    from kille.web.session import PageSession, open_session

    if args.dialogue and not (args.connect or args.net_config):
        raise KilleError(
            "--dialogue watches a dialogue node: give --connect ENDPOINT or --net-config"
        )
    warning = exposure_warning(args.host)
    if warning:
        print(warning, file=sys.stderr)
    with contextlib.ExitStack() as stack:
        opener: Callable[[str], Backend] = open_backend
        spec = args.backend
        if args.connect or args.net_config:
            from kille.net.config import load_net_config
            from kille.net.session import ZenohSession
            from kille.web.remote import CAMERA_NODE, RemoteDialogue, camera_node_opener

            config = load_net_config(args.net_config, {}, connect=args.connect)
            network = stack.enter_context(ZenohSession(config, "kille_web"))
            opener = camera_node_opener(network, open_backend)
            spec = CAMERA_NODE if spec == DEFAULT_BACKEND else spec
        session: PageSession
        if args.dialogue:
            session = RemoteDialogue(network, args.fps)
        else:
            session = open_session(spec, opener, args.memory, args.rules, args.scans, args.fps)
        print(f"kille web: http://{args.host}:{args.port}/", file=sys.stderr)
        uvicorn.Server(server_config(create_app(session), args.host, args.port)).run()
    return 0
