"""``kille parse "TEXT" [--json]``: the incremental events word by word and the final act."""

from __future__ import annotations

import argparse
import json
from dataclasses import asdict
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from kille.parser.events import Event, UtteranceComplete


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add the ``parse`` command."""
    command = subparsers.add_parser(
        "parse", help="parse an utterance word by word: events and dialogue act"
    )
    command.add_argument("text", help='the utterance, e.g. "Do you see the red object?"')
    command.add_argument("--json", action="store_true", help="print one JSON object")
    command.add_argument("--lexicon", metavar="PATH", help="read this lexicon YAML instead")
    command.add_argument(
        "--save-lexicon", metavar="PATH", help="write the lexicon (with nouns learned) here"
    )
    command.set_defaults(handler=run_parse)


def run_parse(args: argparse.Namespace) -> int:
    """Parse ``args.text``; print events and act as text or JSON."""
    from kille.parser.events import UtteranceComplete
    from kille.parser.incremental import IncrementalParser
    from kille.parser.lexicon import Lexicon

    lexicon = Lexicon.load(args.lexicon) if args.lexicon else Lexicon.default()
    parser = IncrementalParser(lexicon)
    trace = parser.parse(args.text)
    complete = next(e for e in trace[-1][1] if isinstance(e, UtteranceComplete))
    if args.json:
        print(json.dumps(trace_json(trace, complete), indent=2))
    else:
        print_trace(trace)
    if args.save_lexicon:
        lexicon.save(args.save_lexicon)
    return 0


def trace_json(
    trace: list[tuple[str, tuple[Event, ...]]], complete: UtteranceComplete
) -> dict[str, Any]:
    """The JSON document: words with their events, the act, all readings, nouns learned."""
    return {
        "words": [
            {"word": word, "events": [event_json(e) for e in events]} for word, events in trace
        ],
        "act": str(complete.act),
        "readings": [str(reading) for reading in complete.readings],
        "new_nouns": list(complete.new_nouns),
    }


def event_json(event: Event) -> dict[str, Any]:
    """One event as a JSON object with its ``type``."""
    from kille.parser.events import UtteranceComplete

    if isinstance(event, UtteranceComplete):
        return {"type": "UtteranceComplete", "act": str(event.act)}
    return {"type": type(event).__name__, **asdict(event)}


def print_trace(trace: list[tuple[str, tuple[Event, ...]]]) -> None:
    """One line per word and event, then the act."""
    from kille.parser.events import UtteranceComplete

    for word, events in trace:
        label = word or "(end)"
        lines = [event.describe() for event in events] or ["-"]
        for index, line in enumerate(lines):
            print(f"{label if index == 0 else '':<12} {line}")
        for event in events:
            if isinstance(event, UtteranceComplete):
                for number, reading in enumerate(event.readings, start=1):
                    print(f"{'':<12} reading {number}: {reading}")
