"""``kille record`` (any backend's frames to a TUM RGB-D folder) and ``kille devices``."""

from __future__ import annotations

import argparse
from itertools import islice
from pathlib import Path
from typing import TYPE_CHECKING

from kille.errors import BackendError, DeviceError

if TYPE_CHECKING:
    from kille.backends.base import Backend


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``record`` and ``devices``."""
    record = subparsers.add_parser("record", help="write a backend's frames as a TUM RGB-D folder")
    record.add_argument(
        "--backend", required=True, help="backend spec: synthetic:SCENE, replay:PATH, kinect[:N]"
    )
    record.add_argument(
        "--frames", type=int, required=True, help="how many frames (fewer if the source ends)"
    )
    record.add_argument(
        "--show", metavar="ID", help="first present this object (backends that control their scene)"
    )
    record.add_argument(
        "out", type=Path, help="folder to write (created; must not hold a recording)"
    )
    record.set_defaults(handler=run_record)

    devices = subparsers.add_parser("devices", help="list the Kinects attached")
    devices.set_defaults(handler=run_devices)


def run_record(args: argparse.Namespace) -> int:
    """Record ``--frames`` frames of ``--backend`` into ``out``."""
    from kille.backends.registry import open_backend
    from kille.backends.replay.tum import write_tum

    if args.frames < 1:
        raise BackendError(f"--frames must be at least 1, got {args.frames}")
    with open_backend(args.backend) as backend:
        if args.show is not None:
            _present(backend, args.show, args.backend)
        written = write_tum(islice(backend, args.frames), args.out)
    if written == 0:
        raise BackendError(f"backend {args.backend!r} delivered no frame")
    print(f"wrote {written} frame{'s' if written != 1 else ''} to {args.out}")
    return 0


def _present(backend: Backend, object_id: str, spec: str) -> None:
    from kille.backends.base import SCENE_CONTROL

    show = getattr(backend, "show", None)
    if SCENE_CONTROL not in backend.capabilities or not callable(show):
        raise BackendError(f"backend {spec!r} cannot present objects (--show needs scene control)")
    show(object_id)


def run_devices(args: argparse.Namespace) -> int:
    """Print the Kinect USB devices found, and whether frames can be read from them."""
    from kille.backends.kinect import find_kinect_parts, load_freenect

    parts = find_kinect_parts()
    if not parts:
        print("no Kinect found")
        return 0
    for part in parts:
        print(part.describe())
    try:
        load_freenect()
    except DeviceError as error:
        print(f"cannot read frames yet: {error.message}")
    return 0
