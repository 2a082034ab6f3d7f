"""Goals: what the world must look like after an instruction, as literals
over thing ids. A goal is a disjunction of conjunctions (Shrdlite's form):
"take a blue thing" is holding(b1) or holding(b2); "collect every diamond"
is in_bag(d1) and in_bag(d2)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

from karel_nlu.ptr.spatial import Target
from karel_nlu.world.model import Cell, Heading


@dataclass(frozen=True)
class Holding:
    thing: str

    def __str__(self) -> str:
        return f"holding({self.thing})"


@dataclass(frozen=True)
class InBag:
    thing: str

    def __str__(self) -> str:
        return f"in_bag({self.thing})"


@dataclass(frozen=True)
class Placed:
    """thing on top of the stack at target.cell (on target.onto if given, or
    inside target.into)."""

    thing: str
    target: Target
    keep_holding: bool = False

    def __str__(self) -> str:
        where = self.target.onto or self.target.into or f"{self.target.cell}"
        rel = "in" if self.target.into else "on"
        return f"{rel}({self.thing}, {where})"


@dataclass(frozen=True)
class Created:
    """A new item from the bag, put down at target."""

    item: str
    target: Target

    def __str__(self) -> str:
        return f"put({self.item}, {self.target.cell})"


@dataclass(frozen=True)
class RobotAt:
    cell: Cell
    level: int | None = None
    target: Target | None = None

    def __str__(self) -> str:
        return f"robot_at({self.cell})"


@dataclass(frozen=True)
class Facing:
    heading: Heading | None = None
    turns: int = 0  # relative: -1 left, +1 right, 2 around

    def __str__(self) -> str:
        return f"facing({self.heading.value if self.heading else self.turns})"


@dataclass(frozen=True)
class Released:
    """Let go of what is held, where the robot is."""

    def __str__(self) -> str:
        return "released"


@dataclass(frozen=True)
class Grasped:
    def __str__(self) -> str:
        return "grasped"


Literal = Union[Holding, InBag, Placed, Created, RobotAt, Facing, Released, Grasped]
Conjunction = tuple[Literal, ...]


@dataclass(frozen=True)
class Goal:
    options: tuple[Conjunction, ...]  # any one of these, each all of its literals
    ordered: bool = True  # False: the planner may reorder literals (collecting)

    def __str__(self) -> str:
        return " or ".join("(" + " and ".join(str(lit) for lit in c) + ")" for c in self.options)
