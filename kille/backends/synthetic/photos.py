"""Photographic textures: real photographs from installed packages, cropped onto object surfaces.

A photo texture names its image by source (``texture: {style: photo, image: SOURCE, crop: [left,
top, size]}`` in scene files):

- ``skimage:NAME``: a photograph bundled in scikit-image's wheel (``skimage/data/NAME.png`` or
  ``.jpg``; only those shipped in the wheel, nothing is downloaded), BSD-3-Clause or public
  domain as scikit-image's data README lists.
- ``mate:PATH``: Debian's ``mate-backgrounds`` (``/usr/share/backgrounds/mate/PATH.jpg``), GPL-2+.
- ``plasma:NAME``: Debian's ``plasma-workspace-wallpapers`` (the largest JPEG of
  ``/usr/share/wallpapers/NAME/contents/images``), GPL-2+.
- any other text: an image file (PNG, JPEG) by path.

The crop is a square: ``left`` and ``top`` as fractions of the image's width and height,
``size`` as a fraction of its shorter side. Greyscale photographs are tinted with the object's
colour (a print of that colour). Images are read once per process.
"""

from __future__ import annotations

import functools
import importlib.util
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import SceneError

Colour = tuple[int, int, int]
Crop = tuple[float, float, float]

MATE_FOLDER = Path("/usr/share/backgrounds/mate")
PLASMA_FOLDER = Path("/usr/share/wallpapers")
SOURCES = {
    "skimage": "scikit-image (pip install 'kille[eval]')",
    "mate": "Debian's mate-backgrounds (apt-get install mate-backgrounds)",
    "plasma": "Debian's plasma-workspace-wallpapers (apt-get install plasma-workspace-wallpapers)",
}
"""Where each source's photographs come from, for error messages."""


def photo_path(image: str) -> Path:
    """The file of a photo source (see the module docstring).

    Raises:
        SceneError: The source's package is not installed or the image does not exist.
    """
    kind, _, name = image.partition(":")
    if kind == "skimage":
        path = _skimage_image(name)
    elif kind == "mate":
        path = MATE_FOLDER / f"{name}.jpg"
    elif kind == "plasma":
        path = _largest(PLASMA_FOLDER / name / "contents" / "images")
    else:
        path = Path(image)
    if not path.is_file():
        where = SOURCES.get(kind, "a file path")
        raise SceneError(f"photo {image!r} not found at {path} (it comes from {where})")
    return path


def _largest(folder: Path) -> Path:
    """The JPEG named ``WIDTHxHEIGHT.jpg`` with the most pixels in ``folder``."""

    def pixels(path: Path) -> int:
        width, _, height = path.stem.partition("x")
        return int(width) * int(height) if width.isdigit() and height.isdigit() else 0

    candidates = sorted(folder.glob("*.jpg"), key=pixels) if folder.is_dir() else []
    return candidates[-1] if candidates else folder / "WIDTHxHEIGHT.jpg"


def _skimage_image(name: str) -> Path:
    spec = importlib.util.find_spec("skimage")
    if spec is None or spec.origin is None:
        raise SceneError(f"photo 'skimage:{name}' needs {SOURCES['skimage']}")
    folder = Path(spec.origin).parent / "data"
    for suffix in (".png", ".jpg"):
        if (folder / f"{name}{suffix}").is_file():
            return folder / f"{name}{suffix}"
    return folder / f"{name}.png"


@functools.lru_cache(maxsize=64)
def _read(path: Path) -> NDArray[np.uint8]:
    """The photo as RGB, through Pillow where it is installed (it comes with scikit-image and
    matplotlib, and does not print libpng's warnings about colour profiles), else OpenCV."""
    try:
        from PIL import Image, UnidentifiedImageError
    except ImportError:
        image = cv2.imread(str(path), cv2.IMREAD_COLOR)
        if image is None:
            raise SceneError(f"cannot read the photo {path}") from None
        return np.asarray(cv2.cvtColor(image, cv2.COLOR_BGR2RGB), dtype=np.uint8)
    try:
        with Image.open(path) as opened:
            return np.asarray(opened.convert("RGB"), dtype=np.uint8)
    except (OSError, UnidentifiedImageError) as error:
        raise SceneError(f"cannot read the photo {path}: {error}") from None


def is_grey(image: NDArray[np.uint8]) -> bool:
    """Whether an RGB image has (nearly) no colour."""
    spread = image.max(axis=2).astype(np.int16) - image.min(axis=2)
    return bool(np.percentile(spread, 95) <= 6)


def photo_texture(image: str, crop: Crop, colour: Colour, size: int) -> NDArray[np.uint8]:
    """A ``size``-square RGB texture cut from the photograph (grey ones tinted by ``colour``).

    Raises:
        SceneError: The photo is missing, unreadable, or the crop leaves the image.
    """
    photo = _read(photo_path(image))
    height, width = photo.shape[:2]
    left, top, fraction = crop
    side = int(round(fraction * min(height, width)))
    x, y = int(round(left * width)), int(round(top * height))
    if side < 16 or x < 0 or y < 0 or x + side > width or y + side > height:
        raise SceneError(
            f"crop {list(crop)} of photo {image!r} ({width}×{height}) leaves the image"
        )
    square = photo[y : y + side, x : x + side]
    texture = np.asarray(cv2.resize(square, (size, size), interpolation=cv2.INTER_AREA), np.uint8)
    if is_grey(texture):
        grey = texture[..., :1].astype(np.float32) / 160.0
        texture = np.clip(grey * np.asarray(colour, dtype=np.float32), 0, 255).astype(np.uint8)
    return np.asarray(texture, dtype=np.uint8)
