"""What the page draws, from a frame: JPEG images, segment outlines as polygons, saliency maps.

Images are encoded with OpenCV; segments travel as polygons (image pixels) so the page outlines
and labels them over the camera image and highlights referents without another image.
"""

from __future__ import annotations

import base64
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.learned_nouns import LearnedNounOperator, NounRecogniser
from kille.perception.saliency import FrameContext, combined_saliency
from kille.perception.search_config import SearchConfig
from kille.perception.segment import SegmentedObject

JPEG_QUALITY = 80
DEPTH_RANGE = (0.4, 3.0)
"""Metres mapped onto the depth image's colour scale (nearer is warmer)."""
SALIENCY_WIDTH = 320
"""Width of the saliency images (half the Kinect's; the page shows them smaller)."""
DEPTH_WIDTH = 320
"""Width of the depth image (the page shows it at half the Kinect's size)."""


@dataclass(frozen=True)
class Outline:
    """A segment as the page draws it.

    Attributes:
        name: The scene's id of the object when the frame has ground truth, else ``seg-N``.
        kind: ``table`` (an object on the table) or ``focus`` (the presentation area).
        box: x, y, width, height in image pixels.
        polygon: The outer contour, simplified, as [x, y] pairs.
        label: The best taught label (None when nothing is taught or nothing scores).
        score: That label's score.
    """

    name: str
    kind: str
    box: tuple[int, int, int, int]
    polygon: tuple[tuple[int, int], ...]
    label: str | None = None
    score: float | None = None

    def as_json(self) -> dict[str, object]:
        """The outline as a JSON object."""
        return {
            "name": self.name,
            "kind": self.kind,
            "box": list(self.box),
            "polygon": [list(p) for p in self.polygon],
            "label": self.label,
            "score": None if self.score is None else round(self.score, 3),
        }


def jpeg(image_bgr: NDArray[np.uint8], quality: int = JPEG_QUALITY) -> bytes:
    """The image as JPEG bytes."""
    ok, encoded = cv2.imencode(".jpg", image_bgr, [cv2.IMWRITE_JPEG_QUALITY, quality])
    if not ok:
        raise PerceptionError("an image could not be encoded as JPEG")
    return encoded.tobytes()


def camera_jpeg(frame: RGBDFrame) -> bytes:
    """The colour image as JPEG."""
    return jpeg(cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR).astype(np.uint8, copy=False))


def depth_jpeg(frame: RGBDFrame) -> bytes:
    """The depth image as JPEG, :data:`DEPTH_WIDTH` wide: near red, far blue, no reading black."""
    low, high = DEPTH_RANGE
    step = max(1, round(frame.shape[1] / DEPTH_WIDTH))
    depth = np.nan_to_num(frame.depth[::step, ::step], nan=0.0)
    valid = depth > 0
    levels = np.clip((high - depth) / (high - low), 0, 1) * 255
    coloured = cv2.applyColorMap(levels.astype(np.uint8), cv2.COLORMAP_JET)
    coloured[~valid] = 0
    return jpeg(coloured.astype(np.uint8))


def outline(
    segment: SegmentedObject,
    name: str,
    kind: str,
    label: str | None = None,
    score: float | None = None,
) -> Outline:
    """The segment's outer contour as a polygon."""
    mask = segment.mask.astype(np.uint8)
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    polygon: tuple[tuple[int, int], ...] = ()
    if contours:
        largest = max(contours, key=cv2.contourArea)
        simplified = cv2.approxPolyDP(largest, 1.5, True).reshape(-1, 2)
        polygon = tuple((int(x), int(y)) for x, y in simplified)
    box = segment.box
    return Outline(name, kind, (box.x, box.y, box.width, box.height), polygon, label, score)


def name_of(frame: RGBDFrame, segment: SegmentedObject, fallback: str) -> str:
    """The scene id covering most of the segment (ground truth), else ``fallback``."""
    labels = frame.ground_truth.get("labels")
    ids = frame.ground_truth.get("label_ids")
    if not isinstance(labels, np.ndarray) or not isinstance(ids, Sequence):
        return fallback
    counts = np.bincount(labels[segment.mask].ravel(), minlength=len(ids) + 1)
    counts[0] = 0
    best = int(np.argmax(counts))
    return str(ids[best - 1]) if counts[best] > 0 else fallback


def best_label(scores: Mapping[str, float]) -> tuple[str | None, float | None]:
    """The best label of a ranking and its score, or (None, None)."""
    if not scores:
        return None, None
    label = max(scores, key=lambda key: scores[key])
    return label, float(scores[label])


def noun_colours(
    context: FrameContext, noun: str | None, learned: NounRecogniser | None
) -> NDArray[np.float32] | None:
    """The colour map of a taught noun: how typical each point's colour is of the objects
    taught by that name, in [0, 1] (the saliency its search uses); None for a noun not taught."""
    if noun is None or learned is None or not learned.knows(noun):
        return None
    return LearnedNounOperator(noun, learned).saliency(context).astype(np.float32, copy=False)


def saliency_map(
    context: FrameContext,
    constraints: Iterable[Sequence[str]],
    config: SearchConfig,
    noun_map: NDArray[np.float32] | None = None,
) -> NDArray[np.float32] | None:
    """A search's saliency: the product over its constraints of the best of each constraint's
    words ("red or blue": the larger of the two maps), and of its taught noun's colour map
    (:func:`noun_colours`); None when no word has an operator."""
    combined = noun_map
    for words in constraints:
        maps = [
            combined_saliency([config.operators[word]()], context)
            for word in words
            if word in config.operators
        ]
        found = [m for m in maps if m is not None]
        if not found:
            continue
        best = np.maximum.reduce(found) if len(found) > 1 else found[0]
        combined = best if combined is None else combined * best
    return combined


def saliency_data_url(frame: RGBDFrame, saliency: NDArray[np.floating] | None) -> str:
    """The saliency map as a JPEG data URL: a heat map (blue 0 to red at its maximum) over the
    dimmed frame; without a map, the frame alone."""
    size = (SALIENCY_WIDTH, round(frame.shape[0] * SALIENCY_WIDTH / frame.shape[1]))
    bgr = cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR)
    image = cv2.resize(bgr, size, interpolation=cv2.INTER_AREA)
    if saliency is not None:
        values = saliency.astype(np.float32, copy=False)
        small = cv2.resize(values, size, interpolation=cv2.INTER_AREA)
        peak = float(saliency.max())
        scaled = small / peak if peak > 0 else small
        levels = (np.clip(scaled, 0, 1) * 255).astype(np.uint8)
        heat = cv2.applyColorMap(levels, cv2.COLORMAP_JET)
        blended = cv2.addWeighted(image // 3, 0.35, heat, 0.65, 0)
        image = np.where(small[..., None] > 0, blended, image // 3).astype(np.uint8)
    encoded = jpeg(np.asarray(image, dtype=np.uint8), 75)
    return "data:image/jpeg;base64," + base64.b64encode(encoded).decode("ascii")
