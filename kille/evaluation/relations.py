"""The paper's spatial-relation experiment: teaching six descriptions, judged by two evaluators.

Geometry (world frame: x to the robot's right, y away from the robot, z up): the landmark (the
car) is held at :data:`LANDMARK` in the presentation area; the target (the book) at 16 locations
around it, 8 directions 45° apart on two rings (:data:`RINGS`, ellipses because the depth band
the agent segments is only 30 cm deep). Where the book would hide the car (in front of it) it is
held 13 cm lower, and behind the car 6 cm higher so the two stay apart in depth and in the image
(the paper relaxed its front locations for the same reason).

The tutor sits opposite the robot and uses the paper's split frame of reference: "in front of"
is towards the robot, "behind" away from it, "to the left of" is the tutor's left (the robot's
right, +x) and "to the right of" the tutor's right; "near" and "close to" hold on the inner ring.
Teaching: each location three times in random order, the tutor choosing among the descriptions
that hold there (:data:`TUTOR_WEIGHTS`). Testing: each location twice in random order; each
evaluator writes down a description (:class:`Evaluator`), the agent is asked "Where is the
book?", and each evaluator judges its answer: the same as theirs (independent), another that
holds there (secondary), or incorrect.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray
from sklearn.metrics import cohen_kappa_score

from kille.agent.agent import DEFAULT_SCANS
from kille.backends.synthetic.backend import SyntheticBackend
from kille.evaluation.progress import Progress
from kille.evaluation.reporting import (
    Cell,
    Report,
    bar_chart,
    heat_map,
    picture_sheet,
    probability_maps,
    write_csv,
)
from kille.evaluation.tutor import WORLDS, SimulatedTutor, evaluation_scene

LEFT, RIGHT, FRONT, BEHIND, NEAR, CLOSE = (
    "to the left of",
    "to the right of",
    "in front of",
    "behind",
    "near",
    "close to",
)
DESCRIPTIONS = (BEHIND, FRONT, LEFT, RIGHT, CLOSE, NEAR)
"""The six descriptions, in the order of the paper's Table 3."""

SHORT = {
    BEHIND: "behind",
    FRONT: "front",
    LEFT: "left",
    RIGHT: "right",
    CLOSE: "close",
    NEAR: "near",
}
"""The paper's short names."""

TARGET, LANDMARK_OBJECT = "book-1", "car-1"
LANDMARK = (0.0, 0.78, 0.17)
"""Where the landmark is held (world metres)."""
RINGS = {"near": (0.25, 0.10), "far": (0.35, 0.15)}
"""Half axes (across, in depth) of the two rings of locations, metres."""
LOWER_IN_FRONT, HIGHER_BEHIND = 0.13, 0.06
TEACHING_REPEATS, TEST_REPEATS = 3, 2

TUTOR_WEIGHTS = {BEHIND: 3.0, FRONT: 3.0, LEFT: 3.0, RIGHT: 3.0, CLOSE: 1.0, NEAR: 1.0}
"""How readily the tutor uses a description where it holds (relative, per location)."""

PAPER_TABLE2 = {
    "Independent": (8, 7, 15),
    "Secondary": (11, 13, 24),
    "Indep. + Second.": (19, 20, 39),
    "Incorrect": (13, 12, 25),
}
"""The paper's Table 2 counts: evaluator 1, evaluator 2, both (of 32, 32, 64)."""
PAPER_KAPPA = {"evaluators": 0.4313, "evaluators and system": 0.0537}
PAPER_EVALUATOR_AGREEMENT = 0.5313

_DESCRIBED = re.compile(r"^The (?P<target>.+?) is (?P<relation>.+) the (?P<landmark>.+?)\.$")


@dataclass(frozen=True)
class Location:
    """One of the 16 locations of the target around the landmark."""

    number: int
    direction: int
    ring: str

    @property
    def offset(self) -> tuple[float, float, float]:
        """The target's world offset from the landmark (metres)."""
        across, depth = RINGS[self.ring]
        angle = math.radians(self.direction)
        dx, dy = across * math.cos(angle), depth * math.sin(angle)
        dz = -LOWER_IN_FRONT if dy < -1e-6 else HIGHER_BEHIND if dy > 1e-6 else 0.0
        return (round(dx, 4), round(dy, 4), dz)

    def holds(self, description: str) -> bool:
        """Whether ``description`` is true here (split frame of reference)."""
        dx, dy, _ = self.offset
        tests = {
            LEFT: dx > 1e-6,
            RIGHT: dx < -1e-6,
            BEHIND: dy > 1e-6,
            FRONT: dy < -1e-6,
            NEAR: self.ring == "near",
            CLOSE: self.ring == "near",
        }
        return tests[description]

    def applicable(self) -> tuple[str, ...]:
        """The descriptions that hold here."""
        return tuple(d for d in DESCRIPTIONS if self.holds(d))


LOCATIONS = tuple(
    Location(index * 8 + k + 1, 45 * k, ring) for index, ring in enumerate(RINGS) for k in range(8)
)
"""The 16 locations: 1–8 on the near ring, 9–16 on the far ring; direction 0° is +x."""


@dataclass(frozen=True)
class Evaluator:
    """A simulated evaluator: the description they would choose, and which they accept.

    Attributes:
        name: How the report names them.
        preference: Descriptions, most preferred first: they choose the first they accept.
        topological_on_diagonals: Whether they say "close to" at an inner-ring diagonal
            (where two projective descriptions compete) instead of a projective one.
        tolerance: The widest angle (degrees, on the table) between the book's direction from
            the car and a projective description's axis at which they accept the description
            (90: wherever it holds).
    """

    name: str
    preference: tuple[str, ...]
    topological_on_diagonals: bool = False
    tolerance: float = 90.0

    def accepts(self, location: Location, description: str) -> bool:
        """Whether this evaluator finds ``description`` right at the location."""
        if not location.holds(description):
            return False
        if description in (NEAR, CLOSE) or self.tolerance >= 90.0:
            return True
        dx, dy, _ = location.offset
        across = math.degrees(math.atan2(abs(dy), abs(dx)))
        off_axis = across if description in (LEFT, RIGHT) else 90.0 - across
        return off_axis <= self.tolerance

    def choose(self, location: Location) -> str:
        """The description this evaluator writes down for the location."""
        if self.topological_on_diagonals and location.ring == "near" and location.direction % 90:
            return CLOSE
        return next(d for d in self.preference if self.accepts(location, d))

    def judge(self, location: Location, system: str | None) -> str:
        """``Independent``, ``Secondary`` or ``Incorrect`` for the system's description."""
        if system is None or system not in DESCRIPTIONS or not self.accepts(location, system):
            return "Incorrect"
        return "Independent" if system == self.choose(location) else "Secondary"


EVALUATORS = (
    Evaluator("Evaluator 1", (FRONT, BEHIND, LEFT, RIGHT, CLOSE, NEAR)),
    Evaluator("Evaluator 2", (LEFT, RIGHT, FRONT, BEHIND, CLOSE, NEAR), True),
)
"""The easy world's evaluators. Evaluator 1 (also the tutor) prefers the robot's axis
(front/behind) where two projective descriptions hold; evaluator 2 prefers left/right there, and
"close to" at the inner diagonals. Both accept any description that holds."""

DISAGREEING_EVALUATORS = (
    Evaluator("Evaluator 1", (FRONT, BEHIND, LEFT, RIGHT, CLOSE, NEAR), tolerance=70.0),
    Evaluator("Evaluator 2", (LEFT, RIGHT, FRONT, BEHIND, CLOSE, NEAR), True, tolerance=60.0),
)
"""The hard world's evaluators: the same choices, but they disagree on what is acceptable, as
the paper's humans did. At the diagonals the book lies 22–23° off the left/right axis and 67–68°
off the front/behind axis (the rings are ellipses); evaluator 1 (the tutor) accepts a
projective description up to 70° off its axis, so everything the tutor taught, evaluator 2 only
up to 60°, so "in front of" and "behind" at a diagonal are wrong to them."""


def evaluators_of(world: str) -> tuple[Evaluator, Evaluator]:
    """The evaluators of a world: lenient in the easy one, disagreeing in the hard one."""
    first, second = EVALUATORS if world == "easy" else DISAGREEING_EVALUATORS
    return first, second


@dataclass(frozen=True)
class Lesson:
    """One teaching presentation."""

    location: Location
    description: str
    reply: str


@dataclass(frozen=True)
class Test:
    """One test placement: the evaluators' choices and the system's description."""

    location: Location
    choices: tuple[str, ...]
    reply: str
    system: str | None
    evaluators: tuple[Evaluator, ...] = EVALUATORS
    picture: NDArray[np.uint8] | None = field(default=None, compare=False, repr=False)

    @property
    def judgements(self) -> tuple[str, ...]:
        """Each evaluator's judgement of the system's description."""
        return tuple(e.judge(self.location, self.system) for e in self.evaluators)


@dataclass(frozen=True)
class RelationsSetting:
    """What a relations run does.

    Attributes:
        seed: Seeds the orders, the tutor's choices and the sensor noise.
        teaching_repeats: Presentations per location while teaching (paper: 3).
        test_repeats: Test placements per location (paper: 2).
        scans: Consecutive scans per observation of the agent.
        world: The world (:data:`~kille.evaluation.tutor.WORLDS`); the hard one has the
            disagreeing evaluators (:data:`DISAGREEING_EVALUATORS`).
    """

    seed: int = 0
    teaching_repeats: int = TEACHING_REPEATS
    test_repeats: int = TEST_REPEATS
    scans: int = DEFAULT_SCANS
    world: str = "easy"


def relations_steps(setting: RelationsSetting) -> int:
    """Dialogue turns of the protocol, for the progress bar."""
    return 4 + len(LOCATIONS) * (setting.teaching_repeats + setting.test_repeats)


def run_relations(
    setting: RelationsSetting, out: Path, progress: Progress | None = None
) -> tuple[list[Lesson], list[Test]]:
    """Run the protocol and write report.md, CSV files and plots into ``out``."""
    progress = progress or Progress(relations_steps(setting), "relations", enabled=False)
    out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng([setting.seed, 29])
    scene = evaluation_scene(setting.seed, world=setting.world)
    with SimulatedTutor(scene, setting.seed, scans=setting.scans) as tutor:
        for object_id, category in [(TARGET, "book"), (LANDMARK_OBJECT, "car")] * 2:
            tutor.teach(object_id, category)
            progress.advance()
        tutor.backend.show(None)
        tutor.backend.jitter(0.0, 0.0)
        lessons = [
            _teach(tutor, location, rng, progress)
            for location in _order(setting.teaching_repeats, rng)
        ]
        tests = [
            _test(tutor, location, setting.world, progress)
            for location in _order(setting.test_repeats, rng)
        ]
        examples = [(e.description, e.offset) for e in tutor.agent.perception.relations.examples_]
        classifier = tutor.agent.perception.relations.classifier_
        templates = _templates(classifier, examples) if classifier is not None else None
    progress.close()
    write_relations_report(setting, lessons, tests, examples, templates, out)
    return lessons, tests


def _order(repeats: int, rng: np.random.Generator) -> list[Location]:
    locations = [location for location in LOCATIONS for _ in range(repeats)]
    return [locations[i] for i in rng.permutation(len(locations))]


def hold(backend: SyntheticBackend, location: Location) -> None:
    """Hold the landmark at :data:`LANDMARK` and the target at the location around it."""
    for object_id in (LANDMARK_OBJECT, TARGET):
        if backend.pose(object_id) is None:
            backend.place(object_id, 0.0, 1.5, yaw=0.0)
    target = tuple(a + b for a, b in zip(LANDMARK, location.offset, strict=True))
    for object_id, position in ((LANDMARK_OBJECT, LANDMARK), (TARGET, target)):
        pose = backend.pose(object_id)
        assert pose is not None
        backend.move(object_id, *(p - q for p, q in zip(position, pose.position, strict=True)))


def _teach(
    tutor: SimulatedTutor, location: Location, rng: np.random.Generator, progress: Progress
) -> Lesson:
    hold(tutor.backend, location)
    candidates = location.applicable()
    weights = np.array([TUTOR_WEIGHTS[d] for d in candidates])
    description = candidates[int(rng.choice(len(candidates), p=weights / weights.sum()))]
    reply = tutor.agent.say(f"The book is {description} the car.").reply or ""
    progress.advance()
    return Lesson(location, description, reply)


def _test(tutor: SimulatedTutor, location: Location, world: str, progress: Progress) -> Test:
    hold(tutor.backend, location)
    evaluators = evaluators_of(world)
    choices = tuple(e.choose(location) for e in evaluators)
    reply = tutor.agent.say("Where is the book?").reply or ""
    progress.advance()
    picture = np.asarray(cv2.resize(tutor.agent.frame().rgb, (320, 240)), dtype=np.uint8)
    return Test(location, choices, reply, described_relation(reply), evaluators, picture)


INVERSE = {LEFT: RIGHT, RIGHT: LEFT, FRONT: BEHIND, BEHIND: FRONT, NEAR: NEAR, CLOSE: CLOSE}
"""What the book is to the car when the car is so to the book (in the split frame of reference
"to the left of" and "to the right of" are one axis seen from one side, likewise front/behind)."""


def described_relation(reply: str) -> str | None:
    """The book's relation to the car in "The book is to the left of the car." or, inverted, in
    "The car is to the right of the book." (None for other replies)."""
    match = _DESCRIBED.match(reply.strip())
    if match is None:
        return None
    pair, relation = (match.group("target"), match.group("landmark")), match.group("relation")
    if pair == ("book", "car"):
        return relation
    if pair == ("car", "book"):
        return INVERSE.get(relation)
    return None


def inverted(reply: str) -> bool:
    """Whether the reply describes the car relative to the book."""
    match = _DESCRIBED.match(reply.strip())
    return match is not None and match.group("target") == "car"


# ---------------------------------------------------------------------------- statistics


def judgement_counts(tests: Sequence[Test]) -> dict[str, tuple[int, int, int]]:
    """Table 2: counts per evaluator and together of each kind of match."""
    counts: dict[str, list[int]] = {k: [0, 0, 0] for k in ("Independent", "Secondary", "Incorrect")}
    for test in tests:
        for index, judgement in enumerate(test.judgements):
            counts[judgement][index] += 1
            counts[judgement][2] += 1
    independent, secondary = counts["Independent"], counts["Secondary"]
    accepted = [a + b for a, b in zip(independent, secondary, strict=True)]
    return {
        "Independent": tuple(independent),  # type: ignore[dict-item]
        "Secondary": tuple(secondary),  # type: ignore[dict-item]
        "Indep. + Second.": tuple(accepted),  # type: ignore[dict-item]
        "Incorrect": tuple(counts["Incorrect"]),  # type: ignore[dict-item]
    }


def confusion(tests: Sequence[Test]) -> np.ndarray:
    """Table 3: evaluators' choices (rows) × the system's description (columns; last: none)."""
    matrix = np.zeros((len(DESCRIPTIONS), len(DESCRIPTIONS) + 1), dtype=np.int64)
    for test in tests:
        column = DESCRIPTIONS.index(test.system) if test.system in DESCRIPTIONS else -1
        for choice in test.choices:
            matrix[DESCRIPTIONS.index(choice), column] += 1
    return matrix


def kappa(first: Sequence[str | None], second: Sequence[str | None]) -> float:
    """Cohen's kappa of two label sequences (1.0 when both are one and the same constant)."""
    a = [value or "none" for value in first]
    b = [value or "none" for value in second]
    if a == b:
        return 1.0
    return float(cohen_kappa_score(a, b, labels=[*DESCRIPTIONS, "none"]))


def kappas(tests: Sequence[Test]) -> dict[str, float]:
    """Kappa between the evaluators, each evaluator and the system, and both and the system."""
    first = [t.choices[0] for t in tests]
    second = [t.choices[1] for t in tests]
    system = [t.system for t in tests]
    return {
        "evaluators": kappa(first, second),
        "evaluator 1 and system": kappa(first, system),
        "evaluator 2 and system": kappa(second, system),
        "evaluators and system": kappa(first + second, system + system),
    }


def mean_offsets(
    examples: Sequence[tuple[str, tuple[float, float, float]]],
) -> dict[str, tuple[float, ...]]:
    """Figure 4: the mean learned offset (x, y, z, camera frame) per description."""
    means: dict[str, tuple[float, ...]] = {}
    for description in dict.fromkeys(d for d, _ in examples):
        points = np.array([o for d, o in examples if d == description])
        means[description] = (*(float(v) for v in points.mean(axis=0)), len(points))
    return means


Templates = tuple[list[str], np.ndarray, np.ndarray, np.ndarray]


def _templates(classifier: object, examples: Sequence[tuple[str, tuple[float, ...]]]) -> Templates:
    """Each description's probability over the x–z plane around the landmark, at the mean y
    of that description's examples."""
    xs = np.linspace(-0.45, 0.45, 61)
    zs = np.linspace(-0.25, 0.25, 41)
    grid_x, grid_z = np.meshgrid(xs, zs)
    names = [str(c) for c in classifier.classes_]  # type: ignore[attr-defined]
    planes = []
    for index, name in enumerate(names):
        y = float(np.mean([o[1] for d, o in examples if d == name]))
        points = np.column_stack([grid_x.ravel(), np.full(grid_x.size, y), grid_z.ravel()])
        probabilities = classifier.predict_proba(points)  # type: ignore[attr-defined]
        planes.append(probabilities[:, index].reshape(len(zs), len(xs)))
    return names, xs, zs, np.stack(planes, axis=-1)


# ---------------------------------------------------------------------------- report


def write_relations_report(
    setting: RelationsSetting,
    lessons: Sequence[Lesson],
    tests: Sequence[Test],
    examples: Sequence[tuple[str, tuple[float, float, float]]],
    templates: Templates | None,
    out: Path,
) -> None:
    """report.md, lessons.csv, tests.csv, examples.csv and the plots."""
    _write_raw(lessons, tests, examples, out)
    counts = judgement_counts(tests)
    matrix = confusion(tests)
    agreement = kappas(tests)
    means = mean_offsets(examples)
    columns = [SHORT[d] for d in DESCRIPTIONS] + ["none"]
    heat_map(
        out / "confusion.png",
        matrix.astype(np.float64),
        [SHORT[d] for d in DESCRIPTIONS],
        columns,
        "Evaluators (rows) × system (columns)",
        digits=0,
    )
    if means:
        bar_chart(
            out / "mean_offsets.png",
            [SHORT.get(d, d) for d in means],
            {axis: [m[i] for m in means.values()] for i, axis in enumerate("xyz")},
            "Average x, y, z per description (camera frame, landmark at 0)",
            "metres",
        )
    if templates is not None:
        names, xs, zs, maps = templates
        points = {n: [(o[0], o[2]) for d, o in examples if d == n] for n in names}
        probability_maps(out / "templates.png", names, (xs, zs), maps, points, ("x (m)", "z (m)"))
    report = Report("Learning to describe spatial relations (Tables 2, 3; Figure 4)")
    _setting_section(report, setting, lessons, tests)
    _table2_section(report, counts, len(tests))
    _table3_section(report, matrix, columns)
    _kappa_section(report, tests, agreement)
    _offsets_section(report, means, templates is not None)
    _hardest_section(report, tests, out)
    accepted = counts["Indep. + Second."][2] / max(2 * len(tests), 1)
    report.heading("Target")
    report.text(
        f"Evaluators accept {accepted:.1%} of the system's descriptions (paper: 60.9 %; "
        f"target: at least 85 %): {'met' if accepted >= 0.85 else 'NOT met'}."
    )
    report.write(out / "report.md")


def _hardest_section(report: Report, tests: Sequence[Test], out: Path) -> None:
    """Pictures of the placements whose description an evaluator found wrong."""
    failed = [t for t in tests if "Incorrect" in t.judgements and t.picture is not None]
    if not failed:
        return
    pictures = [
        (
            t.picture,
            f"loc {t.location.number} ({t.location.direction}°, {t.location.ring}): said "
            f"{SHORT.get(t.system or '', 'nothing')}; "
            f"chose {'/'.join(SHORT[c] for c in t.choices)}",
        )
        for t in failed[:12]
        if t.picture is not None
    ]
    picture_sheet(out / "hardest.png", pictures)
    report.heading("What failed")
    report.text(
        f"{len(failed)} of {len(tests)} placements had a description at least one evaluator "
        "found wrong; the camera's view of the first 12 (book and car held, as the agent saw "
        "them), with what the system said and what the evaluators chose:"
    )
    report.image("hardest.png", "placements judged incorrect")


def _write_raw(
    lessons: Sequence[Lesson],
    tests: Sequence[Test],
    examples: Sequence[tuple[str, tuple[float, float, float]]],
    out: Path,
) -> None:
    write_csv(
        out / "lessons.csv",
        ["location", "direction", "ring", "dx", "dy", "dz", "description", "reply"],
        [
            [x.location.number, x.location.direction, x.location.ring, *x.location.offset,
             x.description, x.reply]
            for x in lessons
        ],
    )  # fmt: skip
    write_csv(
        out / "tests.csv",
        ["location", "direction", "ring", "evaluator1", "evaluator2", "system", "reply",
         "judgement1", "judgement2"],
        [
            [t.location.number, t.location.direction, t.location.ring, *t.choices, t.system,
             t.reply, *t.judgements]
            for t in tests
        ],
    )  # fmt: skip
    write_csv(
        out / "examples.csv",
        ["description", "x", "y", "z"],
        [[d, *o] for d, o in examples],
    )


def _setting_section(
    report: Report, setting: RelationsSetting, lessons: Sequence[Lesson], tests: Sequence[Test]
) -> None:
    learned = sum(x.reply.startswith("OK") for x in lessons)
    answered = sum(t.system is not None for t in tests)
    turned = sum(inverted(t.reply) for t in tests)
    report.text(
        f"World: {WORLDS[setting.world].text}; the book and the car are placed, not presented, "
        "so no hand holds them and nothing is blurred by motion. "
        f"Seed {setting.seed}. The agent first learns the book and the car (each shown twice: "
        f'"This is a book."). Teaching: {len(lessons)} presentations ({setting.teaching_repeats} '
        f'per location, random order), "The book is <description> the car."; the agent '
        f"learned {learned} of them (the others: it did not find both objects). Testing: "
        f'{len(tests)} placements ({setting.test_repeats} per location), "Where is the book?"; '
        f"the agent's reply named a relation between the book and the car {answered} times, "
        f'{turned} of them the car\'s to the book ("The car is to the right of the book."), '
        "which the evaluators read as its inverse (the book is to the left of the car; "
        '"close to" and "near" are their own inverses).\n\n'
        "Frame of reference (tutor and evaluators): split, as the paper found its tutor used: "
        "front/behind towards/away from the robot, left/right as the tutor sees it (the tutor "
        'sits opposite the robot, so "to the left of" is the robot\'s right). "near" and '
        '"close to" hold on the inner ring. The tutor chooses among the descriptions that '
        "hold with weights 3 (projective) and 1 (topological). Evaluator 1 (also the tutor) "
        "prefers front/behind where a front/behind and a left/right description both hold and "
        "never chooses a topological one; evaluator 2 prefers left/right there and chooses "
        '"close to" at the inner ring\'s diagonals. ' + _acceptance_text(setting.world) + " "
        '"near" and "close to" are separate relations of the parser, so the agent learns '
        "six descriptions."
    )


def _acceptance_text(world: str) -> str:
    if world == "easy":
        return "Both accept any description that holds."
    first, second = evaluators_of(world)
    return (
        "They disagree on what is acceptable: each accepts a projective description only up to "
        "an angle off its axis (on the table, between the book's direction from the car and the "
        f"description's axis): evaluator 1 up to {first.tolerance:.0f}°, evaluator 2 up to "
        f"{second.tolerance:.0f}°. At the diagonals the book lies 22–23° off the left/right "
        'axis and 67–68° off the front/behind axis, so there "in front of" and "behind" '
        "are right to evaluator 1 and wrong to evaluator 2."
    )


def _table2_section(report: Report, counts: dict[str, tuple[int, int, int]], tests: int) -> None:
    report.heading("Observed agreement between the evaluators and the system (Table 2)")
    rows: list[list[Cell]] = []
    for kind, (first, second, both) in counts.items():
        paper = PAPER_TABLE2[kind]
        rows.append(
            [kind, first, first / max(tests, 1), second, second / max(tests, 1), both,
             both / max(2 * tests, 1), f"{paper[0]} / {paper[1]} / {paper[2]}"]
        )  # fmt: skip
    rows.append(["Total", tests, 1.0, tests, 1.0, 2 * tests, 1.0, "32 / 32 / 64"])
    report.table(
        ["match", "evaluator 1", "", "evaluator 2", "", "1 + 2", "", "paper (1 / 2 / 1+2)"],
        rows,
        digits=4,
    )


def _table3_section(report: Report, matrix: np.ndarray, columns: list[str]) -> None:
    report.heading("Evaluators (rows) × system (columns) (Table 3)")
    rows: list[list[Cell]] = []
    for index, description in enumerate(DESCRIPTIONS):
        rows.append(
            [SHORT[description], *(int(v) for v in matrix[index]), int(matrix[index].sum())]
        )
    rows.append(["Total", *(int(v) for v in matrix.sum(axis=0)), int(matrix.sum())])
    report.table(["", *columns, "Total"], rows)
    report.text(
        'Paper\'s Table 3 (no "none" column): behind 4 2 1 0 0 2; front 0 5 3 3 6 0; left 0 6 1 '
        "0 0 0; right 4 1 3 3 0 1; close 1 9 1 0 1 2; near 1 1 1 0 1 1 (columns behind, front, "
        "left, right, close, near)."
    )
    report.image("confusion.png", "confusion heat map")


def _kappa_section(report: Report, tests: Sequence[Test], agreement: dict[str, float]) -> None:
    report.heading("Cohen's kappa")
    strict = sum(t.choices[0] == t.choices[1] for t in tests) / max(len(tests), 1)
    rows: list[list[Cell]] = [
        [pair, value, PAPER_KAPPA.get(pair)] for pair, value in agreement.items()
    ]
    report.table(["between", "kappa", "paper"], rows, digits=4)
    report.text(
        f"Strict observed agreement between the evaluators: {strict:.4f} (paper: "
        f'{PAPER_EVALUATOR_AGREEMENT}). "evaluators and system" pools both evaluators\' 2 × '
        f"{len(tests)} choices against the system's answers, as the paper's κ = 0.0537 does."
    )


def _offsets_section(report: Report, means: dict[str, tuple[float, ...]], templates: bool) -> None:
    report.heading("Average x, y, z per description (Figure 4)")
    report.text(
        "Offsets of the book's centroid from the car's in the camera frame the agent learns "
        "in (x across to the robot's right, y down, z away from the camera; metres), from the "
        'examples it learned (`examples.csv`). The paper: "to the left of" has positive x, '
        '"behind" positive z, "close"/"near" small values on every axis.'
    )
    rows: list[list[Cell]] = [[d, m[0], m[1], m[2], m[3]] for d, m in means.items()]
    report.table(["description", "x", "y", "z", "examples"], rows)
    if means:
        report.image("mean_offsets.png", "average offsets per description")
    if templates:
        report.text(
            "Spatial templates: the learned classifier's probability of each description over "
            "the x–z plane around the landmark (at the mean y of its examples), with its "
            "examples; the red square is the landmark."
        )
        report.image("templates.png", "spatial templates per description")
