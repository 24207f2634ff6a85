"""Table-top segmentation: remove the dominant plane, cluster what stands on it."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from functools import cached_property, partial

import cv2
import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.amodal import LEAST_ROWS, NEARER, amodal_pairs
from kille.perception.clustering import ClusterGrowth
from kille.perception.plane import Plane, fit_dominant_plane
from kille.perception.seams import LEAST, continued_seams, seam_pairs
from kille.perception.segment import SegmentedObject, segment_from_mask
from kille.perception.slivers import bridge, sliver_pairs
from kille.perception.stacking import stacked_parts

PLANE_KEPT_FRACTION = 0.95
"""Share of its fitted inliers a support plane kept from an earlier frame must still have."""
GRAZING_HEIGHT = 0.008
"""Metres of height difference within which two grid rows are one horizontal surface."""
GRAZING_BRIDGE = 3.0
"""Such rows are linked up to this many clustering radii apart."""
JOIN_REACH = 3
"""Grid cells beside a cluster's edges looked at for an occluder (see :func:`may_be_joined`)."""


@dataclass(frozen=True, eq=False)
class PreparedFrame:
    """A frame ready for clustering: its support plane and the grid points above it.

    Attributes:
        frame: The RGB-D frame.
        plane: The support surface.
        stride: Pixel step of the grid.
        above: bool grid (H/stride × W/stride): usable points clear of the plane, on its near side.
        points: The grid points above the plane (N×3), in row-major grid order.
        full_above: bool H×W: the same test at full resolution (object masks are cut to it).
        plane_threshold: Points within this distance (metres) of the plane belong to it.
    """

    frame: RGBDFrame
    plane: Plane
    stride: int
    above: NDArray[np.bool_]
    points: NDArray[np.float32]
    full_above: NDArray[np.bool_]
    plane_threshold: float = 0.012

    @cached_property
    def cells(self) -> NDArray[np.intp]:
        """The flat grid cell of each of :attr:`points`."""
        return np.flatnonzero(self.above)

    @cached_property
    def point_rows(self) -> NDArray[np.intp]:
        """The grid row of each of :attr:`points`."""
        rows: NDArray[np.intp] = self.cells // self.above.shape[1]
        return rows

    @cached_property
    def point_index(self) -> NDArray[np.intp]:
        """Grid-shaped: the index into :attr:`points` of each cell's point, -1 without one."""
        index = np.full(self.above.shape, -1, dtype=np.intp)
        index[self.above] = np.arange(len(self.points))
        return index


class TabletopSegmenter:
    """Objects standing on the supporting plane, found by Euclidean clustering.

    The point cloud is subsampled on a pixel grid (every ``stride``-th row and column). Planes are
    found one after another by seeded RANSAC (each on the points the earlier ones left); of those
    parallel to the dominant one, the nearest to the camera is the support (a table, not the floor
    beneath it). Points on or behind the support are dropped, the rest clustered (a cluster of
    objects put one on another parted at the lower one's top face,
    :mod:`kille.perception.stacking`; the parts of one object seen on either side of a nearer one
    joined, :mod:`kille.perception.amodal`, and so are the strips of a face the sensor's depth
    steps cut apart, :mod:`kille.perception.seams`); each cluster's mask is brought back to full
    resolution.

    Args:
        stride: Pixel step of the subsampling grid.
        max_depth: Points farther than this (metres) are ignored.
        plane_threshold: Points within this distance (metres) of a plane belong to it.
        plane_iterations: RANSAC hypotheses per plane.
        max_planes: Planes looked for before choosing the support.
        min_plane_fraction: A plane needs at least this fraction of the points to count.
        parallel_degrees: Largest angle between the dominant plane and a candidate support.
        cluster_radius: Largest gap (metres) inside one object (the packaged visual-search
            configuration's: objects 1.5 cm apart stay two segments).
        min_points: Smallest cluster, in subsampled points.
        random_state: Seed of the RANSAC sampling.
    """

    def __init__(
        self,
        *,
        stride: int = 2,
        max_depth: float = 2.5,
        plane_threshold: float = 0.012,
        plane_iterations: int = 200,
        max_planes: int = 3,
        min_plane_fraction: float = 0.1,
        parallel_degrees: float = 20.0,
        cluster_radius: float = 0.012,
        min_points: int = 40,
        random_state: int = 0,
    ) -> None:
        self.stride = stride
        self.max_depth = max_depth
        self.plane_threshold = plane_threshold
        self.plane_iterations = plane_iterations
        self.max_planes = max_planes
        self.min_plane_fraction = min_plane_fraction
        self.parallel_degrees = parallel_degrees
        self.cluster_radius = cluster_radius
        self.min_points = min_points
        self.random_state = random_state

    def planes(self, frame: RGBDFrame) -> list[Plane]:
        """The large planes of the frame, largest first.

        Raises:
            PerceptionError: The frame has fewer than three usable points.
        """
        points = frame.points()[:: self.stride, :: self.stride].reshape(-1, 3)
        return self._planes(points[self._usable(points)])

    def plane(self, frame: RGBDFrame) -> Plane:
        """The supporting plane: of the planes parallel to the dominant one, the nearest.

        Raises:
            PerceptionError: The frame has fewer than three usable points.
        """
        return self._support(self.planes(frame))

    def prepare(self, frame: RGBDFrame, kept: Plane | None = None) -> PreparedFrame:
        """The frame's support plane and the points above it, ready for :meth:`segments`.

        Args:
            frame: The RGB-D frame.
            kept: A support plane found for an earlier frame: it is used again while at least
                :data:`PLANE_KEPT_FRACTION` of the points it was fitted on still lie on it.

        Raises:
            PerceptionError: The frame has no usable plane.
        """
        points = frame.points()
        flat = points.reshape(-1, 3)
        usable = self._usable(flat)
        grid_usable = usable.reshape(frame.shape)[:: self.stride, :: self.stride]
        candidates = points[:: self.stride, :: self.stride][grid_usable]
        plane = kept if kept is not None and self._holds(kept, candidates) else None
        if plane is None:
            plane = self._support(self._planes(candidates))
        full_above = np.zeros(len(flat), dtype=bool)
        full_above[usable] = plane.distances(flat[usable]) > self.plane_threshold
        full_above = full_above.reshape(frame.shape)
        above = full_above[:: self.stride, :: self.stride]
        grid_points = points[:: self.stride, :: self.stride][above]
        return PreparedFrame(
            frame, plane, self.stride, above, grid_points, full_above, self.plane_threshold
        )

    def segments(
        self, prepared: PreparedFrame, saliency: NDArray[np.floating] | None = None
    ) -> Iterator[SegmentedObject]:
        """Yield the objects of a prepared frame one cluster at a time, ids 0, 1, … in the order
        found.

        Args:
            prepared: The frame from :meth:`prepare`.
            saliency: Optional H×W map in [0, 1]; clusters then grow from the most salient
                point first (see :mod:`kille.perception.clustering`); without it, seeds go in
                row order from the top of the image.

        Raises:
            PerceptionError: ``saliency`` does not match the frame.
        """
        growth = self.growth(prepared)
        for object_id, label in enumerate(growth.labels(grid_saliency(prepared, saliency))):
            yield self.segment_of(prepared, growth.members(label), object_id)

    def growth(self, prepared: PreparedFrame) -> ClusterGrowth:
        """The clusters of a prepared frame's points, grown as seeds reach them (see
        :meth:`segments`)."""
        heights = prepared.plane.distances(prepared.points)
        seams = continued_seams(prepared.point_index, prepared.points, self.cluster_radius)
        return ClusterGrowth(
            prepared.points,
            self.cluster_radius,
            self.min_points,
            links=grazing_links(prepared, self.cluster_radius * GRAZING_BRIDGE),
            split=partial(stacked_parts, heights=heights, min_points=self.min_points),
            join=partial(joined_parts, prepared, heights, seams),
            join_reach=partial(join_reach, prepared, seams),
        )

    def segment_of(
        self, prepared: PreparedFrame, cluster: NDArray[np.intp], object_id: int
    ) -> SegmentedObject:
        """The object of one cluster (indices into the prepared points), at full resolution."""
        mask = _full_mask(np.flatnonzero(prepared.above)[cluster], prepared)
        return segment_from_mask(prepared.frame, mask & prepared.full_above, object_id)

    def segment(
        self, frame: RGBDFrame, saliency: NDArray[np.floating] | None = None
    ) -> Iterator[SegmentedObject]:
        """Yield the objects on the table, ids 0, 1, ... in the order they are found.

        Args:
            frame: The RGB-D frame.
            saliency: Optional H×W map in [0, 1]; objects then come most salient first.

        Raises:
            PerceptionError: The frame has no usable plane, or ``saliency`` has the wrong shape.
        """
        yield from self.segments(self.prepare(frame), saliency)

    def _planes(self, remaining: NDArray[np.float32]) -> list[Plane]:
        """Planes found one after another in the usable grid points, largest first."""
        needed = self.min_plane_fraction * len(remaining)
        found: list[Plane] = []
        rng = np.random.default_rng(self.random_state)
        while len(found) < self.max_planes and (not found or len(remaining) >= max(needed, 3)):
            plane = fit_dominant_plane(
                remaining, self.plane_threshold, self.plane_iterations, random_state=rng
            )
            if found and plane.inliers < needed:
                break
            found.append(plane)
            remaining = remaining[np.abs(plane.distances(remaining)) >= self.plane_threshold]
        return found

    def _support(self, planes: list[Plane]) -> Plane:
        """Of the planes parallel to the dominant (first) one, the nearest."""
        dominant = np.asarray(planes[0].normal)
        limit = np.cos(np.radians(self.parallel_degrees))
        parallel = [p for p in planes if abs(float(np.dot(p.normal, dominant))) >= limit]
        return min(parallel, key=lambda p: p.offset)

    def _holds(self, plane: Plane, candidates: NDArray[np.float32]) -> bool:
        """Whether enough of the usable grid points still lie on a plane fitted earlier."""
        on_plane = np.abs(plane.distances(candidates)) < self.plane_threshold
        return bool(np.count_nonzero(on_plane) >= PLANE_KEPT_FRACTION * plane.inliers)

    def _usable(self, points: NDArray[np.float32]) -> NDArray[np.bool_]:
        """Points with a reading no farther than ``max_depth``."""
        with np.errstate(invalid="ignore"):
            return np.isfinite(points[:, 2]) & (points[:, 2] <= self.max_depth)


def grid_saliency(
    prepared: PreparedFrame, saliency: NDArray[np.floating] | None
) -> NDArray[np.floating] | None:
    """An H×W saliency map's values at the prepared points (None without a map).

    Raises:
        PerceptionError: ``saliency`` does not match the frame.
    """
    if saliency is None:
        return None
    if np.shape(saliency) != prepared.frame.shape:
        raise PerceptionError(
            f"saliency map has shape {np.shape(saliency)}, frame {prepared.frame.shape}"
        )
    stride = prepared.stride
    values: NDArray[np.floating] = np.asarray(saliency)[::stride, ::stride][prepared.above]
    return values


def joined_parts(
    prepared: PreparedFrame,
    heights: NDArray[np.floating],
    seams: tuple[NDArray[np.bool_], NDArray[np.bool_]],
    clusters: list[NDArray[np.intp]],
) -> list[list[int]]:
    """The clusters of a prepared frame grouped into objects, in order of their first cluster:
    the parts of one seen on either side of a nearer one joined
    (:func:`kille.perception.amodal.amodal_pairs`), a side face's strip cut off at a
    grazing angle joined to its object (:func:`kille.perception.slivers.sliver_pairs`), and the
    pieces of one surface cut apart by the sensor's depth steps joined
    (:func:`kille.perception.seams.seam_pairs`, ``seams`` the frame's
    :func:`~kille.perception.seams.continued_seams`)."""
    stride = prepared.stride
    frame = prepared.frame
    depth = frame.depth[::stride, ::stride]
    rgb = frame.rgb[::stride, ::stride]
    grid, points = prepared.above, prepared.points
    pairs = amodal_pairs(clusters, grid, points, heights, depth, rgb)
    pairs += sliver_pairs(clusters, grid, points, heights)
    pairs += seam_pairs(clusters, grid, seams)
    if not pairs:
        return [[index] for index in range(len(clusters))]
    first, second = np.asarray(pairs, dtype=np.intp).T
    ones = np.ones(len(pairs), dtype=np.int8)
    graph = coo_matrix((ones, (first, second)), shape=(len(clusters),) * 2)
    _, labels = connected_components(graph, directed=False)
    groups: dict[int, list[int]] = {}
    for index, label in enumerate(labels):
        groups.setdefault(int(label), []).append(index)
    return sorted(groups.values())


def join_reach(
    prepared: PreparedFrame,
    seams: tuple[NDArray[np.bool_], NDArray[np.bool_]],
    cluster: NDArray[np.intp],
) -> NDArray[np.intp]:
    """The points a cluster of a prepared frame may be joined with (:func:`joined_parts`):
    none unless it :func:`may_be_joined` or is :func:`seamed`, else every point on the grid
    rows it spans (the parts an amodal join or a sliver joins share rows with it), and the row
    above and below when it is seamed (a seam's other side may lie in the next row)."""
    wider = seamed(prepared, seams, cluster)
    if not (wider or may_be_joined(prepared, cluster)):
        return np.zeros(0, dtype=np.intp)
    rows = prepared.point_rows[cluster]
    point_rows = prepared.point_rows
    low, high = rows.min() - wider, rows.max() + wider
    return np.flatnonzero((point_rows >= low) & (point_rows <= high))


def seamed(
    prepared: PreparedFrame,
    seams: tuple[NDArray[np.bool_], NDArray[np.bool_]],
    cluster: NDArray[np.intp],
) -> bool:
    """Whether at least :data:`~kille.perception.seams.LEAST` continued seams
    (:func:`~kille.perception.seams.continued_seams`) lead from the cluster to points of
    something else (the pieces :func:`~kille.perception.seams.seam_pairs` may join)."""
    height, width = prepared.above.shape
    cells = prepared.cells[cluster]
    rows, columns = cells // width, cells % width
    top, left = max(int(rows.min()) - 1, 0), max(int(columns.min()) - 1, 0)
    bottom, right = min(int(rows.max()) + 2, height), min(int(columns.max()) + 2, width)
    member = np.zeros((bottom - top, right - left), dtype=bool)
    member[rows - top, columns - left] = True
    other = prepared.above[top:bottom, left:right] & ~member
    across, down = seams
    across, down = across[top:bottom, left : right - 1], down[top : bottom - 1, left:right]
    sideways = (member[:, :-1] & other[:, 1:]) | (other[:, :-1] & member[:, 1:])
    upright = (member[:-1] & other[1:]) | (other[:-1] & member[1:])
    continued = np.count_nonzero(across & sideways) + np.count_nonzero(down & upright)
    return bool(continued >= LEAST)


def may_be_joined(prepared: PreparedFrame, cluster: NDArray[np.intp]) -> bool:
    """Whether the cluster may be part of an amodal or sliver join (:func:`joined_parts`):
    within :data:`JOIN_REACH` grid cells of its left or right edge on one of its rows lies a
    point nearer to the camera than the edge (by :data:`~kille.perception.amodal.NEARER`: an
    occluder), or in the very next cell a point of something else at most
    :func:`~kille.perception.slivers.bridge` from it (a sliver and its object), on at least
    :data:`~kille.perception.amodal.LEAST_ROWS` rows on one side."""
    width = prepared.above.shape[1]
    cells = prepared.cells[cluster]
    rows, columns = cells // width, cells % width
    order = np.lexsort((columns, rows))
    rows, columns = rows[order], columns[order]
    starts = np.flatnonzero(np.r_[True, rows[1:] != rows[:-1]])
    ends = np.r_[starts[1:], len(rows)] - 1
    padded = np.pad(prepared.point_index, ((0, 0), (JOIN_REACH, JOIN_REACH)), constant_values=-1)
    points = prepared.points
    for edges, direction in ((ends, 1), (starts, -1)):
        own = points[padded[rows[edges], columns[edges] + JOIN_REACH]]
        marked = np.zeros(len(edges), dtype=bool)
        for step in range(1, JOIN_REACH + 1):
            beside = padded[rows[edges], columns[edges] + JOIN_REACH + direction * step]
            found = beside >= 0
            near = points[np.where(found, beside, 0)]
            nearer = found & (near[:, 2] < own[:, 2] - NEARER)
            gap = np.linalg.norm(near - own, axis=1)
            close = found & (gap <= bridge(own[:, 2])) & (step == 1)
            marked |= nearer | close
        if np.count_nonzero(marked) >= LEAST_ROWS:
            return True
    return False


def grazing_links(prepared: PreparedFrame, bridge: float) -> NDArray[np.intp]:
    """Pairs of grid points one grid row apart in a column that lie on one horizontal surface
    seen at a grazing angle: the same height above the support (within
    :data:`GRAZING_HEIGHT`) and at most ``bridge`` metres apart.

    The top of a box seen from the side spreads one grid row over several centimetres of
    surface, more than the clustering radius, which would cut it into slivers of one row each.
    """
    above = prepared.above
    index = np.full(above.shape, -1, dtype=np.intp)
    index[above] = np.arange(int(above.sum()))
    upper, lower = index[:-1], index[1:]
    both = (upper >= 0) & (lower >= 0)
    first, second = upper[both], lower[both]
    if first.size == 0:
        return np.zeros((0, 2), dtype=np.intp)
    points = prepared.points
    heights = prepared.plane.distances(points)
    same_height = np.abs(heights[first] - heights[second]) <= GRAZING_HEIGHT
    gaps = np.linalg.norm(points[first] - points[second], axis=1)
    keep = same_height & (gaps <= bridge)
    return np.stack([first[keep], second[keep]], axis=1)


def _full_mask(positions: NDArray[np.intp], prepared: PreparedFrame) -> NDArray[np.bool_]:
    """The full-resolution mask of the grid cells of one cluster."""
    grid = np.zeros_like(prepared.above, dtype=np.uint8)
    grid.flat[positions] = 1
    height, width = prepared.frame.shape
    stride = prepared.stride
    rows, columns = prepared.above.shape
    upsampled = cv2.resize(grid, (columns * stride, rows * stride), interpolation=cv2.INTER_NEAREST)
    return upsampled[:height, :width].astype(bool)
