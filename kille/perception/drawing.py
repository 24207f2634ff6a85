"""A picture of what the agent sees: the frame with its segmentation and a saliency map drawn.

The objects in the presentation area (the depth band the agent learns from) are outlined in
green, the objects on the table in yellow, and the saliency of the given words ("red", "tall" …;
by default every candidate point is equally salient) is laid over the image as a heat map.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable, Sequence
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.depth_band import DepthBandSegmenter
from kille.perception.saliency import FrameContext, combined_saliency
from kille.perception.search_config import SearchConfig
from kille.perception.seeded_segmentation import SeededSegmenter
from kille.perception.segment import SegmentedObject

FOCUS_COLOUR = (0, 220, 0)
TABLE_COLOUR = (0, 220, 255)
"""Outline colours (BGR)."""


def draw_view(
    frame: RGBDFrame, words: Sequence[str] = (), config: SearchConfig | None = None
) -> NDArray[np.uint8]:
    """The frame (BGR) with the saliency of ``words`` and both segmentations drawn.

    Raises:
        PerceptionError: A word no visual processor handles.
    """
    config = config if config is not None else SearchConfig.default()
    unknown = [word for word in words if word not in config.operators]
    if unknown:
        raise PerceptionError(f"no visual processor handles '{unknown[0]}'")
    image = cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR)
    prepared = SeededSegmenter().prepare(frame)
    context = FrameContext(frame, prepared.plane, prepared.stride, prepared.above)
    saliency = combined_saliency([config.operators[word]() for word in words], context)
    if saliency is None:
        saliency = prepared.full_above.astype(np.float32)
    levels = (np.clip(saliency, 0, 1) * 255).astype(np.uint8)
    heat = cv2.applyColorMap(levels, cv2.COLORMAP_JET)
    blended = cv2.addWeighted(image, 0.5, heat, 0.5, 0)
    drawn = np.where(saliency[..., None] > 0, blended, image).astype(np.uint8)
    _outline(drawn, SeededSegmenter().segments(prepared), TABLE_COLOUR)
    _outline(drawn, DepthBandSegmenter().segment(frame), FOCUS_COLOUR)
    return drawn


def save_view(
    frame: RGBDFrame,
    path: str | Path,
    words: Sequence[str] = (),
    config: SearchConfig | None = None,
) -> Path:
    """Draw the view and write it as a PNG (through a temporary file and a rename)."""
    target = Path(path)
    ok, encoded = cv2.imencode(".png", draw_view(frame, words, config))
    if not ok:
        raise PerceptionError("the view could not be encoded as PNG", path=target)
    descriptor, temporary = tempfile.mkstemp(dir=target.parent or ".", suffix=".png.tmp")
    with os.fdopen(descriptor, "wb") as handle:
        handle.write(encoded.tobytes())
    os.replace(temporary, target)
    return target


def _outline(
    image: NDArray[np.uint8], segments: Iterable[SegmentedObject], colour: tuple[int, int, int]
) -> None:
    for segment in segments:
        mask = segment.mask.astype(np.uint8) * 255
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(image, contours, -1, colour, 2)
