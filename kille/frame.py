"""The RGB-D frame and camera geometry: backends produce frames, perception consumes them."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole camera intrinsics in pixels (Kinect v1 defaults)."""

    fx: float = 525.0
    fy: float = 525.0
    cx: float = 319.5
    cy: float = 239.5


KINECT_V1 = Intrinsics()


@dataclass(frozen=True, eq=False)
class RGBDFrame:
    """One colour and depth image pair.

    Attributes:
        rgb: uint8 array H×W×3 in RGB order.
        depth: float32 array H×W in metres, NaN where the sensor has no reading.
        intrinsics: The camera's pinhole intrinsics.
        timestamp: Seconds (any epoch; monotonic within one source).
        ground_truth: Optional per-source extras (synthetic scenes put ids, masks and poses here).
        stamp_ns: The source's own stamp in nanoseconds, when it gave one (a ROS 2 header's):
            ``timestamp`` as a float is about 200 ns coarse at today's epoch, so replies that
            must carry the images' exact stamp read this.
    """

    rgb: NDArray[np.uint8]
    depth: NDArray[np.float32]
    intrinsics: Intrinsics = KINECT_V1
    timestamp: float = 0.0
    ground_truth: dict[str, object] = field(default_factory=dict)
    stamp_ns: int | None = None

    def __post_init__(self) -> None:
        if self.rgb.dtype != np.uint8 or self.rgb.ndim != 3 or self.rgb.shape[2] != 3:
            raise ValueError(f"rgb must be uint8 H×W×3, got {self.rgb.dtype} {self.rgb.shape}")
        if self.depth.dtype != np.float32 or self.depth.shape != self.rgb.shape[:2]:
            raise ValueError(
                f"depth must be float32 {self.rgb.shape[:2]}, "
                f"got {self.depth.dtype} {self.depth.shape}"
            )

    @property
    def shape(self) -> tuple[int, int]:
        """(height, width) in pixels."""
        return (int(self.depth.shape[0]), int(self.depth.shape[1]))

    def points(self) -> NDArray[np.float32]:
        """Back-project every pixel to camera coordinates: H×W×3 (x right, y down, z forward), NaN
        where depth has no reading."""
        height, width = self.shape
        us = np.arange(width, dtype=np.float32)[None, :]
        vs = np.arange(height, dtype=np.float32)[:, None]
        z = self.depth
        x = (us - self.intrinsics.cx) * z / self.intrinsics.fx
        y = (vs - self.intrinsics.cy) * z / self.intrinsics.fy
        return np.stack([x, y, z], axis=-1).astype(np.float32)

    def project(self, xyz: NDArray[np.floating]) -> NDArray[np.float64]:
        """Project camera-frame points (N×3) to pixel coordinates (N×2, u then v)."""
        pts = np.asarray(xyz, dtype=np.float64).reshape(-1, 3)
        u = pts[:, 0] * self.intrinsics.fx / pts[:, 2] + self.intrinsics.cx
        v = pts[:, 1] * self.intrinsics.fy / pts[:, 2] + self.intrinsics.cy
        return np.stack([u, v], axis=-1)
