"""A picture of what the agent sees: the frame with its segmentation and a saliency map drawn.

The objects in the presentation area (the depth band the agent learns from) are outlined in
green, the objects on the table in yellow, and the saliency of the given words ("red", "tall",
a taught noun …) is laid over the image as a heat map (blue low, red high); without words there is
no heat map. A legend in the corner says what each colour means.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.files import write_atomically
from kille.frame import RGBDFrame
from kille.perception.depth_band import DepthBandSegmenter
from kille.perception.learned_nouns import LearnedNounOperator, NounRecogniser
from kille.perception.saliency import FrameContext, SaliencyOperator, combined_saliency
from kille.perception.search_config import SearchConfig
from kille.perception.seeded_segmentation import SeededSegmenter
from kille.perception.segment import SegmentedObject

FOCUS_COLOUR = (0, 220, 0)
TABLE_COLOUR = (0, 220, 255)
"""Outline colours (BGR)."""


def draw_view(
    frame: RGBDFrame,
    words: Sequence[str] = (),
    config: SearchConfig | None = None,
    nouns: NounRecogniser | None = None,
) -> NDArray[np.uint8]:
    """The frame (BGR) with the saliency of ``words`` (search words, or nouns ``nouns`` knows
    were taught), both segmentations and a legend drawn.

    Raises:
        PerceptionError: A word no visual processor handles and no taught noun.
    """
    config = config if config is not None else SearchConfig.default()
    operators = [_operator(word, config, nouns) for word in words]
    image = cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2BGR)
    prepared = SeededSegmenter().prepare(frame)
    context = FrameContext(frame, prepared.plane, prepared.stride, prepared.above)
    saliency = combined_saliency(operators, context)
    drawn: NDArray[np.uint8] = np.array(image, dtype=np.uint8)
    if saliency is not None:
        levels = (np.clip(saliency, 0, 1) * 255).astype(np.uint8)
        heat = cv2.applyColorMap(levels, cv2.COLORMAP_JET)
        blended = cv2.addWeighted(image, 0.5, heat, 0.5, 0)
        drawn = np.where(saliency[..., None] > 0, blended, image).astype(np.uint8)
    _outline(drawn, SeededSegmenter().segments(prepared), TABLE_COLOUR)
    _outline(drawn, DepthBandSegmenter().segment(frame), FOCUS_COLOUR)
    _legend(drawn, words)
    return drawn


def _operator(word: str, config: SearchConfig, nouns: NounRecogniser | None) -> SaliencyOperator:
    if word in config.operators:
        return config.operators[word]()
    if nouns is not None and nouns.knows(word):
        return LearnedNounOperator(word, nouns)
    raise PerceptionError(
        f"no visual processor handles '{word}' (colour, location, size and height words, and the"
        " nouns taught)"
    )


def _legend(image: NDArray[np.uint8], words: Sequence[str]) -> None:
    """What the colours mean, in the lower left corner on a dark band."""
    lines = [("presentation area", FOCUS_COLOUR), ("on the table", TABLE_COLOUR)]
    if words:
        lines.append((f"saliency of '{' '.join(words)}': blue low, red high", (255, 255, 255)))
    height = image.shape[0]
    top = height - 8 - 18 * len(lines)
    cv2.rectangle(image, (0, top), (image.shape[1] // 2 + 60, height), (30, 30, 30), -1)
    for index, (text, colour) in enumerate(lines):
        y = top + 14 + 18 * index
        cv2.rectangle(image, (6, y - 9), (16, y + 1), colour, -1)
        cv2.putText(image, text, (22, y), cv2.FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv2.LINE_AA)


def save_view(
    frame: RGBDFrame,
    path: str | Path,
    words: Sequence[str] = (),
    config: SearchConfig | None = None,
    nouns: NounRecogniser | None = None,
) -> Path:
    """Draw the view and write it as a PNG (through a temporary file and a rename)."""
    target = Path(path)
    ok, encoded = cv2.imencode(".png", draw_view(frame, words, config, nouns))
    if not ok:
        raise PerceptionError("the view could not be encoded as PNG", path=target)
    try:
        write_atomically(target, encoded.tobytes())
    except OSError as error:
        raise PerceptionError(f"cannot write the view: {error.strerror}", path=target) from error
    return target


def _outline(
    image: NDArray[np.uint8], segments: Iterable[SegmentedObject], colour: tuple[int, int, int]
) -> None:
    for segment in segments:
        mask = segment.mask.astype(np.uint8) * 255
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(image, contours, -1, colour, 2)
