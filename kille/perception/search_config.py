"""The visual-search configuration: which processor handles which word (package data YAML).

Processors advertise their words here, as the paper's XML configuration does; the search manager
routes every predicate by this table, so its callers never learn which processor is behind a word.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from kille.errors import PerceptionError
from kille.perception.saliency import (
    ColourSaliency,
    HeightSaliency,
    LocationSaliency,
    OrientationSaliency,
    SaliencyOperator,
    SizeSaliency,
    rgb_to_lab,
)
from kille.yaml_reader import YamlMap, load_yaml

CONFIG_VERSION = 1
CONFIG_RESOURCE = "visual_search.yaml"

OperatorFactory = Callable[[], SaliencyOperator]


@dataclass(frozen=True)
class RelationSettings:
    """How relation words are judged from centroids.

    Attributes:
        words: The relation words the relation processor advertises.
        scale: Metres over which a directional confidence rises from 0.5 towards 1.
        near: Distance (metres) at which "next to" / "close to" reach confidence 0.
    """

    words: frozenset[str] = frozenset()
    scale: float = 0.03
    near: float = 0.3


@dataclass(frozen=True)
class SearchConfig:
    """The routing table and the settings of visual search.

    Attributes:
        operators: Word → factory of the saliency operator that handles it.
        processors: Word → name of the processor advertising it (for messages and docs).
        nouns: The nouns the cluster detector handles.
        relations: The relation processor's settings.
        threshold: Confidence at which an object satisfies a word.
        thresholds: Words whose processor sets its own threshold → that threshold.
        segmentation: Options of the table-top segmenter.
    """

    operators: Mapping[str, OperatorFactory]
    processors: Mapping[str, str]
    nouns: frozenset[str]
    relations: RelationSettings = RelationSettings()
    threshold: float = 0.5
    thresholds: Mapping[str, float] = field(default_factory=dict)
    segmentation: Mapping[str, Any] = field(default_factory=dict)

    @classmethod
    def default(cls) -> SearchConfig:
        """The packaged configuration (read once per process)."""
        return _packaged_config()

    @classmethod
    def load(cls, path: str | Path) -> SearchConfig:
        """Read a configuration file.

        Raises:
            PerceptionError: The file is unreadable or invalid; the message names it.
        """
        try:
            text = Path(path).read_text("utf-8")
        except OSError as error:
            message = f"cannot read search config: {error.strerror}"
            raise PerceptionError(message, path=path) from error
        return cls.from_yaml(text, str(path))

    @classmethod
    def from_yaml(cls, text: str, source: str) -> SearchConfig:
        """Parse configuration YAML; ``source`` names it in errors."""
        data = load_yaml(text, source, PerceptionError)
        if not isinstance(data, YamlMap) or data.get("version") != CONFIG_VERSION:
            message = f"not a visual-search config of version {CONFIG_VERSION}"
            line = data.line_of("version") if isinstance(data, YamlMap) else 1
            raise PerceptionError(message, path=source, line=line)
        try:
            return _config(data)
        except PerceptionError as error:
            if error.path is not None:
                raise
            raise PerceptionError(error.message, path=source) from error
        except (AttributeError, TypeError, ValueError) as error:
            message = f"malformed search config: {type(error).__name__} {error}"
            raise PerceptionError(message, path=source) from error

    def threshold_of(self, word: str) -> float:
        """The confidence at which an object satisfies ``word``."""
        return self.thresholds.get(word, self.threshold)

    def processor_of(self, word: str) -> str | None:
        """The name of the processor that advertises ``word``, if any."""
        return self.processors.get(word)


@cache
def _packaged_config() -> SearchConfig:
    text = resources.files("kille.perception").joinpath(CONFIG_RESOURCE).read_text("utf-8")
    return SearchConfig.from_yaml(text, f"kille/perception/{CONFIG_RESOURCE}")


def _config(data: Mapping[str, Any]) -> SearchConfig:
    operators: dict[str, OperatorFactory] = {}
    processors: dict[str, str] = {}
    nouns: set[str] = set()
    thresholds: dict[str, float] = {}
    for name, spec in data["processors"].items():
        if "detector" in spec:
            nouns.update(str(word) for word in spec["words"])
            processors.update({str(word): str(name) for word in spec["words"]})
            continue
        for word, factory in _operator_factories(spec).items():
            operators[word] = factory
            processors[word] = str(name)
            if "threshold" in spec:
                thresholds[word] = float(spec["threshold"])
    relations = data.get("relations") or {}
    settings = RelationSettings(
        frozenset(str(word) for word in relations.get("words", ())),
        float(relations.get("scale", 0.03)),
        float(relations.get("near", 0.3)),
    )
    processors.update({word: "relations" for word in settings.words})
    return SearchConfig(
        operators,
        processors,
        frozenset(nouns),
        settings,
        float(data.get("threshold", 0.5)),
        thresholds,
        dict(data.get("segmentation") or {}),
    )


def _operator_factories(spec: Mapping[str, Any]) -> dict[str, OperatorFactory]:
    kind = spec["operator"]
    if kind == "colour":
        scale = float(spec.get("scale", 50.0))
        weight = float(spec.get("lightness_weight", 0.5))
        return {
            str(word): _colour_factory(str(word), prototypes, scale, weight)
            for word, prototypes in spec["words"].items()
        }
    if kind == "size":
        full_size = float(spec.get("full_size", 0.4))
        return {
            str(word): _bind(lambda w: SizeSaliency(w, full_size), str(word))
            for word in _checked(SizeSaliency, spec["words"])
        }
    if kind == "height":
        full_height = float(spec.get("full_height", 0.3))
        return {
            str(word): _bind(lambda w: HeightSaliency(w, full_height), str(word))
            for word in _checked(HeightSaliency, spec["words"])
        }
    simple: dict[str, Callable[[str], SaliencyOperator]] = {
        "location": LocationSaliency,
        "orientation": OrientationSaliency,
    }
    if kind not in simple:
        message = f"unknown operator {kind!r} (known: colour, size, height, {', '.join(simple)})"
        if isinstance(spec, YamlMap):
            raise spec.error(message, "operator")
        raise PerceptionError(message)
    make = simple[kind]
    return {str(word): _bind(make, str(word)) for word in _checked(make, spec["words"])}


def _checked(make: Callable[[str], SaliencyOperator], words: list[str]) -> list[str]:
    """The words, each tried once so a word the operator cannot handle fails at loading."""
    for word in words:
        make(str(word))
    return [str(word) for word in words]


def _bind(make: Callable[[str], SaliencyOperator], word: str) -> OperatorFactory:
    return lambda: make(word)


def _colour_factory(
    word: str, prototypes: list[list[int]], scale: float, weight: float
) -> OperatorFactory:
    rgb = np.asarray(prototypes, dtype=np.uint8).reshape(-1, 1, 3)
    lab = rgb_to_lab(rgb).reshape(-1, 3)
    points = tuple((float(light), float(a), float(b)) for light, a, b in lab)
    operator = ColourSaliency(word, points, scale, weight)
    return lambda: operator
