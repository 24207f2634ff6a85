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

from kille.errors import PerceptionError
from kille.perception.colour_names import ColourNames
from kille.perception.saliency import (
    ColourSaliency,
    HeightSaliency,
    LocationSaliency,
    OrientationSaliency,
    SaliencyOperator,
    SizeSaliency,
)
from kille.yaml_reader import YamlMap, load_yaml

CONFIG_VERSION = 1
CONFIG_RESOURCE = "visual_search.yaml"

OperatorFactory = Callable[[], SaliencyOperator]


@dataclass(frozen=True)
class RelationSettings:
    """How relation words are judged (:mod:`kille.perception.relation_constraints`).

    Attributes:
        words: The relation words the relation processor advertises.
        scale: Metres over which a vertical confidence (on, under, above, below) rises from 0.5
            towards 1.
        near: Horizontal distance (metres) at which "on" / "under" reach confidence 0.
        close: Footprint gap (metres) at which "close to" / "next to" have confidence 0.5.
        near_gap: Footprint gap at which "near" has confidence 0.5.
    """

    words: frozenset[str] = frozenset()
    scale: float = 0.03
    near: float = 0.3
    close: float = 0.09
    near_gap: float = 0.17


@dataclass(frozen=True)
class SearchConfig:
    """The routing table and the settings of visual search.

    Attributes:
        operators: Word → factory of the saliency operator that handles it.
        processors: Word → name of the processor advertising it (for messages and docs).
        nouns: The nouns the cluster detector handles.
        surfaces: The nouns of the support detector (the table itself as a referent).
        relations: The relation processor's settings.
        threshold: Confidence at which an object satisfies a word.
        thresholds: Words whose processor sets its own threshold → that threshold.
        segmentation: Options of the table-top segmenter.
    """

    operators: Mapping[str, OperatorFactory]
    processors: Mapping[str, str]
    nouns: frozenset[str]
    relations: RelationSettings = RelationSettings()
    surfaces: frozenset[str] = frozenset()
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
    surfaces: set[str] = set()
    thresholds: dict[str, float] = {}
    for name, spec in data["processors"].items():
        if "detector" in spec:
            if spec["detector"] not in ("clusters", "support"):
                raise PerceptionError(f"unknown detector {spec['detector']!r}")
            found = surfaces if spec["detector"] == "support" else nouns
            found.update(str(word) for word in spec["words"])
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
        float(relations.get("close", 0.09)),
        float(relations.get("near_gap", 0.17)),
    )
    processors.update({word: "relations" for word in settings.words})
    return SearchConfig(
        operators,
        processors,
        frozenset(nouns),
        settings,
        frozenset(surfaces),
        float(data.get("threshold", 0.5)),
        thresholds,
        dict(data.get("segmentation") or {}),
    )


def _operator_factories(spec: Mapping[str, Any]) -> dict[str, OperatorFactory]:
    kind = spec["operator"]
    if kind == "colour":
        low, high = (float(v) for v in spec.get("shading", (0.5, 1.2)))
        named = {str(w): list(p) for w, p in spec["words"].items() if not isinstance(p, str)}
        aliases = {str(w): str(p) for w, p in spec["words"].items() if isinstance(p, str)}
        reflectances = spec.get("reflectance")
        model = ColourNames.from_rgb(
            named,
            (low, high),
            float(spec.get("scale", 40.0)),
            None if reflectances is None else {str(w): float(v) for w, v in reflectances.items()},
        )
        for alias, word in aliases.items():
            if word not in named:
                raise PerceptionError(f"colour {alias!r} is another name for unknown {word!r}")
        every = {**{w: w for w in named}, **aliases}
        return {w: _colour_factory(ColourSaliency(c, model)) for w, c in every.items()}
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


def _colour_factory(operator: ColourSaliency) -> OperatorFactory:
    return lambda: operator
