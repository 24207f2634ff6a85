"""Perception speed and size on one core.

Prints: segmentation + SIFT of the focused object per frame (target <= 33 ms); recognition of one
observation against 10, 100 and 1,000 stored instances with the pairwise and the indexed matcher
(targets, indexed: <= 30 ms at 100 and <= 100 ms at 1,000); bytes stored per instance (target
<= 100 KB). Stored instances are the bundled synthetic scene's objects, each learned at several
turns, padded with textured patches in the depth band.

Run: ``python benchmarks/perception.py``
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import statistics  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from dataclasses import dataclass  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from kille.backends.registry import open_backend  # noqa: E402
from kille.frame import RGBDFrame  # noqa: E402
from kille.perception.memory import ObjectMemory, StoredInstance  # noqa: E402
from kille.perception.model_files import save_memory  # noqa: E402
from kille.perception.observation import Observation, Observer  # noqa: E402

SIZES = (10, 100, 1000)
TURN_STEPS = (0.0, 40.0, 40.0)  # each object is seen at 0, 40 and 80 degrees
PROBE = "book-1"
REPEATS = 5


@dataclass(frozen=True)
class Sample:
    """One presentation of a scene object: which, at which turn, what was observed."""

    object_id: str
    category: str
    turn: int
    observation: Observation


def synthetic_observations(observer: Observer) -> tuple[list[Sample], list[float]]:
    """Every object of the bundled scene shown at a few turns; and the per-frame times."""
    samples, times = [], []
    with open_backend("synthetic:tabletop") as backend:
        backend.show(PROBE)
        observer.observe([backend.read()])  # warm up: SIFT's and the renderer's first calls
        objects = sorted(backend.scene.objects, key=lambda o: o.id != PROBE)  # the probe's first
        for scene_object in objects:
            backend.show(scene_object.id)
            for turn, step in enumerate(TURN_STEPS):
                backend.rotate(scene_object.id, step)
                frame = backend.read()
                start = time.perf_counter()
                observation = observer.observe([frame])
                times.append(time.perf_counter() - start)
                samples.append(Sample(scene_object.id, scene_object.category, turn, observation))
    return samples, times


def accuracy(taught: list[Sample], tested: list[Sample], colour_weight: float) -> float:
    """Fraction of ``tested`` recognised as their category by a memory of ``taught``."""
    memory = ObjectMemory(colour_weight=colour_weight)
    for sample in taught:
        memory.learn(sample.observation, sample.category)
    hits = [memory.recognise(s.observation).label == s.category for s in tested]
    return sum(hits) / len(hits)


def print_accuracy(samples: list[Sample]) -> None:
    """The paper's experiments on the bundled scene, without and with colour."""
    front = [s for s in samples if s.turn == 0]
    turned = [s for s in samples if s.turn > 0]
    old = [s for s in samples if not s.object_id.endswith("-3")]
    new = [s for s in front if s.object_id.endswith("-3")]
    print("recognition accuracy on the bundled scene (indexed matcher, one scan each)")
    for weight in (0.0, 0.25):
        print(
            f"  colour weight {weight:.2f}: turned by 40/80 degrees"
            f" {accuracy(front, turned, weight):.0%} of {len(turned)},"
            f" unseen instances {accuracy(old, new, weight):.0%} of {len(new)}"
        )


def textured_observation(observer: Observer, seed: int) -> Observation:
    """A random textured box held in the depth band."""
    rng = np.random.default_rng(seed)
    rgb = np.full((480, 640, 3), 90, np.uint8)
    depth = np.full((480, 640), 2.0, np.float32)
    width, height = (int(v) for v in rng.integers(60, 160, 2))
    x, y = int(rng.integers(100, 600 - width)), int(rng.integers(60, 420 - height))
    patch = cv2.GaussianBlur(rng.integers(0, 256, (height, width, 3)).astype(np.uint8), (0, 0), 2)
    for _ in range(40):
        centre = (int(rng.integers(0, width)), int(rng.integers(0, height)))
        colour = tuple(int(c) for c in rng.integers(0, 256, 3))
        cv2.circle(patch, centre, int(rng.integers(2, 12)), colour, -1)
    rgb[y : y + height, x : x + width] = patch
    depth[y : y + height, x : x + width] = float(rng.uniform(0.75, 0.95))
    return observer.observe([RGBDFrame(rgb, depth)])


def recognition_ms(memory: ObjectMemory, probe: Observation) -> tuple[float, float, str | None]:
    """Index build time and the median recognition time (ms), and the winning label."""
    start = time.perf_counter()
    memory.recognise(probe)  # fits the matcher
    build = time.perf_counter() - start
    samples = []
    label = None
    for _ in range(REPEATS):
        start = time.perf_counter()
        label = memory.recognise(probe).label
        samples.append(time.perf_counter() - start)
    return build * 1e3, statistics.median(samples) * 1e3, label


def learn_then_recognise_ms(
    memory: ObjectMemory, instance: StoredInstance, probe: Observation
) -> float:
    """Time (ms) of adding one instance to a fitted memory and recognising right after."""
    start = time.perf_counter()
    memory.add(instance)
    memory.recognise(probe)
    return (time.perf_counter() - start) * 1e3


def stored_bytes(instances: list[StoredInstance]) -> tuple[float, float]:
    """Mean bytes per instance on disk (saved memory) and in memory."""
    memory = ObjectMemory()
    for instance in instances:
        memory.add(instance)
    with tempfile.TemporaryDirectory() as folder:
        save_memory(memory, folder)
        on_disk = sum(p.stat().st_size for p in Path(folder).iterdir())
    return on_disk / len(instances), sum(i.nbytes for i in instances) / len(instances)


def main() -> None:
    """Measure and print the figures."""
    cv2.setNumThreads(1)
    observer = Observer()
    samples, times = synthetic_observations(observer)
    ms = [t * 1e3 for t in times]
    print(f"segmentation + SIFT + colour, focused object: {len(ms)} frames")
    print(
        f"  mean {statistics.mean(ms):.1f} ms, median {statistics.median(ms):.1f} ms,"
        f" 95th percentile {np.percentile(ms, 95):.1f} ms, max {max(ms):.1f} ms (target <= 33 ms)"
    )

    print_accuracy(samples)
    instances = [
        StoredInstance(s.category, view.features, view.colour)
        for s in samples
        for view in [s.observation.representative]
    ]
    seed = 0
    while len(instances) <= max(SIZES):
        view = textured_observation(observer, seed).representative
        instances.append(StoredInstance(f"patch-{seed}", view.features, view.colour))
        seed += 1
    with open_backend("synthetic:tabletop?seed=11") as backend:
        backend.show(PROBE)
        backend.rotate(PROBE, 20.0)
        probe = observer.observe([backend.read()])

    print(f"recognition of one observation of {PROBE} turned by 20 degrees (median of {REPEATS};")
    print("  build = the first call, which fits the matcher)")
    for size in SIZES:
        for matcher in ("pairwise", "indexed"):
            memory = ObjectMemory(matcher=matcher)
            for instance in instances[:size]:
                memory.add(instance)
            build, median, label = recognition_ms(memory, probe)
            grow = learn_then_recognise_ms(memory, instances[size], probe)
            print(
                f"  {size:5d} instances, {matcher:8s}: {median:8.1f} ms"
                f" (build {build:7.1f} ms; learn one more, then recognise {grow:7.1f} ms)"
                f" -> {label}"
            )
    disk, in_memory = stored_bytes(instances)
    keypoints = statistics.mean(len(i.features) for i in instances)
    print(
        f"bytes per stored instance: {disk / 1024:.1f} KB on disk, {in_memory / 1024:.1f} KB"
        f" in memory ({keypoints:.0f} keypoints on average; target <= 100 KB)"
    )


if __name__ == "__main__":
    main()
