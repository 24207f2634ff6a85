"""The console: n-best parsing, replies, state commands, and polite handling of bad input."""

import io
from pathlib import Path

import pytest
from domain_helpers import OPENDIAL, load_text, write

from kille.cli import main
from kille.engine.console import Console, parse_nbest
from kille.engine.system import DialogueSystem
from kille.errors import ParseError

GREETER = """
initial_state:
  mood: {gaussian: {mean: 0, variance: 1}}
models:
  - id: nlu
    trigger: u_u
    rules:
      - id: greet
        if: {var: u_u, contains: hello}
        then: {set: {a_u: Greet}}
  - id: act
    trigger: a_u
    rules:
      - id: reply
        if: {var: a_u, equals: Greet}
        then: {util: 1, set: {u_m: Hi there}}
"""


def test_nbest_with_probabilities() -> None:
    assert parse_nbest("move left (0.7) ; move right (0.2)") == {
        "move left": 0.7,
        "move right": 0.2,
    }


def test_nbest_without_a_number_has_probability_one() -> None:
    assert parse_nbest("  turn left  ") == {"turn left": 1.0}


def test_nbest_keeps_parentheses_that_are_not_probabilities() -> None:
    assert parse_nbest("pick (the) ball (0.5);take it (.25)") == {
        "pick (the) ball": 0.5,
        "take it": 0.25,
    }


def test_nbest_sums_repeated_utterances_skips_empty_parts_and_allows_zero() -> None:
    assert parse_nbest("a (0.2) ; a (0.3) ; ; b (0.0) ;") == {"a": 0.5, "b": 0.0}


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("(0.5)", "has no utterance"),
        ("go (1.5)", "must lie in [0, 1]"),
        ("go (-0.1)", "must lie in [0, 1]"),
        ("go (0.6) ; stop (0.6)", "add up to 1.2"),
        (" ; ", "no utterance"),
    ],
)
def test_nbest_errors(line: str, message: str) -> None:
    with pytest.raises(ParseError, match=message.replace("[", r"\[").replace("]", r"\]")):
        parse_nbest(line)


def _console(tmp_path: Path, planner: bool = True) -> tuple[Console, io.StringIO]:
    out = io.StringIO()
    system = DialogueSystem(load_text(tmp_path, "greeter.yaml", GREETER), planner=planner)
    console = Console(system, out)
    console.start()
    return console, out


def test_reply_is_printed_when_the_system_variable_changed(tmp_path: Path) -> None:
    console, out = _console(tmp_path)
    assert console.handle("hello there (0.9) ; yellow (0.1)")
    assert out.getvalue() == "system: Hi there\n"


def test_no_reply_without_the_planner(tmp_path: Path) -> None:
    console, out = _console(tmp_path, planner=False)
    console.handle("hello")
    assert out.getvalue() == ""


def test_no_reply_when_nothing_was_said_this_turn(tmp_path: Path) -> None:
    console, out = _console(tmp_path)
    console.handle("hello")
    console.handle("what now")
    assert out.getvalue() == "system: Hi there\n"


def test_state_and_var_commands(tmp_path: Path) -> None:
    console, out = _console(tmp_path, planner=False)
    console.handle("hello (0.8)")
    console.handle(":var a_u")
    console.handle(":state")
    lines = out.getvalue().splitlines()
    assert lines[0] == "a_u: Greet (0.800), None (0.200)"
    assert "a_u: Greet (0.800), None (0.200)" in lines[1:]
    assert "u_u: hello (0.800), None (0.200)" in lines[1:]
    assert "mood ~ gaussian(mean=0.0, variance=1.0)" in lines[1:]


def test_var_of_a_variable_not_in_the_state_is_none(tmp_path: Path) -> None:
    console, out = _console(tmp_path)
    console.handle(":var nothing")
    assert out.getvalue() == "nothing: None (1.000)\n"


def test_help_usage_unknown_command_and_quit(tmp_path: Path) -> None:
    console, out = _console(tmp_path)
    assert console.handle(":help")
    assert console.handle(":var")
    assert console.handle(":dance")
    assert console.handle("")
    assert not console.handle(":quit")
    text = out.getvalue()
    assert ":state" in text and ":var NAME" in text
    assert "Usage: :var NAME" in text
    assert "Unknown command ':dance'. Type :help for the commands." in text


def test_bad_input_gets_a_polite_message(tmp_path: Path) -> None:
    console, out = _console(tmp_path)
    assert console.handle("hello (2)")
    assert out.getvalue() == (
        "Sorry, I cannot read that input: the probability of 'hello' must lie in [0, 1], "
        "not 2. Type :help for help.\n"
    )


def test_an_engine_error_is_reported_not_raised(tmp_path: Path) -> None:
    domain = """
    models:
      - id: loop
        trigger: u_u
        rules:
          - then: {set: {u_u: "again {u_u}"}}
    """
    out = io.StringIO()
    console = Console(DialogueSystem(load_text(tmp_path, "loop.yaml", domain)), out)
    console.start()
    assert console.handle("go")
    assert out.getvalue().startswith("Sorry, the dialogue system could not process that: ")
    assert "updated more than 10 times" in out.getvalue()


def test_console_command_reads_piped_lines(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    lines = "move a little bit left (0.4) ; please move a little right (0.3)\nturn right\n"
    monkeypatch.setattr("sys.stdin", io.StringIO(lines + ":var a_u\n:quit\nnot read\n"))
    domain = OPENDIAL / "example-step-by-step_fixed.xml"
    assert main(["console", "--domain", str(domain)]) == 0
    assert capsys.readouterr().out == (
        "system: Sorry, could you repeat?\nsystem: Ok, moving Right\na_u: Request(Right) (1.000)\n"
    )


def test_console_without_planner_and_a_bad_domain(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr("sys.stdin", io.StringIO("hello\n"))
    path = write(tmp_path, "greeter.yaml", GREETER)
    assert main(["console", "--domain", str(path), "--no-planner"]) == 0
    assert capsys.readouterr().out == ""
    broken = write(tmp_path, "broken.yaml", "models: [{id: m}]\n")
    assert main(["console", "--domain", str(broken)]) == 1
    assert "a model needs the key 'trigger'" in capsys.readouterr().err
