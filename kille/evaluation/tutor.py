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
from dataclasses import dataclass, field, replace

import cv2
import numpy as np
from numpy.typing import NDArray

from kille.agent.agent import DEFAULT_SCANS, Agent
from kille.backends.synthetic.backend import SyntheticBackend
from kille.backends.synthetic.scene import Lighting, Scene, SceneObject, Texture
from kille.backends.synthetic.scene_reader import load_scene
from kille.errors import SceneError
from kille.perception.hand import HandMask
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


@dataclass(frozen=True)
class World:
    """A world the protocols run in.

    Attributes:
        name: ``easy`` or ``hard`` (``--world``).
        scene: The bundled scene it is made of.
        instances: Instances per category in the scene.
        text: One line for reports.
    """

    name: str
    scene: str
    instances: int
    text: str


WORLDS = {
    "easy": World(
        "easy",
        "tabletop",
        3,
        "the easy world (scene `tabletop`: analytic shapes with procedural textures, an empty "
        "table, no hand)",
    ),
    "hard": World(
        "hard",
        "tabletop-hard",
        4,
        "the hard world (scene `tabletop-hard`: real photographs on the objects, four different "
        "ones per category; clutter on the table; a hand of one of four skin tones holding each "
        "presented object; motion blur, auto-exposure and white-balance drift, Kinect v1 "
        "projector shadows and holes at depth edges, specular highlights and shadows on the "
        "table; see docs/scenes.md)",
    ),
}
"""The worlds by name."""

KILLE, PAPER_ALGORITHM = "kille", "paper"
"""The recognisers a tutor's agent can have: kille's, or the paper's algorithm (SIFT, pairwise
FLANN with k = 2 and Lowe's ratio 0.75, no colour) as the baseline."""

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


def evaluation_scene(seed: int, extra_instances: int = 0, world: str = "easy") -> Scene:
    """A world's scene with the categories' objects off the table (each waits to be shown);
    the hard world's clutter stays on the table.

    Args:
        seed: The scene's seed (sensor noise and jitter).
        extra_instances: New instances per category beyond the scene's (numbered on): the same
            shape and texture style as the category's first instance, another texture seed and
            a colour a few grey levels off (the easy world only: the hard world's instances are
            photographs).
        world: A key of :data:`WORLDS`.

    Raises:
        SceneError: The hard world cannot make more instances.
    """
    chosen = WORLDS[world]
    scene = load_scene(chosen.scene)
    if extra_instances and world != "easy":
        raise SceneError(
            f"the {world} world has {chosen.instances - 1} new instances per category, "
            "each a different photograph; it makes no more"
        )
    objects = [o if o.category not in CATEGORIES else replace(o, place=None) for o in scene.objects]
    if world == "easy":
        objects = [replace(o, place=None) for o in scene.objects]
    first = chosen.instances + 1
    for category in CATEGORIES:
        base = scene.object(instance_id(category, 1))
        objects.extend(_new_instance(base, n) for n in range(first, first + extra_instances))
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
        picture: What the camera saw around the object in the newest scan (RGB), with the
            segment's outline, for reports of hard cases (None when nothing was segmented).
    """

    object_id: str
    category: str
    reply: str
    label: str | None
    ranking: tuple[tuple[str, float], ...]
    picture: NDArray[np.uint8] | None = field(default=None, compare=False, repr=False)

    @property
    def correct(self) -> bool:
        """Whether the reply named the true category."""
        return self.label == self.category

    @property
    def ranked_first(self) -> bool:
        """Whether the true category has the highest score (the paper's measure: "We choose
        the name of the object with the highest recognition score"), whatever the reply."""
        return bool(self.ranking) and self.ranking[0][0] == self.category

    @property
    def refused(self) -> bool:
        """Whether the reply named no category ("I do not know what this is.")."""
        return self.label is None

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
            int(self.ranked_first),
        ]


ANSWER_COLUMNS = [
    "object", "category", "reply", "answered", "correct", "own_score", "cni", "ranked_first",
]  # fmt: skip
"""The CSV columns of an :class:`Answer`."""


class SimulatedTutor:
    """Shows objects to an agent and teaches or queries it in dialogue.

    Args:
        scene: The scene (see :func:`evaluation_scene`); the tutor opens its backend.
        seed: Seeds the presentation conditions.
        vary: Whether presentations vary (jitter, light, a few degrees of yaw); False keeps every
            presentation at the scene's defaults.
        scans: Consecutive scans per observation of the agent.
        colour_weight: The weight of colour in the agent's recognition scores (0: none, as
            in the paper), or None for the agent's default.
        recogniser: :data:`KILLE` (the agent's own) or :data:`PAPER_ALGORITHM` (the baseline:
            the paper's pairwise FLANN matching without colour or size, on segments with the
            hand left in, naming the closest match however low its score; ``colour_weight`` is
            ignored).

    The scene's hands (objects of shape ``hand``), if any, take turns at holding what is shown:
    one drawn at random per presentation; kille's agent then takes the hand out of what it sees
    (:class:`~kille.perception.hand.HandMask`), the paper's algorithm keeps it.
    """

    def __init__(
        self,
        scene: Scene,
        seed: int,
        vary: bool = True,
        scans: int = DEFAULT_SCANS,
        colour_weight: float | None = None,
        recogniser: str = KILLE,
    ) -> None:
        self.backend = SyntheticBackend(scene)
        self.backend.__enter__()
        self.agent = Agent(self.backend, scans=scans).setup()
        if recogniser == PAPER_ALGORITHM:
            self.agent.perception.memory = ObjectMemory(
                matcher="pairwise",
                colour_weight=0.0,
                size_weight=0.0,
                shape_weight=0.0,
                refuse_unknown=False,
            )
        elif colour_weight is not None:
            self.agent.perception.memory = ObjectMemory(colour_weight=colour_weight)
        self.vary = vary
        self._rng = np.random.default_rng([seed, 17])
        self._default_light = scene.lighting
        self.hands = tuple(o.id for o in scene.objects if o.shape == "hand")
        if self.hands and recogniser == KILLE:
            self.agent.perception.observer.hand_mask = HandMask()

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
        label = answered_label(reply)
        return Answer(object_id, category, reply, label, ranking, self._picture())

    def _picture(self) -> NDArray[np.uint8] | None:
        observation = self.agent.perception.last_observation
        if observation is None:
            return None
        return snapshot(self.agent.frame().rgb, observation.views[-1].segment.mask)

    def present(self, object_id: str, degrees: float = 0.0) -> Conditions:
        """Hold the object up in the presentation area under fresh conditions."""
        conditions = self._conditions()
        if self.hands:
            self.backend.hold(self.hands[int(self._rng.integers(len(self.hands)))])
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


def snapshot(
    rgb: NDArray[np.uint8], mask: NDArray[np.bool_], margin: int = 24
) -> NDArray[np.uint8]:
    """The image around a segment's mask, with the mask's outline in green."""
    rows, columns = np.nonzero(mask)
    if rows.size == 0:
        return rgb.copy()
    top, left = max(int(rows.min()) - margin, 0), max(int(columns.min()) - margin, 0)
    bottom, right = int(rows.max()) + margin + 1, int(columns.max()) + margin + 1
    picture = np.ascontiguousarray(rgb[top:bottom, left:right])
    outline, _ = cv2.findContours(
        mask[top:bottom, left:right].astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE
    )
    cv2.drawContours(picture, outline, -1, (40, 255, 40), 1)
    return picture
