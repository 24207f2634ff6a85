"""``kille ground --backend SPEC "TEXT"``: the reply, the referents and the time to find them."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from kille.agent.grounding import Grounder, GroundingResult
    from kille.frame import RGBDFrame


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add the ``ground`` command."""
    command = subparsers.add_parser(
        "ground", help="find what an utterance refers to in a backend's next frame"
    )
    command.add_argument("text", help='the utterance, e.g. "Do you see the red object?"')
    command.add_argument("--backend", required=True, help="e.g. synthetic:tabletop")
    command.add_argument(
        "--no-attention",
        action="store_true",
        help="cluster in row order and check in random order (no saliency)",
    )
    command.add_argument("--seed", type=int, default=0, help="seed of the random checking order")
    command.add_argument("--config", type=Path, help="a visual-search config YAML instead")
    command.add_argument("--lexicon", type=Path, help="a lexicon YAML instead of the packaged one")
    command.add_argument("--json", action="store_true", help="print {reply, referents, seconds}")
    command.add_argument(
        "--incremental",
        action="store_true",
        help="after each word, run the searches and list the candidates (text output only)",
    )
    command.set_defaults(handler=run_ground)


def run_ground(args: argparse.Namespace) -> int:
    """Ground ``args.text`` in one frame of ``args.backend`` and print the result."""
    from kille.agent.grounding import Grounder
    from kille.backends.registry import open_backend
    from kille.parser.incremental import IncrementalParser
    from kille.parser.lexicon import Lexicon
    from kille.perception.search_config import SearchConfig
    from kille.perception.visual_search import SearchManager

    config = SearchConfig.load(args.config) if args.config else SearchConfig.default()
    lexicon = Lexicon.load(args.lexicon) if args.lexicon else Lexicon.default()
    manager = SearchManager(config, attention=not args.no_attention, random_state=args.seed)
    grounder = Grounder(manager, IncrementalParser(lexicon))
    with open_backend(args.backend, Path.cwd()) as backend:
        frame = backend.read()
    if args.incremental and not args.json:
        result = ground_printing_candidates(grounder, args.text, frame)
    else:
        result = grounder.ground(args.text, frame)
    from kille.agent.agent import RULES
    from kille.agent.grounding import rules_reply

    reply = rules_reply(grounder.facts(result), result.act, RULES)
    if args.json:
        print(json.dumps(result_json(result, reply)))
    else:
        print_result(result, reply)
    return 0


def ground_printing_candidates(grounder: Grounder, text: str, frame: RGBDFrame) -> GroundingResult:
    """Ground word by word, printing each open entity's satisfying objects after every word."""
    from kille.parser.incremental import words_of

    for word in words_of(text):
        grounder.add(word)
        found = grounder.look(frame)
        candidates = "; ".join(
            f"{entity}: {', '.join(t.name for t in tokens) or '-'}"
            for entity, tokens in found.items()
        )
        print(f"{word:<12} {candidates}")
    return grounder.commit(frame)


def result_json(result: GroundingResult, reply: str | None) -> dict[str, object]:
    """``reply`` (the rules', or null), ``referents`` (object ids), ``seconds`` (or null), plus
    the act and outcome."""
    return {
        "reply": reply,
        "referents": list(result.referents),
        "seconds": result.seconds,
        "act": str(result.act),
        "outcome": result.outcome,
    }


def print_result(result: GroundingResult, reply: str | None) -> None:
    """The rules' reply, the act, the referents and the time, one per line."""
    print(reply if reply is not None else f"(no reply without perception: {result.outcome})")
    print(f"act: {result.act}")
    print(f"referents: {', '.join(result.referents) or '-'}")
    seconds = "-" if result.seconds is None else f"{result.seconds:.4f} s CPU until found"
    print(f"time: {seconds}")
