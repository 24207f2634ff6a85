"""``kille perceive``, ``kille teach``, ``kille recognise`` and ``kille forget``: perception from
any backend, with the object memory kept in a directory (format in ``docs/model-format.md``)."""

from __future__ import annotations

import argparse
import json
import sys
from itertools import islice
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kille.errors import BackendError, PerceptionError

if TYPE_CHECKING:
    from kille.backends.base import Backend
    from kille.frame import RGBDFrame
    from kille.memory_folder import MemoryFolder
    from kille.perception.memory import Recognition
    from kille.perception.observation import Observer, Segmenter
    from kille.perception.perceiver import Perception
    from kille.perception.segment import SegmentedObject

SEGMENTERS = ("band", "tabletop")


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add the perception commands."""
    perceive = subparsers.add_parser(
        "perceive", help="list the objects a backend's next frame shows"
    )
    _backend_options(perceive)
    perceive.add_argument(
        "--segmenter", choices=SEGMENTERS, default="band", help="depth band (default) or table-top"
    )
    perceive.add_argument("--json", action="store_true", help='print {"objects": [...]}')
    perceive.set_defaults(handler=run_perceive)

    teach = subparsers.add_parser("teach", help="learn the object in focus under a label")
    _backend_options(teach)
    _scan_option(teach)
    teach.add_argument("--label", required=True, help="the object's name, e.g. cup")
    teach.add_argument("--memory", required=True, type=Path, help="memory directory (created)")
    _salvage_option(teach)
    teach.set_defaults(handler=run_teach)

    recognise = subparsers.add_parser("recognise", help="name the object in focus")
    _backend_options(recognise)
    _scan_option(recognise)
    recognise.add_argument("--memory", required=True, type=Path, help="memory directory")
    _salvage_option(recognise)
    recognise.add_argument(
        "--matcher",
        default="indexed",
        help="indexed: one FLANN index over every stored instance (fast, the default);"
        " pairwise: match against each instance in turn (the paper's method)",
    )
    recognise.add_argument(
        "--colour-weight", type=float, default=0.25, help="weight of colour in [0, 1] (0.25)"
    )
    recognise.add_argument("--json", action="store_true", help="print the result as JSON")
    recognise.set_defaults(handler=run_recognise)

    forget = subparsers.add_parser("forget", help="forget every instance of a label")
    forget.add_argument("--memory", required=True, type=Path, help="memory directory")
    forget.add_argument("--label", required=True, help="the label to forget")
    _salvage_option(forget)
    forget.set_defaults(handler=run_forget)


def _backend_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--backend", required=True, help="backend spec: synthetic:SCENE, replay:PATH, kinect[:N]"
    )
    parser.add_argument(
        "--show",
        metavar="ID",
        help="first present this object in the focus area (backends that control their scene)",
    )


def _salvage_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--salvage",
        action="store_true",
        help="skip memory files that fail their check; read a memory saved without a manifest"
        " (by an older kille) as it is",
    )


def _memory(args: argparse.Namespace, perception: Perception) -> MemoryFolder:
    """Load ``--memory`` into ``perception``, naming on stderr the damaged files skipped."""
    from kille.memory_folder import MemoryFolder

    folder = MemoryFolder(args.memory, args.salvage)
    perception.load(folder)
    for path in folder.skipped:
        print(f"kille: skipped the damaged file {path}", file=sys.stderr)
    return folder


def _scan_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--scans",
        type=int,
        help="consecutive scans to observe (default 10, the paper's; fewer if the source ends)",
    )


def run_perceive(args: argparse.Namespace) -> int:
    """Print the objects of the next frame: segment number, box, centroid, feature count, and
    the scene object it shows where the backend knows (synthetic scenes)."""
    from kille.perception.depth_band import DepthBandSegmenter
    from kille.perception.observation import Observer
    from kille.perception.search_config import SearchConfig
    from kille.perception.tabletop import TabletopSegmenter

    frame = _read_frames(args, 1)[0]
    segmenter: Segmenter = (
        TabletopSegmenter(**SearchConfig.default().segmentation)
        if args.segmenter == "tabletop"
        else DepthBandSegmenter()
    )
    observer = Observer(segmenter)
    objects = [_object_summary(observer, frame, s) for s in segmenter.segment(frame)]
    if args.json:
        print(json.dumps({"objects": objects}))
        return 0
    print(f"{len(objects)} object(s)")
    for item in objects:
        x, y, z = item["centroid"]
        truth = f", shows {item['ground_truth']}" if item.get("ground_truth") else ""
        print(
            f"  segment {item['id']}: box={item['box']} centroid=({x:.3f}, {y:.3f}, {z:.3f}) m,"
            f" {item['pixels']} pixels, {item['features']} features{truth}"
        )
    if not objects and isinstance(segmenter, DepthBandSegmenter):
        print(
            f"The depth band ({segmenter.near:g}-{segmenter.far:g} m) holds nothing: it sees"
            " what is held up in the presentation area (--show ID on a synthetic scene). For"
            " the objects standing on the table use --segmenter tabletop."
        )
    return 0


def run_teach(args: argparse.Namespace) -> int:
    """Learn the object in focus into the memory directory."""
    from kille.perception.perceiver import Perception

    perception = Perception()
    folder = _memory(args, perception)
    observation = perception.observe(_read_frames(args, args.scans))
    instance = perception.learn(args.label)
    perception.save(folder)
    reliability = perception.reliability(instance.label)
    print(
        f"learned {instance.label!r} from {len(observation.views)} scan(s):"
        f" {len(instance.features)} features; {reliability.instances} example(s) of it,"
        f" reliability {reliability.accuracy:.2f}; memory {args.memory}"
        f" holds {len(perception.memory.instances_)} instance(s)"
    )
    return 0


def run_recognise(args: argparse.Namespace) -> int:
    """Recognise the object in focus against the memory directory."""
    from kille.perception.memory import ObjectMemory
    from kille.perception.perceiver import Perception

    memory = ObjectMemory(matcher=args.matcher, colour_weight=args.colour_weight)
    perception = Perception(memory=memory)
    _memory(args, perception)
    if not perception.memory.instances_:
        raise PerceptionError(f"the memory at {args.memory} knows no objects: teach some first")
    recognition = perception.recognise(perception.observe(_read_frames(args, args.scans)))
    if args.json:
        print(json.dumps(_recognition_summary(recognition)))
    else:
        print(f"{recognition.label} {recognition.score:.3f}")
        for label, score in recognition.ranking[1:]:
            print(f"  {label} {score:.3f}")
    return 0


def run_forget(args: argparse.Namespace) -> int:
    """Forget a label in the memory directory."""
    from kille.perception.perceiver import Perception

    if not args.memory.is_dir():
        raise PerceptionError(f"no memory directory at {args.memory}")
    perception = Perception()
    folder = _memory(args, perception)
    removed = perception.forget(args.label)
    perception.save(folder)
    print(f"forgot {removed} instance(s) of {args.label!r}")
    return 0


def _read_frames(args: argparse.Namespace, count: int | None) -> list[RGBDFrame]:
    """Up to ``count`` frames (perception's scans when None) from the backend (fewer if it
    ends), after presenting ``--show``."""
    from kille.backends.registry import open_backend
    from kille.perception.perceiver import SCANS

    count = SCANS if count is None else count
    if count < 1:
        raise PerceptionError(f"--scans must be at least 1, got {count}")
    with open_backend(args.backend) as backend:
        if args.show is not None:
            _present(backend, args.show, args.backend)
        frames = list(islice(backend, count))
    if not frames:
        raise BackendError(f"backend {args.backend!r} delivered no frame")
    return frames


def _present(backend: Backend, object_id: str, spec: str) -> None:
    from kille.backends.base import SCENE_CONTROL

    show = getattr(backend, "show", None)
    if SCENE_CONTROL not in backend.capabilities or not callable(show):
        raise BackendError(f"backend {spec!r} cannot present objects (--show needs scene control)")
    show(object_id)


def _object_summary(
    observer: Observer, frame: RGBDFrame, segment: SegmentedObject
) -> dict[str, Any]:
    view = observer.view(frame, segment)
    summary = {
        "id": segment.id,
        "box": segment.box.as_list(),
        "centroid": [round(v, 4) for v in segment.centroid],
        "pixels": segment.pixel_count,
        "features": len(view.features),
    }
    truth = _ground_truth_id(frame, segment)
    if truth is not None:
        summary["ground_truth"] = truth
    return summary


def _ground_truth_id(frame: RGBDFrame, segment: SegmentedObject) -> str | None:
    """The scene object most of the segment's pixels show, when the frame carries ground truth
    (synthetic scenes); None otherwise or when they show no object (the table, the room)."""
    import numpy as np

    labels = frame.ground_truth.get("labels")
    ids = frame.ground_truth.get("label_ids")
    if not isinstance(labels, np.ndarray) or not isinstance(ids, tuple):
        return None
    counts = np.bincount(labels[segment.mask].ravel(), minlength=len(ids) + 1)
    best = int(np.argmax(counts[1:])) + 1 if counts[1:].any() else 0
    if best == 0 or counts[best] * 2 < segment.pixel_count:
        return None
    return str(ids[best - 1])


def _recognition_summary(recognition: Recognition) -> dict[str, Any]:
    return {
        "label": recognition.label,
        "score": round(recognition.score, 4),
        "ranking": [[label, round(score, 4)] for label, score in recognition.ranking],
        "location": [round(v, 4) for v in recognition.location],
    }
