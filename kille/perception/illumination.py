"""The light falling on a frame, estimated from the frame itself, so colour naming can discount it.

Colour words name surfaces, not the light on them: a white cup is white under a warm bulb and in
the shade of its own side. Shading is computed on **exact normals where the geometry gives
them** (:func:`shading_normals`): the table's fitted plane on the table, the floor's and a
wall's (further planes fitted by RANSAC) on them, the tops and upright sides of what stands on
the table snapped to the table's normal and plane. Point normals from depth are off by tens of
degrees at table distance, and a shading model on them made the table's and the floor's
fully-lit luminance (and with it the frame's white) up to twice what it was. Three estimates,
each from the frame alone (a coarse grid of it):

- **shading**: the ambient light plus one directional light, as a direction and a strength
  (directional over ambient). A surface of one reflectance brightens with its normal's cosine to
  the light, so over each connected part of what stands on the table (mostly one object: its
  top, front and sides; parts are cut where the depth jumps, so an object in front of another
  is a part of its own) the log luminance minus the log shading is about constant. The light is
  the hypothesis (directions over the hemisphere above the table, a few strengths) that makes it
  most nearly so (least absolute deviation from each part's median, every part weighing alike,
  so one big printed box does not outvote the plain objects; prints and labels are outliers it
  tolerates). A part the camera clipped in some channel is measured in its brightest channel
  that did not clip (its lit faces would otherwise be left out, and the light's strength
  underrated). The fit uses face normals (:func:`face_normals`): per-point normals are too
  noisy, and a fit on them underrates the light's strength and misplaces it;
- **anchor**: the luminance of the frame's bright surfaces, as if they faced the light (the
  :data:`ANCHOR_PERCENTILE`-th percentile of the frame's points whose normal is known well: on
  a plane or a face, points the camera saturated
  counted among the brightest): the frame's white, as in lightness anchoring (Gilchrist), but
  of a share of the view rather than its single brightest surface, which a small bright print
  or a mis-modelled edge would set. An object's *reflectance* is its own fully-lit luminance
  over the anchor (about 1 for white paint, 0.5 for mid grey, 0.15 for black), whatever the
  light's strength and direction;
- **colour** (von Kries): of the light temperatures 2500–10000 K, the one under which the most
  of the frame's bright surfaces turn neutral (CIELAB chroma below :data:`NEUTRAL_CHROMA`);
  a tie goes to the temperature nearest white light. Colours are then divided by that light's
  gains (:mod:`kille.colour_temperature`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from weakref import WeakKeyDictionary

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.colour_temperature import LUMINANCE, NEUTRAL, light_gains
from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.plane import Plane, fit_dominant_plane

FloatArray = NDArray[np.float32]

FIT_POINTS = 4000
"""Points of the parts above the table the shading is fitted on (at most)."""
ANCHOR_POINTS = 6000
"""Points of the whole frame the anchor and the light's colour are judged on (at most)."""
STRENGTHS = (0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0)
"""Directional over ambient light strengths tried."""
DIRECTIONS = 120
"""Light directions tried (a Fibonacci sphere's points above the table)."""
KELVINS = tuple(float(1e6 / mired) for mired in np.linspace(100.0, 400.0, 31))
"""Light temperatures tried: 2500–10000 K, evenly in mired."""
NEUTRAL_CHROMA = 9.0
"""CIELAB chroma below which a surface counts as neutral (white, grey)."""
ANCHOR_PERCENTILE = 90.0
"""Percentile of the fully-lit luminances (whole frame) taken for the anchor."""
BRIGHT = 0.6
"""Surfaces at least this share of the anchor are the bright ones the light colour is judged on."""
CLIPPED = 250
"""A channel this bright is taken for clipped by the camera."""
FACE = 3
"""Grid points across the neighbourhood a face's normal is averaged over."""
AGREEMENT = 0.9
"""Least length of the neighbourhood's mean normal (over its points') for it to be one face."""
COLUMN = 5
"""Grid points down a column a curved upright face's normal is averaged over where the square
neighbourhood disagrees (a can's side curves across, not down)."""
LEAST_PART = 10
"""Least fitted points of a part for it to count in the shading fit (each part weighs alike)."""
RELIT_ANCHOR = 220.0
"""Grey level the anchor is given in relit colours (white paint, at about 1.1 of it, is 240)."""
SATURATED = 1e3
"""Reflectance given to points the camera saturated (brighter than any measured one)."""
ON_TABLE = 0.01
"""Points this close to the table's plane (metres) are the table: its normal is theirs."""
ROOM_PLANES = 2
"""Large planes looked for beside the table (the floor, a wall): their normals are exact too."""
ROOM_THRESHOLD = 0.03
"""A point this close to a room plane (metres) is on it (depth noise grows with distance)."""
ROOM_SHARE = 0.1
"""Least share of the frame's points a room plane must have."""
SNAP = 20.0
"""Degrees within which a normal is taken to be the table's or to lie in its plane."""
DEPTH_STEP = 0.03
"""Neighbouring grid points farther apart in depth than this are an edge: no normal there."""


@dataclass(frozen=True)
class Illumination:
    """The light of one frame.

    Attributes:
        direction: Unit vector towards the directional light (camera frame).
        strength: Directional light over ambient light.
        anchor: Fully-lit luminance (0–255 scale) of the frame's brightest surface.
        kelvin: The light's colour temperature.
    """

    direction: tuple[float, float, float] = (0.0, 0.0, -1.0)
    strength: float = 0.0
    anchor: float = 255.0
    kelvin: float = NEUTRAL

    @property
    def gains(self) -> FloatArray:
        """The light's R, G, B gains."""
        return _gains(self.kelvin)

    def neutral(self, rgb: NDArray[np.uint8]) -> NDArray[np.uint8]:
        """The colours as under white light (von Kries: each channel over the light's gain).

        A clipped channel (:data:`CLIPPED` or more) was at least as bright as it shows: it is
        raised to the pixel's brightest corrected channel that was not clipped (a white cup
        under a warm bulb clips in red, and would otherwise turn cyan)."""
        raw = np.asarray(rgb)
        values = raw.astype(np.float32) / self.gains
        clipped = raw >= CLIPPED
        if clipped.any():
            unclipped = np.where(clipped, 0.0, values).max(axis=-1, keepdims=True)
            values = np.where(clipped, np.maximum(values, unclipped), values)
        neutral: NDArray[np.uint8] = np.clip(values + 0.5, 0, 255).astype(np.uint8)
        return neutral

    def reflectance(self, rgb: NDArray[np.uint8], normals: FloatArray) -> FloatArray:
        """Per point: luminance as if facing the light, over the anchor (white ≈ 1).

        A point the camera saturated (every channel :data:`CLIPPED` or more) was brighter than
        it shows by an unknown amount: it gets :data:`SATURATED`, above every measured
        reflectance, so that medians and percentiles rank it among the brightest."""
        raw = np.asarray(rgb)
        luminance = np.asarray(self.neutral(raw), dtype=np.float32) @ LUMINANCE.astype(np.float32)
        shade = self._shade(normals)
        result: FloatArray = (luminance / shade * (1.0 + self.strength) / self.anchor).astype(
            np.float32
        )
        result[(raw >= CLIPPED).all(axis=-1)] = SATURATED
        return result

    def relit(self, rgb: NDArray[np.uint8], normals: FloatArray) -> NDArray[np.uint8]:
        """The colours as under white light facing it, the anchor at :data:`RELIT_ANCHOR`: a
        dim orange side is as light as a lit one, and lighter than brown in any light. A colour
        relit beyond the camera's range is scaled down whole (its hue kept); points the camera
        saturated stay as they are."""
        raw = np.asarray(rgb)
        factor = (1.0 + self.strength) / self._shade(normals) * (RELIT_ANCHOR / self.anchor)
        values = self.neutral(raw).astype(np.float32) * factor[:, None]
        values /= np.maximum(values.max(axis=-1, keepdims=True) / 255.0, 1.0)  # keep the hue
        saturated = (raw >= CLIPPED).all(axis=-1)
        values[saturated] = raw[saturated]
        relit: NDArray[np.uint8] = np.clip(values + 0.5, 0, 255).astype(np.uint8)
        return relit

    def _shade(self, normals: FloatArray) -> FloatArray:
        facing = np.nan_to_num(normals @ np.asarray(self.direction, dtype=np.float32), nan=0.0)
        shade: FloatArray = (1.0 + self.strength * np.maximum(facing, 0.0)).astype(np.float32)
        return shade


_ESTIMATES: WeakKeyDictionary[RGBDFrame, dict[tuple[object, ...], Illumination]] = (
    WeakKeyDictionary()
)
"""Estimates already made, per frame (searches of one frame share them)."""


def estimate_illumination(
    frame: RGBDFrame, plane: Plane, region: NDArray[np.bool_], stride: int
) -> Illumination:
    """The frame's light (see the module's description), estimated once per frame, table and
    region.

    Args:
        frame: The RGB-D frame.
        plane: The table (camera frame).
        region: bool grid (every ``stride``-th pixel) of the points above the table: each of
            its connected parts is taken for a surface of one reflectance in the shading fit.
        stride: Pixel step of ``region``.
    """
    key = (plane.normal, plane.offset, stride, hash(np.packbits(region).tobytes()))
    known = _ESTIMATES.setdefault(frame, {})
    if key not in known:
        known[key] = _estimate(frame, plane, region, stride)
    return known[key]


_NORMALS: WeakKeyDictionary[RGBDFrame, dict[int, FloatArray]] = WeakKeyDictionary()


def frame_normals(frame: RGBDFrame, stride: int) -> FloatArray:
    """The frame's surface normals on every ``stride``-th pixel (computed once per frame)."""
    known = _NORMALS.setdefault(frame, {})
    if stride not in known:
        known[stride] = surface_normals(frame.points()[::stride, ::stride])
    return known[stride]


_FACES: WeakKeyDictionary[RGBDFrame, dict[int, FloatArray]] = WeakKeyDictionary()


def _faces(frame: RGBDFrame, stride: int) -> FloatArray:
    """:func:`face_normals` of the frame's normals (computed once per frame)."""
    known = _FACES.setdefault(frame, {})
    if stride not in known:
        known[stride] = face_normals(frame_normals(frame, stride))
    return known[stride]


_SHADING: WeakKeyDictionary[RGBDFrame, dict[tuple[object, ...], FloatArray]] = WeakKeyDictionary()


def shading_normals(frame: RGBDFrame, stride: int, plane: Plane) -> FloatArray:
    """The normals shading is computed with, on every ``stride``-th pixel (once per frame and
    table): the table's own normal on the table (points within :data:`ON_TABLE` of its plane),
    elsewhere face normals (:func:`face_normals`) where a face is found and point normals where
    not, both brought onto the table's geometry (:func:`support_aligned`).

    The table's normal is exact (its plane is fitted on thousands of points); point normals
    at table distance are off by tens of degrees, and a shading model on them makes the
    table's lit luminance, and with it the frame's white, up to twice what it is."""
    up = plane.normal
    key = (stride, tuple(round(float(v), 5) for v in up), round(float(plane.offset), 5))
    known = _SHADING.setdefault(frame, {})
    if key not in known:
        points = frame_normals(frame, stride)
        faces = _faces(frame, stride)
        chosen = np.where(np.isfinite(faces).all(axis=-1, keepdims=True), faces, points)
        aligned = support_aligned(chosen, up)
        for normal, inliers in _planes(frame, stride, plane):
            aligned[inliers] = normal
        known[key] = aligned
    return known[key]


_PLANES: WeakKeyDictionary[
    RGBDFrame, dict[tuple[object, ...], list[tuple[FloatArray, NDArray[np.bool_]]]]
] = WeakKeyDictionary()


def _planes(
    frame: RGBDFrame, stride: int, plane: Plane
) -> list[tuple[FloatArray, NDArray[np.bool_]]]:
    """The table and up to :data:`ROOM_PLANES` more large planes (floor, walls): each plane's
    normal and bool grid of its points."""
    key = (stride, plane.normal, plane.offset)
    known = _PLANES.setdefault(frame, {})
    if key in known:
        return known[key]
    points = frame.points()[::stride, ::stride]
    finite = np.isfinite(points).all(axis=-1)
    with np.errstate(invalid="ignore"):
        table = np.abs(plane.distances(points)) < ON_TABLE
    found = [(np.asarray(plane.normal, dtype=np.float32), table & finite)]
    free = finite & ~table
    least = max(3.0, ROOM_SHARE * float(finite.sum()))
    for _ in range(ROOM_PLANES):
        if free.sum() < least:
            break
        try:
            room = fit_dominant_plane(points[free], threshold=ROOM_THRESHOLD)
        except PerceptionError:  # every sample degenerate: no plane there
            break
        with np.errstate(invalid="ignore"):
            inliers = free & (np.abs(room.distances(points)) < ROOM_THRESHOLD)
        if inliers.sum() < least:
            break
        found.append((np.asarray(room.normal, dtype=np.float32), inliers))
        free &= ~inliers
    known[key] = found
    return found


def support_aligned(normals: FloatArray, up: tuple[float, float, float]) -> FloatArray:
    """Normals within :data:`SNAP` of the table's normal made the table's normal (the tops of
    what stands on it), those within :data:`SNAP` of its plane made horizontal (upright sides):
    the table's normal is exact (fitted on the whole table), the point normals are not."""
    axis = np.asarray(up, dtype=np.float32)
    along = normals @ axis
    result = normals.copy()
    with np.errstate(invalid="ignore"):
        top = along > np.cos(np.radians(SNAP))
        side = np.abs(along) < np.sin(np.radians(SNAP))
        result[top] = axis
        flat = normals[side] - along[side, None] * axis
        result[side] = flat / np.linalg.norm(flat, axis=1, keepdims=True)
    aligned: FloatArray = result.astype(np.float32)
    return aligned


def _estimate(
    frame: RGBDFrame, plane: Plane, region: NDArray[np.bool_], stride: int
) -> Illumination:
    up = plane.normal
    normals = shading_normals(frame, stride, plane).reshape(-1, 3)
    faces = support_aligned(_faces(frame, stride), up).reshape(-1, 3)
    rgb = frame.rgb[::stride, ::stride].reshape(-1, 3)
    luminance = rgb.astype(np.float32) @ LUMINANCE.astype(np.float32)
    parts = surface_parts(frame.depth[::stride, ::stride], region).reshape(-1)
    measure, usable = _unclipped_measure(rgb, luminance, parts)
    chosen = np.flatnonzero(np.isfinite(faces).all(axis=1) & usable & (parts > 0))
    chosen = chosen[:: max(1, chosen.size // FIT_POINTS)]
    direction, strength = _fit_shading(measure[chosen], faces[chosen], parts[chosen], up)
    light = Illumination(direction, strength)
    reliable = np.isfinite(faces).all(axis=1)
    for _, inliers in _planes(frame, stride, plane):
        reliable |= inliers.reshape(-1)
    whole = np.flatnonzero(reliable & np.isfinite(normals).all(axis=1) & (luminance > 4.0))
    whole = whole[:: max(1, whole.size // ANCHOR_POINTS)]
    if whole.size == 0:
        return light
    colours = rgb[whole]
    saturated: NDArray[np.bool_] = np.asarray((colours >= CLIPPED).all(axis=1))
    lit = light.reflectance(colours, normals[whole]) * light.anchor
    anchor = _anchor(lit, saturated)
    kelvin = _light_colour(colours[~saturated & (lit >= BRIGHT * anchor)])
    light = Illumination(direction, strength, anchor, kelvin)
    lit = light.reflectance(colours, normals[whole]) * anchor
    return Illumination(direction, strength, _anchor(lit, saturated), kelvin)


def surface_parts(depth: FloatArray, region: NDArray[np.bool_]) -> NDArray[np.intp]:
    """Labels (0 off the region) of the region's parts: connected where neighbouring grid
    points are within :data:`DEPTH_STEP` in depth, so an object in front of another, or
    touching it in the image, is a part of its own."""
    with np.errstate(invalid="ignore"):
        across = np.abs(np.diff(depth, axis=1)) > DEPTH_STEP
        down = np.abs(np.diff(depth, axis=0)) > DEPTH_STEP
    edge = np.zeros(depth.shape, dtype=bool)
    edge[:, 1:] |= across
    edge[:, :-1] |= across
    edge[1:] |= down
    edge[:-1] |= down
    inner = np.ascontiguousarray(region & ~edge, dtype=np.uint8)
    _, parts = cv2.connectedComponents(inner, connectivity=4)
    return np.asarray(parts, dtype=np.intp)


def _unclipped_measure(
    rgb: NDArray[np.uint8], luminance: FloatArray, parts: NDArray[np.intp]
) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Per point, the brightness the shading fit compares within a part, and whether it is
    usable: the part's brightest channel that the camera clipped on almost none of its points
    (shading scales every channel alike, so one channel shows it as well as luminance does, and
    a lit face clipped in one channel keeps the others); luminance, clipped points left out,
    where every channel clips."""
    measure = luminance.copy()
    usable = (rgb.max(axis=1) < CLIPPED) & (luminance > 4.0)
    clipped = rgb >= CLIPPED
    order = np.argsort(parts, kind="stable")
    labels, starts, counts = np.unique(parts[order], return_index=True, return_counts=True)
    for label, start, count in zip(labels, starts, counts, strict=True):
        if label == 0:
            continue
        members = order[start : start + count]
        share = clipped[members].mean(axis=0)
        if share.max() == 0.0:
            continue
        levels = np.where(share <= 0.01, np.median(rgb[members], axis=0), -1.0)
        channel = int(np.argmax(levels))
        if levels[channel] < 0:
            continue
        values = rgb[members, channel].astype(np.float32)
        measure[members] = values
        usable[members] = (values > 4.0) & ~clipped[members, channel]
    return measure, usable


def _anchor(lit: FloatArray, saturated: NDArray[np.bool_]) -> float:
    """The :data:`ANCHOR_PERCENTILE` of fully-lit luminances, saturated points counted among
    the brightest; when they are more than the percentile leaves, the brightest measured one."""
    if saturated.all():
        return 255.0
    ranked = np.where(saturated, np.inf, lit)
    top = float(np.percentile(ranked, ANCHOR_PERCENTILE, method="higher"))
    return max(min(top, float(lit[~saturated].max())), 1.0)


def surface_normals(points: FloatArray) -> FloatArray:
    """H×W×3 unit normals of an organised point cloud, facing the camera (NaN where the depth
    jumps: the slope to one neighbour differs from the slope to the other by :data:`DEPTH_STEP`)."""
    across = np.full_like(points, np.nan)
    down = np.full_like(points, np.nan)
    across[:, 1:-1] = points[:, 2:] - points[:, :-2]
    down[1:-1] = points[2:] - points[:-2]
    depth = points[..., 2]
    jump = np.zeros(depth.shape, dtype=bool)
    with np.errstate(invalid="ignore"):
        jump[:, 1:-1] |= np.abs(depth[:, 2:] + depth[:, :-2] - 2 * depth[:, 1:-1]) > DEPTH_STEP
        jump[1:-1] |= np.abs(depth[2:] + depth[:-2] - 2 * depth[1:-1]) > DEPTH_STEP
    normals = np.cross(across, down)
    with np.errstate(invalid="ignore", divide="ignore"):
        normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
        away = np.sum(normals * points, axis=-1) > 0
    normals[away] *= -1.0
    normals[jump] = np.nan
    result: FloatArray = normals.astype(np.float32)
    return result


def face_normals(normals: FloatArray) -> FloatArray:
    """The normals averaged over each point's :data:`FACE`×:data:`FACE` neighbourhood where
    they agree (the mean vector's length at least :data:`AGREEMENT` of the points'); where they
    do not, over the :data:`COLUMN` points above and below it if those agree (the side of a
    can, curving across the view); NaN where neither does (edges, corners, depth jumps).

    Per-point normals are noisy (depth noise and quantisation over a few millimetres), and a
    shading fit on noisy normals underrates how much the light varies over a surface
    (errors in the variables): averaging within a face removes most of the noise."""
    finite: NDArray[np.bool_] = np.asarray(np.isfinite(normals).all(axis=-1))
    zeroed = np.ascontiguousarray(np.where(finite[..., None], normals, 0.0), dtype=np.float32)
    summed = cv2.boxFilter(zeroed, -1, (FACE, FACE), normalize=False)
    counts = cv2.boxFilter(finite.astype(np.float32), -1, (FACE, FACE), normalize=False)
    length = np.linalg.norm(summed, axis=-1)
    agree = finite & (counts >= FACE * FACE - 1) & (length >= AGREEMENT * counts)
    result: FloatArray = np.full_like(normals, np.nan)
    result[agree] = summed[agree] / length[agree, None]
    column = (1, COLUMN)
    summed = cv2.boxFilter(zeroed, -1, column, normalize=False)
    counts = cv2.boxFilter(finite.astype(np.float32), -1, column, normalize=False)
    length = np.linalg.norm(summed, axis=-1)
    down = finite & ~agree & (counts >= COLUMN) & (length >= AGREEMENT * counts)
    result[down] = summed[down] / length[down, None]
    return result


def _fit_shading(
    luminance: FloatArray,
    normals: FloatArray,
    parts: NDArray[np.intp],
    up: tuple[float, float, float],
) -> tuple[tuple[float, float, float], float]:
    """The light direction and strength under which each part's luminance, shading removed,
    deviates least from the part's own median (summed absolute deviation, which the median
    minimises: a print on part of an object does not move it), each part's deviations
    averaged so that every part weighs alike."""
    order = np.argsort(parts, kind="stable")
    _, counts = np.unique(parts[order], return_counts=True)
    keep = np.repeat(counts >= LEAST_PART, counts)
    order, counts = order[keep], counts[counts >= LEAST_PART]
    if order.size == 0:
        return (0.0, 0.0, -1.0), 0.0
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    log_luminance = np.log(luminance[order])
    candidates = _directions(up)
    facing = np.maximum(normals[order] @ candidates.T, 0.0)
    best = (np.inf, candidates[0], 0.0)
    for strength in STRENGTHS:
        residual = log_luminance[:, None] - np.log1p(strength * facing)
        medians = np.stack(
            [np.median(residual[start : start + count], axis=0)
             for start, count in zip(starts, counts, strict=True)]
        )  # fmt: skip
        weights = np.repeat(1.0 / counts, counts)[:, None]
        cost = (np.abs(residual - np.repeat(medians, counts, axis=0)) * weights).sum(axis=0)
        choice = int(np.argmin(cost))
        if cost[choice] < best[0] - 1e-6:
            best = (float(cost[choice]), candidates[choice], strength)
    x, y, z = (float(v) for v in best[1])
    return (x, y, z), best[2]


def _directions(up: tuple[float, float, float]) -> FloatArray:
    """Unit directions more than ~10° above the table's plane (a Fibonacci sphere)."""
    count = 2 * DIRECTIONS
    index = np.arange(count) + 0.5
    polar = np.arccos(1.0 - 2.0 * index / count)
    azimuth = np.pi * (1.0 + 5**0.5) * index
    sphere = np.stack(
        [np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)], axis=1
    )
    result: FloatArray = sphere[sphere @ np.asarray(up) > 0.17].astype(np.float32)
    return result


def _light_colour(bright: NDArray[np.uint8]) -> float:
    """The temperature under which most bright surfaces are neutral (nearest white on a tie).

    Surfaces the camera clipped in some channels count: a clipped channel is only known to be
    at least as bright as it shows, so it is raised to the brightest corrected channel that was
    not clipped (a white wall under a warm bulb clips in red but stays neutral in green and
    blue, as :meth:`Illumination.neutral` corrects it). A corrected colour beyond the 8-bit
    range is scaled down whole, not clipped per channel (which would make it look neutral)."""
    if len(bright) == 0:
        return NEUTRAL
    clipped = bright >= CLIPPED
    scores = []
    for kelvin in KELVINS:
        corrected = bright.astype(np.float32) / _gains(kelvin)
        if clipped.any():
            level = np.where(clipped, 0.0, corrected).max(axis=1, keepdims=True)
            corrected = np.where(clipped, np.maximum(corrected, level), corrected)
        corrected /= np.maximum(corrected.max(axis=1, keepdims=True) / 255.0, 1.0)
        corrected = corrected.astype(np.uint8)
        lab = cv2.cvtColor(corrected.reshape(-1, 1, 3), cv2.COLOR_RGB2Lab).reshape(-1, 3)
        a, b = (lab[:, channel].astype(np.float32) - 128.0 for channel in (1, 2))
        chroma = np.hypot(a, b)
        scores.append(int(np.count_nonzero(chroma < NEUTRAL_CHROMA)))
    best = max(scores)
    if best == 0:
        return NEUTRAL
    tied = [k for k, s in zip(KELVINS, scores, strict=True) if s == best]
    return min(tied, key=lambda k: abs(1e6 / k - 1e6 / NEUTRAL))


@cache
def _gains(kelvin: float) -> FloatArray:
    return np.asarray(light_gains(kelvin), dtype=np.float32)
