"""``kille eval objects | rotation | generalisation | relations | attention | grounding``: the
papers' experiments run on the whole agent with a simulated tutor, written as reports
(docs/evaluation.md).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import TYPE_CHECKING

from kille.errors import KilleError

if TYPE_CHECKING:
    from kille.evaluation.objects import ObjectsSetting
    from kille.evaluation.progress import Progress


WORLD_NAMES = ("easy", "hard")
"""The worlds of ``--world`` (kille.evaluation.tutor.WORLDS; named here so that building the
command line loads no protocol)."""
DEFAULT_OUT = Path("eval-results")
"""Reports go to eval-results/<protocol> unless --out says otherwise."""


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``eval`` and its protocols."""
    command = subparsers.add_parser(
        "eval",
        help="run a paper's experiment with a simulated tutor and write a report",
        description="Rerun one of the papers' experiments on the whole agent (dialogue"
        " included) with a simulated tutor on synthetic scenes, and write a Markdown report with"
        " tables, the papers' figures beside ours, CSV files and plots (docs/evaluation.md)."
        " 'kille eval PROTOCOL --help' lists a protocol's options.",
    )
    protocols = command.add_subparsers(dest="protocol", metavar="PROTOCOL", required=True)
    objects = _protocol(protocols, "objects", "ten categories taught and queried over rounds")
    _object_options(objects)
    objects.add_argument(
        "--models",
        type=Path,
        help="also save the final models in DIR (for rotation, generalisation)",
    )
    objects.set_defaults(handler=objects_command)
    rotation = _protocol(protocols, "rotation", "the final models tested at 45° steps")
    _object_options(rotation)
    _models_option(rotation)
    rotation.add_argument(
        "--angles", type=int, nargs="+", help="degrees (default: 0 … 315 in 45° steps)"
    )
    rotation.set_defaults(handler=rotation_command)
    general = _protocol(protocols, "generalisation", "the final models on new instances")
    _object_options(general)
    _models_option(general)
    general.add_argument("--instances", type=_positive, help="new instances per category")
    general.set_defaults(handler=generalisation_command)
    relations = _protocol(protocols, "relations", "six descriptions taught, judged by two")
    relations.add_argument(
        "--repeats", type=_positive, help="teaching presentations per "
        "location (default 3)",
    )  # fmt: skip
    relations.add_argument(
        "--test-repeats", type=_positive, help="test placements per "
        "location (default 2)",
    )  # fmt: skip
    _scans_option(relations)
    relations.set_defaults(handler=relations_command)
    attention = _protocol(protocols, "attention", "time to find a described object")
    attention.add_argument("--sizes", type=_positive, nargs="+", help="objects per scene")
    attention.add_argument("--repetitions", type=_positive, help="searches per scene")
    attention.add_argument("--scenes", type=_positive, help="scenes per size")
    attention.set_defaults(handler=attention_command)
    grounding = _protocol(protocols, "grounding", "referring expressions against ground truth")
    grounding.add_argument("--scenes", type=_positive, help="generated scenes (default 12)")
    grounding.add_argument(
        "--expressions", type=_positive, help="expressions per scene (default 12)"
    )
    grounding.add_argument(
        "--paper-scenes", type=int, help="scenes of the paper's experiment (default 5; 0: skip)"
    )
    grounding.add_argument(
        "--repetitions", type=_positive, help="frames per utterance in the paper's experiment "
        "(default 10)",
    )  # fmt: skip
    grounding.add_argument(
        "--unknown-scans", type=int, help="scans per observation for the unknown objects "
        "(default 3; 0: skip that part)",
    )  # fmt: skip
    grounding.set_defaults(handler=grounding_command)


def _protocol(
    protocols: argparse._SubParsersAction[argparse.ArgumentParser], name: str, text: str
) -> argparse.ArgumentParser:
    parser = protocols.add_parser(name, help=text)
    parser.add_argument("--seed", type=int, default=0, help="seed of the whole run (default 0)")
    parser.add_argument(
        "--out", type=Path, help=f"folder of the report (default {DEFAULT_OUT}/{name})"
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    parser.add_argument(
        "--world",
        choices=WORLD_NAMES,
        default="easy",
        help="easy: procedural objects, empty table; hard: photographs, clutter, a hand, "
        "sensor faults (default easy; docs/scenes.md)",
    )
    return parser


def _object_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--rounds", type=_positive, default=4, help="rounds (default 4)")
    parser.add_argument(
        "--categories",
        type=_positive,
        metavar="N",
        help="the first N of the ten categories (default 10)",
    )
    _scans_option(parser)
    parser.add_argument(
        "--colour-weight",
        type=float,
        help="weight of colour in recognition, 0 to 1 (0: none; default: the agent's)",
    )
    parser.add_argument(
        "--baseline",
        action="store_true",
        help="also run the paper's algorithm (SIFT, FLANN k=2, ratio 0.75, no colour) and set "
        "it beside kille in every table",
    )


def _scans_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--scans",
        type=_positive,
        help="scans per observation (default: the agent's, 5; the paper took 10)",
    )


def _models_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--models",
        type=Path,
        help="models saved by 'kille eval objects --models DIR' (default: run objects afresh)",
    )


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def _filled(args: argparse.Namespace) -> argparse.Namespace:
    """The protocols' own defaults for the options not given (read when a protocol runs, so
    that ``kille --help`` loads no protocol)."""
    from kille.agent.agent import DEFAULT_SCANS
    from kille.evaluation.attention import REPETITIONS, SCENES, SIZES
    from kille.evaluation.generalisation import NEW_INSTANCES
    from kille.evaluation.relations import TEACHING_REPEATS, TEST_REPEATS
    from kille.evaluation.rotation import ANGLES
    from kille.evaluation.tutor import CATEGORIES

    defaults = {
        "scans": DEFAULT_SCANS,
        "categories": len(CATEGORIES),
        "angles": list(ANGLES),
        "instances": NEW_INSTANCES,
        "repeats": TEACHING_REPEATS,
        "test_repeats": TEST_REPEATS,
        "sizes": list(SIZES),
        "repetitions": REPETITIONS,
        "scenes": SCENES,
    }
    for name, value in defaults.items():
        if getattr(args, name, False) is None:
            setattr(args, name, value)
    if getattr(args, "categories", 0) > len(CATEGORIES):
        raise KilleError(f"--categories: there are {len(CATEGORIES)} categories")
    return args


def _objects_setting(args: argparse.Namespace) -> ObjectsSetting:
    from kille.evaluation.objects import ObjectsSetting
    from kille.evaluation.tutor import CATEGORIES

    categories = CATEGORIES[: args.categories]
    return ObjectsSetting(
        args.seed,
        args.rounds,
        categories,
        args.scans,
        args.colour_weight,
        world=args.world,
        baseline=args.baseline,
    )


def _out(args: argparse.Namespace) -> Path:
    result: Path = args.out if args.out is not None else DEFAULT_OUT / args.protocol
    return result


def _progress(args: argparse.Namespace, total: int) -> Progress:
    from kille.evaluation.progress import Progress

    return Progress(total, args.protocol, enabled=not args.no_progress)


def _done(out: Path, started: float) -> int:
    print(f"wrote {out / 'report.md'} ({time.monotonic() - started:.0f} s)")
    return 0


def objects_command(args: argparse.Namespace) -> int:
    """``kille eval objects``."""
    from kille.evaluation.objects import objects_steps, run_objects

    started = time.monotonic()
    args = _filled(args)
    setting = _objects_setting(args)
    run_objects(setting, _out(args), args.models, _progress(args, objects_steps(setting)))
    return _done(_out(args), started)


def rotation_command(args: argparse.Namespace) -> int:
    """``kille eval rotation``."""
    from kille.evaluation.rotation import rotation_steps, run_rotation

    started = time.monotonic()
    args = _filled(args)
    setting = _objects_setting(args)
    progress = _progress(args, rotation_steps(setting, args.angles))
    run_rotation(setting, _out(args), args.models, tuple(args.angles), progress)
    return _done(_out(args), started)


def generalisation_command(args: argparse.Namespace) -> int:
    """``kille eval generalisation``."""
    from kille.evaluation.generalisation import generalisation_steps, run_generalisation

    started = time.monotonic()
    args = _filled(args)
    setting = _objects_setting(args)
    progress = _progress(args, generalisation_steps(setting, args.instances))
    run_generalisation(setting, _out(args), args.models, args.instances, progress)
    return _done(_out(args), started)


def relations_command(args: argparse.Namespace) -> int:
    """``kille eval relations``."""
    from kille.evaluation.relations import RelationsSetting, relations_steps, run_relations

    started = time.monotonic()
    args = _filled(args)
    setting = RelationsSetting(
        args.seed, args.repeats, args.test_repeats, args.scans, world=args.world
    )
    run_relations(setting, _out(args), _progress(args, relations_steps(setting)))
    return _done(_out(args), started)


def attention_command(args: argparse.Namespace) -> int:
    """``kille eval attention``."""
    from kille.evaluation.attention import AttentionSetting, run_attention

    started = time.monotonic()
    args = _filled(args)
    setting = AttentionSetting(
        args.seed, tuple(args.sizes), args.repetitions, args.scenes, world=args.world
    )
    run_attention(setting, _out(args), _progress(args, len(setting.sizes) * setting.scenes))
    return _done(_out(args), started)


def grounding_command(args: argparse.Namespace) -> int:
    """``kille eval grounding``."""
    from kille.evaluation.grounding import GroundingSetting, grounding_steps, run_grounding

    if args.world != "easy":
        raise KilleError(
            f"kille eval grounding: --world {args.world} is not supported: the benchmark "
            "generates its own scenes (kille's scene format, lit at 2700–8000 K), which have no "
            "photographs, hands or sensor faults; run it without --world"
        )
    started = time.monotonic()
    default = GroundingSetting()
    setting = GroundingSetting(
        args.seed,
        default.scenes if args.scenes is None else args.scenes,
        default.expressions if args.expressions is None else args.expressions,
        default.paper_scenes if args.paper_scenes is None else args.paper_scenes,
        default.repetitions if args.repetitions is None else args.repetitions,
        default.unknown_scans if args.unknown_scans is None else args.unknown_scans,
    )
    run_grounding(setting, _out(args), _progress(args, grounding_steps(setting)))
    return _done(_out(args), started)
