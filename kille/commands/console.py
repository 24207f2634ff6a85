"""``kille console``: talk to the KILLE agent, or with ``--domain FILE`` to a bare dialogue domain.

Without ``--domain`` the console runs the agent (:mod:`kille.agent.console`) on ``--backend``
(the bundled synthetic scene by default), with ``--memory DIR`` and ``--rules FILE``; with
``--domain`` it runs the engine's console (:mod:`kille.engine.console`). Lines are edited with
readline (and kept in its history) when the input is a terminal.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from kille.errors import KilleError

if TYPE_CHECKING:
    from kille.agent.console import AgentConsole


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``kille console``."""
    parser = subparsers.add_parser(
        "console", help="talk to the KILLE agent (or, with --domain, to a dialogue domain)"
    )
    parser.add_argument("--domain", help="only the engine: a domain file (YAML or OpenDial XML)")
    parser.add_argument(
        "--no-planner", action="store_true", help="do not let the planner choose actions"
    )
    parser.add_argument("--backend", default="synthetic:tabletop", help="the agent's camera")
    parser.add_argument("--memory", type=Path, help="load learned models from and save them to DIR")
    parser.add_argument(
        "--salvage",
        action="store_true",
        help="load the --memory files that pass their check, skipping damaged ones; read a memory"
        " saved without a manifest (by an older kille) as it is",
    )
    parser.add_argument(
        "--rules", type=Path, help="the agent's dialogue rules (default: the bundled kille.yaml)"
    )
    parser.add_argument("--scans", type=int, help="scans per observation (default 5)")
    speech = parser.add_argument_group("speech (kille[speech], docs/speech.md)")
    speech.add_argument(
        "--speech", nargs="+", type=Path, metavar="FILE.wav", help="say these recordings first"
    )
    speech.add_argument("--microphone", action="store_true", help="listen on the microphone")
    speech.add_argument(
        "--stock-model", action="store_true", help="PocketSphinx's general English model"
    )
    speech.add_argument(
        "--new-nouns",
        action="store_true",
        help="let a spoken teaching sentence name a noun the lexicon lacks (WordNet's)",
    )
    speech.add_argument("--voice", help="speak replies on the sound device (espeak:en-us ...)")
    speech.add_argument("--say-to", type=Path, metavar="DIR", help="write replies as WAV files")
    parser.set_defaults(handler=run_console)


def run_console(args: argparse.Namespace) -> int:
    """Run the console on stdin/stdout until :quit or end of input."""
    if args.domain is None:
        return run_agent_console(args)
    from kille.engine.console import Console
    from kille.engine.readers.loader import load_domain
    from kille.engine.system import DialogueSystem

    system = DialogueSystem(load_domain(args.domain), planner=not args.no_planner)
    console = Console(system, sys.stdout)
    interactive = sys.stdin.isatty()
    if interactive:
        import readline  # noqa: F401  (importing it gives input() line editing and history)

        print(f"kille console: domain '{system.domain.name}'. Type :help for help.")
    console.start()
    for line in _lines(interactive):
        if not console.handle(line):
            break
    return 0


def run_agent_console(args: argparse.Namespace) -> int:
    """The agent's console: what the tutor types is said to the agent."""
    from kille.agent.agent import DEFAULT_SCANS, RULES, Agent
    from kille.agent.console import AgentConsole
    from kille.backends.base import Backend
    from kille.backends.registry import open_backend
    from kille.backends.spec import loop_spec

    def opener(spec: str) -> Backend:
        return open_backend(spec, Path.cwd())

    backend = opener(loop_spec(args.backend))
    scans = DEFAULT_SCANS if args.scans is None else args.scans
    try:
        agent = Agent(
            backend,
            args.rules or RULES,
            args.memory,
            scans,
            told_of_changes=True,
            salvage=args.salvage,
        )
        agent.setup()
        for path in agent.skipped:
            print(f"kille: skipped the damaged file {path}", file=sys.stderr)
    except KilleError:
        backend.close()
        raise
    console = AgentConsole(agent, sys.stdout, opener, args.backend)
    try:
        if _spoken(args) and _speech(console, args):
            return 0
        interactive = sys.stdin.isatty()
        if interactive:
            import readline  # noqa: F401  (importing it gives input() line editing and history)

            print(f"kille console: the agent on {args.backend}. Type :help for help.")
        for line in _lines(interactive):
            if not console.handle(line):
                break
    finally:
        console.close()
    return 0


def _spoken(args: argparse.Namespace) -> bool:
    """Whether a speech option was given."""
    return bool(args.speech or args.microphone or args.voice or args.say_to)


def _speech(console: AgentConsole, args: argparse.Namespace) -> bool:
    """Give the console ears and a voice, say the recordings; True when the microphone was
    listened to (until Ctrl-C), so the session is over."""
    from kille.agent.speech import attach_speech
    from kille.speech.devices import Microphone

    attach_speech(console, args.stock_model, args.voice, args.say_to, args.new_nouns)
    for path in args.speech or []:
        console.hear(path)
    if not args.microphone:
        return False
    blocks = Microphone()
    if console.speak is not None:
        console.speak = blocks.muting(console.speak)
    print("listening on the microphone; Ctrl-C ends the session", flush=True)
    try:
        console.listen(blocks)
    except KeyboardInterrupt:
        print()
    return True


def _lines(interactive: bool) -> Iterator[str]:
    """Input lines: typed at a prompt (Ctrl-C cancels the line, Ctrl-D ends), or read from a
    pipe."""
    if not interactive:
        yield from sys.stdin
        return
    while True:
        try:
            yield input("user> ")
        except KeyboardInterrupt:  # Ctrl-C drops the line being typed
            print()
        except EOFError:  # Ctrl-D leaves
            print()
            return
