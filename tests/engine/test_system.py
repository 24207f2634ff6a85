"""The update loop: rules firing across rounds, effects, predictions, pruning, modules, errors."""

from pathlib import Path

import pytest
from engine_helpers import make_system

from kille.engine.system import DialogueSystem
from kille.errors import EngineError

CHAIN = """
initial_state:
  u_u: {hello: 0.8}
models:
  - id: nlu
    trigger: u_u
    rules:
      - id: greet
        if: {var: u_u, contains: hello}
        then: {set: {a_u: Greeting}}
  - id: intent
    trigger: a_u
    rules:
      - id: inform
        if: {var: a_u, equals: Greeting}
        then: {prob: 0.7, set: {i_u: Inform, "obj(i_u)": Greet}}
"""


def test_rules_chain_across_rounds(tmp_path: Path) -> None:
    system = make_system(CHAIN, tmp_path)
    assert system.query("a_u").prob("Greeting") == pytest.approx(0.8)
    assert system.query("i_u").prob("Inform") == pytest.approx(0.56)
    assert system.query("obj(i_u)").prob("Greet") == pytest.approx(0.56)
    assert system.query("never_set").prob("None") == 1.0


def test_empty_outcome_sets_none_and_nothing_persists(tmp_path: Path) -> None:
    system = make_system(CHAIN, tmp_path)
    system.add_content("a_u", {"Greeting": 0.5})
    assert system.query("i_u").prob("Inform") == pytest.approx(0.35)
    assert system.query("i_u").prob("None") == pytest.approx(0.65)


def test_new_evidence_replaces_the_old_value(tmp_path: Path) -> None:
    system = make_system(CHAIN, tmp_path)
    system.add_user_input({"goodbye": 0.9})
    assert system.query("u_u").prob("goodbye") == pytest.approx(0.9)
    # greet is not relevant any more: a_u keeps its distribution (no rule fired on it)
    assert system.query("a_u").prob("Greeting") == pytest.approx(0.8)


PRIORITIES = """
initial_state:
  go: true
models:
  - id: m
    trigger: go
    rules:
      - id: first
        priority: 1
        then: {prob: 0.6, set: {x: high}}
      - id: second
        priority: 2
        then: {set: {x: low}}
      - id: third
        then: {set: {y: a}}
      - id: fourth
        then: {set: {y: b}}
"""


def test_priorities_and_even_split(tmp_path: Path) -> None:
    system = make_system(PRIORITIES, tmp_path)
    assert system.query("x").prob("high") == pytest.approx(0.6)
    assert system.query("x").prob("low") == pytest.approx(0.4)
    assert system.query("y").prob("a") == pytest.approx(0.5)
    assert system.query("y").prob("b") == pytest.approx(0.5)


SETS = """
initial_state:
  go: true
  s: {"[a, b]": 1.0}
models:
  - id: m
    trigger: go
    rules:
      - id: keep
        then: {add: {s: "{s}"}}
      - id: more
        then: {add: {s: [c, d]}}
      - id: minus
        then: {discard: {s: a}}
      - id: wipe
        then: {clear: [gone]}
      - id: pick
        then: {set: {p: "[x]"}, discard: {p: "[x]"}}
"""


def test_add_discard_and_clear(tmp_path: Path) -> None:
    system = make_system(SETS, tmp_path)
    assert system.query("s").prob("[b, c, d]") == pytest.approx(1.0)
    assert system.query("gone").prob("None") == 1.0
    assert system.query("p").prob("None") == pytest.approx(1.0)


PREDICTIONS = """
initial_state:
  i_u: {"Want(A)": 0.7, "Want(B)": 0.3}
  start: true
models:
  - id: predict
    trigger: [start]
    rules:
      - id: p
        if: {var: i_u, equals: "Want({X})"}
        then:
          - {prob: 0.9, set: {"a_u^p": "Ask({X})"}}
"""


def test_evidence_reweights_through_predictions(tmp_path: Path) -> None:
    system = make_system(PREDICTIONS, tmp_path, none_prob=0.1, prune_threshold=0.0)
    assert system.query("a_u^p").prob("Ask(A)") == pytest.approx(0.63)
    system.add_content("a_u", {"Ask(B)": 0.8, "None": 0.2})
    assert system.query("i_u").prob("Want(B)") == pytest.approx(0.919672, abs=1e-5)
    assert "a_u^p" not in system.variables()  # a prediction is consumed by its observation


def test_pruning_drops_unlikely_values(tmp_path: Path) -> None:
    domain = """
    initial_state:
      v: {a: 0.995, b: 0.005}
    models: []
    """
    assert make_system(domain, tmp_path).query("v").prob("b") == 0.0
    kept = make_system(domain, tmp_path, prune_threshold=0.0)
    assert kept.query("v").prob("b") == pytest.approx(0.005)


TEMPLATES = """
initial_state:
  "shape(o1)": round
  "shape(o2)": square
  n: 3
models:
  - id: shapes
    trigger: "shape(*)"
    rules:
      - id: describe
        if: {var: "shape({O})", equals: "{S}"}
        then: {set: {"desc({O})": "{O} is {S}"}}
      - id: choose
        if: {var: X, in: "[left, right]"}
        then: {set: {side: "{X}"}}
      - id: count
        then: {set: {next: "{n}+1", twice: "double({n})"}}
"""


def test_variable_name_templates_anchor_one_rule_per_match(tmp_path: Path) -> None:
    path = tmp_path / "d.yaml"
    from textwrap import dedent

    from kille.engine.readers.loader import load_domain

    path.write_text(dedent(TEMPLATES))
    system = DialogueSystem(load_domain(path), planner=False)
    system.register_function("double", lambda n: 2 * float(n))
    system.start()
    assert system.query("desc(o1)").prob("o1 is round") == pytest.approx(1.0)
    assert system.query("desc(o2)").prob("o2 is square") == pytest.approx(1.0)
    assert system.query("side").prob("left") == pytest.approx(0.5)
    assert system.query("side").prob("right") == pytest.approx(0.5)
    assert system.query("next").prob("4") == pytest.approx(1.0)
    assert system.query("twice").prob("6") == pytest.approx(1.0)


def test_a_rule_cycle_is_an_error_naming_the_variable_and_rule(tmp_path: Path) -> None:
    domain = """
    initial_state:
      x: 0
    models:
      - id: loop
        trigger: x
        rules:
          - id: increment
            then: {set: {x: "{x}+1"}}
    """
    with pytest.raises(EngineError, match=r"'x'.*increment"):
        make_system(domain, tmp_path)


def test_blocking_model_stops_the_models_after_it(tmp_path: Path) -> None:
    domain = """
    initial_state:
      go: true
    models:
      - id: first
        trigger: go
        blocking: true
        rules:
          - id: a
            then: {set: {a: done}}
      - id: second
        trigger: go
        rules:
          - id: b
            then: {set: {b: done}}
    """
    system = make_system(domain, tmp_path)
    assert system.query("a").prob("done") == 1.0
    assert system.query("b").prob("None") == 1.0


def test_gaussian_variables_in_conditions(tmp_path: Path) -> None:
    domain = """
    initial_state:
      gaze: {gaussian: {mean: 85, variance: 40}}
    models:
      - id: look
        trigger: gaze
        rules:
          - id: direction
            cases:
              - if: [{var: gaze, greater: 80}, {var: gaze, less: 100}]
                then: {set: {direction: straight}}
              - if: {var: gaze, less: 80}
                then: {set: {direction: left}}
    """
    system = make_system(domain, tmp_path)
    assert system.query("direction").prob("straight") == pytest.approx(0.7763, abs=0.01)
    assert system.query("direction").prob("left") == pytest.approx(0.2146, abs=0.01)


class Echo:
    """A module that perceives something whenever an action is chosen."""

    def __init__(self) -> None:
        self.seen: list[set[str]] = []

    def start(self, system: DialogueSystem) -> None:
        self.seen.clear()

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        self.seen.append(updated)
        if "a_u" in updated:
            system.add_content("percept", {"cup": 0.9})


def test_modules_are_triggered_and_add_content(tmp_path: Path) -> None:
    path = tmp_path / "d.yaml"
    from textwrap import dedent

    from kille.engine.readers.loader import load_domain

    path.write_text(dedent(CHAIN))
    system = DialogueSystem(load_domain(path), planner=False)
    module = Echo()
    system.attach(module)
    system.start()
    assert {"u_u"} in module.seen and {"a_u"} in module.seen
    assert system.query("percept").prob("cup") == pytest.approx(0.9)


def test_bad_evidence_is_refused(tmp_path: Path) -> None:
    system = make_system(CHAIN, tmp_path)
    with pytest.raises(EngineError, match="more than 1"):
        system.add_content("a_u", {"x": 0.7, "y": 0.6})


def test_a_value_reading_a_none_variable_is_none(tmp_path: Path) -> None:
    domain = """
    initial_state:
      go: true
      a_u: {Ask: 0.6}
    models:
      - id: copy
        trigger: go
        rules:
          - id: copy
            then: {set: {"a_u^p": "{a_u}"}}
    """
    system = make_system(domain, tmp_path)
    assert system.query("a_u^p").prob("Ask") == pytest.approx(0.6)
    assert system.query("a_u^p").prob("None") == pytest.approx(0.4)
