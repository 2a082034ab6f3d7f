"""One model for every world.

A grid of cells addressed 1-based (x grows east, y grows north: Karel's
convention). Each cell holds a stack of things, bottom to top; a thing's
`level` is its elevation, the sum of the heights below it (0 = the floor).
Walls sit on cell sides. One robot has a cell, a level, a heading, a gripper
holding at most one thing and a bag of countable items.

A world declares its view. `top` is a floor plan. `side` is the paper's
Figure 3: a world one cell deep seen from the side; its cells are all [x, 1]
and the second coordinate people see and write is level + 1, so the robot
can fly up and over things. Same model, two ways of looking at it: the only
place that converts is `World.display` / `World.from_display`.

Worlds are immutable: actions return new worlds, which is what makes
undo and all-or-nothing execution trivial.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from enum import Enum
from functools import cached_property

Cell = tuple[int, int]


class View(str, Enum):
    TOP = "top"
    SIDE = "side"


class Heading(str, Enum):
    NORTH = "north"
    EAST = "east"
    SOUTH = "south"
    WEST = "west"

    @property
    def delta(self) -> Cell:
        return _DELTAS[self]

    @property
    def left(self) -> Heading:
        return _ORDER[(_ORDER.index(self) - 1) % 4]

    @property
    def right(self) -> Heading:
        return _ORDER[(_ORDER.index(self) + 1) % 4]

    @property
    def opposite(self) -> Heading:
        return _ORDER[(_ORDER.index(self) + 2) % 4]

    @classmethod
    def parse(cls, text: str) -> Heading:
        t = text.strip().lower()
        for h in cls:
            if t in (h.value, h.value[0]):
                return h
        raise ValueError(f"'{text}' is not a heading (north, east, south or west)")


_ORDER = [Heading.NORTH, Heading.EAST, Heading.SOUTH, Heading.WEST]
_DELTAS = {Heading.NORTH: (0, 1), Heading.EAST: (1, 0), Heading.SOUTH: (0, -1), Heading.WEST: (-1, 0)}


@dataclass(frozen=True)
class Thing:
    id: str
    type: str
    color: str | None = None
    size: str | None = None
    height: int = 1


@dataclass(frozen=True)
class Wall:
    """A wall on one side of a cell, kept in a normal form (see `normal`)
    so that "west of (3, 2)" and "east of (2, 2)" are one wall. A wall with
    no side fills its whole cell (a pillar, a thick wall)."""

    cell: Cell
    side: Heading | None = None

    def sort_key(self) -> tuple:
        return (self.cell, self.side.value if self.side else "")

    def normal(self) -> Wall:
        if self.side is None:
            return self
        x, y = self.cell
        if self.side is Heading.WEST and x > 1:
            return Wall((x - 1, y), Heading.EAST)
        if self.side is Heading.SOUTH and y > 1:
            return Wall((x, y - 1), Heading.NORTH)
        return self


# A bag maps an item kind to a count; None means an infinite supply.
Bag = Mapping[str, "int | None"]


@dataclass(frozen=True)
class Robot:
    cell: Cell
    facing: Heading = Heading.EAST
    level: int = 0
    holding: str | None = None
    bag: Bag = field(default_factory=dict)
    name: str = "Karel"
    # "karel" walks (in a side view it flies, but not through solid things);
    # "arm" is the Train Robots arm that moves freely above the board.
    kind: str = "karel"
    gripper_open: bool = True

    def count(self, item: str) -> int | None:
        """How many of an item the bag holds (None: an infinite supply)."""
        if item not in self.bag:
            return 0
        return self.bag[item]


@dataclass(frozen=True, eq=False)
class World:
    name: str
    size: tuple[int, int]
    robot: Robot
    things: Mapping[str, Thing] = field(default_factory=dict)
    stacks: Mapping[Cell, tuple[str, ...]] = field(default_factory=dict)
    contents: Mapping[str, tuple[str, ...]] = field(default_factory=dict)  # container -> inside
    walls: frozenset[Wall] = frozenset()
    view: View = View.TOP
    # World-specific senses of words, e.g. {"box": "block"} on a board where
    # people call cubes boxes. Consulted by the lexicon when grounding.
    words: Mapping[str, str] = field(default_factory=dict)
    # Painted corners (Stanford Karel's paint_corner): cell -> colour word.
    paint: Mapping[Cell, str] = field(default_factory=dict)
    # Stanford Karel's animation speed, 0..1, kept so that a .w file
    # round-trips; it is presentation, not state, so equality ignores it.
    speed: float | None = None

    # ----- identity -------------------------------------------------------
    def key(self) -> tuple:
        """A hashable summary of the whole state (things, places, robot)."""
        r = self.robot
        return (
            tuple(sorted((c, s) for c, s in self.stacks.items() if s)),
            tuple(sorted((c, s) for c, s in self.contents.items() if s)),
            (r.cell, r.facing, r.level, r.holding, tuple(sorted(r.bag.items()))),
            tuple(sorted((t.id, t.type, t.color, t.size, t.height) for t in self.things.values())),
            tuple(sorted(self.paint.items())),
        )

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, World):
            return NotImplemented
        return (self.key() == other.key() and self.size == other.size and self.view == other.view
                and self.walls == other.walls)

    def __hash__(self) -> int:
        return hash(self.key())

    # ----- geometry -------------------------------------------------------
    @property
    def width(self) -> int:
        return self.size[0]

    @property
    def depth(self) -> int:
        """Cells in the y direction of a top view (1 in a side view)."""
        return 1 if self.view is View.SIDE else self.size[1]

    @property
    def levels(self) -> int:
        """How high things can stack: the height of a side view; unlimited
        (the world's y size is used as a generous cap) in a top view."""
        return self.size[1] if self.view is View.SIDE else 64

    def cells(self) -> Iterator[Cell]:
        for y in range(1, self.depth + 1):
            for x in range(1, self.width + 1):
                yield (x, y)

    def is_wall(self, cell: Cell) -> bool:
        """Is this cell filled by a wall?"""
        return Wall(cell) in self.walls

    def in_bounds(self, cell: Cell) -> bool:
        x, y = cell
        return 1 <= x <= self.width and 1 <= y <= self.depth

    def wall_between(self, a: Cell, b: Cell) -> bool:
        if Wall(a) in self.walls or Wall(b) in self.walls:
            return True
        dx, dy = b[0] - a[0], b[1] - a[1]
        for heading in Heading:
            if heading.delta == (dx, dy):
                return Wall(a, heading).normal() in self.walls
        raise ValueError(f"{a} and {b} are not neighbours")

    def display(self, cell: Cell, level: int = 0) -> tuple[int, int]:
        """The coordinates a person sees: [x, y] in a top view, [x, level+1] in a side view."""
        if self.view is View.SIDE:
            return (cell[0], level + 1)
        return cell

    def from_display(self, coords: tuple[int, int]) -> tuple[Cell, int]:
        """The inverse of `display`: (cell, level) for coordinates a person gave."""
        x, y = coords
        if self.view is View.SIDE:
            return (x, 1), y - 1
        return (x, y), 0

    @cached_property
    def memo(self) -> dict:
        """A scratch cache for values derived from this (immutable) world."""
        return {}

    # ----- where things are ----------------------------------------------
    @cached_property
    def _index(self) -> dict[str, tuple[Cell, int, int]]:
        """id -> (cell, position in its stack, level); things in containers
        get the container's cell and level and position -1."""
        out: dict[str, tuple[Cell, int, int]] = {}
        for cell, stack in self.stacks.items():
            level = 0
            for i, tid in enumerate(stack):
                out[tid] = (cell, i, level)
                level += self.things[tid].height
        for box, inside in self.contents.items():
            if box in out:
                cell, _, level = out[box]
                for tid in inside:
                    out[tid] = (cell, -1, level)
        return out

    def thing(self, tid: str) -> Thing:
        return self.things[tid]

    def is_held(self, tid: str) -> bool:
        return self.robot.holding == tid

    def cell_of(self, tid: str) -> Cell:
        if self.is_held(tid):
            return self.robot.cell
        return self._index[tid][0]

    def level_of(self, tid: str) -> int:
        if self.is_held(tid):
            return self.robot.level
        return self._index[tid][2]

    def stack(self, cell: Cell) -> tuple[str, ...]:
        return self.stacks.get(cell, ())

    def top(self, cell: Cell) -> str | None:
        s = self.stack(cell)
        return s[-1] if s else None

    def height_at(self, cell: Cell) -> int:
        """Elevation of the top surface of a cell's stack."""
        return sum(self.things[t].height for t in self.stack(cell))

    def below(self, tid: str) -> str | None:
        """The thing this one rests on (None: the floor, a container or the gripper)."""
        if tid not in self._index:
            return None
        cell, i, _ = self._index[tid]
        return self.stacks[cell][i - 1] if i > 0 else None

    def above(self, tid: str) -> str | None:
        if tid not in self._index:
            return None
        cell, i, _ = self._index[tid]
        if i < 0:
            return None
        s = self.stacks[cell]
        return s[i + 1] if i + 1 < len(s) else None

    def container_of(self, tid: str) -> str | None:
        for box, inside in self.contents.items():
            if tid in inside:
                return box
        return None

    def inside(self, box: str) -> tuple[str, ...]:
        return self.contents.get(box, ())

    def placed(self) -> list[str]:
        """Ids of things standing somewhere (not held), in a stable order."""
        return [t for t in self.things if t != self.robot.holding]

    def occupant(self, cell: Cell, level: int) -> str | None:
        """The thing filling the space at (cell, level), if any."""
        for tid in self.stack(cell):
            lv = self._index[tid][2]
            if lv <= level < lv + self.things[tid].height:
                return tid
        return None

    def new_id(self, kind: str) -> str:
        n = 1
        while f"{kind}{n}" in self.things:
            n += 1
        return f"{kind}{n}"

    def replace(self, **changes) -> World:
        return replace(self, **changes)

    # ----- state as data --------------------------------------------------
    def to_json(self) -> dict:
        """The state as `karel show --json` prints it: `cell` is always the
        floor cell and `level` the elevation in its stack, whatever the view."""
        r = self.robot
        things = []
        for tid, t in self.things.items():
            entry = {"id": tid, "type": t.type, "color": t.color, "cell": list(self.cell_of(tid)),
                     "level": self.level_of(tid), "height": t.height}
            if t.size:
                entry["size"] = t.size
            box = self.container_of(tid)
            if box:
                entry["in"] = box
            if self.is_held(tid):
                entry["held"] = True
            things.append(entry)
        out = {
            "name": self.name,
            "view": self.view.value,
            "size": list(self.size),
            "robot": {
                "cell": list(r.cell), "level": r.level, "facing": r.facing.value,
                "holding": r.holding,
                "bag": {k: ("infinite" if v is None else v) for k, v in r.bag.items()},
            },
            "things": things,
            "walls": [{"cell": list(w.cell), "side": w.side.value if w.side else None}
                      for w in sorted(self.walls, key=Wall.sort_key)],
        }
        if self.paint:
            out["paint"] = [{"cell": list(c), "color": col} for c, col in sorted(self.paint.items())]
        return out
