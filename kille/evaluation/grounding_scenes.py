"""Seeded table-top scenes for the grounding benchmark, with what their author meant.

A generated scene is a document in kille's scene format (docs/scenes.md) plus, for every object,
the facts its author gave it: the colour *name* it was painted with (the RGB values are that
colour under neutral light, jittered a little), whether it is meant tall, short, big or small,
and its place and footprint on the table. The benchmark's expected answers come from these facts
and the scene geometry, never from kille's perception.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from kille.backends.synthetic.textures import make_texture

COLOURS: dict[str, tuple[int, int, int]] = {
    "red": (200, 35, 35),
    "green": (45, 150, 60),
    "blue": (40, 70, 175),
    "yellow": (232, 205, 50),
    "orange": (235, 125, 30),
    "purple": (125, 55, 150),
    "pink": (235, 140, 175),
    "brown": (120, 80, 45),
    "white": (238, 238, 232),
    "grey": (128, 128, 128),
    "black": (32, 32, 34),
}
"""The authors' named colours (sRGB under neutral light)."""

TEXTURES = ("plain", "plain", "label", "print", "speckle")
"""Texture styles objects get (plain twice as often: many objects are one colour)."""

BODIES = {
    # kind: (width range, height range); depth follows the width
    "small": ((0.04, 0.07), (0.04, 0.07)),
    "tall": ((0.05, 0.075), (0.17, 0.25)),
    "big": ((0.20, 0.27), (0.06, 0.10)),
}
"""Body kinds: a small short object, a tall thin one, a big flat one (extents in metres)."""

TABLE_X = (-0.5, 0.5)
TABLE_Y = (1.2, 1.8)
"""Where objects stand (within the default table, all of it in view)."""
TEMPERATURES = (2700.0, 8000.0)
"""Colour temperatures of the light (Kelvin): from a warm bulb to a cool overcast day."""
GAP = 0.025
"""Least clearance between two objects' footprints (metres)."""


@dataclass(frozen=True)
class SceneObject:
    """One object as its author meant it.

    Attributes:
        id: The scene id.
        colour: The colour name it was painted with.
        colour_share: Fraction of its surface texture in that colour (a label or print covers
            the rest); below :data:`DOMINANT` its colour is not one name.
        body: ``small``, ``tall`` or ``big``.
        shape: The scene shape.
        size: Full extents (x, y, z) in metres.
        x: Centre across the table (metres, right positive).
        y: Centre away from the camera.
        yaw: Degrees about the vertical.
        texture: The texture style.
    """

    id: str
    colour: str
    colour_share: float
    body: str
    shape: str
    size: tuple[float, float, float]
    x: float
    y: float
    yaw: float
    texture: str

    @property
    def radius(self) -> float:
        """Radius of the footprint's bounding circle."""
        return 0.5 * math.hypot(self.size[0], self.size[1])

    @property
    def height(self) -> float:
        """Height above the table (metres)."""
        return self.size[2]

    @property
    def diagonal(self) -> float:
        """Diagonal of its extents (metres)."""
        return float(np.linalg.norm(self.size))

    def footprint(self) -> tuple[float, float, float, float]:
        """Axis-aligned footprint on the table: (x min, x max, y min, y max)."""
        half_x, half_y = 0.5 * self.size[0], 0.5 * self.size[1]
        if self.shape == "box":
            angle = math.radians(self.yaw)
            cos, sin = abs(math.cos(angle)), abs(math.sin(angle))
            half_x, half_y = half_x * cos + half_y * sin, half_x * sin + half_y * cos
        return (self.x - half_x, self.x + half_x, self.y - half_y, self.y + half_y)


DOMINANT = 0.6
"""Least share of the surface for an object's colour to be its colour name."""


@dataclass(frozen=True)
class GeneratedScene:
    """A scene document with its objects as their author meant them."""

    name: str
    document: dict[str, Any]
    objects: tuple[SceneObject, ...]
    properties: tuple[str, ...]

    def object(self, object_id: str) -> SceneObject:
        """The object with this id."""
        return next(o for o in self.objects if o.id == object_id)


def generate_scene(seed: int, count: int | None = None, name: str | None = None) -> GeneratedScene:
    """A scene of ``count`` objects (0–20 drawn from the seed when None) on the table.

    Lighting (its strength, direction and colour temperature), table colour and the objects'
    colours, bodies, textures and places all come from the seed; objects stand at least
    :data:`GAP` apart. Some objects are placed deliberately in front of, behind or beside
    another, so that projective relations are tested at their edges.
    """
    rng = np.random.default_rng(seed)
    count = int(rng.integers(0, 21)) if count is None else count
    objects: list[SceneObject] = []
    attempts = 0
    while len(objects) < count and attempts < 400:
        attempts += 1
        candidate = _object(rng, len(objects) + 1, objects)
        if candidate is not None:
            objects.append(candidate)
    dark = bool(rng.random() < 0.3)
    table_colour = [40, 36, 34] if dark else [150, 112, 78]
    lights = {
        "ambient": round(float(rng.uniform(0.25, 0.6)), 3),
        "intensity": round(float(rng.uniform(0.45, 1.0)), 3),
        "direction": [round(float(v), 3) for v in (*rng.uniform(-0.6, 0.6, 2), 1.0)],
        "temperature": light_temperature(rng),
    }
    document = {
        "version": 1,
        "seed": seed,
        "lights": lights,
        "table": {"colour": table_colour, "texture": {"style": "plain" if dark else "wood"}},
        "objects": [_entry(o, index) for index, o in enumerate(objects)],
    }
    properties = _properties(objects, dark, lights)
    return GeneratedScene(name or f"scene-{seed}", document, tuple(objects), properties)


def light_temperature(rng: np.random.Generator) -> float:
    """A light's colour temperature: uniform in mired (10^6 / K) from :data:`TEMPERATURES`."""
    low, high = (1e6 / kelvin for kelvin in TEMPERATURES)
    return round(1e6 / float(rng.uniform(high, low)), -1)


def _object(rng: np.random.Generator, index: int, placed: list[SceneObject]) -> SceneObject | None:
    """A new object at a free place (None when the place drawn is taken)."""
    colour = str(rng.choice(list(COLOURS)))
    body = str(rng.choice(list(BODIES), p=[0.45, 0.35, 0.2]))
    widths, heights = BODIES[body]
    width = float(rng.uniform(*widths))
    depth = width if body != "big" else float(rng.uniform(0.1, 0.16))
    shape = "box" if body == "big" else str(rng.choice(["box", "cylinder", "cylinder", "sphere"]))
    height = float(rng.uniform(*heights))
    if shape == "sphere":
        body, width = "small", min(max(width, height), 0.07)
        depth = height = width
    texture = "plain" if shape == "sphere" else str(rng.choice(TEXTURES))
    x, y = _place(rng, placed)
    yaw = float(rng.uniform(0, 90)) if shape == "box" else 0.0
    share = _colour_share(colour, texture, index)
    size = (round(width, 3), round(depth, 3), round(height, 3))
    candidate = SceneObject(
        f"o{index}", colour, share, body, shape, size, x, y, round(yaw, 1), texture
    )
    fits = _fits(candidate)
    return candidate if fits and all(_clear(candidate, other) for other in placed) else None


def _place(rng: np.random.Generator, placed: list[SceneObject]) -> tuple[float, float]:
    """Anywhere on the table, or (half the time) in front of, behind or beside a placed one."""
    if placed and rng.random() < 0.5:
        anchor = placed[int(rng.integers(len(placed)))]
        angle = float(rng.choice([0.0, 90.0, 180.0, 270.0]) + rng.normal(0.0, 12.0))
        distance = anchor.radius + float(rng.uniform(0.06, 0.2))
        x = anchor.x + distance * math.cos(math.radians(angle))
        y = anchor.y + distance * math.sin(math.radians(angle))
        return round(x, 3), round(y, 3)
    return round(float(rng.uniform(*TABLE_X)), 3), round(float(rng.uniform(*TABLE_Y)), 3)


def _fits(candidate: SceneObject) -> bool:
    x0, x1, y0, y1 = candidate.footprint()
    return TABLE_X[0] - 0.05 <= x0 and x1 <= TABLE_X[1] + 0.05 and 1.15 <= y0 and y1 <= 1.85


def _clear(a: SceneObject, b: SceneObject) -> bool:
    ax0, ax1, ay0, ay1 = a.footprint()
    bx0, bx1, by0, by1 = b.footprint()
    apart_x = max(bx0 - ax1, ax0 - bx1)
    apart_y = max(by0 - ay1, ay0 - by1)
    return max(apart_x, apart_y) >= GAP


def _palette(colour: str, texture: str) -> list[list[int]]:
    """The motif colours: mostly the base, with another named colour and white or black."""
    others = [c for c in COLOURS if c != colour]
    second = COLOURS[others[(len(colour) * 7 + len(texture)) % len(others)]]
    ink = [25, 25, 28] if colour in ("white", "yellow", "pink") else [240, 240, 235]
    return [list(COLOURS[colour])] * 3 + [list(second), ink]


def _colour_share(colour: str, texture: str, seed: int) -> float:
    """Fraction of the texture's texels nearest to the base colour among its palette."""
    if texture == "plain":
        return 1.0
    colours = tuple((int(r), int(g), int(b)) for r, g, b in _palette(colour, texture))
    image = make_texture(texture, COLOURS[colour], seed, colours)
    palette = np.asarray(colours[2:], dtype=np.float32)
    texels = image.reshape(-1, 3).astype(np.float32)
    nearest = np.argmin(((texels[:, None, :] - palette[None]) ** 2).sum(axis=2), axis=1)
    return round(float(np.mean(nearest == 0)), 3)


def _entry(item: SceneObject, index: int) -> dict[str, Any]:
    texture: dict[str, Any] = {"style": item.texture, "seed": index + 1}
    if item.texture != "plain":
        texture["palette"] = _palette(item.colour, item.texture)
    return {
        "id": item.id,
        "category": "thing",
        "shape": item.shape,
        "size": list(item.size),
        "colour": list(COLOURS[item.colour]),
        "texture": texture,
        "place": {"x": item.x, "y": item.y, "yaw": item.yaw},
    }


def _properties(objects: list[SceneObject], dark: bool, lights: dict[str, Any]) -> tuple[str, ...]:
    """The scene's properties the report breaks accuracy down by."""
    count = len(objects)
    size = "empty" if count == 0 else "1-5" if count <= 5 else "6-12" if count <= 12 else "13-20"
    found = [f"objects {size}", "dark table" if dark else "wooden table"]
    light = float(lights["ambient"]) + float(lights["intensity"])
    found.append("dim light" if light < 0.9 else "bright light" if light > 1.3 else "medium light")
    kelvin = float(lights["temperature"])
    warmth = "warm" if kelvin < 4500 else "cool" if kelvin > 7500 else "white"
    found.append(f"{warmth} light")
    colours = [o.colour for o in objects]
    if len(colours) != len(set(colours)):
        found.append("repeated colours")
    if any(o.texture != "plain" for o in objects):
        found.append("printed or banded objects")
    if any(o.body == "tall" for o in objects) and any(o.body != "tall" for o in objects):
        found.append("tall and short")
    return tuple(found)
