"""The ``kille`` command line: ``main(argv) -> int`` so tests call it in-process.

Each command group lives in its own module under :mod:`kille.commands` and exposes
``register(subparsers)``; the module registers its sub-commands with a ``handler`` default that
takes the parsed arguments and returns the exit code.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from kille import __version__
from kille.errors import KilleError

COMMAND_MODULES: tuple[str, ...] = (
    "kille.commands.domain",
    "kille.commands.console",
    "kille.commands.perception",
    "kille.commands.parse",
    "kille.commands.ground",
    "kille.commands.backends",
    "kille.commands.net",
    "kille.commands.run",
    "kille.commands.evaluate",
)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every registered command."""
    parser = argparse.ArgumentParser(prog="kille", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"kille {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run one ``kille`` command and return its exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    handler = getattr(args, "handler", None)
    if handler is None:
        parser.print_help(sys.stderr)
        return 2
    try:
        return int(handler(args))
    except KilleError as error:
        print(f"kille: error: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130


def entry_point() -> None:
    """Console-script entry point."""
    sys.exit(main())
