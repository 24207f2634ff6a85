"""Port of OpenDial's JUnit test ``opendial.domains.TemplateStringTest`` (test/opendial/domains/
TemplateStringTest.java), each Java test by name: full and partial matches of templates (a
partial match is :meth:`~kille.engine.templates.Template.find` finding one), slot filling,
arithmetic and functions in filled values, and ``quicktest.xml``. (``testTemplate9`` and the
``or`` template are commented out in the Java file.)"""

from __future__ import annotations

from pathlib import Path

import pytest

from kille.engine import DialogueSystem, load_domain
from kille.engine.expressions import evaluate_filled
from kille.engine.templates import template

DOMAINS = Path(__file__).parent / "data/opendial_repository/test/domains"


def matches(raw: str, text: str) -> bool:
    return template(raw).match(text) is not None


def partial(raw: str, text: str) -> bool:
    return bool(template(raw).find(text))


def value(raw: str, text: str, slot: str) -> str:
    found = template(raw).match(text)
    assert found is not None, (raw, text)
    return str(found[slot])


def test_template1() -> None:
    assert partial("this is a first test", "bla bla this is a first test bla")


def test_template2() -> None:
    raw = "hi my name is {name}"
    assert partial(raw, "hi my name is Pierre, how are you?")
    assert not partial(raw, "hello how are you?")
    assert partial(raw, "hi my name is Pierre")
    assert matches(raw, "hi my name is Pierre")


def test_template3() -> None:
    raw = "hi my name is {name} and I need coffee"
    assert partial(raw, " hi my name is Pierre and i need coffee ")
    assert partial(raw, "hi my name is Pierre and I need coffee right now")
    assert not partial(raw, "hello how are you?")
    assert not matches(raw, "hello how are you?")
    assert matches(raw, " hi my name is Pierre and i need coffee ")


def test_template4() -> None:
    assert value("hi my name is {name}", "hi my name is Pierre Lison ", "name") == "Pierre Lison"
    assert value("{name} is my name", "Pierre Lison is my name", "name") == "Pierre Lison"
    raw = "hi my name is {name} and I need coffee"
    assert value(raw, "hi my name is Pierre and I need coffee ", "name") == "Pierre"


def test_template5() -> None:
    raw, text = "hi this is {A} and this is {B}", "hi this is an apple and this is a banana"
    assert value(raw, text, "A") == "an apple"
    assert value(raw, text, "B") == "a banana"


def test_template6() -> None:
    assert value("{anything}", "bla bla bla", "anything") == "bla bla bla"
    assert value("{anything} is good", "bla bla bla is good", "anything") == "bla bla bla"
    assert not matches("{anything} is good", "blo blo")
    assert not matches("{anything} is good", "bla bla bla is bad")
    assert matches("{anything} is good", "blo is good")
    raw = "this could be {anything}"
    assert value(raw, "this could be pretty much anything", "anything") == "pretty much anything"
    assert not matches(raw, "but not this")
    assert not matches(raw, "this could beA")
    assert not partial(raw, "this could beA")
    assert not matches(raw, "this could be")
    assert not partial(raw, "this could be")


def test_template7() -> None:
    raw = "here we have slot {A} and slot {B}"
    assert template(raw).fill({"A": "apple", "B": "banana"}) == (
        "here we have slot apple and slot banana"
    )
    assert template(template(raw).fill({"A": "apple"})).slots == ("B",)


def test_template8() -> None:
    raw = "here we have a test"
    assert not matches(raw, "here we have a test2")
    assert not partial(raw, "here we have a test2")
    assert partial(raw, "here we have a test that is working")
    assert not matches(raw, "here we have a test that is working")
    assert not partial("bla", "bla2")
    assert not partial("bla", "blabla")
    assert partial("bla", "bla bla")
    assert not matches("bla", "bla bla")


def test_template_quick() -> None:
    system = DialogueSystem(load_domain(DOMAINS / "quicktest.xml"))
    system.start()
    assert system.query("caught").prob(False) == pytest.approx(1.0, abs=0.01)
    assert system.query("caught2").prob(True) == pytest.approx(1.0, abs=0.01)


def test_template_math() -> None:
    assert evaluate_filled("1+2") == pytest.approx(3.0, abs=0.001)
    assert evaluate_filled("-1.2*3") == pytest.approx(-3.6, abs=0.001)
    assert evaluate_filled(template("{X}+2").fill({"X": "3"})) == 5.0


def test_complex_regex() -> None:
    assert matches("a (pizza)? margherita", "a margherita")
    assert matches("a (pizza)? margherita", "a pizza margherita")
    assert not matches("a (pizza)? margherita", "a pizza")
    assert partial("a (pizza)? margherita", "I would like a margherita")
    drink = "a (bottle of)? (beer|wine)"
    assert matches(drink, "a beer")
    assert matches(drink, "a bottle of wine")
    assert not matches(drink, "a bottle of")
    assert not matches(drink, "a coke")
    assert partial(drink, "I would like a bottle of beer")
    move = "move (a (little)? bit)? (to the)? left"
    assert matches(move, "move a little bit to the left")
    assert matches(move, "move a bit to the left")
    assert matches(move, "move to the left")
    assert matches(move, "move a little bit left")
    assert not matches(move, "move a to the left")
    assert matches("I want beer(s)?", "I want beer")
    assert matches("I want beer(s)?", "I want beers")
    assert not matches("I want beer(s)?", "I want beer s")
    assert matches("(beer(s)?|wine)", "beer")
    assert matches("(beer(s)?|wine)", "beers")
    assert matches("(beer(s)?|wine)", "wine")
    assert not matches("(beer(s)?|wine)", "wines")
    assert not matches("(beer(s)?|wine)", "beer wine")
    left = "* (to the|at the)? left of"
    assert matches(left, "window to the left of")
    assert matches(left, "window left of")
    assert matches(left, "left of")


def test_double() -> None:
    assert matches("MakeOrder({Price})", "MakeOrder(179)")
    assert matches("MakeOrder({Price})", "MakeOrder(179.0)")
    assert not matches("MakeOrder({Price})", "MakkeOrder(179.0)")
    assert not matches("MakeOrder({Price})", "MakkeOrder()")


def test_match_in_string() -> None:
    assert matches("{X}th of March", "20th of March")
    assert partial("{X}th of March", "on the 20th of March")
    assert not matches("{X}th of March", "20 of March")


def test_star() -> None:
    assert matches("here is * test", "here is test")
    assert matches("here is * test", "here is a test")
    assert matches("here is * test", "here is a great test")
    assert not matches("here is * test", "here is a bad nest")
    assert matches("* test", "test")
    assert matches("* test", "great test")
    assert not matches("* test", "here is a bad nest")
    assert matches("test *", "test")
    assert matches("test *", "test that works")
    assert not matches("test *", "nest that is bad")
    assert matches("this is a * {test}", "this is a ball")
    assert matches("this is a * {test}", "this is a really great ball")
    assert not matches("this is a * {test}", "this is huge")
    assert value("this is a * {test}", "this is a ball", "test") == "ball"
    assert value("this is a * {test}", "this is a great blue ball", "test") == "ball"
    assert value("* {test}", "this is a great ball", "test") == "ball"
    assert value("* {test}", "ball", "test") == "ball"
    assert value("{test} *", "great ball", "test") == "great ball"
    assert value("{test} *", "ball", "test") == "ball"


def test_one_char_and_parenthesis() -> None:
    assert partial("?", "how are you?")
    assert partial("?", "how are you ?")
    assert matches("Pred1({X})", "Pred1(FirstTest)")
    assert matches("Pred1({X})", "Pred1(Pred2(Bla))")
    assert value("Pred1({X})", "Pred1(Pred2(Bla))", "X") == "Pred2(Bla)"
    assert value("Pred2({X},{Y})", "Pred2(Bla,Blo)", "X") == "Bla"
    assert value("Pred2({X},{Y})", "Pred2(Bla,Blo)", "Y") == "Blo"
    assert value("Pred2({X},{Y})", "Pred2(Bla(1,2),Blo)", "Y") == "Blo"
    assert value("Pred2({X},{Y})", "Pred2(Bla,Blo(1,2))", "X") == "Bla"


def test_functions() -> None:
    assert evaluate_filled(template("{X}+{Y}").fill({"X": 1.0, "Y": 2.0})) == 3.0
    assert evaluate_filled(template("{X}+{Y}").fill({"X": "[1,2]", "Y": 4.0})) == frozenset(
        {1.0, 2.0, 4.0}
    )
    assert evaluate_filled(template("{X}-{Y}").fill({"X": "[1,2]", "Y": 2.0})) == frozenset({1.0})


REAL_FUNCTIONS = """<domain>
  <initialstate>
    <variable id="X"><value>3</value></variable>
    <variable id="Y"><value>1</value></variable>
    <variable id="Z"><value>4</value></variable>
    <variable id="A"><value>2</value></variable>
  </initialstate>
  <model trigger="X">
    <rule>
      <case>
        <effect>
          <set var="two" value="add({X},{Y})"/>
          <set var="three" value="add(4,{Y},{Z})"/>
          <set var="constant" value="add(4,2)"/>
          <set var="nested" value="add(substract({X},{Y}),{Z})"/>
          <set var="nested2" value="add(substract({X},{Y}),substract({Z}, {A}))"/>
        </effect>
      </case>
    </rule>
  </model>
</domain>
"""


def test_real_function(tmp_path: Path) -> None:
    """Java's ``realFunctionTest``: functions registered by the program, nested in a value."""

    def add(*numbers: float) -> float:
        return sum(numbers)

    def substract(first: float, *rest: float) -> float:
        return first - sum(rest)

    path = tmp_path / "functions.xml"
    path.write_text(REAL_FUNCTIONS, encoding="utf-8")
    system = DialogueSystem(load_domain(path), functions={"add": add, "substract": substract})
    system.start()
    expected = {"two": 4.0, "three": 9.0, "constant": 6.0, "nested": 6.0, "nested2": 4.0}
    assert {v: system.query(v).best() for v in expected} == expected
