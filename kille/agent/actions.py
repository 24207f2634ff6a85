"""The agent's hands: each value of the action variable ``a_m`` becomes one perception call.

:class:`PerceptionActions` is a dialogue-engine module. When the planner sets ``a_m`` to an action
such as ``Learn(cup)``, it carries the action out on :class:`~kille.perception.perceiver.Perception`
and writes what came of it back into the information state as facts (``docs/state-variables.md``),
last of all ``percept``, the outcome the reply rules are triggered by. It never speaks: every word
the agent says comes from the dialogue rules.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from kille.engine import DialogueSystem
from kille.errors import PerceptionError
from kille.frame import RGBDFrame
from kille.perception.memory import Recognition
from kille.perception.observation import Observation
from kille.perception.perceiver import Perception

ACTION_VARIABLE = "a_m"
"""The variable whose values are perception actions."""

USER_ACT = "a_u"
"""The variable the tutor's dialogue act is written to."""
USER_UTTERANCE = "u_u"
"""The variable the tutor's words are written to (a recogniser's n-best list)."""

ORDER_MARGIN = 0.05
"""How much better the other order of a pair must be described to be said instead of the
preferred one (the asked-about or last taught target first)."""

_ACTION = re.compile(r"^(?P<name>\w+)(?:\((?P<arguments>.*)\))?$", re.DOTALL)

Facts = dict[str, object]
"""Fact variable → a value or a distribution (as :meth:`DialogueSystem.add_content` takes)."""


@dataclass(frozen=True)
class Action:
    """An action value split into its name and arguments: ``Learn(cup)`` → Learn, (cup,)."""

    name: str
    arguments: tuple[str, ...]

    @classmethod
    def parse(cls, text: str) -> Action | None:
        """The action written as ``Name`` or ``Name(a,b)``, or None for other text."""
        match = _ACTION.match(text.strip())
        if match is None:
            return None
        inner = match.group("arguments")
        arguments = tuple(part.strip() for part in inner.split(",")) if inner else ()
        return cls(match.group("name"), arguments)


def label_of(argument: str) -> str:
    """A label as perception stores it: the parser's ``teddy_bear`` is ``teddy bear``."""
    return argument.replace("_", " ").strip()


def label_distribution(recognition: Recognition) -> dict[str, float]:
    """The ranking's scores normalised into a distribution over labels."""
    total = sum(score for _, score in recognition.ranking)
    if total <= 0:
        return {}
    return {label: score / total for label, score in recognition.ranking}


def recognition_facts(recognition: Recognition) -> Facts:
    """``focus_label`` (a distribution), ``focus_best``, ``focus_second``, ``focus_score``,
    ``focus_ratio`` (second score / best score) and ``focus_margin`` (best score minus the best
    label's calibrated unknown threshold: negative means the object is not one the robot knows)."""
    ranking = recognition.ranking
    best_score = ranking[0][1] if ranking else 0.0
    second = ranking[1] if len(ranking) > 1 else None
    ratio = second[1] / best_score if second is not None and best_score > 0 else 0.0
    return {
        "focus_label": label_distribution(recognition),
        "focus_best": recognition.label,
        "focus_second": second[0] if second is not None else None,
        "focus_score": round(best_score, 4),
        "focus_ratio": round(ratio, 4),
        "focus_margin": round(best_score - recognition.threshold, 4),
    }


def chosen_action(
    system: DialogueSystem, updated: set[str], names: tuple[str, ...]
) -> Action | None:
    """The action the planner just chose, if ``a_m`` was updated and names one of ``names``."""
    if ACTION_VARIABLE not in updated:
        return None
    value = system.query(ACTION_VARIABLE).best()
    action = Action.parse(str(value)) if isinstance(value, str) else None
    return action if action is not None and action.name in names else None


HANDLERS = {
    "Learn": "_learn",
    "Reinforce": "_reinforce",
    "Unlearn": "_unlearn",
    "Rename": "_rename",
    "Forget": "_forget",
    "Describe": "_describe",
    "Observe": "_observe",
    "LearnRelation": "_learn_relation",
    "DescribeRelations": "_describe_relations",
}
"""Each perception action with the method of :class:`PerceptionActions` that carries it out."""

ACTIONS = tuple(HANDLERS)
"""The action names perception carries out (in process, or on the perception node)."""


class PerceptionActions:
    """Carries out ``a_m`` actions on perception and writes the results back as facts.

    Args:
        perception: The agent's perception.
        camera: ``camera(n)`` returns the next ``n`` frames of the current backend.
        learned: Called after every change to what was learned (the agent saves its memory).
        scans: Consecutive scans an observation takes.
    """

    def __init__(
        self,
        perception: Perception,
        camera: Callable[[int], list[RGBDFrame]],
        learned: Callable[[], None],
        scans: int = 5,
    ) -> None:
        self.perception = perception
        self.camera = camera
        self.learned = learned
        self.scans = scans
        self._handlers: dict[str, Callable[[tuple[str, ...]], Facts]] = {
            name: getattr(self, method) for name, method in HANDLERS.items()
        }

    @property
    def actions(self) -> tuple[str, ...]:
        """The action names this module carries out."""
        return ACTIONS

    def start(self, system: DialogueSystem) -> None:
        """Nothing to prepare."""

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """Run the action the planner chose, if ``a_m`` was updated and names one."""
        action = chosen_action(system, updated, self.actions)
        if action is not None:
            write_facts(system, self.run(action))

    def run(self, action: Action) -> Facts:
        """Carry out one action; a perception failure becomes the fact ``percept: Failed(...)``."""
        try:
            return self._handlers[action.name](action.arguments)
        except PerceptionError:
            return {"percept": f"Failed({action.name})"}

    # ------------------------------------------------------------------ learning

    def _learn(self, arguments: tuple[str, ...]) -> Facts:
        label = label_of(_first(arguments))
        try:
            self.perception.observe(self.camera(self.scans))
        except PerceptionError:
            return {"percept": "NothingInFocus"}
        self.perception.learn(label)
        self.learned()
        return {**self._reliability_facts(label), "percept": f"Learned({label})"}

    def _reinforce(self, arguments: tuple[str, ...]) -> Facts:
        label = label_of(_first(arguments))
        self.perception.learn(label)
        self.learned()
        return {**self._reliability_facts(label), "percept": f"Reinforced({label})"}

    def _unlearn(self, arguments: tuple[str, ...]) -> Facts:
        try:
            instance = self.perception.unlearn_last()
        except PerceptionError:
            return {"percept": "NothingToUnlearn"}
        self.learned()
        return {"percept": f"Unlearned({instance.label})"}

    def _rename(self, arguments: tuple[str, ...]) -> Facts:
        label = label_of(arguments[-1] if arguments else "")
        try:
            self.perception.rename_last(label)
        except PerceptionError:
            return {"percept": "NothingToUnlearn"}
        self.learned()
        return {**self._reliability_facts(label), "percept": f"Renamed({label})"}

    def _forget(self, arguments: tuple[str, ...]) -> Facts:
        label = label_of(_first(arguments))
        try:
            count = self.perception.forget(label)
        except PerceptionError:
            count = 0
        if count == 0:
            return {"percept": f"Unknown({label})"}
        self.learned()
        return {"forgotten": float(count), "percept": f"Forgot({label})"}

    def _reliability_facts(self, label: str) -> Facts:
        reliability = self.perception.reliability(label)
        return {
            "instances": float(reliability.instances),
            "accuracy": round(reliability.accuracy, 4),
        }

    # ------------------------------------------------------------------ describing

    def _describe(self, arguments: tuple[str, ...]) -> Facts:
        try:
            self.perception.observe(self.camera(self.scans))
        except PerceptionError:
            return {"percept": "NothingInFocus"}
        recognition = self.perception.recognise()
        if recognition.label is None:
            return {"percept": "NothingKnown"}
        facts = recognition_facts(recognition)
        facts.update(self._reliability_facts(recognition.label))
        facts["percept"] = f"Recognised({recognition.label})"
        return facts

    def _observe(self, arguments: tuple[str, ...]) -> Facts:
        observations = self._scene()
        facts: Facts = {"visible_count": float(len(observations))}
        labels: list[str] = []
        for index, (_, recognition) in enumerate(observations, start=1):
            facts[f"object({index})"] = recognition.label
            facts[f"score({index})"] = round(recognition.score, 4)
            if recognition.label is not None:
                labels.append(recognition.label)
        facts["visible"] = frozenset(labels)
        facts["relation_examples"] = float(len(self.perception.relations.examples_))
        facts["percept"] = "SceneObserved"
        return facts

    def _scene(self) -> list[tuple[Observation, Recognition]]:
        """Every object in view with its recognition, left to right."""
        observations = self.perception.observe_all(self.camera(self.scans))
        observations.sort(key=lambda observation: observation.location[0])
        if not self.perception.memory.instances_:
            empty = Recognition(None, 0.0, (), (0.0, 0.0, 0.0))
            return [(observation, empty) for observation in observations]
        return [(o, self.perception.recognise(o)) for o in observations]

    # ------------------------------------------------------------------ relations

    def _learn_relation(self, arguments: tuple[str, ...]) -> Facts:
        if len(arguments) not in (3, 4):
            return {"percept": "Failed(LearnRelation)"}
        description, target, landmark = arguments[0], label_of(arguments[1]), label_of(arguments[2])
        scene = self._scene()
        found = _pick(scene, target, landmark)
        if isinstance(found, str):
            return {"percept": f"NotInView({found})"}
        self.perception.learn_relation(description, found[0], found[1])
        if len(arguments) == 4:  # the converse: the same pair seen from the landmark
            self.perception.learn_relation(arguments[3], found[1], found[0])
        self.learned()
        return {
            "relation_target": target,
            "relation_landmark": landmark,
            "relation_examples": float(len(self.perception.relations.examples_)),
            "percept": f"RelationLearned({description})",
        }

    def _describe_relations(self, arguments: tuple[str, ...]) -> Facts:
        if not self.perception.relations.examples_:
            return {"percept": "NoRelationsKnown"}
        scene = [(o, r) for o, r in self._scene() if r.label is not None]
        if len(scene) < 2:
            return {"visible_count": float(len(scene)), "percept": "TooFewObjects"}
        target = label_of(arguments[0]) if arguments and arguments[0] else None
        first, second = _pair(scene, target)
        forward = self.perception.describe_relation(first[0], second[0])
        backward = self.perception.describe_relation(second[0], first[0])
        asked = target is not None and first[1].label == target
        if not asked and max(backward.values()) > max(forward.values()) + ORDER_MARGIN:
            first, second, forward = second, first, backward
        return {
            "relation": forward,
            "relation_target": first[1].label,
            "relation_landmark": second[1].label,
            "percept": "RelationDescribed",
        }


def write_facts(system: DialogueSystem, facts: Facts) -> None:
    """Enter the facts into the state, ``percept`` last (the reply rules are triggered by it)."""
    for variable, value in facts.items():
        if variable != "percept":
            system.add_content(variable, value)
    if "percept" in facts:
        system.add_content("percept", facts["percept"])


def _first(arguments: tuple[str, ...]) -> str:
    if not arguments or not arguments[0]:
        raise PerceptionError("the action needs a label")
    return arguments[0]


def _best_with(
    scene: Sequence[tuple[Observation, Recognition]], label: str, exclude: Observation | None
) -> Observation | None:
    """The observation scoring best for ``label`` (other than ``exclude``)."""
    best: tuple[float, Observation] | None = None
    for observation, recognition in scene:
        if observation is exclude:
            continue
        score = dict(recognition.ranking).get(label)
        if recognition.label == label and score is not None and (best is None or score > best[0]):
            best = (score, observation)
    return best[1] if best else None


def _pick(
    scene: Sequence[tuple[Observation, Recognition]], target: str, landmark: str
) -> tuple[Observation, Observation] | str:
    """The target's and the landmark's observations, or the label not in view."""
    target_observation = _best_with(scene, target, None)
    if target_observation is None:
        return target
    landmark_observation = _best_with(scene, landmark, target_observation)
    if landmark_observation is None:
        return landmark
    return target_observation, landmark_observation


def _pair(
    scene: Sequence[tuple[Observation, Recognition]], target: str | None
) -> tuple[tuple[Observation, Recognition], tuple[Observation, Recognition]]:
    """The two best recognised objects, the one labelled ``target`` first when there is one
    (the order the description prefers when both orders are described equally well)."""
    ranked = sorted(scene, key=lambda item: -item[1].score)[:2]
    if target is not None and ranked[1][1].label == target and ranked[0][1].label != target:
        ranked.reverse()
    return ranked[0], ranked[1]
