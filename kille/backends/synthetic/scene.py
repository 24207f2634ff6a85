"""Synthetic table-top scenes: what the YAML scene files describe (format in docs/scenes.md).

World coordinates: metres, x to the right, y away from the camera, z up; the table top is the plane
z = 0. A scene is immutable; the synthetic backend keeps where objects are now.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path

from kille.colour_temperature import NEUTRAL
from kille.errors import SceneError
from kille.frame import Intrinsics

SHAPES = ("box", "cylinder", "sphere", "ellipsoid", "hand")
"""The shapes an object can have."""

Vector = tuple[float, float, float]
Colour = tuple[int, int, int]


@dataclass(frozen=True)
class Camera:
    """The pinhole camera: where it is, where it looks, and its image."""

    position: Vector = (0.0, 0.0, 0.40)
    look_at: Vector = (0.0, 1.2, 0.0)
    width: int = 640
    height: int = 480
    intrinsics: Intrinsics = Intrinsics()
    fps: float = 30.0


@dataclass(frozen=True)
class Sensor:
    """The Kinect-like depth and colour sensor model.

    Attributes:
        min_range: Nothing nearer than this (metres) has a depth reading.
        max_range: Nothing farther than this has a depth reading.
        depth_noise: Standard deviation of depth noise is ``depth_noise * z**2`` (metres).
        quantise: Round depth to the Kinect's disparity steps (about 3 mm at 1 m).
        border: Pixels without depth at the left, top, right and bottom edges.
        hole_rate: Fraction of pixels that start a small random hole in the depth image.
        edge_dropout: Probability that a pixel at a depth jump (> 3 cm) has no reading.
        colour_noise: Standard deviation of the colour noise in grey levels.
        depth_shadows: Kinect v1 projector shadows: background just left of a nearer surface,
            which the projector (``baseline`` metres to the camera's right) cannot light, has no
            reading.
        baseline: Projector-to-camera distance for ``depth_shadows`` (metres).
        edge_holes: Depth-edge dropouts (``edge_dropout``) widened to a band this many pixels
            on each side of a jump.
        exposure: Auto-exposure: the image gain is ``exp(N(0, exposure))``, drawn anew every
            :data:`ADAPT_FRAMES` frames, as the camera re-adapts.
        white_balance: Auto white balance: each channel's gain is ``exp(N(0, white_balance))``,
            drawn with the exposure.
        motion_blur: The held (presented) object moves during the exposure: its image is smeared
            along a random direction over up to this many pixels per frame.
    """

    min_range: float = 0.7
    max_range: float = 3.5
    depth_noise: float = 0.0014
    quantise: bool = True
    border: tuple[int, int, int, int] = (8, 0, 0, 0)
    hole_rate: float = 0.0005
    edge_dropout: float = 0.5
    colour_noise: float = 2.0
    depth_shadows: bool = False
    baseline: float = 0.075
    edge_holes: int = 0
    exposure: float = 0.0
    white_balance: float = 0.0
    motion_blur: float = 0.0


ADAPT_FRAMES = 15
"""Frames between the sensor's auto-exposure and white-balance adjustments (half a second)."""


@dataclass(frozen=True)
class Lighting:
    """Ambient plus one directional light; ``direction`` points towards the light.

    Attributes:
        specular: Strength of specular highlights (Blinn-Phong, white, 0: matte surfaces).
        shininess: Blinn-Phong exponent of the highlights (higher: smaller, sharper).
        shadows: How much of the directional light objects take from the table and floor beneath
            them (0: no cast shadows, 1: only ambient light in the shadow).
        temperature: Colour temperature of the light in Kelvin (6500: white; 2700: a warm
            bulb, 10000: an overcast sky), see :mod:`kille.colour_temperature`.
    """

    ambient: float = 0.4
    intensity: float = 0.7
    direction: Vector = (0.3, -0.6, 1.0)
    specular: float = 0.0
    shininess: float = 40.0
    shadows: float = 0.0
    temperature: float = NEUTRAL


@dataclass(frozen=True)
class Texture:
    """A surface texture: procedural (a style, i.e. family, an optional palette and a seed, i.e.
    instance) or, with style ``photo``, a square crop of a real photograph (``image``, a source
    of :mod:`kille.backends.synthetic.photos`; ``crop``: left, top, size as fractions)."""

    style: str = "plain"
    seed: int = 0
    palette: tuple[Colour, ...] = ()
    image: str = ""
    crop: tuple[float, float, float] = (0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Table:
    """The table top: a rectangle on z = 0."""

    x: tuple[float, float] = (-0.6, 0.6)
    y: tuple[float, float] = (1.1, 1.9)
    colour: Colour = (150, 112, 78)
    texture: Texture = Texture(style="wood", seed=1)


@dataclass(frozen=True)
class Room:
    """The floor (z of its plane) and the back wall (y of its plane) behind the table."""

    floor: float = -0.75
    wall: float = 3.0
    floor_colour: Colour = (110, 110, 118)
    wall_colour: Colour = (205, 200, 190)


@dataclass(frozen=True)
class Pose:
    """Where an object is: its centre in world coordinates and its rotation in degrees."""

    position: Vector
    yaw: float = 0.0
    pitch: float = 0.0
    roll: float = 0.0


@dataclass(frozen=True)
class TablePlace:
    """Where an object rests on the table: x, y of its centre and its yaw in degrees."""

    x: float
    y: float
    yaw: float = 0.0


@dataclass(frozen=True)
class SceneObject:
    """One object of the scene.

    Attributes:
        id: Unique id (``cup-1``).
        category: What it is (``cup``); the label perception should learn.
        shape: One of :data:`SHAPES`.
        size: Full extents along its own x, y, z in metres (z up when it rests on the table).
        colour: Base colour.
        texture: Procedural texture.
        place: Where it rests on the table; None when it is off the table until shown.
    """

    id: str
    category: str
    shape: str
    size: Vector
    colour: Colour
    texture: Texture = Texture()
    place: TablePlace | None = None

    def resting_pose(self, place: TablePlace) -> Pose:
        """The pose of the object standing on the table at ``place``."""
        return Pose((place.x, place.y, self.size[2] / 2), yaw=place.yaw)


@dataclass(frozen=True)
class Scene:
    """A whole synthetic scene as read from a scene file."""

    objects: tuple[SceneObject, ...]
    camera: Camera = Camera()
    sensor: Sensor = Sensor()
    lighting: Lighting = Lighting()
    table: Table = Table()
    room: Room = Room()
    focus: Vector = (0.0, 0.82, 0.15)
    seed: int = 0
    source: str = field(default="<scene>", compare=False)

    def object(self, object_id: str) -> SceneObject:
        """The object with this id.

        Raises:
            SceneError: No object has this id.
        """
        for item in self.objects:
            if item.id == object_id:
                return item
        known = ", ".join(item.id for item in self.objects)
        raise SceneError(
            f"no object {object_id!r} in the scene (objects: {known})", path=self.source
        )

    def with_seed(self, seed: int) -> Scene:
        """The same scene with another seed for noise and jitter."""
        return replace(self, seed=seed)


def bundled_scenes() -> tuple[str, ...]:
    """Names of the scenes shipped with kille (``synthetic:NAME``)."""
    folder = resources.files("kille.backends") / "scenes"
    return tuple(sorted(item.name[:-5] for item in folder.iterdir() if item.name.endswith(".yaml")))


def bundled_scene_path(name: str) -> Path:
    """The file of a bundled scene."""
    return Path(str(resources.files("kille.backends") / "scenes" / f"{name}.yaml"))
