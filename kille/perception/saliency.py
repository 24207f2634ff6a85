"""Saliency operators: how much a word (red, left, tall, horizontal) applies to each pixel.

Each operator gives an H×W map in [0, 1] over the frame (maps are combined by multiplying) and a
graded confidence in [0, 1] for a segmented object, which a threshold turns into yes or no. The
operators are cheap and deliberately imprecise: their maps only decide which points seed the
clustering first (Schlangen et al., "Incremental Vision").
"""

from __future__ import annotations

from collections.abc import Hashable, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any, Protocol

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.colour_names import ColourNames, rgb_to_lab
from kille.perception.illumination import (
    CLIPPED,
    Illumination,
    estimate_illumination,
    shading_normals,
)
from kille.perception.plane import Plane
from kille.perception.segment import SegmentedObject

FloatMap = NDArray[np.float32]


class FrameContext:
    """A frame with what the operators share: the candidate points and their colours, heights
    and surface orientations.

    Operators look at the points the segmentation can cluster: every ``stride``-th row and column
    (the grid), and of those only the ``region`` above the support surface. Maps are 0 elsewhere
    and are expanded to the frame's size. Everything is computed on first use and then kept.

    Args:
        frame: The RGB-D frame.
        plane: The support surface (normal towards the camera).
        stride: Pixel step of the grid.
        region: bool grid of the candidate points (every grid point with depth by default).
    """

    def __init__(
        self,
        frame: RGBDFrame,
        plane: Plane,
        stride: int = 2,
        region: NDArray[np.bool_] | None = None,
    ) -> None:
        self.frame = frame
        self.plane = plane
        self.stride = stride
        grid_depth = frame.depth[::stride, ::stride]
        self.region = np.isfinite(grid_depth) if region is None else region
        self.rows, self.columns = np.nonzero(self.region)
        self._index = np.full(self.region.shape, -1, dtype=np.intp)
        self._index[self.rows, self.columns] = np.arange(len(self.rows))
        self.memo: dict[Hashable, Any] = {}
        """What operators compute once per frame and object (keys of their own choosing)."""

    @property
    def grid_shape(self) -> tuple[int, int]:
        """(rows, columns) of the grid."""
        return (int(self.region.shape[0]), int(self.region.shape[1]))

    @cached_property
    def illumination(self) -> Illumination:
        """The frame's light (:mod:`kille.perception.illumination`)."""
        return estimate_illumination(self.frame, self.plane, self.region, self.stride)

    @cached_property
    def camera_rgb(self) -> NDArray[np.uint8]:
        """N×3 colours of the region's points as the camera gave them."""
        rgb: NDArray[np.uint8] = self.frame.rgb[:: self.stride, :: self.stride][
            self.rows, self.columns
        ]
        return rgb

    @cached_property
    def lab(self) -> FloatMap:
        """N×3 CIE Lab colours of the region's points as under white light facing them
        (:meth:`~kille.perception.illumination.Illumination.relit`; L 0–100, a and b about
        −128–127)."""
        return rgb_to_lab(self.illumination.relit(self.camera_rgb, self._normals))

    @cached_property
    def hue_clipped(self) -> NDArray[np.bool_]:
        """N: the camera clipped some of the point's channels, not all."""
        clipped = self.camera_rgb >= CLIPPED
        result: NDArray[np.bool_] = np.asarray(clipped.any(axis=-1) & ~clipped.all(axis=-1))
        return result

    @cached_property
    def _normals(self) -> FloatMap:
        return shading_normals(self.frame, self.stride, self.plane)[self.rows, self.columns]

    @cached_property
    def reflectance(self) -> FloatMap:
        """N reflectances of the region's points: luminance as if facing the light, over the
        frame's brightest surface (:class:`~kille.perception.illumination.Illumination`)."""
        return self.illumination.reflectance(self.camera_rgb, self._normals)

    @cached_property
    def points(self) -> NDArray[np.float32]:
        """N×3 camera-frame positions of the region's points."""
        return self._points_at(self.rows, self.columns)

    @cached_property
    def heights(self) -> FloatMap:
        """N heights of the region's points above the support surface (metres)."""
        return self.plane.distances(self.points).astype(np.float32)

    @cached_property
    def upness(self) -> FloatMap:
        """N |cos| of the angle between the surface normal at each point and the support's."""
        rows, columns = self.rows, self.columns
        height, width = self.grid_shape
        step = 2
        across = self._points_at(rows, np.minimum(columns + step, width - 1)) - self._points_at(
            rows, np.maximum(columns - step, 0)
        )
        down = self._points_at(np.minimum(rows + step, height - 1), columns) - self._points_at(
            np.maximum(rows - step, 0), columns
        )
        normals = np.cross(across, down)
        lengths = np.linalg.norm(normals, axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            cosine = np.abs(normals @ np.asarray(self.plane.normal, dtype=np.float32)) / lengths
        result: FloatMap = np.clip(np.nan_to_num(cosine, nan=0.0), 0.0, 1.0).astype(np.float32)
        return result

    def to_map(self, values: FloatMap) -> FloatMap:
        """Per-point values as an H×W map (each grid value fills its cell; 0 off the region)."""
        grid = np.zeros(self.grid_shape, dtype=np.float32)
        grid[self.rows, self.columns] = values
        return self.expand(grid)

    def expand(self, grid_map: FloatMap) -> FloatMap:
        """A grid map brought to the frame's size."""
        height, width = self.frame.shape
        rows, columns = self.grid_shape
        size = (columns * self.stride, rows * self.stride)
        full = cv2.resize(grid_map, size, interpolation=cv2.INTER_NEAREST)
        return np.ascontiguousarray(full[:height, :width], dtype=np.float32)

    def members(self, segment: SegmentedObject) -> NDArray[np.intp]:
        """Indices (into the per-point arrays) of the segment's region points."""
        indices = self._index[segment.mask[:: self.stride, :: self.stride]]
        return indices[indices >= 0]

    def _points_at(self, rows: NDArray[np.intp], columns: NDArray[np.intp]) -> NDArray[np.float32]:
        """Back-projected camera-frame points of grid cells (NaN without depth)."""
        v, u = rows * self.stride, columns * self.stride
        z = self.frame.depth[v, u].astype(np.float32)
        intrinsics = self.frame.intrinsics
        x = (u - intrinsics.cx) * z / intrinsics.fx
        y = (v - intrinsics.cy) * z / intrinsics.fy
        return np.stack([x, y, z], axis=-1).astype(np.float32)


class SaliencyOperator(Protocol):
    """What every operator offers."""

    @property
    def word(self) -> str:
        """The word the operator was made for."""
        ...

    def saliency(self, context: FrameContext) -> FloatMap:
        """The H×W map in [0, 1]."""
        ...

    def confidence(self, context: FrameContext, segment: SegmentedObject) -> float:
        """How well the word applies to a segmented object, in [0, 1]."""
        ...


@dataclass(frozen=True)
class ColourSaliency:
    """A colour word, judged by the named-colour model (:mod:`kille.perception.colour_names`).

    The map is each pixel's closeness to the word (shading-tolerant CIELAB distance); an
    object's confidence is the share of its pixels named by the word relative to its dominant
    colour's share (1 for the dominant colour, 0.5 for a colour covering half as much).

    Attributes:
        word: The colour word.
        model: The named colours (shared by all colour words).
    """

    word: str
    model: ColourNames

    def saliency(self, context: FrameContext) -> FloatMap:
        """1 on the word's colours, falling to 0 at the model's scale."""
        return context.to_map(self.model.closeness(context.lab, self.word))

    def confidence(self, context: FrameContext, segment: SegmentedObject) -> float:
        """The word's share of the object's pixels over the dominant colour's share."""
        shares = object_colours(context, segment, self.model)
        return shares.get(self.word, 0.0) / max(shares.values()) if shares else 0.0


LEAST_UNCLIPPED = 0.2
"""Least share of an object's pixels with their hue intact (no channel clipped, or every one)
for the others to be left out of its colour."""


def object_colours(
    context: FrameContext, segment: SegmentedObject, model: ColourNames
) -> dict[str, float]:
    """The share of each colour name among an object's pixels (computed once per frame).

    Pixels the camera clipped in some channels but not all have lost their hue (an orange
    surface in bright light clips in red and shows yellow): they are left out while at least
    :data:`LEAST_UNCLIPPED` of the object's pixels are not (an orange box in bright light can
    be clipped on most of its surface: its shaded sides still show its hue)."""
    key = ("colours", id(model), id(segment))
    if key not in context.memo:
        members = context.members(segment)
        kept = members[~context.hue_clipped[members]]
        if kept.size >= LEAST_UNCLIPPED * members.size:
            members = kept
        shares = model.shares(context.lab[members], context.reflectance[members])
        context.memo[key] = (segment, shares)
    return dict(context.memo[key][1])


LOCATIONS = ("left", "right", "top", "bottom", "centre", "middle")


@dataclass(frozen=True)
class LocationSaliency:
    """Where in the image: linear from one border to the opposite, or a Gaussian at the centre.

    Attributes:
        word: left, right, top, bottom, centre or middle (both centre words: the image centre).
        spread: Standard deviation of the centre Gaussian as a fraction of the image size.
    """

    word: str
    spread: float = 0.25

    def __post_init__(self) -> None:
        if self.word not in LOCATIONS:
            raise PerceptionError(f"unknown location {self.word!r} (known: {', '.join(LOCATIONS)})")

    def saliency(self, context: FrameContext) -> FloatMap:
        """The location's map over the candidate points."""
        rows, columns = context.grid_shape
        across = (context.columns / max(columns - 1, 1)).astype(np.float32)
        down = (context.rows / max(rows - 1, 1)).astype(np.float32)
        return context.to_map(self._value(across, down))

    def confidence(self, context: FrameContext, segment: SegmentedObject) -> float:
        """The map's value at the object's pixel centroid (in the image; a visual search makes
        it relative to the other objects: ``SearchManager``)."""
        return self.value_at(*self.centroid(context, segment))

    def centroid(self, context: FrameContext, segment: SegmentedObject) -> tuple[float, float]:
        """The object's pixel centroid as relative image positions (across, down)."""
        rows, columns = np.nonzero(segment.mask)
        height, width = context.frame.shape
        return float(columns.mean() / max(width - 1, 1)), float(rows.mean() / max(height - 1, 1))

    def value_at(self, across: float, down: float) -> float:
        """The map's value at relative positions (0 = left or top border, 1 = right or bottom)."""
        position = (np.asarray([across], np.float32), np.asarray([down], np.float32))
        return float(self._value(*position)[0])

    def _value(self, across: FloatMap, down: FloatMap) -> FloatMap:
        """The map at relative image positions (0 = left or top border, 1 = right or bottom)."""
        if self.word == "left":
            values = 1.0 - across
        elif self.word == "right":
            values = across
        elif self.word == "top":
            values = 1.0 - down
        elif self.word == "bottom":
            values = down
        else:
            spread = 2 * self.spread**2
            values = np.exp(-((across - 0.5) ** 2) / spread - ((down - 0.5) ** 2) / spread)
        result: FloatMap = np.clip(values, 0.0, 1.0).astype(np.float32)
        return result


@dataclass(frozen=True)
class HeightSaliency:
    """Height above the support surface, relative to a height that counts as fully tall.

    Attributes:
        word: ``tall`` (high is salient) or ``short`` (low is salient).
        full_height: Metres above the surface mapped to 1 for tall (0 for short).
    """

    word: str
    full_height: float = 0.3

    def __post_init__(self) -> None:
        if self.word not in ("tall", "short"):
            raise PerceptionError(f"unknown height word {self.word!r} (known: tall, short)")

    def saliency(self, context: FrameContext) -> FloatMap:
        """Height / full height, in [0, 1] for tall and [1, 0] for short."""
        relative = np.clip(np.nan_to_num(context.heights) / self.full_height, 0.0, 1.0)
        values = relative if self.word == "tall" else 1.0 - relative
        return context.to_map(values.astype(np.float32))

    def confidence(self, context: FrameContext, segment: SegmentedObject) -> float:
        """The object's top (95th percentile of its heights) relative to the full height."""
        heights = context.heights[context.members(segment)]
        heights = heights[np.isfinite(heights)]
        top = float(np.percentile(heights, 95)) if heights.size else 0.0
        relative = float(np.clip(top / self.full_height, 0.0, 1.0))
        return relative if self.word == "tall" else 1.0 - relative


@dataclass(frozen=True)
class OrientationSaliency:
    """Surface orientation relative to the support: horizontal (facing up) or vertical.

    Attributes:
        word: ``horizontal`` or ``vertical``.
    """

    word: str

    def __post_init__(self) -> None:
        if self.word not in ("horizontal", "vertical"):
            raise PerceptionError(
                f"unknown orientation word {self.word!r} (known: horizontal, vertical)"
            )

    def saliency(self, context: FrameContext) -> FloatMap:
        """|cos| of the normal angle for horizontal, 1 − |cos| for vertical."""
        upness = context.upness
        return context.to_map(upness if self.word == "horizontal" else 1.0 - upness)

    def confidence(self, context: FrameContext, segment: SegmentedObject) -> float:
        """The mean over the object's pixels."""
        upness = _mean(context.upness[context.members(segment)])
        return upness if self.word == "horizontal" else 1.0 - upness


@dataclass(frozen=True)
class SizeSaliency:
    """Object size: the diagonal of its points' extent, relative to a size that counts as big.

    Size is a property of a segmented object, not of a pixel, so the map is flat (1 on every
    candidate point): it does not steer the clustering, only the judging.

    Attributes:
        word: ``big``/``large`` (big is salient) or ``small``/``little``.
        full_size: Diagonal (metres) mapped to 1 for big (0 for small).
    """

    word: str
    full_size: float = 0.4

    def __post_init__(self) -> None:
        if self.word not in ("big", "large", "small", "little"):
            raise PerceptionError(
                f"unknown size word {self.word!r} (known: big, large, small, little)"
            )

    def saliency(self, context: FrameContext) -> FloatMap:
        """1 on every candidate point."""
        return context.to_map(np.ones(len(context.rows), dtype=np.float32))

    def confidence(self, context: FrameContext, segment: SegmentedObject) -> float:
        """Extent diagonal / full size, in [0, 1] for big and [1, 0] for small."""
        points = context.points[context.members(segment)]
        points = points[np.isfinite(points).all(axis=1)]
        diagonal = float(np.linalg.norm(np.ptp(points, axis=0))) if len(points) > 1 else 0.0
        relative = min(diagonal / self.full_size, 1.0)
        return relative if self.word in ("big", "large") else 1.0 - relative


@dataclass(frozen=True)
class AnyOfSaliency:
    """Alternatives ("red or blue"): the most salient of the operators counts.

    For colours this is the paper's rule: the distance to the nearest salient colour.

    Attributes:
        operators: The alternatives' operators.
    """

    operators: tuple[SaliencyOperator, ...]

    @property
    def word(self) -> str:
        """``red or blue``."""
        return " or ".join(operator.word for operator in self.operators)

    def saliency(self, context: FrameContext) -> FloatMap:
        """The pointwise maximum of the alternatives' maps."""
        result: FloatMap = np.maximum.reduce(
            [operator.saliency(context) for operator in self.operators]
        )
        return result

    def confidence(self, context: FrameContext, segment: SegmentedObject) -> float:
        """The best alternative's confidence."""
        return max(operator.confidence(context, segment) for operator in self.operators)


def _mean(values: FloatMap) -> float:
    return float(values.mean()) if values.size else 0.0


def combined_saliency(
    operators: Sequence[SaliencyOperator], context: FrameContext, smoothing: int = 9
) -> FloatMap | None:
    """The product of the operators' maps, box-filtered over about ``smoothing`` pixels (so an
    area salient throughout beats a lone salient point), or None without operators."""
    combined: FloatMap | None = None
    for operator in operators:
        values = operator.saliency(context)
        combined = values.copy() if combined is None else combined * values
    if combined is None or smoothing <= 1:
        return combined
    grid = combined[:: context.stride, :: context.stride]
    size = max(smoothing // context.stride, 1)
    return context.expand(np.asarray(cv2.blur(grid, (size, size)), dtype=np.float32))
