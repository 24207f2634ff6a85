"""The tutor's hand in an object's segment: skin-coloured pixels joined to the segment's bottom.

A tutor holds an object up from below (fingers across its lowest front, the palm and wrist under
it), so the hand shares the object's depth band and joins its segment: for a small object it is
half of the segment, its keypoints match every category the same hand held, and it stretches the
segment's height and tints its colour. :class:`HandMask` takes it out before features are computed.

Skin is found by its chrominance: YCrCb with Cr in 133–173 and Cb in 77–127 (Chai and Ngan,
"Face segmentation using skin-color map", 1999), which holds from light to dark skin because
skin tones differ mostly in luminance. The hand is the skin-coloured part of the segment that is
connected to the segment's lowest rows, where a hand holding an object from below enters it;
skin-coloured print elsewhere on the object stays. An object whose own lower part is skin-
coloured loses that part too, and when the would-be hand covers most of the segment (more than
``max_fraction``) colour cannot tell hand from object and nothing is removed.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.segment import SegmentedObject, segment_from_mask

SKIN_CR = (133, 173)
"""Chai and Ngan's skin range of Cr (8-bit YCrCb)."""
SKIN_CB = (77, 127)
"""Chai and Ngan's skin range of Cb."""
MIN_LUMA = 30
"""Darker pixels carry too little chrominance to be called skin."""
_CLOSING = np.ones((7, 7), np.uint8)
"""Joins the parts of a hand that shadows between the fingers separate."""


def skin_pixels(rgb: NDArray[np.uint8]) -> NDArray[np.bool_]:
    """Pixels whose chrominance is in the skin range."""
    return _in_skin_range(_ycrcb(rgb))


def _ycrcb(rgb: NDArray[np.uint8]) -> NDArray[np.uint8]:
    return np.asarray(cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2YCrCb), np.uint8)


def _in_skin_range(ycrcb: NDArray[np.uint8]) -> NDArray[np.bool_]:
    luma, cr, cb = ycrcb[..., 0], ycrcb[..., 1], ycrcb[..., 2]
    return np.asarray(
        (cr >= SKIN_CR[0])
        & (cr <= SKIN_CR[1])
        & (cb >= SKIN_CB[0])
        & (cb <= SKIN_CB[1])
        & (luma >= MIN_LUMA)
    )


@dataclass(frozen=True)
class HandMask:
    """Removes a holding hand from segments.

    Attributes:
        bottom: The segment's lowest rows where a hand joins it, as a fraction of its height.
        max_fraction: Largest share of the segment taken for a hand; beyond it nothing is removed.
        min_pixels: Smallest skin region taken for a hand.
        tone_distance: How far (Mahalanobis, in Cr-Cb) from the tone of the skin in the lowest
            rows a pixel may be and still be the hand's.
    """

    bottom: float = 0.15
    max_fraction: float = 0.6
    min_pixels: int = 40
    tone_distance: float = 3.0

    def __post_init__(self) -> None:
        if not 0.0 < self.bottom <= 1.0 or not 0.0 < self.max_fraction < 1.0:
            raise PerceptionError(
                f"HandMask needs 0 < bottom <= 1 and 0 < max_fraction < 1, got {self.bottom}, "
                f"{self.max_fraction}"
            )

    def hand(self, frame: RGBDFrame, segment: SegmentedObject) -> NDArray[np.bool_]:
        """The pixels of ``segment`` taken for a holding hand (all False when none)."""
        rows, columns = segment.box.slices()
        inside = segment.mask[rows, columns]
        ycrcb = _ycrcb(frame.rgb[rows, columns])
        skin = _in_skin_range(ycrcb) & inside
        lowest = max(int(np.ceil(segment.box.height * self.bottom)), 1)
        seed = np.zeros_like(skin)
        seed[-lowest:] = skin[-lowest:]
        found = np.zeros(segment.mask.shape, dtype=bool)
        if int(seed.sum()) < self.min_pixels:
            return found
        chroma = ycrcb[..., 1:].astype(np.float64)
        like = _near(chroma, chroma[seed], self.tone_distance) & skin
        joined = cv2.morphologyEx(like.astype(np.uint8), cv2.MORPH_CLOSE, _CLOSING)
        _, labels = cv2.connectedComponents(joined, connectivity=8)
        touching = np.unique(labels[seed & like])
        hand = np.isin(labels, touching[touching > 0]) & like
        if hand.sum() < self.min_pixels or hand.sum() > self.max_fraction * inside.sum():
            return found
        found[rows, columns] = hand
        return found

    def remove(self, frame: RGBDFrame, segment: SegmentedObject) -> SegmentedObject:
        """``segment`` without the hand holding it (unchanged when none is found)."""
        hand = self.hand(frame, segment)
        if not hand.any():
            return segment
        return segment_from_mask(frame, segment.mask & ~hand, segment.id)


def _near(
    chroma: NDArray[np.float64], samples: NDArray[np.float64], distance: float
) -> NDArray[np.bool_]:
    """Pixels within Mahalanobis ``distance`` of the samples' Cr-Cb distribution."""
    mean = samples.mean(axis=0)
    covariance = np.cov(samples, rowvar=False) + np.eye(2) * 4.0
    offset = chroma - mean
    squared = np.einsum("...i,ij,...j->...", offset, np.linalg.inv(covariance), offset)
    return np.asarray(squared <= distance * distance)
