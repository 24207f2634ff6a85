"""The perception facade the agent uses: observe, learn, recognise, relate, save and load.

It only wires the parts together: an :class:`~kille.perception.observation.Observer` turns frames
into observations, an :class:`~kille.perception.memory.ObjectMemory` learns and recognises them,
a :class:`~kille.perception.relations.RelationModel` learns spatial descriptions, and
:mod:`kille.perception.model_files` persists both.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

from kille.errors import ModelFileError, PerceptionError
from kille.frame import RGBDFrame
from kille.memory_folder import MemoryFolder, as_folder
from kille.perception.memory import ObjectMemory, Recognition, Reliability, StoredInstance
from kille.perception.model_files import (
    MEMORY_FILE,
    load_memory,
    load_relations,
    memory_files,
    relation_files,
    stale_arrays,
)
from kille.perception.observation import Observation, Observer
from kille.perception.relations import RelationExample, RelationModel
from kille.perception.segment import SegmentedObject

SCANS = 10
"""Consecutive scans an observation averages over (the paper's N)."""


class Perception:
    """One agent's perception.

    Args:
        observer: Frames to observations (default: depth band, SIFT, colour).
        memory: The object memory (default: indexed matcher, colour weight 0.25).
        relations: The relation model.
    """

    def __init__(
        self,
        observer: Observer | None = None,
        memory: ObjectMemory | None = None,
        relations: RelationModel | None = None,
    ) -> None:
        self.observer = observer or Observer()
        self.memory = memory or ObjectMemory()
        self.relations = relations or RelationModel()
        self.last_observation: Observation | None = None
        self.recognition_listeners: list[Callable[[Observation, Recognition], None]] = []
        """Called with every observation recognised and its recognition."""

    def observe(self, frames: Sequence[RGBDFrame]) -> Observation:
        """Observe the object in focus over ``frames``; it becomes the last observation."""
        self.last_observation = self.observer.observe(frames)
        return self.last_observation

    def in_focus(self, frame: RGBDFrame) -> SegmentedObject | None:
        """The segment of the object in focus in ``frame`` (what :meth:`observe` looks at), or
        None when nothing is shown."""
        return self.observer.in_focus(frame)

    def observe_all(self, frames: Sequence[RGBDFrame]) -> list[Observation]:
        """Every object in view, followed over ``frames``."""
        return self.observer.observe_all(frames)

    def learn(self, label: str, observation: Observation | None = None) -> StoredInstance:
        """Learn ``observation`` (default: the last one) as an instance of ``label``."""
        return self.memory.learn(self._observation(observation), label)

    def unlearn_last(self) -> StoredInstance:
        """Remove the most recently learned instance."""
        return self.memory.unlearn_last()

    def forget(self, label: str) -> int:
        """Forget every instance of ``label``; returns how many were removed."""
        return self.memory.forget(label)

    def rename_last(self, label: str) -> StoredInstance:
        """Relabel the most recently learned instance."""
        return self.memory.rename_last(label)

    def recognise(self, observation: Observation | None = None) -> Recognition:
        """Recognise ``observation`` (default: the last one) and tell the listeners."""
        observed = self._observation(observation)
        recognition = self.memory.recognise(observed)
        for listener in self.recognition_listeners:
            listener(observed, recognition)
        return recognition

    def reliability(self, label: str) -> Reliability:
        """How reliably the memory recognises ``label``."""
        return self.memory.reliability(label)

    def learn_relation(
        self, description: str, target: Observation, landmark: Observation
    ) -> RelationExample:
        """Learn that ``description`` holds between the target and the landmark."""
        return self.relations.learn(description, target.location, landmark.location)

    def describe_relation(self, target: Observation, landmark: Observation) -> dict[str, float]:
        """The probability of each taught description, most probable first."""
        return self.relations.describe(target.location, landmark.location)

    def save(
        self, directory: str | Path | MemoryFolder, extra: Mapping[str, bytes] | None = None
    ) -> None:
        """Write the object memory and the relation examples into ``directory``, with the
        ``extra`` files (name → bytes) of the same memory, in one step."""
        folder = as_folder(directory)
        files = {**memory_files(self.memory), **relation_files(self.relations), **(extra or {})}
        folder.write(files, remove=stale_arrays(folder, files))

    def load(self, directory: str | Path | MemoryFolder) -> Perception:
        """Replace what was learned by what ``directory`` holds; returns self. Nothing is
        replaced unless everything was read.

        Raises:
            ModelFileError: A file is damaged, corrupt, of an unknown version, or its colour
                histograms do not fit this observer's bins.
        """
        directory = as_folder(directory)
        memory = load_memory(directory, self.memory.empty_like())
        settings = self.relations
        relations = load_relations(
            directory, RelationModel(settings.C, settings.sharpness, settings.random_state)
        )
        bins = self.observer.hue_bins * self.observer.saturation_bins
        for instance in memory.instances_:
            if instance.colour.size != bins:
                raise ModelFileError(
                    f"colour histograms have {instance.colour.size} bins, this perception {bins}",
                    path=directory.directory / MEMORY_FILE,
                )
        self.memory, self.relations = memory, relations
        return self

    def _observation(self, observation: Observation | None) -> Observation:
        if observation is not None:
            return observation
        if self.last_observation is None:
            raise PerceptionError("nothing observed yet")
        return self.last_observation
