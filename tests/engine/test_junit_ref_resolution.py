"""Port of OpenDial's JUnit test ``opendial.domains.RefResolution`` (test/opendial/domains/
RefResolution.java): parsing referring expressions (``nluTest``) and resolving them against the
objects of the scene (``resolutionTest``) on ``test/domains/refres.xml``, and an underspecified
match (``underspecTest1`` on ``underspectest.xml``), with OpenDial's expected values and
tolerances. (``underspecTest1``'s count of Bayesian-network nodes is a Java internal.)"""

from __future__ import annotations

from pathlib import Path

import pytest

from kille.engine import DialogueSystem, load_domain

DOMAINS = Path(__file__).parent / "data/opendial_repository/test/domains"
MAIN = "properties(ref_main)"

NLU: list[tuple[str, dict[str, str]]] = [
    # the user's utterance, then the most likely value of some variables after it
    ("take the red box", {MAIN: "[type=box, def=def, nb=sg, attr=red]"}),
    ("take the big yellow box", {MAIN: "[type=box, def=def, nb=sg, attr=big, attr=yellow]"}),
    ("take the big and yellow box", {MAIN: "[type=box, def=def, nb=sg, attr=big, attr=yellow]"}),
    (
        "take the big box on your left",
        {MAIN: "[rel=left(agent), type=box, def=def, nb=sg, attr=big]"},
    ),
    ("take one box now", {MAIN: "[def=indef, nb=sg, type=box]"}),
    ("take the small and ugly box ", {MAIN: "[type=box, def=def, nb=sg, attr=small, attr=ugly]"}),
    (
        "now please pick up the book that is behind you",
        {
            MAIN: "[type=book, def=def, nb=sg, rel=behind(ref_behind)]",
            "ref_behind": "you",
            "ref_main": "the book",
        },
    ),
    (
        "could you take the red ball on the desk",
        {
            MAIN: "[type=ball, attr=red, rel=on(ref_on), def=def, nb=sg]",
            "ref_main": "the red ball",
            "ref_on": "the desk",
        },
    ),
    (
        "could you take the red ball next to the window",
        {
            MAIN: "[type=ball, attr=red, rel=next to(ref_next to), def=def, nb=sg]",
            "ref_main": "the red ball",
            "ref_next to": "the window",
        },
    ),
    (
        "could you take the big red ball near the window to your left",
        {
            MAIN: "[type=ball, attr=red, attr=big, rel=near(ref_near), def=def, nb=sg]",
            "ref_main": "the big red ball",
            "ref_near": "the window",
        },
    ),
    (
        "could you take the big red ball near the window and to your left",
        {
            "ref_main": "the big red ball",
        },
    ),
    (
        "and now pick up the books that are on top of the shelf",
        {
            MAIN: "[type=book, rel=top(ref_top), def=def, nb=pl]",
            "properties(ref_top)": "[type=shelf,def=def, nb=sg]",
        },
    ),
    ("and now pick up one book which is big", {MAIN: "[type=book,def=indef, attr=big, nb=sg]"}),
]


ATTACHMENT = [
    (
        "could you take the big red ball near the window to your left",
        {"properties(ref_near)": "[type=window, rel=left(agent), def=def, nb=sg]"},
    ),
    (
        "could you take the big red ball near the window and to your left",
        {
            MAIN: "[type=ball, attr=red, attr=big, rel=left(agent), rel=near(ref_near),"
            " def=def, nb=sg]",
            "properties(ref_near)": "[type=window, def=def, nb=sg]",
            "ref_near": "the window",
        },
    ),
]
"""The checks of ``nluTest`` on "near the window (and) to your left" (kept apart: they hang on
OpenDial's reading of ``*`` and of a None value matched by a template)."""


def started(name: str) -> DialogueSystem:
    system = DialogueSystem(load_domain(DOMAINS / name))
    system.start()
    return system


def best(system: DialogueSystem, variable: str) -> str:
    return str(system.query(variable).best())


def test_nlu() -> None:
    system = started("refres.xml")
    for utterance, expected in NLU[:4]:
        system.add_user_input(utterance)
        for variable, value in expected.items():
            assert system.query(variable).prob(value) == pytest.approx(1.0), utterance
    system.add_user_input("take the big box on the left")
    for side in ("agent", "spk"):
        value = f"[rel=left({side}), type=box, def=def, nb=sg, attr=big]"
        assert system.query(MAIN).prob(value) == pytest.approx(0.5, abs=0.01)
    for utterance, expected in NLU[4:]:
        system.add_user_input(utterance)
        for variable, value in expected.items():
            assert system.query(variable).prob(value) == system.query(variable).items()[0][1], (
                utterance,
                variable,
                system.query(variable),
            )
    system.add_user_input({"and take the red book": 0.5, "and take the wred hook": 0.1})
    found = system.query(MAIN)
    assert found.prob("[type=book,attr=red,def=def,nb=sg]") == pytest.approx(0.5, abs=0.01)
    assert found.prob("[type=hook,attr=wred,def=def,nb=sg]") == pytest.approx(0.1, abs=0.01)


def test_nlu_attachment() -> None:
    system = started("refres.xml")
    for utterance, expected in ATTACHMENT:
        system.add_user_input(utterance)
        for variable, value in expected.items():
            assert system.query(variable).prob(value) == pytest.approx(1.0), utterance


RESOLUTION: list[tuple[dict[str, float] | str, str, dict[str, tuple[float, float]]]] = [
    # the user's input, the system action (a prefix ending with "_" means "starts with"), then
    # probabilities of matches(ref_main) with their tolerances
    ("take the red ball", "Select(object_1)", {"[object_1]": (0.94, 0.05)}),
    (
        "take the red object",
        "AskConfirm(object_1)",
        {"[object_1,object_3]": (0.39, 0.05), "[object_1]": (0.108, 0.05)},
    ),
    ("take the box", "Select(object_2)", {"[object_2]": (0.7, 0.05), "[]": (0.3, 0.05)}),
    ({"and take the ball now": 0.3}, "AskConfirm(object_1)", {"[object_1]": (0.27, 0.005)}),
    ("yes", "Select(object_1)", {}),
    ("pick up the newspaper", "Failed(the newspaper)", {}),
    ("pick up an object", "AskConfirm(object_", {"[object_1,object_2,object_3]": (1.0, 0.005)}),
    ("no", "AskConfirm(object_", {}),
    ("yes", "Select(object_", {}),
    ("pick up the ball to the left of the box", "Select(object_1)", {"[object_1]": (0.75, 0.05)}),
    ("pick up the box to the left of the ball", "Failed(the box)", {"[object_2]": (0.34, 0.05)}),
]


def test_resolution() -> None:
    system = started("refres.xml")
    for user, action, matches in RESOLUTION:
        system.add_user_input(user)
        chosen = best(system, "a_m")
        assert chosen.startswith(action) if action.endswith("_") else chosen == action, user
        for value, (expected, tolerance) in matches.items():
            got = system.query("matches(ref_main)").prob(value)
            assert got == pytest.approx(expected, abs=tolerance), (user, value)


def test_underspec1() -> None:
    system = DialogueSystem(
        load_domain(DOMAINS / "underspectest.xml"), settings={"prune_threshold": 0.0}
    )
    system.start()
    assert system.query("match").prob("obj_1") == pytest.approx(0.66, abs=0.05)
    assert system.query("match").prob("obj_3") == pytest.approx(0.307, abs=0.05)
