"""Referring expressions over a generated scene, with the answer the scene's author expects.

The truth of each word for each object is three-valued: it holds, it does not, or it is vague
(an object 40 % across the image is neither clearly on the left nor clearly not; a tall thin
object is neither big nor small). An expression is only asked when no object is vague for it,
so every case has one right answer, computed from the scene definition alone:

- projective relations ("behind", "in front of", "to the left of", "to the right of") hold when
  the direction from the nearest point of the landmark's footprint to the target's centre lies
  within 30° of the relation's axis and fail beyond 60° (the robot's frame of reference: left is
  the camera's left, behind is away from it);
- "close to", "next to" and "beside" hold when the footprints are at most 6 cm apart and fail
  from 12 cm; "near" holds up to 12 cm and fails from 22 cm;
- "on the left"/"on the right": the object's centre in the left (right) 35 % of the image, not
  in it beyond 45 %; after "the" ("the object on the left", the grounding paper's relative
  location) the same measured among the candidates, from the leftmost to the rightmost of the
  objects the other words fit, when there are two or more spread over 5 % of the image;
- tall: meant tall (17–25 cm); short: at most 10 cm high; big: a big flat object, small: a small
  one (a tall thin object is vague for size);
- an object's colour is the name its author painted it with when that colour covers at least
  60 % of its surface (vague for colour words below);
- an object of which the camera sees less than half (or fewer than 200 pixels) is vague for
  everything: whether it counts depends on how much of it one sees.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace

import numpy as np

from kille.evaluation.grounding_scenes import COLOURS, DOMINANT, GeneratedScene, SceneObject

Truth = bool | None
"""True, False or None (vague)."""

PROJECTIVE = {
    "behind": (0.0, 1.0),
    "in front of": (0.0, -1.0),
    "to the left of": (-1.0, 0.0),
    "left of": (-1.0, 0.0),
    "to the right of": (1.0, 0.0),
    "right of": (1.0, 0.0),
}
"""Projective phrases and their axis on the table (x right, y away from the camera)."""
TOPOLOGICAL = {"close to": (0.06, 0.12), "next to": (0.06, 0.12), "beside": (0.06, 0.12),
               "near": (0.12, 0.22)}  # fmt: skip
"""Topological phrases: footprint gap (metres) up to which they hold, and from which they fail."""
HOLDS_DEGREES, FAILS_DEGREES = 30.0, 60.0
LEAST_SPREAD = 0.05
"""Candidates spread over less of the image than this are placed by the image position."""


@dataclass(frozen=True)
class View:
    """What the camera shows of each object: visible pixels, the share of it in view and its
    image position (0–1 across)."""

    pixels: dict[str, int]
    visible: dict[str, float]
    across: dict[str, float]

    def seen(self, object_id: str) -> bool:
        """At least half of it and 200 pixels in view."""
        return self.pixels.get(object_id, 0) >= 200 and self.visible.get(object_id, 0.0) >= 0.5


@dataclass(frozen=True)
class Description:
    """A noun phrase's content: adjectives, location, a relation to a landmark (or the table)."""

    colour: str | None = None
    height: str | None = None
    size: str | None = None
    location: str | None = None
    relation: str | None = None
    landmark: Description | None = None
    table: bool = False

    def words(self, plural: bool = False) -> str:
        """The phrase without its determiner: "small red object behind the blue object"."""
        adjectives = [w for w in (self.size, self.height, self.colour) if w]
        noun = "objects" if plural else "object"
        parts = [*adjectives, noun]
        if self.location:
            parts.append(f"on the {self.location}")
        if self.table:
            parts.append("on the table")
        if self.relation and self.landmark is not None:
            parts.append(f"{self.relation} the {self.landmark.words()}")
        return " ".join(parts)

    @property
    def kind(self) -> str:
        """The expression's kind for the report: its one property, or ``combined``."""
        kinds = [k for k, v in (("colour", self.colour), ("height", self.height),
                                ("size", self.size), ("location", self.location)) if v]  # fmt: skip
        if self.relation:
            return f"relation: {self.relation}"
        if self.table:
            return "on the table"
        if not kinds:
            return "any object"
        return kinds[0] if len(kinds) == 1 else "combined"


@dataclass(frozen=True)
class Case:
    """One utterance and the answer its author expects.

    Attributes:
        scene: The scene's name.
        utterance: What the tutor says.
        kind: The expression's kind (colour, height, relation: behind, …).
        determiner: ``the``, ``a``, ``all the``, ``the (plural)``, ``every``, ``bare plural``.
        act: The question or instruction form (see :data:`FORMS`).
        expected: ``one``, ``any``, ``all``, ``none`` or ``ambiguous``.
        referents: The ids the description fits (the target for ``one``).
        colour: For "What colour is …?", the colour the reply must name.
    """

    scene: str
    utterance: str
    kind: str
    determiner: str
    act: str
    expected: str
    referents: tuple[str, ...]
    colour: str | None = None


def holds(scene: GeneratedScene, view: View, description: Description, item: SceneObject) -> Truth:
    """Whether the description fits the object (None when that is vague)."""
    if not view.seen(item.id):
        return None
    truths: list[Truth] = []
    if description.colour:
        truths.append(colour_truth(item, description.colour))
    if description.height:
        truths.append(item.body == "tall" if description.height == "tall" else item.height <= 0.1)
    if description.size:
        truths.append(size_truth(item, description.size))
    if description.location:
        truths.append(location_truth(view.across[item.id], description.location))
    if description.relation and description.landmark is not None:
        landmarks = fitting(scene, view, description.landmark)
        if landmarks is None or len(landmarks) != 1:
            return None
        if landmarks[0] == item.id:
            return False
        truths.append(relation_truth(description.relation, item, scene.object(landmarks[0])))
    return conjunction(truths)


def fitting(
    scene: GeneratedScene, view: View, description: Description, relative: bool = False
) -> list[str] | None:
    """The ids the description fits, or None when it is vague for some object (``relative``:
    its location word read among the candidates, as after "the": :func:`relative_fitting`)."""
    if relative and description.location:
        return relative_fitting(scene, view, description)
    found = []
    for item in scene.objects:
        truth = holds(scene, view, description, item)
        if truth is None:
            if not view.seen(item.id) and not _could_fit(description, item):
                continue
            return None
        if truth:
            found.append(item.id)
    return found


def relative_fitting(
    scene: GeneratedScene, view: View, description: Description
) -> list[str] | None:
    """ "The object on the left": the location word placed among the candidates (the objects
    the other words fit), their image positions rescaled from the leftmost (0) to the rightmost
    (1) and judged as :func:`location_truth` judges the image; with one candidate, or candidates
    spread over less than :data:`LEAST_SPREAD` of the image, the image position counts."""
    assert description.location is not None
    candidates = fitting(scene, view, replace(description, location=None))
    if candidates is None:
        return None
    places = [view.across[item] for item in candidates]
    if len(candidates) < 2 or max(places) - min(places) < LEAST_SPREAD:
        return fitting(scene, view, description)
    low, span = min(places), max(places) - min(places)
    truths = [location_truth((place - low) / span, description.location) for place in places]
    if any(truth is None for truth in truths):
        return None
    return [item for item, truth in zip(candidates, truths, strict=True) if truth]


def _could_fit(description: Description, item: SceneObject) -> bool:
    """Whether a hidden object might fit (its colour and body agree): then the case is vague."""
    if description.colour and colour_truth(item, description.colour) is False:
        return False
    if description.height == "tall" and item.body != "tall":
        return False
    if description.height == "short" and item.height > 0.1:
        return False
    return not (description.size and size_truth(item, description.size) is False)


def conjunction(truths: list[Truth]) -> Truth:
    """False if any is False, else None if any is vague, else True."""
    if any(t is False for t in truths):
        return False
    return None if any(t is None for t in truths) else True


def colour_truth(item: SceneObject, word: str) -> Truth:
    """The author's colour name, when it covers most of the object."""
    return item.colour == word if item.colour_share >= DOMINANT else None


def size_truth(item: SceneObject, word: str) -> Truth:
    """Big: a big flat object; small: a small one; tall thin objects are vague."""
    if item.body == "tall":
        return None
    return (item.body == "big") == (word == "big")


def location_truth(across: float, word: str) -> Truth:
    """In the left or right 35 % of the image; not beyond 45 %."""
    position = across if word == "left" else 1.0 - across
    if position <= 0.35:
        return True
    return False if position >= 0.45 else None


def relation_truth(relation: str, target: SceneObject, landmark: SceneObject) -> Truth:
    """A relation from the target to the landmark, by their footprints on the table."""
    x0, x1, y0, y1 = landmark.footprint()
    nearest = (min(max(target.x, x0), x1), min(max(target.y, y0), y1))
    offset = np.subtract((target.x, target.y), nearest)
    if relation in PROJECTIVE:
        length = float(np.linalg.norm(offset))
        if length < 0.01:
            return None
        cosine = float(offset @ np.asarray(PROJECTIVE[relation])) / length
        angle = math.degrees(math.acos(max(-1.0, min(1.0, cosine))))
        if angle <= HOLDS_DEGREES:
            return True
        return False if angle >= FAILS_DEGREES else None
    near, far = TOPOLOGICAL[relation]
    gap = footprint_gap(target, landmark)
    if gap <= near:
        return True
    return False if gap >= far else None


def footprint_gap(a: SceneObject, b: SceneObject) -> float:
    """Distance between two footprints (0 when they touch)."""
    ax0, ax1, ay0, ay1 = a.footprint()
    bx0, bx1, by0, by1 = b.footprint()
    dx = max(bx0 - ax1, ax0 - bx1, 0.0)
    dy = max(by0 - ay1, ay0 - by1, 0.0)
    return math.hypot(dx, dy)


FORMS: dict[str, Callable[[str], str]] = {
    "AskSee": lambda np_: f"Do you see {np_}?",
    "AskExists": lambda np_: f"Is there {np_}?",
    "AssertExists": lambda np_: f"There is {np_}.",
    "Instruct": lambda np_: f"Pick up {np_}.",
    "AskWhere": lambda np_: f"Where is {np_}?",
    "AskAttribute": lambda np_: f"What colour is {np_}?",
}
"""The papers' questions, statements and instructions, by act."""

DETERMINERS = ("the", "a", "all the", "the (plural)", "every", "bare plural")
KINDS = ("colour", "height", "size", "location", "combined", "on the table",
         *(f"relation: {r}" for r in [*PROJECTIVE, *TOPOLOGICAL]))  # fmt: skip
"""The kinds of expression the report measures one by one."""
QUOTA_ATTEMPTS = 20
"""Descriptions drawn for a kind in a scene before the scene is taken to allow no more."""
QUOTA_PER_SCENE = 3
"""Most cases of one kind the quota adds in one scene."""


def indefinite(words: str) -> str:
    """The indefinite article before ``words``: "an" before a vowel ("an orange object")."""
    return "an" if words[:1].lower() in tuple("aeiou") else "a"


def generate_cases(
    scene: GeneratedScene, view: View, count: int, rng: np.random.Generator
) -> list[Case]:
    """``count`` cases (fewer if the scene allows no more) drawn from the grammar."""
    cases: list[Case] = []
    seen: set[str] = set()
    for _ in range(count * 20):
        if len(cases) >= count:
            break
        description = _description(scene, view, rng)
        fits = fitting(scene, view, description) if description else None
        if description is None or fits is None:
            continue
        case = _case(scene, description, fits, rng, fitting(scene, view, description, True))
        if case is not None and case.utterance not in seen:
            seen.add(case.utterance)
            cases.append(case)
    return cases


def quota_cases(
    scene: GeneratedScene,
    view: View,
    wanted: Mapping[str, int],
    asked: set[str],
    rng: np.random.Generator,
) -> list[Case]:
    """Up to ``wanted[kind]`` more cases of each kind (of :data:`KINDS`, at most
    :data:`QUOTA_PER_SCENE`) as far as the scene allows, none of them an utterance in ``asked``:
    the run's quota keeps every kind measured on enough cases."""
    cases = []
    for kind, count in wanted.items():
        made = 0
        for _ in range(QUOTA_ATTEMPTS):
            if made >= min(count, QUOTA_PER_SCENE):
                break
            description = _description(scene, view, rng, kind)
            fits = fitting(scene, view, description) if description else None
            if description is None or fits is None or description.kind != kind:
                continue
            case = _case(scene, description, fits, rng, fitting(scene, view, description, True))
            if case is not None and case.utterance not in asked:
                asked.add(case.utterance)
                cases.append(case)
                made += 1
    return cases


def _description(
    scene: GeneratedScene, view: View, rng: np.random.Generator, wanted: str | None = None
) -> Description | None:
    """A description built around an object of the scene (or a colour it lacks); of the kind
    ``wanted`` (one of :data:`KINDS`) when given, else of a drawn kind."""
    visible = [o for o in scene.objects if view.seen(o.id)]
    anchor = visible[int(rng.integers(len(visible)))] if visible else None
    relation = None
    if wanted is None:
        kind = str(rng.choice(["colour", "colour", "height", "size", "location", "relation",
                               "relation", "relation", "table", "combined"]))  # fmt: skip
    elif wanted.startswith("relation: "):
        kind, relation = "relation", wanted.removeprefix("relation: ")
    else:
        kind = "table" if wanted == "on the table" else wanted
    colour = (
        anchor.colour
        if anchor is not None and rng.random() < 0.85
        else str(rng.choice(list(COLOURS)))
    )
    height = None if anchor is None else "tall" if anchor.body == "tall" else "short"
    if kind == "colour":
        return Description(colour=colour)
    if kind == "height":
        return Description(height=height or "tall")
    if kind == "size":
        return Description(size="big" if anchor is not None and anchor.body == "big" else "small")
    if kind == "location":
        return Description(location=str(rng.choice(["left", "right"])))
    if kind == "table":
        return Description(colour=colour, table=True)
    if kind == "combined":
        return Description(
            colour=colour,
            height=height if rng.random() < 0.6 else None,
            location=str(rng.choice(["left", "right"])) if rng.random() < 0.5 else None,
        )
    return _relational(scene, view, rng, colour, relation)


def _relational(
    scene: GeneratedScene,
    view: View,
    rng: np.random.Generator,
    colour: str,
    relation: str | None = None,
) -> Description | None:
    """ "the red object behind the blue object": the landmark is described uniquely."""
    landmarks = []
    for item in scene.objects:
        for landmark in (Description(colour=item.colour),
                         Description(colour=item.colour, height="tall" if item.body == "tall"
                                     else "short")):  # fmt: skip
            if fitting(scene, view, landmark) == [item.id]:
                landmarks.append(landmark)
                break
    if not landmarks:
        return None
    landmark = landmarks[int(rng.integers(len(landmarks)))]
    relation = relation or str(rng.choice([*PROJECTIVE, *TOPOLOGICAL]))
    return Description(colour=colour if rng.random() < 0.5 else None, relation=relation,
                       landmark=landmark)  # fmt: skip


def _case(
    scene: GeneratedScene,
    description: Description,
    fits: list[str],
    rng: np.random.Generator,
    relative_fits: list[str] | None,
) -> Case | None:
    """A case of the description with a drawn determiner and form (``relative_fits``: what it
    fits after "the", its location word read among the candidates); None when that is vague."""
    determiner = str(rng.choice(DETERMINERS, p=[0.4, 0.2, 0.1, 0.1, 0.1, 0.1]))
    act = str(rng.choice(list(FORMS), p=[0.35, 0.15, 0.1, 0.15, 0.1, 0.15]))
    if determiner != "the" and act in ("AskWhere", "AskAttribute"):
        act = "AskSee"
    if determiner != "a" and act == "AssertExists":
        act = "Instruct"
    if determiner == "bare plural" and act != "AskExists":
        act = "AskExists"
    if act == "AskExists" and determiner in ("the", "all the", "the (plural)", "every"):
        act = "AskSee"
    plural = determiner in ("all the", "the (plural)", "bare plural")
    words = description.words(plural)
    phrase = {
        "the": f"the {words}",
        "a": f"{indefinite(words)} {words}",
        "all the": f"all the {words}",
        "the (plural)": f"the {words}",
        "every": f"every {words}",
        "bare plural": words,
    }[determiner]
    utterance = FORMS[act](phrase)
    if determiner == "bare plural":
        utterance = f"Are there {phrase}?"
    if determiner == "the":
        if relative_fits is None:
            return None
        fits = relative_fits
    if not fits:
        expected = "none"
    elif determiner == "the":
        expected = "one" if len(fits) == 1 else "ambiguous"
    elif determiner in ("a", "bare plural"):
        expected = "any"
    else:
        expected = "all"
    colour = None
    if act == "AskAttribute" and expected == "one":
        target = scene.object(fits[0])
        if target.colour_share < DOMINANT:
            return None
        colour = target.colour
    utterance = utterance[0].upper() + utterance[1:]
    return Case(scene.name, utterance, description.kind, determiner, act, expected,
                tuple(fits), colour)  # fmt: skip
