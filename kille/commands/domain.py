"""``kille domain``: check dialogue domain files and convert OpenDial XML to YAML.

- ``kille domain check FILE`` loads a domain (YAML or XML, imports included) and prints a one-line
  summary; an invalid domain exits with 1 and the error (file:line:column, rule) on stderr.
- ``kille domain convert IN [-o OUT]`` writes the equivalent YAML domain to OUT (atomically) or
  to stdout.
- ``kille domain simulate FILE --user USER [--turns N]`` plays FILE against the simulated user of
  the domain USER (OpenDial's ``-Dsimulator=USER``) and prints each turn: the system's action,
  its reward, the user's act and what the system observed; then the parameters' means.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from kille.errors import DomainError

if TYPE_CHECKING:
    from kille.engine.domain import Domain


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``kille domain check`` and ``kille domain convert``."""
    parser = subparsers.add_parser("domain", help="check and convert dialogue domain files")
    commands = parser.add_subparsers(dest="domain_command", metavar="COMMAND", required=True)
    check = commands.add_parser("check", help="validate a domain file (YAML or OpenDial XML)")
    check.add_argument("file", help="the domain file")
    check.set_defaults(handler=run_check)
    convert = commands.add_parser("convert", help="write a domain (e.g. OpenDial XML) as YAML")
    convert.add_argument("input", help="the domain file to convert")
    convert.add_argument("-o", "--output", help="the YAML file to write (default: stdout)")
    convert.set_defaults(handler=run_convert)
    simulate = commands.add_parser(
        "simulate", help="play a domain against a simulated user (OpenDial's simulator)"
    )
    simulate.add_argument("file", help="the system's domain file")
    simulate.add_argument("--user", required=True, help="the simulated user's domain file")
    simulate.add_argument("--turns", type=_positive, default=10, help="user turns (default 10)")
    simulate.set_defaults(handler=run_simulate)


def run_check(args: argparse.Namespace) -> int:
    """Load the domain and print its summary."""
    from kille.engine.lint import unwritten_reads
    from kille.engine.readers.loader import load_domain

    domain = load_domain(args.file)
    for warning in unwritten_reads(domain):
        print(warning, file=sys.stderr)
    print(f"{args.file}: ok: {summary(domain)}")
    return 0


def run_convert(args: argparse.Namespace) -> int:
    """Write the domain as YAML."""
    from kille.engine.readers.loader import load_domain
    from kille.engine.writers.writer import write_yaml

    text = write_yaml(load_domain(args.input))
    if args.output is None:
        sys.stdout.write(text)
        return 0
    write_atomically(Path(args.output), text)
    print(f"wrote {args.output}", file=sys.stderr)
    return 0


def run_simulate(args: argparse.Namespace) -> int:
    """Play the simulated dialogue and print its transcript."""
    from kille.engine.readers.loader import load_domain
    from kille.engine.simulator import Simulator
    from kille.engine.system import DialogueSystem

    system = DialogueSystem(load_domain(args.file))
    simulator = Simulator(system, load_domain(args.user))
    system.attach(simulator)
    system.start()
    for turn in simulator.run(args.turns):
        for line in turn.lines(system.settings.system, system.settings.user):
            print(line)
    for name in sorted(p.name for p in system.domain.parameters):
        mean = system.query(name).mean()
        numbers = mean if isinstance(mean, tuple) else (mean,)
        shown = ", ".join("?" if x is None else f"{x:.3f}" for x in numbers)
        print(f"parameter {name}: mean {shown}")
    return 0


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def summary(domain: Domain) -> str:
    """A one-line description: models, rules, variables, parameters, imports."""
    from kille.engine.domain import RuleKind

    rules = [rule for model in domain.models for rule in model.rules]
    utility = sum(1 for rule in rules if rule.kind is RuleKind.UTILITY)
    parts = [
        _count(len(domain.models), "model"),
        f"{_count(len(rules), 'rule')} ({utility} utility)",
        _count(len(domain.initial_state), "initial variable"),
        _count(len(domain.parameters), "parameter"),
        _count(len(domain.imports), "import"),
    ]
    return f"domain '{domain.name}': " + ", ".join(parts)


def _count(number: int, noun: str) -> str:
    return f"{number} {noun}{'' if number == 1 else 's'}"


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename.

    Raises:
        DomainError: when the file cannot be written (the old file, if any, is left as it was).
    """
    from kille import files

    try:
        files.write_atomically(path, text)
    except OSError as error:
        raise DomainError(f"cannot write: {error.strerror}", path=path) from None
