"""Procedural, seeded surface textures in category families.

A texture is a square image of :data:`TEXTURE_SIZE` texels, one texel per millimetre of surface,
that wraps around. A *style* is a family (the shared look of one category: background kind, motif
kinds, sizes and density); the seed makes one instance (where the motifs fall, which palette colour
each takes, which letters a label shows). The same style, palette and seed always give the same
texture.
"""

from __future__ import annotations

import string
import zlib
from dataclasses import dataclass, replace

import cv2
import numpy as np
from numpy.typing import NDArray

TEXTURE_SIZE = 512
"""Texels along each side of a texture."""
TEXEL = 0.001
"""Metres of surface per texel."""
PHOTO = "photo"
"""The texture style of real photographs (:mod:`kille.backends.synthetic.photos`)."""

Colour = tuple[int, int, int]
Image = NDArray[np.uint8]


@dataclass(frozen=True)
class Layer:
    """Motifs drawn over the background.

    Attributes:
        motif: dot, ring, stroke, vstroke, glyph, flower, block, text or line.
        count: How many motifs (per texture, i.e. per 0.26 m² of surface).
        size: Range of motif sizes in texels (millimetres).
    """

    motif: str
    count: int
    size: tuple[int, int]


@dataclass(frozen=True)
class TextureStyle:
    """A texture family: a background kind and motif layers.

    Attributes:
        background: flat, noise, grain, gradient or checks.
        layers: Motif layers, drawn in order.
        shared: Fraction of each layer's motifs that every instance of the family has in the same
            place (drawn from the style's own seed); the rest come from the instance seed.
    """

    background: str
    layers: tuple[Layer, ...] = ()
    shared: float = 0.7


STYLES: dict[str, TextureStyle] = {
    "plain": TextureStyle("flat"),
    "wood": TextureStyle("grain", (Layer("stroke", 300, (8, 30)),)),
    "speckle": TextureStyle("noise", (Layer("flower", 900, (4, 7)), Layer("dot", 1500, (1, 3)))),
    "streaks": TextureStyle(
        "noise",
        (Layer("vstroke", 1200, (12, 40)), Layer("dot", 1500, (2, 5)), Layer("glyph", 600, (4, 8))),
    ),
    "fur": TextureStyle("noise", (Layer("stroke", 9000, (3, 8)), Layer("dot", 800, (1, 3)))),
    "print": TextureStyle(
        "gradient",
        (Layer("block", 60, (15, 50)), Layer("text", 200, (12, 22)), Layer("glyph", 900, (3, 7))),
    ),
    "fabric": TextureStyle("checks", (Layer("glyph", 1500, (5, 12)), Layer("ring", 700, (3, 6)))),
    "livery": TextureStyle(
        "flat",
        (
            Layer("block", 200, (8, 30)),
            Layer("line", 12, (2, 5)),
            Layer("ring", 1200, (3, 7)),
            Layer("text", 100, (12, 20)),
        ),
    ),
    "pattern": TextureStyle("flat", (Layer("flower", 1500, (5, 9)), Layer("dot", 1800, (1, 2)))),
    "label": TextureStyle(
        "flat",
        (
            Layer("block", 40, (30, 90)),
            Layer("text", 250, (14, 24)),
            Layer("vstroke", 400, (5, 20)),
        ),
    ),
    "skin": TextureStyle("noise", (Layer("dot", 400, (1, 2)), Layer("stroke", 120, (4, 9)))),
    "mesh": TextureStyle(
        "flat",
        (Layer("line", 80, (1, 2)), Layer("ring", 1600, (2, 4)), Layer("stroke", 2500, (3, 7))),
    ),
    "cardboard": TextureStyle(
        "noise",
        (Layer("text", 150, (12, 22)), Layer("block", 30, (15, 50)), Layer("glyph", 1200, (4, 10))),
    ),
}
"""The texture families by name (``texture: {style: NAME}`` in scene files)."""


def default_palette(colour: Colour) -> tuple[Colour, ...]:
    """Palette derived from a base colour: the base, darker, lighter, a contrast and near-black."""
    base = np.array(colour, dtype=np.float64)
    dark = base * 0.45
    light = base + (255.0 - base) * 0.6
    contrast = 255.0 - base * 0.8
    shades = (base, dark, light, contrast, np.full(3, 28.0))
    return tuple(_colour(shade) for shade in shades)


def make_texture(style: str, colour: Colour, seed: int, palette: tuple[Colour, ...] = ()) -> Image:
    """Render a texture image (RGB, TEXTURE_SIZE square) for one object.

    Args:
        style: A key of :data:`STYLES`.
        colour: The object's base colour.
        seed: The instance seed.
        palette: Colours for motifs; derived from ``colour`` when empty.
    """
    family = STYLES[style]
    rng = np.random.default_rng(seed)
    family_rng = np.random.default_rng(zlib.crc32(style.encode()))
    colours = palette or default_palette(colour)
    image = _background(family.background, colour, rng)
    for layer in family.layers:
        shared = round(layer.count * family.shared)
        _draw_layer(image, replace(layer, count=layer.count - shared), colours, rng)
        _draw_layer(image, replace(layer, count=shared), colours, family_rng)
    return np.asarray(cv2.GaussianBlur(image, (3, 3), 0.6), dtype=np.uint8)


def _colour(values: NDArray[np.float64]) -> Colour:
    red, green, blue = (int(round(v)) for v in np.clip(values, 0, 255))
    return (red, green, blue)


def _smooth_noise(rng: np.random.Generator, cells: int) -> NDArray[np.float32]:
    coarse = rng.uniform(-1.0, 1.0, (cells, cells)).astype(np.float32)
    size = (TEXTURE_SIZE, TEXTURE_SIZE)
    return np.asarray(cv2.resize(coarse, size, interpolation=cv2.INTER_CUBIC), dtype=np.float32)


def _background(kind: str, colour: Colour, rng: np.random.Generator) -> Image:
    base = np.array(colour, dtype=np.float32)
    shade: NDArray[np.float32]
    if kind == "noise":
        shade = 1.0 + 0.18 * _smooth_noise(rng, 16) + 0.10 * _smooth_noise(rng, 96)
    elif kind == "grain":
        rows = np.arange(TEXTURE_SIZE, dtype=np.float32)[:, None]
        warp = 14.0 * _smooth_noise(rng, 6)
        shade = 1.0 + 0.16 * np.sin((rows + warp) * 0.35) + 0.08 * _smooth_noise(rng, 64)
    elif kind == "gradient":
        ramp = np.linspace(1.1, 0.75, TEXTURE_SIZE, dtype=np.float32)[:, None]
        shade = np.broadcast_to(ramp, (TEXTURE_SIZE, TEXTURE_SIZE)).astype(np.float32)
    elif kind == "checks":
        cell = int(rng.integers(4, 7))
        grid = (np.indices((TEXTURE_SIZE, TEXTURE_SIZE)) // cell).sum(axis=0) % 2
        shade = 1.0 - 0.22 * grid.astype(np.float32)
    else:
        shade = np.ones((TEXTURE_SIZE, TEXTURE_SIZE), dtype=np.float32)
    result: Image = np.clip(shade[..., None] * base, 0, 255).astype(np.uint8)
    return result


def _draw_layer(
    image: Image, layer: Layer, colours: tuple[Colour, ...], rng: np.random.Generator
) -> None:
    low, high = layer.size
    centres = rng.integers(0, TEXTURE_SIZE, (layer.count, 2)).tolist()
    sizes = rng.integers(low, high + 1, layer.count).tolist()
    picks = rng.integers(1 if len(colours) > 1 else 0, len(colours), layer.count).tolist()
    extras = rng.random((layer.count, _EXTRAS))
    draw = _DRAW[layer.motif]
    for centre, size, pick, extra in zip(centres, sizes, picks, extras, strict=True):
        draw(image, (centre[0], centre[1]), size, colours[pick], extra)


Point = tuple[int, int]
Extra = NDArray[np.float64]
_EXTRAS = 12
"""Uniform random numbers drawn per motif for its own details (angles, letters, corners)."""


def _dot(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    cv2.circle(image, centre, size, colour, -1, cv2.LINE_AA)


def _ring(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    cv2.circle(image, centre, size + 1, colour, 1, cv2.LINE_AA)


def _segment(image: Image, centre: Point, size: int, colour: Colour, angle: float) -> None:
    dx, dy = size * np.cos(angle) / 2, size * np.sin(angle) / 2
    start = (int(centre[0] - dx), int(centre[1] - dy))
    end = (int(centre[0] + dx), int(centre[1] + dy))
    cv2.line(image, start, end, colour, 1 + size // 12, cv2.LINE_AA)


def _stroke(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    _segment(image, centre, size, colour, float(extra[0] * np.pi))


def _vstroke(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    _segment(image, centre, size, colour, float(np.pi / 2 + (extra[0] - 0.5) * 0.3))


def _glyph(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    corners = 3 + int(extra[0] * 3)
    offsets = (extra[1 : 1 + 2 * corners].reshape(corners, 2) * 2 - 1) * size
    points = (offsets + np.array(centre)).astype(np.int32)
    cv2.polylines(image, [points], False, colour, 1, cv2.LINE_AA)


def _flower(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    petals = 4 + int(extra[0] * 3)
    turn = float(extra[1] * np.pi)
    for petal in range(petals):
        angle = turn + 2 * np.pi * petal / petals
        spot = (int(centre[0] + size * np.cos(angle)), int(centre[1] + size * np.sin(angle)))
        cv2.circle(image, spot, max(1, size // 3), colour, -1, cv2.LINE_AA)
    cv2.circle(image, centre, max(1, size // 4), (250, 240, 120), -1, cv2.LINE_AA)


def _block(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    width, height = size, int(size * (0.4 + 0.6 * extra[0]))
    corner = (centre[0] + width, centre[1] + height)
    cv2.rectangle(image, centre, corner, colour, -1)


_LETTERS = string.ascii_uppercase + string.digits


def _text(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    length = 3 + int(extra[0] * 6)
    word = "".join(_LETTERS[int(value * len(_LETTERS))] for value in extra[1 : 1 + length])
    scale = size / 22.0
    cv2.putText(image, word, centre, cv2.FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv2.LINE_AA)


def _line(image: Image, centre: Point, size: int, colour: Colour, extra: Extra) -> None:
    if extra[0] < 0.5:
        cv2.line(image, (0, centre[1]), (TEXTURE_SIZE - 1, centre[1]), colour, size)
    else:
        cv2.line(image, (centre[0], 0), (centre[0], TEXTURE_SIZE - 1), colour, size)


_DRAW = {
    "dot": _dot,
    "ring": _ring,
    "stroke": _stroke,
    "vstroke": _vstroke,
    "glyph": _glyph,
    "flower": _flower,
    "block": _block,
    "text": _text,
    "line": _line,
}
