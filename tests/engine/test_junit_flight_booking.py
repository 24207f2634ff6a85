"""Port of OpenDial's JUnit test ``opendial.domains.FlightBookingTest`` (test/opendial/domains/
FlightBookingTest.java): its two dialogues on ``test/domains/example-flightbooking.xml`` with
OpenDial's expected values and tolerances, turn by turn."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from opendial_reference import example_system

from kille.engine import DialogueSystem

DOMAIN = Path(__file__).parent / "data/opendial_repository/test/domains/example-flightbooking.xml"
Check = tuple[Any, ...]
"""``("p", var, value, expected, tolerance)``, ``("best", var, value)``, ``("says", text)`` (the
system's utterance contains it), ``("count", var, n)`` values, ``("absent", var)``."""


def check(system: DialogueSystem, expectation: Check) -> None:
    """Assert one expectation of the Java test."""
    kind, *args = expectation
    if kind == "p":
        variable, value, expected, tolerance = args
        got = system.query(variable).prob(value)
        assert got == pytest.approx(expected, abs=tolerance), expectation
    elif kind == "best":
        assert str(system.query(args[0]).best()) == args[1], expectation
    elif kind == "says":
        assert args[0] in str(system.query("u_m").best()), expectation
    elif kind == "count":
        assert len(system.query(args[0]).items()) == args[1], expectation
    else:
        assert args[0] not in system.variables(), expectation


def play(system: DialogueSystem, turns: list[tuple[dict[str, float], list[Check]]]) -> None:
    """Each user input, then the Java test's assertions after it."""
    for nbest, expectations in turns:
        system.add_user_input(nbest)
        for expectation in expectations:
            check(system, expectation)


FINAL_SLOTS = ("Date", "Departure", "Destination", "NbTickets", "ReturnDate", "TotalCost")
FINAL_VARIABLES = [
    *FINAL_SLOTS,
    *("a_m", "a_m-prev", "a_u", "current_step", "u_m", "u_u"),
]

DIALOGUE1 = [
    (
        {"to Bergen": 0.4, "to Bethleem": 0.2},
        [
            ("p", "a_u", "[Inform(Airport,Bergen)]", 0.833, 0.01),
            ("count", "a_u", 3),
            ("best", "a_m", "Confirm(Destination,Bergen)"),
        ],
    ),
    (
        {"yes exactly": 0.8},
        [
            ("p", "a_u", "[Confirm]", 0.98, 0.01),
            ("p", "Destination", "Bergen", 1.0, 0.01),
            ("best", "a_m", "Ground(Destination,Bergen)"),
            ("says", "your departure?"),
        ],
    ),
    (
        {"to Stockholm": 0.8},
        [
            ("p", "a_u", "[Other]", 0.8, 0.01),
            ("best", "a_m-prev", "Ground(Destination,Bergen)"),
            ("count", "Destination", 1),
            ("p", "Destination", "Bergen", 1.0, 0.01),
            ("absent", "Departure"),
            ("best", "a_m", "AskRepeat"),
            ("says", "you repeat?"),
        ],
    ),
    (
        {"to Sandefjord then": 0.6},
        [
            ("p", "a_u", "None", 0.149, 0.05),
            ("p", "Departure", "Sandefjord", 0.88, 0.05),
            ("best", "a_m", "Confirm(Departure,Sandefjord)"),
            ("says", "that correct?"),
        ],
    ),
    (
        {"no to Trondheim sorry": 0.08},
        [
            ("p", "a_u", "[Inform(Airport,Trondheim),Disconfirm]", 0.51, 0.01),
            ("p", "Departure", "Trondheim", 0.51, 0.05),
            ("best", "a_m", "AskRepeat"),
            ("says", "repeat?"),
        ],
    ),
    (
        {"to Trondheim": 0.3, "Sandefjord": 0.1},
        [
            ("p", "a_u", "[Inform(Airport,Trondheim)]", 0.667, 0.01),
            ("p", "Destination", "Bergen", 1.0, 0.01),
            ("p", "Departure", "Trondheim", 0.89, 0.01),
            ("best", "a_m", "Confirm(Departure,Trondheim)"),
        ],
    ),
    (
        {"yes exactly that's it": 0.8},
        [("best", "a_m", "Ground(Departure,Trondheim)"), ("says", "which date")],
    ),
    (
        {"that will be on May 26": 0.4, "this will be on May 24": 0.2},
        [
            ("p", "a_u", "[Inform(Date,May,24)]", 0.2, 0.01),
            ("p", "a_u", "[Inform(Date,May,26)]", 0.4, 0.01),
            ("p", "Destination", "Bergen", 1.0, 0.01),
            ("p", "Departure", "Trondheim", 1.0, 0.01),
            ("p", "Date", "May 26", 0.4, 0.01),
            ("p", "Date", "May 24", 0.2, 0.01),
            ("best", "a_m", "AskRepeat"),
            ("best", "a_m-prev", "Ground(Departure,Trondheim)"),
        ],
    ),
    (
        {"May 24": 0.5, "Mayday four": 0.5},
        [
            ("p", "a_u", "[Inform(Date,May,24)]", 0.82, 0.05),
            ("p", "a_u", "[Inform(Number,4)]", 0.176, 0.01),
            ("p", "Date", "May 26", 0.02, 0.01),
            ("p", "Date", "May 24", 0.94, 0.01),
            ("best", "a_m-prev", "AskRepeat"),
            ("best", "a_m", "Ground(Date,May 24)"),
            ("says", "return trip"),
        ],
    ),
    (
        {"no thanks": 0.9},
        [
            ("says", "to order tickets?"),
            ("p", "ReturnDate", "NoReturn", 1.0, 0.01),
            ("p", "current_step", "MakeOffer", 1.0, 0.01),
            ("best", "a_m", "MakeOffer(179)"),
        ],
    ),
    (
        {"yes": 0.02},
        [
            ("p", "a_u", "[Confirm]", 0.177, 0.01),
            ("p", "current_step", "MakeOffer", 1.0, 0.01),
            ("absent", "a_m"),
        ],
    ),
    (
        {"yes": 0.8},
        [
            ("p", "a_u", "[Confirm]", 0.978, 0.01),
            ("p", "current_step", "NbTickets", 1.0, 0.01),
            ("says", "many tickets"),
        ],
    ),
    (
        {"uh I don't know me": 0.6},
        [
            ("p", "a_u", "[Other]", 0.6, 0.01),
            ("p", "current_step", "NbTickets", 1.0, 0.01),
            ("best", "a_m-prev", "Ground(MakeOffer)"),
            ("best", "a_m", "AskRepeat"),
        ],
    ),
    (
        {"three tickets please": 0.9},
        [
            ("p", "a_u", "[Inform(Number,3)]", 0.9, 0.01),
            ("p", "current_step", "NbTickets", 1.0, 0.01),
            ("best", "a_m-prev", "AskRepeat"),
            ("best", "a_m", "Confirm(NbTickets,3)"),
        ],
    ),
    (
        {"no sorry two tickets": 0.4, "sorry to tickets": 0.3},
        [
            ("count", "a_u", 3),
            ("p", "a_u", "[Disconfirm,Inform(Number,2)]", 0.86, 0.05),
            ("p", "NbTickets", 2, 0.86, 0.05),
            ("p", "NbTickets", 3, 0.125, 0.05),
            ("best", "a_m-prev", "Confirm(NbTickets,3)"),
            ("best", "a_m", "Confirm(NbTickets,2)"),
            ("p", "current_step", "NbTickets", 1.0, 0.01),
        ],
    ),
    (
        {"yes thank you": 0.75, "yes mind you": 0.15},
        [
            ("count", "a_u", 2),
            ("p", "a_u", "[Confirm]", 1.0, 0.05),
            ("p", "NbTickets", 2, 1.0, 0.05),
            ("p", "NbTickets", 3, 0.0, 0.05),
            ("best", "a_m-prev", "Confirm(NbTickets,2)"),
            ("best", "a_m", "Ground(NbTickets,2)"),
            ("p", "current_step", "LastConfirm", 1.0, 0.01),
            ("says", "Shall I confirm"),
            ("says", "358 EUR"),
        ],
    ),
    (
        {"err yes": 0.2},
        [("p", "a_u", "[Confirm]", 0.726, 0.01), ("p", "current_step", "LastConfirm", 1.0, 0.01)],
    ),
    (
        {"yes please confirm": 0.5},
        [
            ("p", "a_u", "[Confirm]", 0.934, 0.01),
            ("p", "current_step", "Final", 1.0, 0.01),
            ("best", "a_m", "Book"),
            ("says", "additional tickets?"),
        ],
    ),
    (
        {"thanks but no thanks": 0.7},
        [
            ("p", "a_u", "[Disconfirm]", 0.97, 0.01),
            ("p", "current_step", "Close", 1.0, 0.01),
            ("says", "welcome back!"),
        ],
    ),
]


def test_dialogue1() -> None:
    """``FlightBookingTest.dialogue1``."""
    system = example_system(DOMAIN)
    assert "your destination?" in str(system.query("u_m").best())
    play(system, DIALOGUE1)
    assert system.variables() == FINAL_VARIABLES
    final = {
        "Date": "May 24",
        "Departure": "Trondheim",
        "Destination": "Bergen",
        "NbTickets": 2,
        "ReturnDate": "NoReturn",
        "TotalCost": 358,
    }
    for variable, value in final.items():
        assert system.query(variable).prob(value) == pytest.approx(1.0, abs=0.01)


DIALOGUE2_TO_OFFER = [
    (
        {"err I don't know, where can I go?": 0.8},
        [("p", "a_u", "[Other]", 0.8, 0.01), ("best", "a_m", "AskRepeat")],
    ),
    (
        {"ah ok well I want to go to Tromsø please": 0.8},
        [
            ("p", "a_u", "[Inform(Airport,Tromsø)]", 0.91, 0.01),
            ("p", "Destination", "Tromsø", 0.91, 0.01),
            ("best", "a_m", "Confirm(Destination,Tromsø)"),
        ],
    ),
    (
        {"that's right": 0.6},
        [("best", "a_m", "Ground(Destination,Tromsø)"), ("says", "departure?")],
    ),
    (
        {"I'll be leaving from Moss": 0.1},
        [
            ("p", "a_u", "[Inform(Airport,Moss)]", 0.357, 0.01),
            ("p", "Destination", "Tromsø", 1.0, 0.01),
            ("p", "Departure", "Moss", 0.357, 0.01),
            ("best", "a_m", "AskRepeat"),
        ],
    ),
    (
        {
            "I am leaving from Moss, did you get that right?": 0.2,
            "Bodø, did you get that right?": 0.4,
        },
        [
            ("p", "a_u", "[Confirm,Inform(Airport,Moss)]", 0.72, 0.01),
            ("p", "Departure", "Moss", 0.88, 0.01),
            ("p", "Departure", "Bodø", 0.10, 0.01),
            ("best", "a_m", "Confirm(Departure,Moss)"),
        ],
    ),
    ({"yes": 0.6}, [("best", "a_m", "Ground(Departure,Moss)"), ("says", "which date")]),
    (
        {"March 16": 0.7, "March 60": 0.2},
        [
            ("p", "a_u", "[Inform(Date,March,16)]", 0.7, 0.01),
            ("p", "a_u", "[Other]", 0.2, 0.01),
            ("best", "a_m", "AskRepeat"),
        ],
    ),
    ({"March 16": 0.05, "March 60": 0.3}, [("best", "a_m", "Confirm(Date,March 16)")]),
    ({"yes": 0.6}, [("best", "a_m", "Ground(Date,March 16)"), ("says", "return trip?")]),
    ({"err": 0.1}, [("absent", "a_m")]),
    ({"yes": 0.3}, [("best", "a_m", "AskRepeat")]),
    ({"yes": 0.5}, [("p", "current_step", "ReturnDate", 1.0, 0.01), ("says", "travel back")]),
    (
        {"on the 20th of March": 0.7},
        [
            ("best", "a_m", "Confirm(ReturnDate,March 20)"),
            ("p", "ReturnDate", "March 20", 0.7, 0.01),
        ],
    ),
    ({"yes": 0.6}, [("says", "299 EUR"), ("says", "to order tickets?")]),
]

DIALOGUE2_CANCEL = [
    (
        {"no": 0.7},
        [
            ("best", "a_m", "Ground(Cancel)"),
            ("best", "current_step", "Final"),
            ("says", "additional tickets?"),
        ],
    ),
]

DIALOGUE2_CLOSE = [
    (
        {"no": 0.7},
        [
            ("best", "a_m", "Ground(Close)"),
            ("best", "current_step", "Close"),
            ("says", "welcome back"),
        ],
    ),
]

DIALOGUE2_BOOK = [
    (
        {"yes": 0.8},
        [("p", "current_step", "NbTickets", 1.0, 0.01), ("best", "a_m", "Ground(MakeOffer)")],
    ),
    (
        {"one single ticket": 0.9},
        [
            ("p", "a_u", "[Inform(Number,1)]", 0.9, 0.01),
            ("p", "current_step", "NbTickets", 1.0, 0.01),
            ("best", "a_m-prev", "Ground(MakeOffer)"),
            ("best", "a_m", "Confirm(NbTickets,1)"),
        ],
    ),
    (
        {"yes thank you": 1.0},
        [
            ("count", "a_u", 1),
            ("p", "a_u", "[Confirm]", 1.0, 0.05),
            ("p", "NbTickets", 1, 1.0, 0.05),
            ("best", "a_m-prev", "Confirm(NbTickets,1)"),
            ("best", "a_m", "Ground(NbTickets,1)"),
            ("p", "current_step", "LastConfirm", 1.0, 0.01),
            ("says", "Shall I confirm"),
            ("says", "299 EUR"),
        ],
    ),
    (
        {"yes please": 0.5, "yellow": 0.4},
        [
            ("p", "a_u", "[Confirm]", 0.9397, 0.01),
            ("p", "current_step", "Final", 1.0, 0.01),
            ("best", "a_m", "Book"),
            ("says", "additional tickets?"),
        ],
    ),
]

DIALOGUE2_DONE = [
    (
        {"thanks but no thanks": 0.7},
        [
            ("p", "a_u", "[Disconfirm]", 0.97, 0.01),
            ("p", "current_step", "Close", 1.0, 0.01),
            ("says", "welcome back!"),
        ],
    ),
]

RESTART = [
    (
        {"yes": 0.7},
        [("absent", "Destination"), ("says", "destination?")],
    ),
]


def restart_and_book_oslo(system: DialogueSystem) -> None:
    """The restart of ``dialogue2``: another booking starts, Oslo is grounded at once."""
    play(system, RESTART)
    assert system.variables() == ["Destination^p", "a_m-prev", "current_step", "u_m", "u_u"]
    system.add_user_input("Oslo")
    check(system, ("best", "a_m", "Ground(Destination,Oslo)"))


def test_dialogue2() -> None:
    """``FlightBookingTest.dialogue2``: a round trip, cancelled, then resumed from a copy of the
    state and booked (the two restarts are in the next test)."""
    system = example_system(DOMAIN)
    play(system, DIALOGUE2_TO_OFFER)
    offer = system.state.copy()
    play(system, DIALOGUE2_CANCEL)
    play(system, DIALOGUE2_CLOSE)
    system.state = offer
    play(system, DIALOGUE2_BOOK)
    play(system, DIALOGUE2_DONE)
    assert system.variables() == FINAL_VARIABLES
    final_values = {
        "Date": "March 16",
        "Departure": "Moss",
        "Destination": "Tromsø",
        "NbTickets": 1,
        "ReturnDate": "March 20",
        "TotalCost": 299,
    }
    for variable, value in final_values.items():
        assert system.query(variable).prob(value) == pytest.approx(1.0, abs=0.01)


def test_dialogue2_restarts() -> None:
    """The restarts of ``FlightBookingTest.dialogue2``: ``yes`` to another booking, from the
    state after the cancellation and from the state after the booking."""
    system = example_system(DOMAIN)
    play(system, DIALOGUE2_TO_OFFER)
    offer = system.state.copy()
    play(system, DIALOGUE2_CANCEL)
    cancelled = system.state.copy()
    play(system, DIALOGUE2_CLOSE)
    system.state = cancelled
    restart_and_book_oslo(system)
    system.state = offer
    play(system, DIALOGUE2_BOOK)
    system.state = system.state.copy()
    restart_and_book_oslo(system)
