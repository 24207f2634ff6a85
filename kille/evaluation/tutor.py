"""The simulated tutor: presents synthetic objects to the whole agent and talks to it.

The tutor holds objects up in the presentation area of the bundled table-top scene, the way the
paper's human tutor did: with a hand that wobbles (the backend's jitter), under light that changes
from presentation to presentation, before a noisy sensor. It teaches with "This is a cup." and
queries with "What is this?"; the agent answers through its dialogue rules, and the tutor reads
the category out of the reply. The recognition ranking behind the answer (every known category
with its matching score) comes from the agent's perception, for the score matrices.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

import numpy as np

from kille.agent.agent import DEFAULT_SCANS, Agent
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene import Lighting, Scene, SceneObject, Texture
from kille.backends.synthetic.scene_reader import load_scene
from kille.perception.memory import ObjectMemory

CATEGORIES = (
    "apple",
    "banana",
    "teddy bear",
    "book",
    "cap",
    "car",
    "cup",
    "paint can",
    "shoe",
    "shoe-box",
)
"""The paper's ten categories, in the fixed order of presentation."""

PAPER_NAMES = {"teddy bear": "bear", "paint can": "paint"}
"""How the paper's tables name the categories whose label here is longer."""

_ANSWER = re.compile(r"(?:this is|thought to be) an? (?P<label>[^.,]+)", re.IGNORECASE)


def paper_name(category: str) -> str:
    """The category's name in the paper's tables."""
    return PAPER_NAMES.get(category, category)


def instance_id(category: str, number: int) -> str:
    """The scene id of a category's n-th instance (``teddy bear``, 1 → ``teddy-bear-1``)."""
    return f"{category.replace(' ', '-')}-{number}"


def answered_label(reply: str | None) -> str | None:
    """The category an agent's reply names ("I think this is a cup, but ..." → cup), or None."""
    match = _ANSWER.search(reply or "")
    return match.group("label").strip() if match else None


def evaluation_scene(seed: int, extra_instances: int = 0) -> Scene:
    """The bundled table-top scene with an empty table (every object waits to be shown).

    Args:
        seed: The scene's seed (sensor noise and jitter).
        extra_instances: New instances per category beyond the scene's three (numbered 4, 5,
            ...): the same shape and texture style as the category's first instance, another
            texture seed and a colour a few grey levels off.
    """
    scene = load_scene("tabletop")
    objects = [replace(o, place=None) for o in scene.objects]
    for category in CATEGORIES:
        first = scene.object(instance_id(category, 1))
        objects.extend(_new_instance(first, n) for n in range(4, 4 + extra_instances))
    return replace(scene, objects=tuple(objects), seed=seed)


def _new_instance(first: SceneObject, number: int) -> SceneObject:
    shift = 6 * (number - 3) * (-1) ** number
    colour = tuple(int(np.clip(c + shift, 0, 255)) for c in first.colour)
    texture = Texture(
        first.texture.style, first.texture.seed + 1000 * number, first.texture.palette
    )
    return replace(
        first,
        id=instance_id(first.category, number),
        colour=(colour[0], colour[1], colour[2]),
        texture=texture,
        place=None,
    )


@dataclass(frozen=True)
class Conditions:
    """How one presentation differs from the scene's defaults.

    Attributes:
        intensity: The directional light's intensity.
        ambient: The ambient light.
        direction: Towards the light.
        yaw: Degrees the object is turned from its reference side (the hand is not exact).
    """

    intensity: float
    ambient: float
    direction: tuple[float, float, float]
    yaw: float


@dataclass(frozen=True)
class Answer:
    """The agent's answer to "What is this?" about one presented object.

    Attributes:
        object_id: The instance shown.
        category: Its true category.
        reply: What the agent said.
        label: The category the reply named (None when it named none).
        ranking: Every known category with its recognition score, best first.
    """

    object_id: str
    category: str
    reply: str
    label: str | None
    ranking: tuple[tuple[str, float], ...]

    @property
    def correct(self) -> bool:
        """Whether the reply named the true category."""
        return self.label == self.category

    def score(self, category: str) -> float:
        """The ranking's score for ``category`` (0 when it is not known)."""
        return dict(self.ranking).get(category, 0.0)

    @property
    def correct_next_incorrect(self) -> float:
        """The true category's score minus the best score of another category (C-NI)."""
        others = [score for label, score in self.ranking if label != self.category]
        return self.score(self.category) - max(others, default=0.0)

    def csv_row(self) -> list[str | int | float | None]:
        """The answer's cells, in the order of :data:`ANSWER_COLUMNS`."""
        return [
            self.object_id,
            self.category,
            self.reply,
            self.label,
            int(self.correct),
            self.score(self.category),
            self.correct_next_incorrect,
        ]


ANSWER_COLUMNS = ["object", "category", "reply", "answered", "correct", "own_score", "cni"]
"""The CSV columns of an :class:`Answer`."""


class SimulatedTutor:
    """Shows objects to an agent and teaches or queries it in dialogue.

    Args:
        scene: The scene (see :func:`evaluation_scene`); the tutor opens its backend.
        seed: Seeds the presentation conditions.
        vary: Whether presentations vary (jitter, light, a few degrees of yaw); False keeps every
            presentation at the scene's defaults.
        scans: Consecutive scans per observation of the agent.
        colour_weight: The weight of colour in the agent's recognition scores (0: SIFT only, as
            in the paper), or None for the agent's default.
    """

    def __init__(
        self,
        scene: Scene,
        seed: int,
        vary: bool = True,
        scans: int = DEFAULT_SCANS,
        colour_weight: float | None = None,
    ) -> None:
        self.backend = SyntheticBackend(scene)
        self.backend.__enter__()
        self.agent = Agent(self.backend, scans=scans).setup()
        if colour_weight is not None:
            self.agent.perception.memory = ObjectMemory(colour_weight=colour_weight)
        self.vary = vary
        self._rng = np.random.default_rng([seed, 17])
        self._default_light = scene.lighting

    def close(self) -> None:
        """Release the backend."""
        self.backend.close()

    def __enter__(self) -> SimulatedTutor:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def teach(self, object_id: str, category: str) -> str:
        """Present the object and say "This is a <category>."; the agent's reply."""
        self.present(object_id)
        return self.agent.say(f"This is a {category}.").reply or ""

    def ask(self, object_id: str, category: str, degrees: float = 0.0) -> Answer:
        """Present the object (turned by ``degrees``), ask "What is this?", read the answer."""
        self.present(object_id, degrees)
        reply = self.agent.say("What is this?").reply or ""
        ranking = self.agent.perception.recognise().ranking
        return Answer(object_id, category, reply, answered_label(reply), ranking)

    def present(self, object_id: str, degrees: float = 0.0) -> Conditions:
        """Hold the object up in the presentation area under fresh conditions."""
        conditions = self._conditions()
        self.backend.show(object_id)
        self.backend.rotate(object_id, degrees + conditions.yaw)
        self.backend.relight(conditions.intensity, conditions.direction, conditions.ambient)
        if self.vary:
            self.backend.jitter()
        return conditions

    def _conditions(self) -> Conditions:
        light: Lighting = self._default_light
        if not self.vary:
            return Conditions(light.intensity, light.ambient, light.direction, 0.0)
        rng = self._rng
        x, y, z = (float(v + rng.normal(0.0, 0.15)) for v in light.direction)
        return Conditions(
            intensity=float(light.intensity * rng.uniform(0.8, 1.2)),
            ambient=float(light.ambient * rng.uniform(0.85, 1.15)),
            direction=(x, y, max(z, 0.3)),
            yaw=float(rng.normal(0.0, 3.0)),
        )
