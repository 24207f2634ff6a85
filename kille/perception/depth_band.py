"""Depth-band segmentation: the paper's object in focus, held between 0.7 m and 1.0 m.

The Kinect sees nothing nearer than 0.7 m, and whatever lies beyond 1.0 m is background, so the
band in between is the presentation area. Pixels in the band are cut where the depth jumps (two
objects overlapping in the image at different depths) and split into connected components; each
large enough component is one object, the largest being the object in focus.
"""

from __future__ import annotations

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.segment import Box, SegmentedObject, segment_from_mask


class DepthBandSegmenter:
    """Objects in a depth band, largest first.

    Args:
        near: Nearest depth of the band, in metres.
        far: Farthest depth of the band, in metres.
        min_pixels: Components with fewer pixels are noise, not objects.
        depth_jump: A depth step between neighbouring pixels above this (metres) separates objects.
        opening: Side of the square structuring element that removes speckle (0 or 1: none).
    """

    def __init__(
        self,
        near: float = 0.7,
        far: float = 1.0,
        min_pixels: int = 200,
        depth_jump: float = 0.03,
        opening: int = 3,
    ) -> None:
        if not 0 <= near < far:
            raise PerceptionError(f"depth band needs 0 <= near < far, got {near}..{far}")
        self.near = near
        self.far = far
        self.min_pixels = min_pixels
        self.depth_jump = depth_jump
        self.opening = opening

    def band_mask(self, frame: RGBDFrame) -> NDArray[np.bool_]:
        """Pixels with a reading inside the band, cut at depth jumps and cleaned of speckle."""
        mask = np.zeros(frame.shape, dtype=bool)
        region = self._band_region(frame)
        if region is not None:
            mask[region.slices()] = self._clean_band(frame.depth[region.slices()])
        return mask

    def segment(self, frame: RGBDFrame) -> list[SegmentedObject]:
        """Every object in the band, largest first (ids 0, 1, ...)."""
        region = self._band_region(frame)
        if region is None:
            return []
        band = self._clean_band(frame.depth[region.slices()])
        count, labels, stats, _ = cv2.connectedComponentsWithStats(
            band.astype(np.uint8), connectivity=8
        )
        areas = stats[1:, cv2.CC_STAT_AREA]
        keep = [
            int(i) + 1 for i in np.argsort(-areas, kind="stable") if areas[i] >= self.min_pixels
        ]
        objects = []
        for n, label in enumerate(keep):
            mask = np.zeros(frame.shape, dtype=bool)
            mask[region.slices()] = labels == label
            objects.append(segment_from_mask(frame, mask, n))
        return objects

    def _band_region(self, frame: RGBDFrame) -> Box | None:
        """The bounding box of the band's pixels, grown so that cleaning the box alone gives what
        cleaning the whole frame would (None: nothing in the band)."""
        with np.errstate(invalid="ignore"):
            in_band = (frame.depth >= self.near) & (frame.depth <= self.far)
        x, y, width, height = cv2.boundingRect(in_band.view(np.uint8))
        if width == 0 or height == 0:
            return None
        return Box(x, y, width, height).expanded(max(self.opening, 1), frame.shape)

    def _clean_band(self, depth: NDArray[np.float32]) -> NDArray[np.bool_]:
        """The band's pixels of ``depth``, cut at depth jumps and cleaned of speckle."""
        with np.errstate(invalid="ignore"):
            mask = (depth >= self.near) & (depth <= self.far)
        mask &= ~_depth_edges(depth, mask, self.depth_jump)
        if self.opening > 1:
            kernel = np.ones((self.opening, self.opening), np.uint8)
            mask = cv2.morphologyEx(mask.view(np.uint8), cv2.MORPH_OPEN, kernel).astype(bool)
        return mask

    def focus(self, frame: RGBDFrame) -> SegmentedObject:
        """The object in focus: the largest object in the band.

        Raises:
            PerceptionError: Nothing of at least ``min_pixels`` pixels is in the band.
        """
        objects = self.segment(frame)
        if not objects:
            raise PerceptionError(
                f"no object in focus: nothing of {self.min_pixels}+ pixels between"
                f" {self.near} m and {self.far} m"
            )
        return objects[0]


def _depth_edges(
    depth: NDArray[np.float32], band: NDArray[np.bool_], jump: float
) -> NDArray[np.bool_]:
    """Band pixels whose band neighbour is nearer by more than ``jump`` (the occluded side of a
    depth step between two objects; steps to pixels outside the band do not count)."""
    edges = np.zeros(depth.shape, dtype=bool)
    for axis in (0, 1):
        step = np.diff(depth, axis=axis)
        both = _pairs(band, axis)
        with np.errstate(invalid="ignore"):
            first_farther = both & (step < -jump)
            second_farther = both & (step > jump)
        _head(edges, axis)[...] |= first_farther
        _tail(edges, axis)[...] |= second_farther
    return edges


def _pairs(mask: NDArray[np.bool_], axis: int) -> NDArray[np.bool_]:
    """For each pair of neighbours along ``axis``: both are in the mask."""
    return _head(mask, axis) & _tail(mask, axis)


def _head(array: NDArray[np.bool_], axis: int) -> NDArray[np.bool_]:
    """All but the last element along ``axis`` (a view)."""
    return array[:-1, :] if axis == 0 else array[:, :-1]


def _tail(array: NDArray[np.bool_], axis: int) -> NDArray[np.bool_]:
    """All but the first element along ``axis`` (a view)."""
    return array[1:, :] if axis == 0 else array[:, 1:]
