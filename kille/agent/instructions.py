"""Instructions carried out: "Pick up the short blue object", "Put the red shoe on the box".

When grounding found the object an instruction names (and its landmark), the rules set ``a_m`` to
``Carry(verb,object[,relation,landmark | ,location,region])`` with the objects' ids.
:class:`InstructionActions` hands it to a :data:`Carrier`: on a backend that controls its scene
(the synthetic one) :func:`scene_carrier` moves the object there; the distributed dialogue node
publishes it as a command message (``/kille/robot/command``). The outcome is the ``percept``
``Carried(verb)``, ``CannotPlace`` or ``CannotCarry``; the rules word the reply.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

from kille.agent.actions import Action, chosen_action, write_facts
from kille.backends.base import SCENE_CONTROL, Backend
from kille.engine import DialogueSystem
from kille.errors import KilleError

CARRY = "Carry"
"""The action name."""

GAP = 0.04
"""Metres left between an object put beside a landmark and the landmark."""

REGIONS = {"left": (0.2, 0.5), "right": (0.8, 0.5), "centre": (0.5, 0.5), "middle": (0.5, 0.5),
           "top": (0.5, 0.8), "bottom": (0.5, 0.2)}  # fmt: skip
"""Where on the table (fractions of its width and depth) "put it on the left" puts things."""


@dataclass(frozen=True)
class Instruction:
    """What to do: ``verb`` (pickup, take, give, put) the object ``target``, for a put towards
    ``relation`` of ``landmark`` (an object id), or ``relation`` ``location`` and ``landmark`` a
    region (left, top …)."""

    verb: str
    target: str
    relation: str | None = None
    landmark: str | None = None

    @classmethod
    def of(cls, action: Action) -> Instruction | None:
        """The instruction a ``Carry`` action names, or None when it is malformed."""
        arguments = action.arguments
        if len(arguments) == 2:
            return cls(arguments[0], arguments[1])
        if len(arguments) == 4:
            return cls(*arguments)
        return None

    def as_dict(self) -> dict[str, str | None]:
        """The instruction as the JSON of a command message."""
        return asdict(self)


Carrier = Callable[[Instruction], str]
"""Carries out an instruction; returns the ``percept`` (``Carried(verb)``, ``CannotPlace``,
``CannotCarry``)."""


class InstructionActions:
    """The engine module carrying out ``Carry`` actions through a carrier."""

    actions = (CARRY,)

    def __init__(self, carrier: Carrier) -> None:
        self.carrier = carrier

    def start(self, system: DialogueSystem) -> None:
        """Nothing to prepare."""

    def trigger(self, system: DialogueSystem, updated: set[str]) -> None:
        """Carry out the instruction the planner chose, if ``a_m`` names one."""
        action = chosen_action(system, updated, self.actions)
        if action is None:
            return
        instruction = Instruction.of(action)
        percept = "CannotPlace" if instruction is None else self.carrier(instruction)
        write_facts(system, {"percept": percept})


def scene_carrier(backend: Callable[[], Backend], moved: Callable[[], None]) -> Carrier:
    """A carrier moving objects in the scene of the current backend, when it controls it (the
    synthetic scene: picking up holds the object in front of the camera, giving takes it off the
    table, putting stands it on or beside the landmark); ``moved`` is told after each move."""

    def carry(instruction: Instruction) -> str:
        current = backend()
        if SCENE_CONTROL not in current.capabilities:
            return "CannotCarry"
        try:
            carry_out(current, instruction)
        except KilleError:
            return "CannotPlace"
        moved()
        return f"Carried({instruction.verb})"

    return carry


def carry_out(backend: Any, instruction: Instruction) -> None:
    """Move the object on a scene-controlling backend (``SyntheticBackend``'s ``show``,
    ``remove``, ``pose``, ``move``, ``place``); an object held up that is put somewhere is put
    down there.

    Raises:
        KilleError: The object or landmark is not in the scene, or the place is not on the table
            or beside the landmark (SceneError).
    """
    scene = backend.scene
    target = instruction.target
    if instruction.verb in ("pickup", "take"):
        backend.show(target)
        return
    if instruction.verb == "give":
        backend.remove(target)
        return
    pose = backend.pose(target)
    if pose is None or instruction.relation is None or instruction.landmark is None:
        raise KilleError(f"{target!r} is not in view")
    size = scene.object(target).size
    if instruction.relation == "location":
        fraction = REGIONS.get(instruction.landmark)
        if fraction is None:
            raise KilleError(f"no region {instruction.landmark!r}")
        (x_low, x_high), (y_low, y_high) = scene.table.x, scene.table.y
        x, y = x_low + fraction[0] * (x_high - x_low), y_low + fraction[1] * (y_high - y_low)
        backend.place(target, x, y)
        return
    goal = beside(instruction.relation, backend, instruction.landmark, size)
    on_table = abs(goal[2] - size[2] / 2) < 1e-6
    (x_low, x_high), (y_low, y_high) = scene.table.x, scene.table.y
    if on_table and not (x_low <= goal[0] <= x_high and y_low <= goal[1] <= y_high):
        raise KilleError(f"({goal[0]:.2f}, {goal[1]:.2f}) is not on the table")
    if backend.focused == target:  # put down what is held up: it stays where it is put
        backend.place(target, goal[0], goal[1])
        pose = backend.pose(target)
    delta = (g - p for g, p in zip(goal, pose.position, strict=True))
    backend.move(target, *delta)


def beside(
    relation: str, backend: Any, landmark: str, size: tuple[float, float, float]
) -> tuple[float, float, float]:
    """Where an object of ``size`` stands in ``relation`` to the landmark (world x to the robot's
    right, y away from it, z up), resting at the landmark's foot (on it for ``on``).

    Raises:
        KilleError: The landmark is not in view, or the relation is not one to put things in.
    """
    pose = backend.pose(landmark)
    if pose is None:
        raise KilleError(f"{landmark!r} is not in view")
    other = backend.scene.object(landmark).size
    x, y, z = pose.position
    floor = z - other[2] / 2 + size[2] / 2
    across = (size[0] + other[0]) / 2 + GAP
    along = (size[1] + other[1]) / 2 + GAP
    places = {
        "on": (x, y, z + other[2] / 2 + size[2] / 2),
        "left_of": (x - across, y, floor),
        "right_of": (x + across, y, floor),
        "next_to": (x + across, y, floor),
        "near": (x + across, y, floor),
        "close_to": (x + across, y, floor),
        "behind": (x, y + along, floor),
        "in_front_of": (x, y - along, floor),
    }
    if relation not in places:
        raise KilleError(f"cannot put things {relation.replace('_', ' ')} another")
    return places[relation]
