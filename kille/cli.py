"""The ``kille`` command line: ``main(argv) -> int`` so tests call it in-process.

Each command group lives in its own module under :mod:`kille.commands` and exposes
``register(subparsers)``; the module registers its sub-commands with a ``handler`` default that
takes the parsed arguments and returns the exit code. Command modules import what their handlers
use when they run, so ``kille --help`` loads no engine, perception or agent.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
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
    "kille.commands.web",
)

OPTIONAL_COMMANDS: dict[str, tuple[str, tuple[str, ...], tuple[str, ...]]] = {
    "kille.commands.net": ("net", ("router", "node"), ("zenoh", "rosbags")),
    "kille.commands.evaluate": ("eval", ("eval",), ("matplotlib",)),
    "kille.commands.web": ("web", ("web",), ("starlette", "uvicorn")),
}
"""Command modules that need an extra: module → (extra, the commands it registers, the
modules of the extra it needs)."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every registered command."""
    parser = argparse.ArgumentParser(prog="kille", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"kille {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        missing = _missing_module(name)
        if missing is not None:
            _register_missing(subparsers, name, missing)
            continue
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as error:
            if name not in OPTIONAL_COMMANDS or (error.name or "").startswith("kille"):
                raise
            _register_missing(subparsers, name, error.name or "?")
            continue
        module.register(subparsers)
    return parser


def _missing_module(name: str) -> str | None:
    """The first module of an optional command's extra that is not installed, if any (found
    without importing it)."""
    for needed in OPTIONAL_COMMANDS.get(name, ("", (), ()))[2]:
        if importlib.util.find_spec(needed) is None:
            return needed
    return None


def _register_missing(
    subparsers: argparse._SubParsersAction[argparse.ArgumentParser], name: str, missing: str
) -> None:
    """Commands whose extra is not installed: they say how to install it."""
    extra, commands, _ = OPTIONAL_COMMANDS[name]

    def explain(args: argparse.Namespace) -> int:
        raise KilleError(
            f"'kille {args.command}' needs the optional packages of kille[{extra}] "
            f"(missing module '{missing}'): pip install 'kille[{extra}]'"
        )

    for command in commands:
        stub = subparsers.add_parser(command, help=f"(needs pip install 'kille[{extra}]')")
        stub.add_argument("arguments", nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
        stub.set_defaults(handler=explain)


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


if __name__ == "__main__":
    entry_point()
