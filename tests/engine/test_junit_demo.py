"""Port of OpenDial's JUnit test ``opendial.domains.DemoTest.testDemo`` (test/opendial/domains/
DemoTest.java): the robot demo dialogue on ``test/domains/domain-demo.xml`` with the planner, the
system's utterance checked after each turn as in the Java test. (``testParam1`` is no test: it
has no ``@Test`` and asserts nothing, it prints samples.)"""

from pathlib import Path

from kille.engine import DialogueSystem, load_domain

DOMAIN = Path(__file__).parent / "data/opendial_repository/test/domains/domain-demo.xml"
SILENT = None
"""The system says nothing: ``u_m`` is not in the state."""

TURNS: list[tuple[str, object, str | None]] = [
    # variable, its new distribution, the system's utterance after it (None: silent)
    ("u_u", {"move forward": 0.06}, SILENT),
    ("u_u", {"move forward": 0.45}, "OK, moving Forward"),
    (
        "u_u",
        {"now do that again": 0.3, "move backward": 0.22, "move a bit to the left": 0.22},
        "Sorry, could you repeat?",
    ),
    ("u_u", {"do that one more time": 0.65}, "OK, moving Forward"),
    ("perceived", "[BlueObj]", ...),
    ("u_u", {"what do you see": 0.6, "do you see it": 0.3}, "I see a blue cylinder"),
    ("u_u", {"pick up the blue object": 0.75, "turn left": 0.12}, "OK, picking up the blue object"),
    ("perceived", "[]", ...),
    ("carried", "[BlueObj]", ...),
    (
        "u_u",
        {"now please move a bit forward": 0.21, "move backward a little bit": 0.13},
        "Should I move a bit forward?",
    ),
    ("u_u", {"yes": 0.8, "move backward": 0.1}, "OK, moving Forward a little bit"),
    ("u_u", {"and now move forward": 0.21, "move backward": 0.09}, "Should I move forward?"),
    ("u_u", {"no": 0.6}, "Should I move backward?"),
    ("u_u", {"yes": 0.5}, "OK, moving Backward"),
    ("u_u", {"now what can you see now?": 0.7}, "I do not see anything"),
    ("u_u", {"please release the object": 0.5}, "OK, putting down the object"),
    ("u_u", {"something unexpected": 0.7}, SILENT),
    ("u_u", {"goodbye": 0.7}, "Bye, see you next time"),
]


def test_demo() -> None:
    system = DialogueSystem(load_domain(DOMAIN))
    system.start()
    system.add_user_input({"hello there": 0.7, "hello": 0.2})
    assert {"a_u", "a_m", "u_m"} <= set(system.variables())
    assert system.query("u_m").best() == "Hi there"
    for step, (variable, distribution, said) in enumerate(TURNS):
        system.add_content(variable, distribution)
        if said is SILENT:
            assert "u_m" not in system.variables(), (step, distribution)
        elif said is not ...:
            assert system.query("u_m").best() == said, (step, distribution)
