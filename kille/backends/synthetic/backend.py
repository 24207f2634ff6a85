"""The synthetic backend: renders a scene and lets a script act as the tutor.

Scene control (capability ``scene-control``): :meth:`SyntheticBackend.show` presents one object in
the focus area (the one shown before goes back to its place), :meth:`~SyntheticBackend.place`,
:meth:`~SyntheticBackend.move`, :meth:`~SyntheticBackend.rotate` and
:meth:`~SyntheticBackend.remove` change the table, :meth:`~SyntheticBackend.relight` the light and
:meth:`~SyntheticBackend.jitter` makes presentations wobble like a hand-held object.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from kille.backends.base import GROUND_TRUTH, SCENE_CONTROL, Backend
from kille.backends.registry import resolve_path
from kille.backends.spec import BackendSpec
from kille.backends.synthetic.geometry import camera_to_world
from kille.backends.synthetic.renderer import Renderer, Rendering
from kille.backends.synthetic.scene import Lighting, Pose, Scene, TablePlace, bundled_scenes
from kille.backends.synthetic.scene_reader import load_scene
from kille.backends.synthetic.sensor_model import SensorModel
from kille.backends.synthetic.shapes import HAND_CONTACT
from kille.colour_temperature import RANGE
from kille.errors import SceneError
from kille.frame import RGBDFrame

_NOISE_STREAM = 1
_JITTER_STREAM = 2


class SyntheticBackend(Backend):
    """Frames of a synthetic table-top scene, with ground truth.

    Args:
        scene: A :class:`Scene`, a scene file, or the name of a bundled scene.
        seed: Overrides the scene's seed (noise, holes and jitter depend on it).
    """

    capabilities = frozenset({SCENE_CONTROL, GROUND_TRUTH})

    def __init__(self, scene: Scene | str | Path, seed: int | None = None) -> None:
        super().__init__()
        loaded = scene if isinstance(scene, Scene) else load_scene(scene)
        self.scene = loaded if seed is None else loaded.with_seed(seed)
        self._renderer = Renderer(self.scene)
        shape = (self.scene.camera.height, self.scene.camera.width)
        focal = self.scene.camera.intrinsics.fx
        self._sensor = SensorModel(self.scene.sensor, shape, self.scene.seed, focal)
        self._homes: dict[str, Pose | None] = {
            o.id: o.resting_pose(o.place) if o.place else None for o in self.scene.objects
        }
        self._poses = dict(self._homes)
        self._focused: str | None = None
        self._hand: str | None = None
        self._lighting = self.scene.lighting
        self._jitter = (0.0, 0.0)
        self._frame_index = 0
        self._last: _Clean | None = None

    @property
    def focused(self) -> str | None:
        """The id of the object presented in the focus area, if any."""
        return self._focused

    @property
    def lighting(self) -> Lighting:
        """The current lighting."""
        return self._lighting

    def pose(self, object_id: str) -> Pose | None:
        """Where an object is now (None when it is off the table and not shown)."""
        self.scene.object(object_id)
        return self._poses[object_id]

    def show(self, object_id: str | None) -> None:
        """Present an object in the focus area; the one presented before returns to its place.

        ``show(None)`` ends the presentation.
        """
        if self._focused is not None:
            self._poses[self._focused] = self._homes[self._focused]
            self._focused = None
        if object_id is None:
            return
        self.scene.object(object_id)
        current = self._poses[object_id]
        yaw = current.yaw if current is not None else 0.0
        self._poses[object_id] = Pose(self.scene.focus, yaw=yaw)
        self._focused = object_id

    def hold(self, hand_id: str | None) -> None:
        """Let a hand (an object of shape ``hand``) hold whatever is presented: it grips the
        object's lowest front edge and moves with it (``hold(None)``: no hand).

        Raises:
            SceneError: The object is not a hand.
        """
        if hand_id is not None and self.scene.object(hand_id).shape != "hand":
            raise SceneError(f"{hand_id!r} is not a hand", path=self.scene.source)
        self._hand = hand_id

    @property
    def hand(self) -> str | None:
        """The hand that holds presented objects, if any."""
        return self._hand

    def place(self, object_id: str, x: float, y: float, yaw: float | None = None) -> None:
        """Put an object on the table at (x, y), standing upright; that becomes its place."""
        scene_object = self.scene.object(object_id)
        (x_low, x_high), (y_low, y_high) = self.scene.table.x, self.scene.table.y
        if not (x_low <= x <= x_high and y_low <= y <= y_high):
            raise SceneError(
                f"cannot place {object_id!r} at ({x}, {y}): not on the table"
                f" {self.scene.table.x} x {self.scene.table.y}",
                path=self.scene.source,
            )
        current = self._poses[object_id]
        keep_yaw = current.yaw if current else 0.0
        pose = scene_object.resting_pose(TablePlace(x, y, keep_yaw if yaw is None else yaw))
        self._set_home(object_id, pose)

    def move(self, object_id: str, dx: float, dy: float, dz: float = 0.0) -> None:
        """Shift an object (on the table or in focus) by (dx, dy, dz) metres."""
        pose = self._present_pose(object_id)
        x, y, z = pose.position
        self._update(object_id, replace(pose, position=(x + dx, y + dy, z + dz)))

    def rotate(self, object_id: str, degrees: float) -> None:
        """Turn an object about its vertical axis, so that another side faces the camera."""
        pose = self._present_pose(object_id)
        self._update(object_id, replace(pose, yaw=pose.yaw + degrees))

    def remove(self, object_id: str) -> None:
        """Take an object off the table (and out of focus)."""
        self.scene.object(object_id)
        if self._focused == object_id:
            self._focused = None
        self._set_home(object_id, None)

    def relight(
        self,
        intensity: float | None = None,
        direction: tuple[float, float, float] | None = None,
        ambient: float | None = None,
        temperature: float | None = None,
    ) -> None:
        """Change the directional light's intensity or direction, the ambient light, or the
        light's colour temperature (Kelvin)."""
        if direction is not None and not any(direction):
            raise SceneError("a light direction cannot be zero", path=self.scene.source)
        if temperature is not None and not RANGE[0] <= temperature <= RANGE[1]:
            message = f"a light's colour temperature must be {RANGE[0]:g}-{RANGE[1]:g} K"
            raise SceneError(message, path=self.scene.source)
        self._lighting = replace(
            self._lighting,
            ambient=self._lighting.ambient if ambient is None else ambient,
            intensity=self._lighting.intensity if intensity is None else intensity,
            direction=self._lighting.direction if direction is None else direction,
            temperature=self._lighting.temperature if temperature is None else temperature,
        )

    def jitter(self, position: float = 0.005, degrees: float = 4.0) -> None:
        """Wobble the presented object by seeded noise each frame (``jitter(0, 0)`` stops it).

        Args:
            position: Standard deviation of the offset in metres, per axis.
            degrees: Standard deviation of each rotation angle.
        """
        self._jitter = (position, degrees)

    def read(self) -> RGBDFrame:
        """Render the next frame with Kinect-like noise and ground truth."""
        self._require_open()
        index = self._frame_index
        self._frame_index += 1
        poses = {key: pose for key, pose in self._poses.items() if pose is not None}
        if self._focused is not None and any(self._jitter):
            poses[self._focused] = self._jittered(poses[self._focused], index)
        if self._focused is not None and self._hand is not None:
            poses[self._hand] = self._hand_pose(self._focused, poses[self._focused])
        clean = self._clean(poses)
        rng = np.random.default_rng([self.scene.seed, _NOISE_STREAM, index])
        depth = self._sensor.depth(clean.rendering.depth, rng)
        rgb = self._sensor.colour(clean.rendering.rgb, rng, index, clean.moving)
        k = self.scene.camera.intrinsics
        timestamp = index / self.scene.camera.fps
        truth = clean.truth | {"poses": poses, "centres": clean.centres}
        return RGBDFrame(rgb, depth, k, timestamp, truth)

    def _clean(self, poses: dict[str, Pose]) -> _Clean:
        """The clean rendering of the objects at ``poses`` in the current light, with what it
        shows; the last one again while nothing changed (a still scene is cast once: the
        sensor's noise is drawn for every frame all the same)."""
        key = (poses, self._lighting, self._focused, self._hand)
        if self._last is None or self._last.key != key:
            rendering = self._renderer.render(poses, self._lighting)
            for array in (rendering.rgb, rendering.depth, rendering.labels):
                array.flags.writeable = False  # shared by the frames of a still scene
            centres = {key: self._renderer.camera_point(p.position) for key, p in poses.items()}
            truth = self._ground_truth(rendering)
            self._last = _Clean(key, rendering, self._moving(rendering), truth, centres)
        return self._last

    def _jittered(self, pose: Pose, index: int) -> Pose:
        rng = np.random.default_rng([self.scene.seed, _JITTER_STREAM, index])
        shift = rng.normal(0.0, self._jitter[0], 3)
        yaw, pitch, roll = rng.normal(0.0, self._jitter[1], 3)
        x, y, z = (float(a + b) for a, b in zip(pose.position, shift, strict=True))
        return Pose((x, y, z), pose.yaw + yaw, pose.pitch + pitch, pose.roll + roll)

    def _hand_pose(self, object_id: str, pose: Pose) -> Pose:
        """Where the hand is when it holds the object at ``pose``: its fingers across the
        object's front (towards the camera), its palm under the object."""
        assert self._hand is not None
        held, hand = self.scene.object(object_id), self.scene.object(self._hand)
        hx, hy, hz = (v / 2 for v in held.size)
        turn = np.radians(pose.yaw)
        sin, cos = abs(np.sin(turn)), abs(np.cos(turn))
        if held.shape == "box":
            front = hx * sin + hy * cos
        else:
            front = float(np.hypot(hx * sin, hy * cos))
        x, y, z = pose.position
        contact = np.array([x, y - front, z - hz])
        offset = np.asarray(HAND_CONTACT) * np.asarray(hand.size) / 2
        hand_x, hand_y, hand_z = (float(v) for v in contact - offset)
        return Pose((hand_x, hand_y, hand_z))

    def _moving(self, rendering: Rendering) -> NDArray[np.bool_] | None:
        """The pixels of the presented object and the hand holding it."""
        if self._focused is None:
            return None
        ids = [o.id for o in self.scene.objects]
        moving = np.asarray(rendering.labels == ids.index(self._focused) + 1)
        if self._hand is not None:
            moving |= rendering.labels == ids.index(self._hand) + 1
        return moving

    def _ground_truth(self, rendering: Rendering) -> dict[str, object]:
        """What the rendering shows (its arrays read-only: the frames of a still scene share
        them); the poses and centres are each frame's."""
        ids = tuple(o.id for o in self.scene.objects)
        counts = np.bincount(rendering.labels.ravel(), minlength=len(ids) + 1)
        visible = tuple(ids[label - 1] for label in np.flatnonzero(counts[1:]) + 1)
        masks = {object_id: rendering.labels == ids.index(object_id) + 1 for object_id in visible}
        transform = camera_to_world(self.scene.camera)
        for array in (*masks.values(), transform):
            array.flags.writeable = False
        return {
            "ids": visible,
            "labels": rendering.labels,
            "label_ids": ids,
            "masks": masks,
            "categories": {o.id: o.category for o in self.scene.objects},
            "focus": self._focused,
            "camera_to_world": transform,
        }

    def _present_pose(self, object_id: str) -> Pose:
        self.scene.object(object_id)
        pose = self._poses[object_id]
        if pose is None:
            raise SceneError(
                f"{object_id!r} is not in the scene: place or show it first", path=self.scene.source
            )
        return pose

    def _update(self, object_id: str, pose: Pose) -> None:
        self._poses[object_id] = pose
        if self._focused != object_id:
            self._homes[object_id] = pose

    def _set_home(self, object_id: str, pose: Pose | None) -> None:
        if self._focused == object_id:
            self._focused = None
        self._homes[object_id] = pose
        self._poses[object_id] = pose


@dataclass(frozen=True, eq=False)
class _Clean:
    """A clean rendering and what it shows, for the frames of a still scene."""

    key: tuple[object, ...]
    rendering: Rendering
    moving: NDArray[np.bool_] | None
    truth: dict[str, object]
    centres: dict[str, tuple[float, float, float]]


def backend_from_spec(spec: BackendSpec, base_dir: Path | None) -> SyntheticBackend:
    """``synthetic:SCENE[?seed=N]``: SCENE is a scene file or a bundled scene's name."""
    spec.check_options({"seed"})
    if not spec.target:
        bundled = ", ".join(bundled_scenes())
        raise SceneError(f"backend spec {spec.text!r} names no scene; bundled scenes: {bundled}")
    seed = spec.integer("seed")
    if spec.target in bundled_scenes() and not resolve_path(spec.target, base_dir).exists():
        return SyntheticBackend(spec.target, seed)
    return SyntheticBackend(resolve_path(spec.target, base_dir), seed)
