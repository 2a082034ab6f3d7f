"""Stanford Karel world files (`.w`), read and written.

    Dimension: (7, 5)        avenues (the width, x) and streets (the height, y)
    Wall: (3, 2); west       a wall on one side of a corner (north/east/south/west)
    Beeper: (6, 3); 2        beepers stacked on a corner (the count may be left out: 1)
    Karel: (3, 4); east      where Karel stands and which way it faces
    BeeperBag: INFINITY      a count, or INFINITY / INFINITE
    Color: (2, 3); red       a painted corner
    Speed: 0.75              the animation speed, 0 to 1

Keys and words are read case-insensitively and spaces are free, as Stanford
Karel reads them, so its own worlds load as they are. Where Stanford Karel
silently ignores a line it cannot read, this reader stops and says
FILE:LINE: what is wrong, because a world that loads differently from what
its author wrote is worse than one that does not load.

Dumping writes what Stanford Karel's world editor writes (walls on the west
and south sides of corners where possible, everything sorted), so dump is
stable and Stanford Karel can read the result. A `.w` file can only say
beepers, walls between corners, paint and one Karel: dumping a world with
anything else is refused with a message naming what does not fit.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import PurePath

from karel_nlu.errors import FileError, KarelError
from karel_nlu.world import physics
from karel_nlu.world.model import Cell, Heading, Robot, Thing, View, Wall, World

BEEPER = "beeper"
# Stanford Karel's spelling of each key, used in messages and when writing.
_KEYS = {k.lower(): k for k in ("Dimension", "Wall", "Beeper", "Karel", "BeeperBag", "Color",
                                "Speed")}
_ONCE = ("dimension", "karel", "beeperbag", "speed")  # keys that describe the whole world
_INFINITE = ("infinity", "infinite")
_MAX_SIDE = 1000          # as for YAML worlds
_MAX_BEEPERS = 10_000     # per corner: each beeper is a thing in the model
_CORNER = re.compile(r"\(\s*([+-]?\d+)\s*,\s*([+-]?\d+)\s*\)\s*(?:;\s*)?(.*)$")
_COLOR_WORD = re.compile(r"[a-z][a-z0-9 ]*$")


@dataclass(frozen=True)
class _Line:
    number: int
    key: str     # lower case
    value: str   # stripped


def _read_lines(text: str, path: str) -> Iterator[_Line]:
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if ":" not in line:
            raise FileError(path, number,
                            f"expected KEY: VALUE, like Beeper: (6, 3); 1, not '{line}'")
        key, value = line.split(":", 1)
        key = key.strip().lower()
        if key not in _KEYS:
            known = ", ".join(sorted(_KEYS.values()))
            raise FileError(path, number, f"unknown key '{key}' (known keys: {known})")
        yield _Line(number, key, value.strip())


@dataclass
class _Builder:
    """The world as the lines so far describe it; one method per key."""

    path: str
    size: tuple[int, int] = (0, 0)
    walls: set[Wall] = field(default_factory=set)
    beepers: dict[Cell, int] = field(default_factory=dict)
    paint: dict[Cell, str] = field(default_factory=dict)
    painted_at: dict[Cell, int] = field(default_factory=dict)
    karel: tuple[Cell, Heading] = ((1, 1), Heading.EAST)  # Stanford Karel's defaults
    bag: int | None = 0
    speed: float | None = None

    def fail(self, line: _Line, problem: str) -> FileError:
        return FileError(self.path, line.number, problem)

    # ----- pieces of a value -------------------------------------------------
    def corner(self, line: _Line) -> tuple[Cell, str]:
        """The (avenue, street) a line starts with, checked against the
        Dimension, and the rest of the line after it."""
        m = _CORNER.match(line.value)
        if not m:
            raise self.fail(line, f"bad coordinates in '{line.value}': write (avenue, street) "
                                  f"like ({_example(line.key)})")
        cell = (int(m.group(1)), int(m.group(2)))
        w, h = self.size
        if not (1 <= cell[0] <= w and 1 <= cell[1] <= h):
            raise self.fail(line, f"({cell[0]}, {cell[1]}) is outside the world "
                                  f"(Dimension: ({w}, {h}))")
        return cell, m.group(3).strip()

    def heading(self, line: _Line, word: str) -> Heading:
        for h in Heading:
            if word.lower() == h.value:
                return h
        what = f"'{word}'" if word else "nothing"
        raise self.fail(line, f"{_KEYS[line.key]} needs a direction (north, east, south or west), "
                              f"not {what}")

    def count(self, line: _Line, word: str, what: str) -> int:
        if not re.fullmatch(r"[+-]?\d+", word):
            raise self.fail(line, f"{what} must be a whole number, not '{word}'")
        n = int(word)
        if n < 0:
            raise self.fail(line, f"{what} cannot be negative ({n})")
        return n

    # ----- one method per key --------------------------------------------------
    def read_dimension(self, line: _Line) -> None:
        m = _CORNER.match(line.value)
        if not m or m.group(3):
            raise self.fail(line, f"Dimension must look like (7, 5): avenues and streets, "
                                  f"not '{line.value}'")
        w, h = int(m.group(1)), int(m.group(2))
        if not (1 <= w <= _MAX_SIDE and 1 <= h <= _MAX_SIDE):
            raise self.fail(line, f"Dimension must be between 1 and {_MAX_SIDE} each way, "
                                  f"not ({w}, {h})")
        self.size = (w, h)

    def read_wall(self, line: _Line) -> None:
        cell, rest = self.corner(line)
        self.walls.add(Wall(cell, self.heading(line, rest)).normal())

    def read_beeper(self, line: _Line) -> None:
        cell, rest = self.corner(line)
        n = self.count(line, rest, "the number of beepers") if rest else 1
        # Several lines for one corner add up, as in Stanford Karel.
        total = self.beepers.get(cell, 0) + n
        if total > _MAX_BEEPERS:
            raise self.fail(line, f"more than {_MAX_BEEPERS} beepers on one corner")
        self.beepers[cell] = total

    def read_karel(self, line: _Line) -> None:
        cell, rest = self.corner(line)
        self.karel = (cell, self.heading(line, rest))

    def read_beeperbag(self, line: _Line) -> None:
        word = line.value.lower()
        self.bag = None if word in _INFINITE else self.count(line, word, "BeeperBag")

    def read_color(self, line: _Line) -> None:
        cell, rest = self.corner(line)
        name = " ".join(rest.lower().split())
        if not _COLOR_WORD.match(name):
            raise self.fail(line, f"Color needs a colour name, like Color: (2, 3); red, "
                                  f"not '{rest}'")
        if cell in self.paint:
            raise self.fail(line, f"corner ({cell[0]}, {cell[1]}) is painted twice "
                                  f"(first on line {self.painted_at[cell]})")
        self.paint[cell] = name
        self.painted_at[cell] = line.number

    def read_speed(self, line: _Line) -> None:
        try:
            value = float(line.value)
        except ValueError:
            value = -1.0
        if not 0 <= value <= 1:
            raise self.fail(line, f"Speed must be a number from 0 to 1, not '{line.value}'")
        # Stanford Karel keeps hundredths (its slider goes 0 to 100).
        self.speed = round(value, 2)

    def read(self, line: _Line) -> None:
        reader: Callable[[_Line], None] = getattr(self, f"read_{line.key}")
        reader(line)

    # ----- the world ------------------------------------------------------------
    def world(self, name: str) -> World:
        things: dict[str, Thing] = {}
        stacks: dict[Cell, tuple[str, ...]] = {}
        height = physics.kind(BEEPER).height
        # Ids follow corner order, the order dump writes, so that a dumped
        # file loads back with the same ids.
        for cell in sorted(self.beepers):
            ids = []
            for _ in range(self.beepers[cell]):
                tid = f"{BEEPER}{len(things) + 1}"
                things[tid] = Thing(tid, BEEPER, None, None, height)
                ids.append(tid)
            if ids:
                stacks[cell] = tuple(ids)
        cell, facing = self.karel
        robot = Robot(cell=cell, facing=facing, bag={BEEPER: self.bag}, name="Karel", kind="karel")
        return World(name=name, size=self.size, robot=robot, things=things, stacks=stacks,
                     walls=frozenset(self.walls), view=View.TOP, paint=dict(self.paint),
                     speed=self.speed)


def _example(key: str) -> str:
    return "7, 5" if key == "dimension" else "3, 2"


def _once_only(lines: list[_Line], path: str) -> None:
    first: dict[str, int] = {}
    for line in lines:
        if line.key in _ONCE:
            if line.key in first:
                raise FileError(path, line.number, f"{_KEYS[line.key]} is given twice "
                                                   f"(first on line {first[line.key]})")
            first[line.key] = line.number


def load_text(text: str, path: str = "<world>") -> World:
    """Read a Stanford Karel world. Dimension may come anywhere in the file
    (Stanford Karel allows it), so it is read first and the other lines are
    then checked against it."""
    lines = list(_read_lines(text, path))
    _once_only(lines, path)
    builder = _Builder(path)
    dimension = [line for line in lines if line.key == "dimension"]
    if not dimension:
        raise FileError(path, 1, "the world needs a Dimension line, like Dimension: (7, 5)")
    builder.read(dimension[0])
    for line in lines:
        if line.key != "dimension":
            builder.read(line)
    world = builder.world(PurePath(path).stem or path)
    problems = physics.world_problems(world)
    if problems:  # cannot happen with beepers only; kept as a guard
        raise FileError(path, 1, problems[0])
    return world


# ----- writing ------------------------------------------------------------------
def _a(words: str) -> str:
    return ("an " if words[:1] in "aeiou" else "a ") + words


def _thing_name(t: Thing) -> str:
    return f"{t.color} {t.type}" if t.color else t.type


def dump_problem(world: World) -> str | None:
    """Why this world cannot be written as a `.w` file (None: it can)."""
    if world.view is not View.TOP:
        return "a Stanford Karel world is seen from above; this world is a side view"
    for t in world.things.values():
        if t.type != BEEPER:
            return ("a Stanford Karel world can only hold beepers; "
                    f"this world has {_a(_thing_name(t))}")
    if world.robot.holding:
        return "a Stanford Karel world cannot say that Karel holds something in a gripper"
    if any(world.contents.values()):
        return "a Stanford Karel world cannot put things inside other things"
    for w in world.walls:
        if w.side is None:
            return (f"a Stanford Karel world has walls only between corners; this world has a wall "
                    f"filling ({w.cell[0]}, {w.cell[1]})")
    for item, n in world.robot.bag.items():
        if item != BEEPER and n != 0:
            return f"Karel's bag can only hold beepers; this one holds {physics.plural(item)}"
    return None


def _stanford_wall(world: World, wall: Wall) -> tuple[int, int, str]:
    """A wall as Stanford Karel's editor writes it: on the west or south
    side of a corner, except on the east and north edges of the world."""
    (x, y), side = wall.cell, wall.side
    if side is Heading.EAST and x < world.width:
        return (x + 1, y, Heading.WEST.value)
    if side is Heading.NORTH and y < world.size[1]:
        return (x, y + 1, Heading.SOUTH.value)
    return (x, y, side.value)


def dump(world: World) -> str:
    """The world as a Stanford Karel `.w` file (loads back to an equal world)."""
    why = dump_problem(world)
    if why:
        raise KarelError(why)
    lines = [f"Dimension: ({world.width}, {world.size[1]})"]
    for x, y, side in sorted(_stanford_wall(world, w) for w in world.walls):
        lines.append(f"Wall: ({x}, {y}); {side}")
    for cell in sorted(world.stacks):
        if world.stacks[cell]:
            lines.append(f"Beeper: ({cell[0]}, {cell[1]}); {len(world.stacks[cell])}")
    for (x, y), color in sorted(world.paint.items()):
        lines.append(f"Color: ({x}, {y}); {color}")
    r = world.robot
    lines.append(f"Karel: ({r.cell[0]}, {r.cell[1]}); {r.facing.value}")
    bag = r.count(BEEPER)
    lines.append(f"BeeperBag: {'INFINITY' if bag is None else bag}")
    if world.speed is not None:
        lines.append(f"Speed: {world.speed:.2f}")
    return "\n".join(lines) + "\n"
