"""Playing OpenDial's example domains with scripted users, as ``benchmarks/opendial/KilleDriver``
plays them on Java OpenDial, and comparing the transcripts with those Java OpenDial wrote.

A transcript starts with the system's first utterance; then, per user turn (``text (p) ; text
(p)``), the turn and the most likely values of ``a_u``, ``a_m`` and the system variable after it.
"""

from __future__ import annotations

import re
from pathlib import Path

from kille.engine import DialogueSystem, load_domain
from kille.engine.values import format_value, parse_value

DATA = Path(__file__).parent / "data"
EXAMPLES = DATA / "opendial_repository" / "domains" / "examples"
SCRIPTS = DATA / "opendial_scripts"
TRANSCRIPTS = DATA / "opendial_transcripts"
EXAMPLE_DIALOGUES = {
    "step-by-step": "example-step-by-step_fixed.xml",
    "flightbooking": "example-flightbooking.xml",
    "pizzas": "example-pizzas.xml",
    "pizzas-v2": "example-pizzas-v2.xml",
}
"""The scripted example dialogues: script name -> domain of ``domains/examples``."""
_TURN = re.compile(r"^(?P<text>.*?)\s*\((?P<prob>[-+.\deE]+)\)\s*$")


class FlightBookingModule:
    """OpenDial's ``opendial.modules.examples.FlightBookingExample``: prices the offer.

    OpenDial triggers a module after the round's rules with the state as it was before them
    (their outputs are still pending), kille with the state after them; so the port acts on the
    value ``a_m`` had when the round began (what it saw at the end of the round before).
    """

    def __init__(self) -> None:
        self.seen: object = None

    def start(self, system: DialogueSystem) -> None:
        """Remember the first system action."""
        self.seen = system.query("a_m").best()

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """On ``a_m = FindOffer``, make the offer: 179 EUR one way, 299 with a return trip."""
        processed, self.seen = self.seen, system.query("a_m").best()
        if "a_m" in updated and processed == "FindOffer":
            one_way = system.query("ReturnDate").best() == "NoReturn"
            self.seen = offer = f"MakeOffer({179 if one_way else 299})"
            system.add_content("a_m", offer)


MODULES = {"opendial.modules.examples.FlightBookingExample": FlightBookingModule}
"""OpenDial's Java modules a domain may name in its ``modules`` setting, ported."""


def script(name: str) -> list[str]:
    """The user turns of a script, comments and blank lines left out."""
    lines = (SCRIPTS / f"{name}.txt").read_text(encoding="utf-8").splitlines()
    return [line.strip() for line in lines if line.strip() and not line.startswith("#")]


def nbest(turn: str) -> dict[str, float]:
    """``text (p) ; text (p)`` as a table (a text without a number has probability 1)."""
    table: dict[str, float] = {}
    for part in turn.split(";"):
        found = _TURN.match(part.strip())
        text, prob = (found["text"], float(found["prob"])) if found else (part.strip(), 1.0)
        table[text] = table.get(text, 0.0) + prob
    return table


def example_system(domain_file: str | Path) -> DialogueSystem:
    """A started system on an OpenDial domain, with the Java modules it names ported."""
    domain = load_domain(domain_file)
    system = DialogueSystem(domain)
    named = str(domain.settings.get("modules", ""))
    for module in (m.strip() for m in named.split(",") if m.strip()):
        system.attach(MODULES[module]())
    system.start()
    return system


def transcript(name: str, domain_file: Path | None = None) -> list[str]:
    """kille's transcript of a scripted example dialogue (on another copy of the domain when
    ``domain_file`` is given)."""
    system = example_system(domain_file or EXAMPLES / EXAMPLE_DIALOGUES[name])
    say = system.settings.system
    lines = [f"system: {_best(system, say)}"]
    for turn in script(name):
        system.add_user_input(nbest(turn))
        lines.append(f"user: {turn}")
        lines += [f"{var}: {_best(system, var)}" for var in ("a_u", "a_m")]
        lines.append(f"system: {_best(system, say)}")
    return lines


def _best(system: DialogueSystem, variable: str) -> str:
    return format_value(system.query(variable).best())


def reference_transcripts(name: str) -> list[list[str]]:
    """Every transcript Java OpenDial gave for the script (it samples: there may be several)."""
    files = sorted(TRANSCRIPTS.glob(f"{name}.*.txt"))
    return [f.read_text(encoding="utf-8").splitlines() for f in files]


def normalise(line: str) -> tuple[str, frozenset[str]]:
    """A transcript line as its label and the values it allows: white space collapsed, sets in
    kille's order, and every value of a tie (Java writes them joined by ``||``)."""
    label, _, value = line.partition(": ")
    if label == "user":
        return label, frozenset({" ".join(value.split())})
    options = value.split(" || ")
    return label, frozenset(format_value(parse_value(" ".join(o.split()))) for o in options)


def matches(ours: list[str], reference: list[str]) -> list[str]:
    """The lines where kille's transcript leaves Java's (empty when it follows it all along)."""
    problems = (
        [f"{len(ours)} lines, OpenDial {len(reference)}"] if len(ours) != len(reference) else []
    )
    for number, (mine, theirs) in enumerate(zip(ours, reference, strict=False), 1):
        label, value = normalise(mine)
        expected_label, allowed = normalise(theirs)
        if label != expected_label or not value <= allowed:
            problems.append(f"line {number}: kille '{mine}', OpenDial '{theirs}'")
    return problems
