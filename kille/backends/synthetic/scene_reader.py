"""Reading scene files (YAML, format in docs/scenes.md) into :class:`~.scene.Scene` values."""

from __future__ import annotations

from pathlib import Path

from kille.backends.synthetic.photos import photo_path, photo_texture
from kille.backends.synthetic.scene import (
    SHAPES,
    Camera,
    Lighting,
    Room,
    Scene,
    SceneObject,
    Sensor,
    Table,
    TablePlace,
    Texture,
    bundled_scene_path,
    bundled_scenes,
)
from kille.backends.synthetic.textures import PHOTO, STYLES
from kille.backends.synthetic.yaml_nodes import NodeReader
from kille.colour_temperature import RANGE
from kille.errors import SceneError
from kille.frame import Intrinsics

_TOP = {"version", "seed", "camera", "sensor", "lights", "table", "room", "focus", "objects"}
SCENE_VERSION = 1
"""The scene format version this reader understands."""


def load_scene(path: str | Path) -> Scene:
    """Read a scene file, or a bundled scene given by name (``tabletop``).

    Raises:
        SceneError: The file is missing or invalid; the message names the file, line and key.
    """
    file = Path(path)
    if not file.suffix and not file.exists() and str(path) in bundled_scenes():
        file = bundled_scene_path(str(path))
    try:
        text = file.read_text(encoding="utf-8")
    except OSError as error:
        bundled = ", ".join(bundled_scenes())
        raise SceneError(
            f"cannot read scene file: {error.strerror} (bundled scenes: {bundled})", path=file
        ) from None
    return parse_scene(text, file)


def parse_scene(text: str, path: str | Path = "<scene>") -> Scene:
    """Read a scene from YAML text; ``path`` names it in errors."""
    root = NodeReader.from_text(text, path)
    entries = root.mapping(_TOP, frozenset({"objects"}))
    if "version" in entries and entries["version"].integer() != SCENE_VERSION:
        raise entries["version"].error(f"unknown scene version (this kille reads {SCENE_VERSION})")
    defaults = Scene(objects=())
    scene = Scene(
        objects=_objects(entries["objects"]),
        camera=_camera(entries["camera"]) if "camera" in entries else defaults.camera,
        sensor=_sensor(entries["sensor"]) if "sensor" in entries else defaults.sensor,
        lighting=_lighting(entries["lights"]) if "lights" in entries else defaults.lighting,
        table=_table(entries["table"]) if "table" in entries else defaults.table,
        room=_room(entries["room"]) if "room" in entries else defaults.room,
        focus=_focus(entries["focus"]) if "focus" in entries else defaults.focus,
        seed=entries["seed"].integer() if "seed" in entries else 0,
        source=str(path),
    )
    _check_places(scene, entries["objects"])
    return scene


def _camera(node: NodeReader) -> Camera:
    entries = node.mapping({"position", "look_at", "width", "height", "intrinsics", "fps"})
    default = Camera()
    camera = Camera(
        position=_vec3(entries["position"]) if "position" in entries else default.position,
        look_at=_vec3(entries["look_at"]) if "look_at" in entries else default.look_at,
        width=entries["width"].integer(16, 4096) if "width" in entries else default.width,
        height=entries["height"].integer(16, 4096) if "height" in entries else default.height,
        intrinsics=_intrinsics(entries["intrinsics"]) if "intrinsics" in entries else Intrinsics(),
        fps=entries["fps"].number(0.1, 1000) if "fps" in entries else default.fps,
    )
    if camera.position == camera.look_at:
        raise node.error("position and look_at must differ")
    return camera


def _intrinsics(node: NodeReader) -> Intrinsics:
    entries = node.mapping({"fx", "fy", "cx", "cy"}, frozenset({"fx", "fy", "cx", "cy"}))
    fx, fy = entries["fx"].number(1, 1e5), entries["fy"].number(1, 1e5)
    return Intrinsics(fx, fy, entries["cx"].number(), entries["cy"].number())


def _sensor(node: NodeReader) -> Sensor:
    names = {
        "min_range", "max_range", "depth_noise", "quantise", "border", "hole_rate",
        "edge_dropout", "colour_noise", "depth_shadows", "baseline", "edge_holes", "exposure",
        "white_balance", "motion_blur",
    }  # fmt: skip
    entries = node.mapping(names)
    default = Sensor()

    def number(key: str, value: float, high: float) -> float:
        return entries[key].number(0, high) if key in entries else value

    border = default.border
    if "border" in entries:
        left, top, right, bottom = (round(v) for v in entries["border"].vector(4, 0, 1000))
        border = (left, top, right, bottom)
    sensor = Sensor(
        min_range=number("min_range", default.min_range, 100),
        max_range=number("max_range", default.max_range, 100),
        depth_noise=number("depth_noise", default.depth_noise, 1),
        quantise=entries["quantise"].boolean() if "quantise" in entries else default.quantise,
        border=border,
        hole_rate=number("hole_rate", default.hole_rate, 1),
        edge_dropout=number("edge_dropout", default.edge_dropout, 1),
        colour_noise=number("colour_noise", default.colour_noise, 100),
        depth_shadows=entries["depth_shadows"].boolean()
        if "depth_shadows" in entries
        else default.depth_shadows,
        baseline=number("baseline", default.baseline, 1),
        edge_holes=round(number("edge_holes", default.edge_holes, 50)),
        exposure=number("exposure", default.exposure, 2),
        white_balance=number("white_balance", default.white_balance, 1),
        motion_blur=number("motion_blur", default.motion_blur, 100),
    )
    if sensor.max_range <= sensor.min_range:
        raise node.error("max_range must be greater than min_range")
    return sensor


def _lighting(node: NodeReader) -> Lighting:
    entries = node.mapping(
        {"ambient", "intensity", "direction", "specular", "shininess", "shadows", "temperature"}
    )
    default = Lighting()

    def number(key: str, value: float, low: float, high: float) -> float:
        return entries[key].number(low, high) if key in entries else value

    return Lighting(
        ambient=number("ambient", default.ambient, 0, 4),
        intensity=number("intensity", default.intensity, 0, 4),
        direction=_direction(entries["direction"]) if "direction" in entries else default.direction,
        specular=number("specular", default.specular, 0, 4),
        shininess=number("shininess", default.shininess, 1, 1000),
        shadows=number("shadows", default.shadows, 0, 1),
        temperature=number("temperature", default.temperature, *RANGE),
    )


def _table(node: NodeReader) -> Table:
    entries = node.mapping({"x", "y", "colour", "texture"})
    default = Table()
    colour = entries["colour"].colour() if "colour" in entries else default.colour
    return Table(
        x=_interval(entries["x"]) if "x" in entries else default.x,
        y=_interval(entries["y"]) if "y" in entries else default.y,
        colour=colour,
        texture=_texture(entries["texture"]) if "texture" in entries else default.texture,
    )


def _room(node: NodeReader) -> Room:
    entries = node.mapping({"floor", "wall", "floor_colour", "wall_colour"})
    default = Room()
    return Room(
        floor=entries["floor"].number(-100, 0) if "floor" in entries else default.floor,
        wall=entries["wall"].number(0, 100) if "wall" in entries else default.wall,
        floor_colour=entries["floor_colour"].colour()
        if "floor_colour" in entries
        else default.floor_colour,
        wall_colour=entries["wall_colour"].colour()
        if "wall_colour" in entries
        else default.wall_colour,
    )


def _focus(node: NodeReader) -> tuple[float, float, float]:
    entries = node.mapping({"position"}, frozenset({"position"}))
    return _vec3(entries["position"])


def _objects(node: NodeReader) -> tuple[SceneObject, ...]:
    objects: list[SceneObject] = []
    seen: set[str] = set()
    for item in node.sequence():
        scene_object = _object(item)
        if scene_object.id in seen:
            raise item.error(f"object id {scene_object.id!r} is used twice")
        seen.add(scene_object.id)
        objects.append(scene_object)
    return tuple(objects)


def _object(node: NodeReader) -> SceneObject:
    required = frozenset({"id", "category", "shape", "size", "colour"})
    entries = node.mapping(set(required) | {"texture", "place"}, required)
    shape = entries["shape"].string()
    if shape not in SHAPES:
        raise entries["shape"].error(f"unknown shape {shape!r} (known: {', '.join(SHAPES)})")
    size = entries["size"].vector(3, 0.005, 3.0)
    if shape == "sphere" and len(set(size)) != 1:
        raise entries["size"].error("a sphere has three equal extents (use ellipsoid otherwise)")
    return SceneObject(
        id=entries["id"].string(),
        category=entries["category"].string(),
        shape=shape,
        size=(size[0], size[1], size[2]),
        colour=entries["colour"].colour(),
        texture=_texture(entries["texture"]) if "texture" in entries else Texture(),
        place=_place(entries["place"]) if "place" in entries else None,
    )


def _place(node: NodeReader) -> TablePlace:
    entries = node.mapping({"x", "y", "yaw"}, frozenset({"x", "y"}))
    yaw = entries["yaw"].number(-3600, 3600) if "yaw" in entries else 0.0
    return TablePlace(entries["x"].number(), entries["y"].number(), yaw)


def _texture(node: NodeReader) -> Texture:
    entries = node.mapping({"style", "seed", "palette", "image", "crop"}, frozenset({"style"}))
    style = entries["style"].string()
    if style == PHOTO:
        return _photo(entries, node)
    if style not in STYLES:
        known = ", ".join([*STYLES, PHOTO])
        raise entries["style"].error(f"unknown texture style {style!r} (known: {known})")
    for key in ("image", "crop"):
        if key in entries:
            raise entries[key].error(f"{key} is for photo textures (style: {PHOTO})")
    palette = (
        tuple(item.colour() for item in entries["palette"].sequence())
        if "palette" in entries
        else ()
    )
    seed = entries["seed"].integer() if "seed" in entries else 0
    return Texture(style=style, seed=seed, palette=palette)


def _photo(entries: dict[str, NodeReader], node: NodeReader) -> Texture:
    if "image" not in entries:
        raise node.error("a photo texture needs an image (e.g. image: skimage:coffee)")
    for key in ("seed", "palette"):
        if key in entries:
            raise entries[key].error(f"{key} is for procedural textures, not photos")
    left, top, size = entries["crop"].vector(3, 0, 1) if "crop" in entries else (0.0, 0.0, 1.0)
    image = entries["image"].string()
    try:
        photo_path(image)
    except SceneError as error:
        raise entries["image"].error(error.message) from None
    try:
        photo_texture(image, (left, top, size), (128, 128, 128), 16)
    except SceneError as error:
        raise entries["crop" if "crop" in entries else "image"].error(error.message) from None
    return Texture(style=PHOTO, image=image, crop=(left, top, size))


def _check_places(scene: Scene, objects_node: NodeReader) -> None:
    for item, scene_object in zip(objects_node.sequence(), scene.objects, strict=True):
        place = scene_object.place
        if place is None:
            continue
        (x_low, x_high), (y_low, y_high) = scene.table.x, scene.table.y
        if not (x_low <= place.x <= x_high and y_low <= place.y <= y_high):
            table = f"{scene.table.x} x {scene.table.y}"
            raise item.error(f"place ({place.x}, {place.y}) is not on the table {table}")


def _vec3(node: NodeReader) -> tuple[float, float, float]:
    x, y, z = node.vector(3)
    return (x, y, z)


def _direction(node: NodeReader) -> tuple[float, float, float]:
    direction = _vec3(node)
    if not any(direction):
        raise node.error("a light direction cannot be zero")
    return direction


def _interval(node: NodeReader) -> tuple[float, float]:
    low, high = node.vector(2)
    if high <= low:
        raise node.error("expected [low, high] with low < high")
    return (low, high)
