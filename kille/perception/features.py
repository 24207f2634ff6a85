"""SIFT features of a segmented object, stored compactly, with the 3-D point of each keypoint."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.frame import RGBDFrame
from kille.perception.segment import SegmentedObject

DESCRIPTOR_SIZE = 128
"""Length of a SIFT descriptor; each value is an integer in 0..255 and is stored as uint8."""
LOCATION_FEATURES = 20
"""The paper's number of features whose 3-D centroid locates an object."""


@dataclass(frozen=True, eq=False)
class ObjectFeatures:
    """The keypoints of one object in one frame.

    Attributes:
        pixels: float32 N×2 keypoint positions (u, v) in the frame.
        points: float32 N×3 camera-frame positions (x, y, z) of the keypoints, in metres.
        responses: float32 N keypoint strengths (SIFT's local contrast).
        descriptors: uint8 N×128 SIFT descriptors (lossless: SIFT's values are 0..255 integers).
    """

    pixels: NDArray[np.float32]
    points: NDArray[np.float32]
    responses: NDArray[np.float32]
    descriptors: NDArray[np.uint8]

    def __len__(self) -> int:
        return int(self.descriptors.shape[0])

    @property
    def nbytes(self) -> int:
        """Bytes the arrays take."""
        arrays = (self.pixels, self.points, self.responses, self.descriptors)
        return sum(a.nbytes for a in arrays)

    def centroid(self, indices: NDArray[np.intp]) -> tuple[float, float, float] | None:
        """Mean 3-D point of the given keypoints, or None when there are none."""
        if len(indices) == 0:
            return None
        x, y, z = self.points[indices].astype(np.float64).mean(axis=0)
        return (float(x), float(y), float(z))

    def strongest(self, count: int = LOCATION_FEATURES) -> NDArray[np.intp]:
        """Indices of the ``count`` keypoints with the highest response."""
        return np.argsort(-self.responses, kind="stable")[:count]

    def strongest_centroid(
        self, count: int = LOCATION_FEATURES
    ) -> tuple[float, float, float] | None:
        """The paper's location: the centroid of the ``count`` strongest keypoints."""
        return self.centroid(self.strongest(count))


def empty_features() -> ObjectFeatures:
    """Features of an object without any keypoint."""
    return ObjectFeatures(
        np.zeros((0, 2), np.float32),
        np.zeros((0, 3), np.float32),
        np.zeros(0, np.float32),
        np.zeros((0, DESCRIPTOR_SIZE), np.uint8),
    )


class SiftExtractor:
    """OpenCV SIFT on the masked object: the background is blacked out, as in the paper.

    Only the object's bounding box (grown by ``margin``) is processed, which is what keeps this
    within a Kinect frame period.

    Args:
        max_features: Keep at most this many keypoints, the strongest (0: all).
        contrast_threshold: SIFT's contrast threshold (higher: fewer, stronger keypoints).
        edge_threshold: SIFT's edge threshold (higher: more edge-like keypoints kept).
        margin: Pixels of context around the object's box.
    """

    def __init__(
        self,
        max_features: int = 500,
        contrast_threshold: float = 0.04,
        edge_threshold: float = 10.0,
        margin: int = 16,
    ) -> None:
        self.max_features = max_features
        self.contrast_threshold = contrast_threshold
        self.edge_threshold = edge_threshold
        self.margin = margin
        self._sift = cv2.SIFT.create(
            max_features, 3, contrast_threshold, edge_threshold, 1.6, cv2.CV_8U
        )

    def extract(self, frame: RGBDFrame, segment: SegmentedObject) -> ObjectFeatures:
        """The SIFT features of ``segment`` in ``frame``."""
        box = segment.box.expanded(self.margin, frame.shape)
        rows, columns = box.slices()
        mask = segment.mask[rows, columns].astype(np.uint8) * 255
        grey = cv2.cvtColor(frame.rgb[rows, columns], cv2.COLOR_RGB2GRAY)
        grey[mask == 0] = 0
        keypoints, descriptors = self._sift.detectAndCompute(grey, mask)
        if not keypoints:
            return empty_features()
        pixels = np.array([k.pt for k in keypoints], np.float32) + np.array(
            [box.x, box.y], np.float32
        )
        responses = np.array([k.response for k in keypoints], np.float32)
        return ObjectFeatures(
            pixels=pixels,
            points=_keypoint_points(frame, segment, pixels),
            responses=responses,
            descriptors=np.ascontiguousarray(descriptors, dtype=np.uint8),
        )


def _keypoint_points(
    frame: RGBDFrame, segment: SegmentedObject, pixels: NDArray[np.float32]
) -> NDArray[np.float32]:
    """Back-project keypoints; one off the object's mask takes the object's mean depth."""
    height, width = frame.shape
    u = np.clip(np.rint(pixels[:, 0]).astype(np.intp), 0, width - 1)
    v = np.clip(np.rint(pixels[:, 1]).astype(np.intp), 0, height - 1)
    z = frame.depth[v, u].astype(np.float64)
    z = np.where(segment.mask[v, u] & np.isfinite(z), z, segment.mean_depth)
    intrinsics = frame.intrinsics
    x = (pixels[:, 0] - intrinsics.cx) * z / intrinsics.fx
    y = (pixels[:, 1] - intrinsics.cy) * z / intrinsics.fy
    return np.stack([x, y, z], axis=1).astype(np.float32)
