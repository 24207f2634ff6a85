import numpy as np
import pytest

from kille.errors import PerceptionError
from kille.perception.relations import (
    DESCRIPTIONS,
    RelationClassifier,
    RelationExample,
    RelationModel,
    relative_offset,
)

LANDMARK = (0.0, 0.05, 0.9)


def _around(offset):
    return (LANDMARK[0] + offset[0], LANDMARK[1] + offset[1], LANDMARK[2] + offset[2])


def _taught() -> RelationModel:
    """The paper's split frame of reference: left = +x, behind = +z (away from the robot)."""
    model = RelationModel()
    rng = np.random.default_rng(0)
    for description, direction in [
        ("to the left of", (1, 0, 0)),
        ("to the right of", (-1, 0, 0)),
        ("behind", (0, 0, 1)),
        ("in front of", (0, 0, -1)),
    ]:
        for distance in (0.15, 0.3):
            for _ in range(3):
                jitter = rng.normal(0, 0.02, 3)
                offset = np.asarray(direction) * distance + jitter
                model.learn(description, _around(tuple(offset)), LANDMARK)
    return model


def test_offsets_are_relative_to_the_landmark():
    assert relative_offset((0.3, 0.1, 1.0), (0.1, 0.1, 0.8)) == pytest.approx((0.2, 0.0, 0.2))


def test_learned_relations_describe_new_positions():
    model = _taught()
    assert len(model.examples_) == 24
    for offset, expected in [
        ((0.25, 0.0, 0.02), "to the left of"),
        ((-0.2, 0.01, 0.0), "to the right of"),
        ((0.0, 0.0, 0.25), "behind"),
        ((0.02, 0.0, -0.2), "in front of"),
    ]:
        distribution = model.describe(_around(offset), LANDMARK)
        assert next(iter(distribution)) == expected
        assert sum(distribution.values()) == pytest.approx(1.0)
        assert list(distribution.values()) == sorted(distribution.values(), reverse=True)


def test_one_and_two_descriptions_are_handled():
    model = RelationModel()
    assert model.describe(_around((0.1, 0, 0)), LANDMARK) == {}
    model.learn("near", _around((0.05, 0, 0)), LANDMARK)
    assert model.describe(_around((0.5, 0, 0)), LANDMARK) == {"near": 1.0}
    model.learn("far from", _around((0.6, 0, 0)), LANDMARK)
    close = model.describe(_around((0.04, 0, 0)), LANDMARK)
    far = model.describe(_around((0.7, 0, 0)), LANDMARK)
    assert close["near"] > 0.5 > far["near"]
    assert close["near"] + close["far from"] == pytest.approx(1.0)


def test_the_classifier_follows_scikit_learn_conventions():
    classifier = RelationClassifier(C=0.5, random_state=3)
    assert classifier.fit([(1, 0, 0), (-1, 0, 0)], ["left", "right"]) is classifier
    assert classifier.classes_.tolist() == ["left", "right"]
    probabilities = classifier.predict_proba([(2, 0, 0), (-2, 0, 0)])
    assert probabilities.shape == (2, 2)
    assert probabilities[0, 0] > 0.5 and probabilities[1, 1] > 0.5


def test_bad_input_is_an_error():
    with pytest.raises(PerceptionError, match="need examples"):
        RelationClassifier().fit([], [])
    with pytest.raises(PerceptionError, match="not been fitted"):
        RelationClassifier().predict_proba([(0, 0, 0)])
    with pytest.raises(PerceptionError, match="must not be empty"):
        RelationModel().learn(" ", (0, 0, 1), (0, 0, 1))


def test_fit_replaces_the_examples():
    model = _taught().fit([RelationExample("near", (0.0, 0.0, 0.05))])
    assert model.describe((0, 0, 1), (0, 0, 1)) == {"near": 1.0}


def test_topological_descriptions_are_learned_from_distance():
    model = RelationModel()
    rng = np.random.default_rng(1)
    for _ in range(12):
        angle = rng.uniform(0, 2 * np.pi)
        near = 0.06 * np.array([np.cos(angle), 0.0, np.sin(angle)])
        model.learn("near", _around(tuple(near)), LANDMARK)
        side = "to the left of" if np.cos(angle) > 0 else "to the right of"
        model.learn(side, _around(tuple(5 * near)), LANDMARK)
    for angle in np.linspace(0.1, 2 * np.pi, 6, endpoint=False):
        direction = np.array([np.cos(angle), 0.0, np.sin(angle)])
        if abs(direction[0]) < 0.6:  # mostly sideways: left or right is clear
            continue
        assert next(iter(model.describe(_around(tuple(0.04 * direction)), LANDMARK))) == "near"
        far = next(iter(model.describe(_around(tuple(0.35 * direction)), LANDMARK)))
        assert far == ("to the left of" if direction[0] > 0 else "to the right of")


def test_the_papers_six_descriptions_at_its_sixteen_locations():
    """Section 5.2: 8 directions 45 degrees apart at two distances, each shown three times."""
    model = RelationModel()
    rng = np.random.default_rng(4)
    for _ in range(3):
        for step in range(8):
            angle = np.radians(45 * step)
            direction = np.array([np.cos(angle), 0.0, np.sin(angle)])
            for distance in (0.12, 0.3):
                offset = direction * distance + rng.normal(0, 0.01, 3)
                model.learn(
                    _paper_description(direction, distance), _around(tuple(offset)), LANDMARK
                )
    assert set(e.description for e in model.examples_) == set(DESCRIPTIONS)
    distribution = model.describe(_around((0.3, 0.0, 0.0)), LANDMARK)
    assert set(distribution) == set(DESCRIPTIONS)
    assert next(iter(distribution)) == "to the left of"
    assert next(iter(model.describe(_around((0.0, 0.0, 0.3)), LANDMARK))) == "behind"


def _paper_description(direction, distance):
    """The tutor's split frame of reference: left = +x, behind = away from the robot (+z);
    at the short distance diagonal positions are "near" or "close to"."""
    x, _, z = direction
    if distance < 0.2 and abs(abs(x) - abs(z)) < 0.1:
        return "near" if x * z > 0 else "close to"
    if abs(x) >= abs(z):
        return "to the left of" if x > 0 else "to the right of"
    return "behind" if z > 0 else "in front of"
