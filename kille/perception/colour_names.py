"""Colour names in CIELAB: what colour word fits a pixel, and an object's dominant colour.

A model of named colours (the basic colour terms, each with prototype surface colours in sRGB:
in the packaged configuration the centroids of the XKCD colour-naming survey and colours as a
Kinect tends to see them) that tolerates shading:

- **shading**: a shaded surface keeps its hue and its chroma relative to lightness: in CIELAB,
  dimming a colour scales ``L + 16``, ``a`` and ``b`` by about the same factor. A pixel is
  compared with each prototype *dimmed or brightened to the pixel's lightness* (within
  ``shading``, the range of brightness factors a lit surface shows), so only its chromaticity
  and any lightness outside that range count;
- **light colour**: pixels come already corrected for the light's colour
  (:mod:`kille.perception.illumination`), so a white cup under a warm bulb is named white;
- **dominant colour**: an object's colour is the name most of its pixels get, a label band or
  print does not change it. Names that differ only in lightness (white, grey, black) are told
  apart by the object's *reflectance* (its luminance as if it faced the light, over the frame's
  brightest surface: :class:`~kille.perception.illumination.Illumination`): the median over its
  achromatic pixels gets the family name whose reflectance is nearest on a log scale (so a
  white box in its own shade is not grey, nor a grey box in full light white).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.errors import PerceptionError

FloatArray = NDArray[np.float32]

FAMILIES: tuple[tuple[str, ...], ...] = (("white", "grey", "black"),)
"""Names that differ in lightness only: decided by the object's reflectance."""
REFLECTANCES = {"white": 1.1, "grey": 0.6, "black": 0.12}
"""Reflectance of each lightness name (relative to the frame's brightest surface)."""


MOST_REFLECTANCE = 3.0
"""Reflectances are capped here before the lightness modes are looked for (saturated points
have an arbitrary high one)."""
BIMODAL = 0.8
"""Least share of the variance of log reflectance that two lightness modes must explain (a
unimodal spread explains at most about 0.64–0.75 of it; a label band of another lightness,
near 1)."""
LEAST_MODE = 0.15
"""Least share of an object's neutral pixels in each of two lightness modes."""


def lightness_modes(logged: FloatArray) -> list[FloatArray]:
    """The neutral pixels' log reflectances as one mode, or as two when they fall clearly into
    two (a grey can with a white label band, a white box with black print: each part is named
    by its own median, where one median of both would fall between them).

    Two modes: Otsu's split of the sorted values, kept when it explains at least
    :data:`BIMODAL` of their variance and leaves at least :data:`LEAST_MODE` on each side."""
    values = np.sort(np.asarray(logged, dtype=np.float64).reshape(-1))
    count = values.size
    least = max(2, int(np.ceil(LEAST_MODE * count)))
    total = float(values.var()) * count
    if count < 2 * least or total <= 1e-12:
        return [values.astype(np.float32)]
    sums = np.cumsum(values)
    below = np.arange(1, count)
    mean_low = sums[:-1] / below
    mean_high = (sums[-1] - sums[:-1]) / (count - below)
    between = below * (count - below) / count * (mean_high - mean_low) ** 2
    between[: least - 1] = 0.0
    between[count - least :] = 0.0
    split = int(np.argmax(between)) + 1
    if between[split - 1] < BIMODAL * total:
        return [values.astype(np.float32)]
    return [values[:split].astype(np.float32), values[split:].astype(np.float32)]


def rgb_to_lab(rgb: NDArray[np.uint8]) -> FloatArray:
    """sRGB (uint8, RGB order) to CIE Lab (L 0–100, a and b −128–127), via OpenCV's 8-bit path.

    An empty input gives an empty result (OpenCV refuses empty images).
    """
    array = np.asarray(rgb, dtype=np.uint8)
    if array.size == 0:
        return np.zeros(array.shape, dtype=np.float32)
    image = np.ascontiguousarray(array.reshape(-1, 1, 3))
    lab = cv2.cvtColor(image, cv2.COLOR_RGB2Lab).reshape(-1, 3).astype(np.float32)
    lab *= np.asarray([100.0 / 255.0, 1.0, 1.0], dtype=np.float32)
    lab -= np.asarray([0.0, 128.0, 128.0], dtype=np.float32)
    return lab.reshape(array.shape)


@dataclass(frozen=True)
class ColourNames:
    """The named-colour model.

    Attributes:
        words: The colour words, in order.
        prototypes: Lab prototypes (one or more per word) and the word index of each.
        shading: Range of ``(L + 16)`` ratios between a pixel and a prototype that count as the
            same surface under other light (no lightness penalty inside it).
        scale: Lab distance at which a pixel's closeness to a word reaches 0 (the map).
        reflectances: Reflectance of the words that differ in lightness only (white, grey,
            black), relative to the frame's brightest surface.
    """

    words: tuple[str, ...]
    prototypes: FloatArray
    owners: NDArray[np.intp]
    shading: tuple[float, float] = (0.5, 1.2)
    scale: float = 40.0
    reflectances: Mapping[str, float] = field(default_factory=lambda: dict(REFLECTANCES))

    @classmethod
    def from_rgb(
        cls,
        words: Mapping[str, Sequence[Sequence[int]]],
        shading: tuple[float, float] = (0.5, 1.2),
        scale: float = 40.0,
        reflectances: Mapping[str, float] | None = None,
    ) -> ColourNames:
        """The model of ``{word: [[r, g, b], ...]}`` prototypes."""
        names = tuple(words)
        rgb = [colour for word in names for colour in words[word]]
        owners = np.asarray([i for i, word in enumerate(names) for _ in words[word]], np.intp)
        lab = rgb_to_lab(np.asarray(rgb, dtype=np.uint8).reshape(-1, 3))
        known = (
            dict(reflectances)
            if reflectances is not None
            else {word: value for word, value in REFLECTANCES.items() if word in names}
        )
        wrong = [w for w, v in known.items() if w not in names or not 0.0 < v <= 1.5]
        if wrong:
            raise PerceptionError(
                f"colour reflectances must be of known colour words and in (0, 1.5]: {wrong}"
            )
        return cls(names, lab.astype(np.float32), owners, shading, scale, known)

    def distances(self, lab: FloatArray) -> FloatArray:
        """N×W shading-tolerant Lab distance of each pixel to each word's nearest prototype."""
        pixels = np.asarray(lab, dtype=np.float32).reshape(-1, 3)
        light = pixels[:, None, 0] + 16.0
        proto = self.prototypes[None, :, :]
        ratio = light / (proto[..., 0] + 16.0)
        kept = np.clip(ratio, *self.shading)
        da = pixels[:, None, 1] - proto[..., 1] * kept
        db = pixels[:, None, 2] - proto[..., 2] * kept
        dl = (proto[..., 0] + 16.0) * (ratio - kept)
        per_prototype = np.sqrt(da * da + db * db + dl * dl)
        best = np.full((len(pixels), len(self.words)), np.inf, dtype=np.float32)
        for index in range(len(self.words)):
            columns = per_prototype[:, self.owners == index]
            if columns.shape[1]:
                best[:, index] = columns.min(axis=1)
        return best

    def closeness(self, lab: FloatArray, word: str) -> FloatArray:
        """Per pixel: how close to ``word`` in [0, 1] (1 − distance / scale; the saliency map)."""
        index = self.words.index(word)
        distances = self.distances(lab)
        closeness: FloatArray = np.clip(1.0 - distances[:, index] / self.scale, 0.0, 1.0)
        return closeness.astype(np.float32)

    def shares(self, lab: FloatArray, reflectance: FloatArray | None = None) -> dict[str, float]:
        """The share of an object's pixels each word names (summing to 1; {} for no pixels).

        Args:
            lab: The object's pixels (N×3 Lab, corrected for the light's colour).
            reflectance: Their reflectances (N; see the module's description); without them,
                the lightness names are told apart by Lab lightness alone.
        """
        pixels = np.asarray(lab, dtype=np.float32).reshape(-1, 3)
        if len(pixels) == 0:
            return {}
        nearest = self.distances(pixels).argmin(axis=1)
        counts = np.bincount(nearest, minlength=len(self.words)).astype(np.float64)
        for family in FAMILIES:
            members = [self.words.index(w) for w in family if w in self.reflectances]
            inside = np.isin(nearest, members)
            if len(members) < 2 or not inside.any():
                continue
            if reflectance is None:
                values = pixels[inside, 0] / 100.0
            else:
                values = np.asarray(reflectance, dtype=np.float32).reshape(-1)[inside]
            counts[members] = 0.0
            for mode in lightness_modes(np.log(np.clip(values, 1e-3, MOST_REFLECTANCE))):
                logged = float(np.median(mode))
                chosen = min(
                    members, key=lambda i: abs(np.log(self.reflectances[self.words[i]]) - logged)
                )
                counts[chosen] += mode.size
        shares = counts / counts.sum()
        return {word: float(shares[i]) for i, word in enumerate(self.words) if shares[i] > 0}

    def dominant(self, lab: FloatArray, reflectance: FloatArray | None = None) -> str | None:
        """The name most of the object's pixels get (None for no pixels)."""
        shares = self.shares(lab, reflectance)
        return max(shares, key=lambda word: shares[word]) if shares else None
