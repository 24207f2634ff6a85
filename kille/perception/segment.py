"""A segmented object: the pixels of one object candidate in one frame, and where it is."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.frame import RGBDFrame


@dataclass(frozen=True)
class Box:
    """An axis-aligned pixel rectangle: columns ``x .. x + width``, rows ``y .. y + height``."""

    x: int
    y: int
    width: int
    height: int

    def expanded(self, margin: int, shape: tuple[int, int]) -> Box:
        """The box grown by ``margin`` pixels on each side, clipped to an image of ``shape``."""
        height, width = shape
        x0, y0 = max(self.x - margin, 0), max(self.y - margin, 0)
        x1 = min(self.x + self.width + margin, width)
        y1 = min(self.y + self.height + margin, height)
        return Box(x0, y0, x1 - x0, y1 - y0)

    def slices(self) -> tuple[slice, slice]:
        """Row and column slices that cut the box out of an image."""
        return slice(self.y, self.y + self.height), slice(self.x, self.x + self.width)

    def as_list(self) -> list[int]:
        """``[x, y, width, height]`` (for JSON)."""
        return [self.x, self.y, self.width, self.height]


@dataclass(frozen=True, eq=False)
class SegmentedObject:
    """One object candidate cut out of a frame.

    Attributes:
        id: Index of the object within its frame's segmentation (0 is the first found).
        mask: bool H×W, True on the object's pixels (all of them have a depth reading).
        box: The bounding box of the mask.
        centroid: Mean camera-frame position (x, y, z) of the object's points, in metres.
        pixel_count: Number of True pixels in the mask.
        mean_depth: Mean depth of the object's pixels, in metres.
        extent: Width, height and depth (x, y, z) its points span, in metres.
    """

    id: int
    mask: NDArray[np.bool_]
    box: Box
    centroid: tuple[float, float, float]
    pixel_count: int
    mean_depth: float
    extent: tuple[float, float, float] = (0.0, 0.0, 0.0)


def segment_from_mask(frame: RGBDFrame, mask: NDArray[np.bool_], object_id: int) -> SegmentedObject:
    """Describe the object whose pixels are ``mask`` (pixels without depth are dropped).

    Raises:
        PerceptionError: The mask has the wrong shape or no pixel with a depth reading.
    """
    if mask.shape != frame.shape:
        raise PerceptionError(f"object mask has shape {mask.shape}, the frame {frame.shape}")
    valid = mask & np.isfinite(frame.depth)
    rows, columns = _pixels(valid)
    if rows.size == 0:
        raise PerceptionError(f"object {object_id} has no pixel with a depth reading")
    z = frame.depth[rows, columns].astype(np.float64)
    x = (columns - frame.intrinsics.cx) * z / frame.intrinsics.fx
    y = (rows - frame.intrinsics.cy) * z / frame.intrinsics.fy
    box = Box(
        int(columns.min()),
        int(rows.min()),
        int(columns.max() - columns.min() + 1),
        int(rows.max() - rows.min() + 1),
    )
    return SegmentedObject(
        id=object_id,
        mask=valid,
        box=box,
        centroid=(float(x.mean()), float(y.mean()), float(z.mean())),
        pixel_count=int(rows.size),
        mean_depth=float(z.mean()),
        extent=(float(np.ptp(x)), float(np.ptp(y)), float(np.ptp(z))),
    )


def _pixels(mask: NDArray[np.bool_]) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Row and column indices of the mask's True pixels (searched within their bounding box)."""
    occupied_rows = np.flatnonzero(mask.any(axis=1))
    if occupied_rows.size == 0:
        return np.zeros(0, np.intp), np.zeros(0, np.intp)
    occupied_columns = np.flatnonzero(mask.any(axis=0))
    top, left = int(occupied_rows[0]), int(occupied_columns[0])
    rows, columns = np.nonzero(mask[top : occupied_rows[-1] + 1, left : occupied_columns[-1] + 1])
    return rows + top, columns + left
