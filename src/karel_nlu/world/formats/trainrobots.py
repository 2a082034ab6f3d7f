"""Train Robots board configurations (SemEval-2014 Task 6), read and written.

A configuration file holds boards separated by blank lines (CRLF or LF):

    12<TAB>3            GROUP, INDEX: the board's key
    6 5 4 O             the gripper: x y z, O(pen) or C(losed)
    3 3 0 B 1           one line per block: x y z COLOUR TYPE
    3 3 1 G 2

Coordinates are 0-based, x and y 0..7 and z the level in the stack (0 = on
the board). Colours are the `letter`s of knowledge/colors.yaml (B C R Y G M
X W; X is gray); type 1 is a cube (our "block"), 2 a prism ("pyramid"). A
block exactly at the gripper's position is held, whatever the O/C flag says.

Orientation. The world is laid out as the robot arm sees the board: the
arm stands at the file's x = 0 edge, facing x = 7. The commands show it:
"forward" moves blocks towards x = 7, "in front of", "top", "far" all point
that way, "back", "bottom" and "nearest to you" point to x = 0, and the
speaker's "left" is y = 7. Our worlds grow x to the east and y to the
north, so the arm stands at the south edge facing north (front = north,
left = west), with 1-based cells on the 8x8 board:

    world (x, y) = (8 - file_y, file_x + 1)      level = file z
    file  (x, y) = (world_y - 1, 8 - world_x)

File (7, 7), the far left ("top left") corner, is world (1, 8), the
north-west corner; file (0, 0), back right, is world (8, 1), south-east.

Written boards are one configuration with LF line endings and tab-separated
fields, blocks sorted by (x, y, z) as the data set lists them. Its header is
the GROUP and INDEX the world was loaded as (kept in its name, "Train Robots
board 12.3"), or 1 1 for a world that did not come from a board file.
"""

from __future__ import annotations

import re
from collections import Counter, defaultdict
from collections.abc import Iterator
from dataclasses import dataclass
from typing import NamedTuple

from karel_nlu.errors import FileError, KarelError
from karel_nlu.knowledge import knowledge
from karel_nlu.world import physics
from karel_nlu.world.model import Cell, Heading, Robot, Thing, View, World

SIDE = 8  # the board is SIDE x SIDE cells
TYPES = {1: "block", 2: "pyramid"}
TYPE_NUMBERS = {name: n for n, name in TYPES.items()}
NAME_PREFIX = "Train Robots board"
_NAME = re.compile(re.escape(NAME_PREFIX) + r" (\d+)\.(\d+)$")
_SELECTOR = re.compile(r"\s*(\d+)\s*\.\s*(\d+)\s*$")

Key = tuple[int, int]  # (GROUP, INDEX)


class Block(NamedTuple):
    """One block as the file gives it (0-based, colour letter, type number)."""

    x: int
    y: int
    z: int
    color: str
    type: int


@dataclass(frozen=True)
class Board:
    """One configuration, raw as in the file: what is compared when
    checking a command's result against the data set's after-board."""

    gripper: tuple[int, int, int]
    open: bool
    blocks: tuple[Block, ...]

    def held(self) -> Block | None:
        return next((b for b in self.blocks if (b.x, b.y, b.z) == self.gripper), None)

    def placed(self) -> tuple[Block, ...]:
        return tuple(b for b in self.blocks if (b.x, b.y, b.z) != self.gripper)


# ----- orientation ------------------------------------------------------------------
def to_world(file_x: int, file_y: int) -> Cell:
    """The world cell of a file position (see the module docstring)."""
    return (SIDE - file_y, file_x + 1)


def to_file(cell: Cell) -> tuple[int, int]:
    """The file's (x, y) of a world cell: the inverse of `to_world`."""
    return (cell[1] - 1, SIDE - cell[0])


def _colors() -> dict[str, str]:
    """Colour letter -> colour name, from knowledge/colors.yaml."""
    return {c.letter: c.name for c in knowledge().colors.values() if c.letter}


def _letters() -> dict[str, str]:
    return {name: letter for letter, name in _colors().items()}


# ----- the laws a board must obey ------------------------------------------------------
def _place(b: Block) -> str:
    return f"({b.x}, {b.y}, {b.z})"


def _thing(b: Block) -> Thing:
    return Thing("", TYPES[b.type], _colors()[b.color])


def _block_problem(b: Block) -> str | None:
    if not (0 <= b.x < SIDE and 0 <= b.y < SIDE):
        return f"the block at {_place(b)} is off the board (x and y go from 0 to {SIDE - 1})"
    if b.z < 0:
        return f"the block at {_place(b)} is below the board (z starts at 0)"
    if b.color not in _colors():
        return f"unknown colour letter '{b.color}' (known: {' '.join(_colors())})"
    if b.type not in TYPES:
        return f"unknown block type {b.type} (1 is a cube, 2 a prism)"
    return None


def _stack_problems(column: list[tuple[int, Block]]) -> Iterator[tuple[int, str]]:
    """A column's blocks must fill levels 0, 1, 2 ... with no gaps, and each
    must be allowed to rest on the one below it (physics decides)."""
    column.sort(key=lambda item: item[1].z)
    below: Block | None = None
    for level, (i, b) in enumerate(column):
        if b.z != level:
            yield i, (f"the block at {_place(b)} floats: nothing is at "
                      f"({b.x}, {b.y}, {level}) below it")
            return
        why = physics.support_problem(_thing(below) if below else None, _thing(b))
        if why:
            yield i, f"the block at {_place(b)} cannot rest on the block below it: {why}"
        below = b


def board_problems(board: Board) -> list[tuple[int | None, str]]:
    """Every way a board breaks the rules, each with the index of the block
    at fault (None: the gripper), so a file reader can name the line."""
    out: list[tuple[int | None, str]] = []
    gx, gy, gz = board.gripper
    if not (0 <= gx < SIDE and 0 <= gy < SIDE and gz >= 0):
        out.append((None, f"the gripper at ({gx}, {gy}, {gz}) is off the board"))
    seen: dict[tuple[int, int, int], int] = {}
    columns: dict[tuple[int, int], list[tuple[int, Block]]] = defaultdict(list)
    for i, b in enumerate(board.blocks):
        why = _block_problem(b)
        if why:
            out.append((i, why))
            continue
        if (b.x, b.y, b.z) in seen:
            out.append((i, f"two blocks at {_place(b)}"))
            continue
        seen[(b.x, b.y, b.z)] = i
        if (b.x, b.y, b.z) != board.gripper:
            columns[(b.x, b.y)].append((i, b))
    if out:
        return out
    # The gripper cannot be inside a stack: a block at its place is held,
    # which leaves a gap under any block above it.
    for column in columns.values():
        out.extend(_stack_problems(column))
    return out


# ----- reading ------------------------------------------------------------------
def _chunks(text: str) -> Iterator[list[tuple[int, list[str]]]]:
    """Blank-line separated configurations: lists of (line number, fields)."""
    chunk: list[tuple[int, list[str]]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        fields = line.split()
        if fields:
            chunk.append((number, fields))
        elif chunk:
            yield chunk
            chunk = []
    if chunk:
        yield chunk


class _Reader:
    def __init__(self, path: str):
        self.path = path

    def fail(self, line: int, problem: str) -> FileError:
        return FileError(self.path, line, problem)

    def ints(self, line: int, fields: list[str], what: str) -> list[int]:
        try:
            return [int(f) for f in fields]
        except ValueError:
            raise self.fail(line, f"{what} must be whole numbers, "
                                  f"not '{' '.join(fields)}'") from None

    def fields(self, line: int, fields: list[str], count: int, example: str) -> list[str]:
        if len(fields) != count:
            raise self.fail(line, f"expected {count} fields like '{example}', "
                                  f"not '{' '.join(fields)}'")
        return fields

    def header(self, line: int, fields: list[str]) -> Key:
        group, index = self.ints(line, self.fields(line, fields, 2, "12 3"), "GROUP and INDEX")
        if group < 1 or index < 1:
            raise self.fail(line, f"GROUP and INDEX start at 1, not {group} {index}")
        return group, index

    def gripper(self, line: int, fields: list[str]) -> tuple[tuple[int, int, int], bool]:
        *coords, flag = self.fields(line, fields, 4, "6 5 4 O")
        x, y, z = self.ints(line, coords, "the gripper's x y z")
        flag = flag.upper()
        if flag not in ("O", "C"):
            raise self.fail(line, f"the gripper is O (open) or C (closed), not '{flag}'")
        return (x, y, z), flag == "O"

    def block(self, line: int, fields: list[str]) -> Block:
        *coords, color, kind = self.fields(line, fields, 5, "3 3 0 B 1")
        x, y, z = self.ints(line, coords, "a block's x y z")
        (number,) = self.ints(line, [kind], "a block's type")
        return Block(x, y, z, color.upper(), number)

    def board(self, chunk: list[tuple[int, list[str]]]) -> tuple[Key, Board]:
        key = self.header(*chunk[0])
        if len(chunk) < 2:
            raise self.fail(chunk[0][0], f"board {key[0]}.{key[1]} has no gripper line "
                                         f"(like '6 5 4 O')")
        gripper, is_open = self.gripper(*chunk[1])
        board = Board(gripper, is_open, tuple(self.block(*item) for item in chunk[2:]))
        problems = board_problems(board)
        if problems:
            i, why = problems[0]
            raise self.fail(chunk[1][0] if i is None else chunk[2 + i][0], why)
        return key, board


def parse_configurations(text: str, path: str = "<boards>") -> dict[Key, Board]:
    """Every board of a configuration file, keyed by (GROUP, INDEX) in file order."""
    r = _Reader(path)
    boards: dict[Key, Board] = {}
    first_line: dict[Key, int] = {}
    for chunk in _chunks(text):
        key, board = r.board(chunk)
        if key in boards:
            raise r.fail(chunk[0][0], f"board {key[0]}.{key[1]} is given twice "
                                      f"(first on line {first_line[key]})")
        boards[key] = board
        first_line[key] = chunk[0][0]
    if not boards:
        raise r.fail(1, "no board configurations in this file (each starts with GROUP INDEX)")
    return boards


def board_to_world(board: Board, name: str = NAME_PREFIX) -> World:
    """The world of a board: blocks b1..bN in the board's order, the arm at
    the gripper's place holding the block there, if any."""
    problems = board_problems(board)
    if problems:
        raise KarelError(f"{name}: {problems[0][1]}")
    colors = _colors()
    things: dict[str, Thing] = {}
    columns: dict[Cell, list[tuple[int, str]]] = defaultdict(list)
    holding = None
    for i, b in enumerate(board.blocks, start=1):
        tid = f"b{i}"
        things[tid] = Thing(tid, TYPES[b.type], colors[b.color])
        if (b.x, b.y, b.z) == board.gripper:
            holding = tid
        else:
            columns[to_world(b.x, b.y)].append((b.z, tid))
    stacks = {cell: tuple(tid for _, tid in sorted(col)) for cell, col in columns.items()}
    gx, gy, gz = board.gripper
    robot = Robot(cell=to_world(gx, gy), facing=Heading.NORTH, level=gz, holding=holding,
                  name="the arm", kind="arm", gripper_open=board.open)
    # People call the cubes of these boards boxes and the board a table;
    # the boards hold no boxes or tables of their own.
    world = World(name=name, size=(SIDE, SIDE), robot=robot, things=things, stacks=stacks,
                  view=View.TOP, words={"box": "block"})
    problems = physics.world_problems(world)
    if problems:  # board_problems covers these; a guard in case the laws grow
        raise KarelError(f"{name}: {problems[0]}")
    return world


def _select(boards: dict[Key, Board], selector: str | None, path: str) -> Key:
    if selector is None:
        return next(iter(boards))
    m = _SELECTOR.match(selector)
    if not m:
        raise FileError(path, None, f"'{selector}' does not name a board: write "
                                    f"FILE.txt#GROUP.INDEX, like configuration.txt#12.3")
    key = (int(m.group(1)), int(m.group(2)))
    if key not in boards:
        names = [f"{g}.{i}" for g, i in boards]
        has = ", ".join(names) if len(names) <= 6 else (
            f"{len(names)} boards, from {names[0]} to {names[-1]}")
        raise FileError(path, None, f"there is no board {key[0]}.{key[1]} in this file "
                                    f"(it has {has})")
    return key


def load_board(text: str, path: str = "<boards>", selector: str | None = None) -> World:
    """One board of a configuration file as a world: the one `selector`
    ("GROUP.INDEX", e.g. "12.3") names, or the file's first."""
    boards = parse_configurations(text, path)
    key = _select(boards, selector, path)
    return board_to_world(boards[key], name=f"{NAME_PREFIX} {key[0]}.{key[1]}")


# ----- writing ------------------------------------------------------------------
def _name(t: Thing) -> str:
    words = f"{t.color} {t.type}" if t.color else t.type
    return ("an " if words[:1] in "aeiou" else "a ") + words


def board_problem(world: World) -> str | None:
    """Why this world cannot be written as a Train Robots board (None: it can)."""
    if world.size != (SIDE, SIDE) or world.view is not View.TOP:
        w, h = world.size
        return (f"a Train Robots board is {SIDE} by {SIDE} cells seen from above; "
                f"this world is {w} by {h} seen from the {world.view.value}")
    if world.walls:
        return "a Train Robots board has no walls"
    letters = _letters()
    for t in world.things.values():
        if t.type not in TYPE_NUMBERS:
            return f"a Train Robots board holds only cubes and prisms; this world has {_name(t)}"
        if t.color not in letters:
            return (f"a Train Robots board's blocks are {', '.join(letters)}; "
                    f"this world has {_name(t)}")
        if t.height != 1:
            return f"a Train Robots board's blocks are one level high; {t.id} is {t.height}"
    if any(n != 0 for n in world.robot.bag.values()):
        return "the Train Robots arm has no bag"
    return None


def world_to_board(world: World) -> Board:
    """The board of a world. The arm hovers: its gripper is never written
    lower than the top of the stack below it (the file could not say so)."""
    why = board_problem(world)
    if why:
        raise KarelError(why)
    letters = _letters()
    r = world.robot
    gripper = (*to_file(r.cell), max(r.level, world.height_at(r.cell)))
    blocks = []
    for tid, t in world.things.items():
        if world.is_held(tid):
            x, y, z = gripper
        else:
            x, y = to_file(world.cell_of(tid))
            z = world.level_of(tid)
        blocks.append(Block(x, y, z, letters[t.color], TYPE_NUMBERS[t.type]))
    return Board(gripper, r.gripper_open, tuple(sorted(blocks)))


def _header(world: World) -> str:
    m = _NAME.match(world.name)
    return f"{m.group(1)}\t{m.group(2)}" if m else "1\t1"


def dump_board(world: World) -> str:
    """The world as one configuration in the data set's notation."""
    board = world_to_board(world)
    gx, gy, gz = board.gripper
    lines = [_header(world), f"{gx}\t{gy}\t{gz}\t{'O' if board.open else 'C'}"]
    lines += ["\t".join(str(v) for v in b) for b in board.blocks]
    return "\n".join(lines) + "\n"


def board_final_json(world: World) -> dict:
    """The world's board as data, in the data set's 0-based notation: the
    form in which a command's result is compared with the after-board."""
    board = world_to_board(world)
    return {"gripper": list(board.gripper), "blocks": [list(b) for b in board.blocks]}


def boards_equal(a: Board, b: Board) -> bool:
    """The task's success criterion: the same blocks (colour, type) at the
    same places for every block not held, and the same held block (colour,
    type) or none. Where the gripper is does not count."""
    def held(board: Board) -> tuple[str, int] | None:
        h = board.held()
        return (h.color, h.type) if h else None

    return Counter(a.placed()) == Counter(b.placed()) and held(a) == held(b)


def scene_configs(scene: int) -> tuple[Key, Key]:
    """The (before, after) boards of a scene number, as the task defines
    them: a group's eight scenes are 1->2, 2->1, 1->3, 3->1, ... 5->1."""
    if scene < 1:
        raise ValueError(f"scene numbers start at 1, not {scene}")
    group, offset = (scene - 1) // 8 + 1, (scene - 1) % 8
    other = offset // 2 + 2
    if offset % 2 == 0:
        return (group, 1), (group, other)
    return (group, other), (group, 1)
