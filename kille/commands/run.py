"""``kille run FILE [--json]``: play a scenario against the agent and check its replies."""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from kille.errors import ScenarioError

if TYPE_CHECKING:
    from kille.agent.scenario import TranscriptLine


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add the ``run`` command."""
    command = subparsers.add_parser(
        "run", help="play a scenario file against the agent and check the replies"
    )
    command.add_argument("file", type=Path, help="the scenario (YAML, see docs/agent.md)")
    command.add_argument("--json", action="store_true", help="print the transcript as JSON")
    command.add_argument(
        "--memory", type=Path, help="load and save learned models in DIR (overrides the file's)"
    )
    command.add_argument(
        "--connect",
        action="append",
        metavar="ENDPOINT",
        help="play against running kille processes reached here (docs/distributed.md)",
    )
    command.add_argument(
        "--net-config",
        type=Path,
        metavar="FILE",
        help="network settings (YAML, docs/distributed.md) for playing against processes",
    )
    command.set_defaults(handler=run_command)


def run_command(args: argparse.Namespace) -> int:
    """Run the scenario; 0 when every expectation held, 1 otherwise."""
    from kille.agent.scenario import ScenarioRunner, load_scenario

    echo = None if args.json else print_line
    scenario = load_scenario(args.file)
    if args.memory is not None:
        scenario = replace(scenario, memory=args.memory)
    if args.connect or args.net_config:
        from kille.net.remote_scenario import run_remote

        if scenario.spoken:
            raise ScenarioError(
                "spoken scenarios play in process; against processes, speak through"
                " `kille node speech` (docs/speech.md)",
                path=scenario.path,
            )

        outcome = run_remote(scenario, args.connect or [], echo, args.net_config)
    else:
        outcome = ScenarioRunner(scenario, echo).run()
    if args.json:
        print(json.dumps(outcome.as_json(), ensure_ascii=False))
    elif outcome.failure is not None:
        print(f"FAILED: {outcome.failure}")
    else:
        print(f"passed: {args.file}")
    return 0 if outcome.passed else 1


def print_line(line: TranscriptLine) -> None:
    """``user: ...`` or ``kille: ...``."""
    print(f"{line.speaker}: {line.text}", flush=True)
