"""``a_m`` after a turn in which no decision rule fires: as in OpenDial, the last chosen action
stays in the state (ForwardPlanner only replaces it when it chooses again: the action nodes of a
turn are removed and the best action added, ``ForwardPlanner.java`` ``PlannerProcess``), but it
is not updated that turn, so nothing carries it out again (kille.agent.actions.chosen_action)."""

from pathlib import Path

from engine_helpers import make_system

from kille.engine.system import DialogueSystem

DOMAIN = """
models:
  - id: teach
    trigger: a_u
    rules:
      - id: learn
        cases:
          - if: {var: a_u, equals: "Teach({N})"}
            then: {util: 1, set: {a_m: "Learn({N})"}}
      - id: zero
        cases:
          - if: {var: a_u, equals: "Ignored"}
            then: {util: 0, set: {a_m: "Nothing"}}
  - id: replies
    trigger: a_u
    rules:
      - id: see
        if: {var: a_u, equals: "AskSee({N})"}
        then: {set: {u_m: "I see a {N}."}}
"""


class Updates:
    """A module recording the variables each update changed."""

    def __init__(self) -> None:
        self.seen: list[set[str]] = []

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        self.seen.append(set(updated))

    def changed_since(self, index: int) -> set[str]:
        return set().union(*self.seen[index:])


def test_a_turn_without_a_decision_leaves_the_last_action_not_updated(tmp_path: Path) -> None:
    system = make_system(DOMAIN, tmp_path, planner=True)
    updates = Updates()
    system.attach(updates)
    system.add_content("a_u", "Teach(cup)")
    assert system.query("a_m").best() == "Learn(cup)"
    before = len(updates.seen)
    system.add_content("a_u", {"AskSee(cup)": 0.6, "AskSee(cap)": 0.3})
    assert system.query("u_m").best() == "I see a cup."
    assert system.query("a_m").best() == "Learn(cup)"  # as OpenDial: kept, not cleared
    assert "a_m" not in updates.changed_since(before)  # so no module runs it again


def test_a_decision_below_the_threshold_sets_the_action_to_none(tmp_path: Path) -> None:
    system = make_system(DOMAIN, tmp_path, planner=True)
    system.add_content("a_u", "Teach(cup)")
    system.add_content("a_u", "Ignored")
    assert system.query("a_m").best() is None  # OpenDial: the default (None) assignment
