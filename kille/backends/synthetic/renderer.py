"""Ray casting of a synthetic scene: clean depth, shaded colour and an object label image.

The static part (table, floor, back wall) is cast once per scene and shaded once per lighting; each
object is cast only inside the image rectangle its bounding sphere covers.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.backends.synthetic.geometry import camera_to_world, pixel_rays, rotation
from kille.backends.synthetic.photos import photo_texture
from kille.backends.synthetic.scene import Lighting, Pose, Scene, SceneObject
from kille.backends.synthetic.shapes import Shape, make_shape
from kille.backends.synthetic.textures import PHOTO, TEXEL, TEXTURE_SIZE, make_texture
from kille.colour_temperature import light_gains

Float = NDArray[np.float32]
MAX_BLUR_LEVEL = 3
"""Textures are pre-filtered at most at this level (a pixel covering 8 texels or more)."""


@dataclass(frozen=True, eq=False)
class Rendering:
    """One cast image before the sensor model.

    Attributes:
        rgb: Shaded colour, float32 H×W×3 in 0-255.
        depth: Camera z per pixel in metres, inf where nothing is hit.
        labels: int16 H×W; 0 = no object, k = the k-th object of the scene (1-based).
    """

    rgb: Float
    depth: Float
    labels: NDArray[np.int16]


@dataclass(frozen=True, eq=False)
class _Surface:
    depth: Float
    albedo: Float
    normals: Float
    points: Float
    on_table: NDArray[np.bool_]


SHADOW_FILL = {"box": 1.2, "cylinder": 1.1, "hand": 0.8}
"""The ellipsoid that casts an object's shadow: its half extents × this (1 for ellipsoids)."""


class Renderer:
    """Casts one scene's images for given object poses and lighting.

    Args:
        scene: The scene; its objects' textures are made once here.
    """

    def __init__(self, scene: Scene) -> None:
        self._scene = scene
        transform = camera_to_world(scene.camera)
        self._origin = transform[:3, 3].astype(np.float32)
        self._world_to_camera = np.linalg.inv(transform)
        self._rays = pixel_rays(scene.camera)
        self._shapes: dict[str, Shape] = {o.id: make_shape(o.shape, o.size) for o in scene.objects}
        self._objects = {o.id: o for o in scene.objects}
        self._textures: dict[tuple[str, int], Float] = {}
        self._labels = {o.id: index + 1 for index, o in enumerate(scene.objects)}
        self._static = self._cast_static()
        self._static_rgb: tuple[Lighting, Float] | None = None

    def render(self, poses: dict[str, Pose], lighting: Lighting) -> Rendering:
        """Cast the scene with the objects in ``poses`` (others are absent)."""
        rgb = self._static_colour(lighting).copy()
        depth = self._static.depth.copy()
        labels = np.zeros(depth.shape, dtype=np.int16)
        light = _unit(lighting.direction)
        if lighting.shadows > 0 and light[2] > 0.05:
            for object_id, pose in poses.items():
                self._cast_shadow(object_id, pose, lighting, light, rgb)
        for object_id, pose in poses.items():
            self._cast_object(object_id, pose, lighting, light, (rgb, depth, labels))
        return Rendering(rgb, depth, labels)

    def camera_point(self, world: tuple[float, float, float]) -> tuple[float, float, float]:
        """A world point in camera coordinates."""
        x, y, z = (self._world_to_camera @ np.array([*world, 1.0]))[:3]
        return (float(x), float(y), float(z))

    def _static_colour(self, lighting: Lighting) -> Float:
        if self._static_rgb is None or self._static_rgb[0] != lighting:
            shade = _shade(self._static.normals, lighting, _unit(lighting.direction))
            tinted = shade[..., None] * _gains(lighting)
            self._static_rgb = (lighting, self._static.albedo * tinted)
        return self._static_rgb[1]

    def _cast_static(self) -> _Surface:
        scene, rays, origin = self._scene, self._rays, self._origin
        with np.errstate(divide="ignore", invalid="ignore"):
            table_t = (0.0 - origin[2]) / rays[..., 2]
            floor_t = (scene.room.floor - origin[2]) / rays[..., 2]
            wall_t = (scene.room.wall - origin[1]) / rays[..., 1]
        table_xy = origin[:2] + table_t[..., None] * rays[..., :2]
        (x_low, x_high), (y_low, y_high) = scene.table.x, scene.table.y
        on_table = (
            (table_xy[..., 0] >= x_low) & (table_xy[..., 0] <= x_high)
            & (table_xy[..., 1] >= y_low) & (table_xy[..., 1] <= y_high)
        )  # fmt: skip
        candidates = np.stack([np.where(on_table, table_t, np.inf), floor_t, wall_t])
        candidates = np.where(candidates > 0, candidates, np.inf)
        which = np.argmin(candidates, axis=0)
        depth = np.take_along_axis(candidates, which[None], axis=0)[0].astype(np.float32)
        texture = scene.table.texture
        image = make_texture(texture.style, scene.table.colour, texture.seed, texture.palette)
        middle = (sum(scene.table.x) / 2, sum(scene.table.y) / 2, 0.0)
        level = blur_level(self.camera_point(middle)[2], scene.camera.intrinsics.fx)
        table_texture = _prefilter(image.astype(np.float32), level)
        albedo = np.empty(depth.shape + (3,), dtype=np.float32)
        albedo[which == 0] = _sample(table_texture, table_xy[which == 0])
        albedo[which == 1] = scene.room.floor_colour
        albedo[which == 2] = scene.room.wall_colour
        albedo[~np.isfinite(depth)] = 0.0
        normals = np.zeros(depth.shape + (3,), dtype=np.float32)
        normals[which != 2] = (0.0, 0.0, 1.0)
        normals[which == 2] = (0.0, -1.0, 0.0)
        points = (origin + depth[..., None] * rays).astype(np.float32)
        return _Surface(depth, albedo, normals, points, (which == 0) & np.isfinite(depth))

    def _cast_object(
        self,
        object_id: str,
        pose: Pose,
        lighting: Lighting,
        light: Float,
        buffers: tuple[Float, Float, NDArray[np.int16]],
    ) -> None:
        shape = self._shapes[object_id]
        turn = rotation(pose.yaw, pose.pitch, pose.roll).astype(np.float32)
        window = self._window(self._objects[object_id].size, pose, turn)
        if window is None:
            return
        rows, cols = window
        centre = np.asarray(pose.position, dtype=np.float32)
        block = self._rays[rows, cols]
        directions = _rotate_rows(block, turn.T)
        origin = ((self._origin - centre) @ turn).astype(np.float32)
        t = shape.intersect(origin, directions)
        rgb, depth, labels = buffers
        nearer = t < depth[rows, cols].reshape(-1)
        if not nearer.any():
            return
        points = (origin + t[nearer, None] * directions[nearer]).astype(np.float32)
        normals, coords = shape.surface(points)
        distance = self.camera_point(pose.position)[2]
        colour = _sample(self._texture(object_id, distance), coords)
        world_normals = _rotate_rows(normals, turn)
        gains = _gains(lighting)
        colour *= _shade(world_normals, lighting, light)[:, None] * gains
        if lighting.specular > 0:
            view = -block.reshape(-1, 3)[nearer]
            colour += _highlight(world_normals, view, lighting, light)[:, None] * gains
        mask = nearer.reshape(block.shape[:2])
        rgb[rows, cols][mask] = colour
        depth[rows, cols][mask] = t[nearer]
        labels[rows, cols][mask] = self._labels[object_id]

    def _cast_shadow(
        self, object_id: str, pose: Pose, lighting: Lighting, light: Float, rgb: Float
    ) -> None:
        """Darken the table where the object (as an ellipsoid) stands between it and the light."""
        scene_object = self._objects[object_id]
        half = np.asarray(scene_object.size, dtype=np.float32) / 2
        half *= SHADOW_FILL.get(scene_object.shape, 1.0)
        turn = rotation(pose.yaw, pose.pitch, pose.roll).astype(np.float32)
        centre = np.asarray(pose.position, dtype=np.float32)
        corners = (_BOX_CORNERS * half) @ turn.T + centre
        footprint = corners - (corners[:, 2:3] / light[2]) * light
        window = self._window_of(np.vstack([corners, footprint]))
        if window is None:
            return
        rows, cols = window
        on_table = self._static.on_table[rows, cols]
        if not on_table.any():
            return
        points = self._static.points[rows, cols][on_table]
        start = ((points - centre) @ turn) / half
        direction = (light @ turn) / half
        a = float(direction @ direction)
        b = 2.0 * start @ direction
        c = np.einsum("ij,ij->i", start, start) - 1.0
        disc = b * b - 4 * a * c
        hit = (disc >= 0) & (-b + np.sqrt(np.maximum(disc, 0)) > 0)
        if not hit.any():
            return
        direct = lighting.intensity * max(float(light[2]), 0.0)
        keep = 1.0 - lighting.shadows * direct / (lighting.ambient + direct)
        block = rgb[rows, cols]
        shaded = block[on_table]
        shaded[hit] *= np.float32(keep)
        block[on_table] = shaded

    def _texture(self, object_id: str, distance: float) -> Float:
        """The object's texture, pre-filtered for its distance; made when first needed."""
        level = blur_level(distance, self._scene.camera.intrinsics.fx)
        if (object_id, level) not in self._textures:
            if (object_id, 0) not in self._textures:
                self._textures[object_id, 0] = _texture_of(self._objects[object_id])
            self._textures[object_id, level] = _prefilter(self._textures[object_id, 0], level)
        return self._textures[object_id, level]

    def _window(
        self, size: tuple[float, float, float], pose: Pose, turn: Float
    ) -> tuple[slice, slice] | None:
        """The image rectangle covered by the object's bounding box (None when out of view)."""
        corners = _BOX_CORNERS * (np.asarray(size, dtype=np.float32) / 2)
        world = corners @ turn.T + np.asarray(pose.position, dtype=np.float32)
        return self._window_of(world.astype(np.float32))

    def _window_of(self, world: Float) -> tuple[slice, slice] | None:
        """The image rectangle covered by world points (None when out of view)."""
        camera = self._scene.camera
        points = world @ self._world_to_camera[:3, :3].T + self._world_to_camera[:3, 3]
        if (points[:, 2] <= 0.01).all():
            return None
        if (points[:, 2] <= 0.01).any():
            return slice(0, camera.height), slice(0, camera.width)
        k = camera.intrinsics
        u = points[:, 0] * k.fx / points[:, 2] + k.cx
        v = points[:, 1] * k.fy / points[:, 2] + k.cy
        cols = slice(max(0, int(u.min()) - 1), min(camera.width, int(u.max()) + 2))
        rows = slice(max(0, int(v.min()) - 1), min(camera.height, int(v.max()) + 2))
        if cols.start >= cols.stop or rows.start >= rows.stop:
            return None
        return rows, cols


_BOX_CORNERS = np.array(
    [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=np.float32
)


def _rotate_rows(vectors: Float, matrix: Float) -> Float:
    """``matrix @ v`` for every row ``v`` of an N×3 (or H×W×3) array, through OpenCV (fast)."""
    rotated = cv2.transform(np.ascontiguousarray(vectors).reshape(-1, 1, 3), matrix)
    return np.asarray(rotated, dtype=np.float32).reshape(-1, 3)


def blur_level(distance: float, focal_length: float) -> int:
    """How much to pre-filter a texture seen at ``distance`` (0 = not at all, up to 3).

    A pixel then covers ``distance / focal_length`` metres, i.e. about ``2**level`` texels; the
    texture is blurred to match, as a camera averages over a pixel's area (no aliasing).
    """
    texels_per_pixel = distance / focal_length / TEXEL
    return int(np.clip(np.floor(np.log2(max(texels_per_pixel, 1.0))), 0, MAX_BLUR_LEVEL))


def _prefilter(texture: Float, level: int) -> Float:
    if level == 0:
        return texture
    blurred = cv2.GaussianBlur(texture, (0, 0), 0.5 * 2**level, borderType=cv2.BORDER_REFLECT)
    return np.asarray(blurred, dtype=np.float32)


def _texture_of(scene_object: SceneObject) -> Float:
    texture = scene_object.texture
    if texture.style == PHOTO:
        image = photo_texture(texture.image, texture.crop, scene_object.colour, TEXTURE_SIZE)
    else:
        image = make_texture(texture.style, scene_object.colour, texture.seed, texture.palette)
    return image.astype(np.float32)


def _sample(texture: NDArray[np.generic], coords: NDArray[np.floating]) -> Float:
    """Nearest texel at surface coordinates in metres (u → column, v → row, upwards)."""
    column = np.floor(coords[..., 0] / TEXEL).astype(np.int64) % TEXTURE_SIZE
    row = np.floor(-coords[..., 1] / TEXEL).astype(np.int64) % TEXTURE_SIZE
    return np.asarray(texture[row, column], dtype=np.float32)


def _unit(vector: tuple[float, float, float]) -> Float:
    array = np.asarray(vector, dtype=np.float32)
    return np.asarray(array / np.linalg.norm(array), dtype=np.float32)


def _highlight(normals: Float, view: Float, lighting: Lighting, light: Float) -> Float:
    """Blinn-Phong specular highlights (grey levels) for unit normals and view directions."""
    halfway = view / np.linalg.norm(view, axis=1, keepdims=True) + light
    halfway /= np.maximum(np.linalg.norm(halfway, axis=1, keepdims=True), 1e-6)
    facing = np.maximum(np.einsum("ij,ij->i", normals, halfway), 0.0)
    lit = (normals @ light) > 0
    strength = 255.0 * lighting.specular * lighting.intensity
    return np.asarray(strength * facing**lighting.shininess * lit, dtype=np.float32)


def _gains(lighting: Lighting) -> Float:
    """The light's colour as R, G, B gains (1, 1, 1 for white light)."""
    return np.asarray(light_gains(lighting.temperature), dtype=np.float32)


def _shade(normals: Float, lighting: Lighting, light: Float) -> Float:
    """Lambertian brightness: ambient plus the directional light on each normal."""
    facing = np.maximum(normals @ light, 0.0)
    return np.asarray(lighting.ambient + lighting.intensity * facing, dtype=np.float32)
