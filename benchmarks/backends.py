"""Backend speed on one core: synthetic rendering, TUM replay and recording, SIFT keypoints.

Prints: the time to render one 640x480 frame of the bundled ``tabletop`` scene (target well under
50 ms) with nothing and with an object presented; the first frame's extra cost (textures are made
when an object is first seen); reading and writing TUM RGB-D frames; and the SIFT keypoints on each
category's first instance in the focus area (the depth band 0.7-1.0 m).

Run: ``python benchmarks/backends.py``
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import statistics  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from kille.backends.registry import open_backend  # noqa: E402
from kille.backends.replay.tum import write_tum  # noqa: E402
from kille.backends.synthetic import SyntheticBackend  # noqa: E402

REPEATS = 20


def milliseconds(action: Callable[[], object], repeats: int = REPEATS) -> float:
    """Median wall time of ``action`` in milliseconds."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        action()
        times.append((time.perf_counter() - start) * 1000)
    return statistics.median(times)


def rendering() -> None:
    """Synthetic frame times."""
    cv2.setNumThreads(1)
    backend = SyntheticBackend("tabletop").open()
    start = time.perf_counter()
    backend.read()
    first = (time.perf_counter() - start) * 1000
    print(f"synthetic first frame (makes textures): {first:.1f} ms")
    print(f"synthetic frame, table only:          {milliseconds(backend.read):.1f} ms")
    backend.show("shoe-box-1")
    backend.jitter(0.004, 3)
    backend.read()
    print(f"synthetic frame, shoe-box in focus:   {milliseconds(backend.read):.1f} ms")


def replay() -> None:
    """TUM write and read times per frame."""
    with SyntheticBackend("small") as backend:
        backend.show("cup-1")
        frames = [backend.read() for _ in range(REPEATS)]
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        write_tum(frames, Path(folder) / "run")
        written = (time.perf_counter() - start) * 1000 / len(frames)
        with open_backend(f"replay:{folder}/run") as replay:
            start = time.perf_counter()
            count = len(list(replay))
            read = (time.perf_counter() - start) * 1000 / count
    print(f"TUM write per frame:                  {written:.1f} ms")
    print(f"TUM replay per frame:                 {read:.1f} ms")


def keypoints() -> None:
    """SIFT keypoints per category on its first instance in focus."""
    backend = SyntheticBackend("tabletop").open()
    sift = cv2.SIFT_create()
    counts = []
    for scene_object in backend.scene.objects:
        if not scene_object.id.endswith("-1"):
            continue
        backend.show(scene_object.id)
        frame = backend.read()
        with np.errstate(invalid="ignore"):
            band = (frame.depth >= 0.7) & (frame.depth <= 1.0)
        mask = frame.ground_truth["masks"][scene_object.id] & band  # type: ignore[index]
        grey = cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2GRAY)
        found = len(sift.detect(grey, mask.astype(np.uint8) * 255))
        counts.append(f"{scene_object.category} {found}")
    print("SIFT keypoints in focus:              " + ", ".join(counts))


if __name__ == "__main__":
    rendering()
    replay()
    keypoints()
