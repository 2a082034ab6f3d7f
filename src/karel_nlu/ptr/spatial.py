"""Every spatial concept of the knowledge base, defined once.

A concept (knowledge/spatial.yaml: left, on, near, between, ...) has
  - a test: does thing X stand in this relation to landmark L?
  - places: where could X go to make it true? (the paper's default
    referent: "right of the box" is the place touching the box's right side)
for top and side views alike. Regions of the world (corners, edges, the
centre, sides, halves) are defined here too.

Positions in the plane: a top view uses (x, y) with y growing north, the
viewer standing at the south edge (so front = south, left = west); a side
view uses (x, level). Landmarks are thing ids, `Group`s (a stack of things),
`Place`s (sets of cells), or `ROBOT`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Union

from karel_nlu.world.model import Cell, View, World


@dataclass(frozen=True)
class Place:
    """A set of cells: a region ("the top left corner"), a cell ("(5, 2)"),
    the board. `level` is set for a side-view cell given with its height."""

    cells: frozenset[Cell]
    name: str = ""
    level: int | None = None


@dataclass(frozen=True)
class Group:
    """Things standing on one another in one cell, bottom to top: a tower, a stack."""

    ids: tuple[str, ...]


class _Robot:
    def __repr__(self) -> str:
        return "ROBOT"


ROBOT = _Robot()
Landmark = Union[str, Group, Place, _Robot]


@dataclass(frozen=True)
class Target:
    """Where a moved thing ends up: on top of the stack in `cell`, or inside
    the container `into`. `reference` is the landmark's position and `exact`
    the destination itself, both in the coordinates people see (Figure 4)."""

    cell: Cell
    reference: tuple[int, int]
    exact: tuple[int, int]
    into: str | None = None
    onto: str | None = None  # the thing it must rest on directly, if the concept says so
    indirect: bool = False  # "above" a covered thing: on top of what covers it
    level: int | None = None  # for the robot itself in a side view: a place in the air


# ----- positions ------------------------------------------------------------------
def cell_of(world: World, lm: Landmark) -> Cell:
    if isinstance(lm, str):
        return world.cell_of(lm)
    if isinstance(lm, Group):
        return world.cell_of(lm.ids[0])
    if isinstance(lm, Place):
        return _centre_cell(lm.cells)
    return world.robot.cell


def point(world: World, lm: Landmark) -> tuple[float, float]:
    """A landmark's position in the plane of the view (for distances and
    comparisons): (x, y) in a top view, (x, level) in a side view."""
    if isinstance(lm, str):
        c = world.cell_of(lm)
        return (c[0], world.level_of(lm)) if world.view is View.SIDE else c
    if isinstance(lm, Group):
        return point(world, lm.ids[-1])
    if isinstance(lm, Place):
        xs = [c[0] for c in lm.cells]
        ys = [c[1] for c in lm.cells]
        if world.view is View.SIDE:
            return (sum(xs) / len(xs), lm.level or 0)
        return (sum(xs) / len(xs), sum(ys) / len(ys))
    r = world.robot
    base = robot_base(world)
    if base is not None:
        return base
    return (r.cell[0], r.level) if world.view is View.SIDE else r.cell


def robot_base(world: World) -> tuple[float, float] | None:
    """Where an arm is mounted: off the board, by the middle of its south
    (back) edge, looking north across it. "Nearest to you" is measured from
    there; a walking Karel is simply where it stands."""
    if world.robot.kind == "arm" and world.view is View.TOP:
        return ((world.width + 1) / 2, 0)
    return None


def _centre_cell(cells: frozenset[Cell]) -> Cell:
    xs = sorted(c[0] for c in cells)
    ys = sorted(c[1] for c in cells)
    mid = (xs[len(xs) // 2], ys[len(ys) // 2])
    return min(cells, key=lambda c: (abs(c[0] - mid[0]) + abs(c[1] - mid[1]), c))


def distance(world: World, a: Landmark, b: Landmark) -> float:
    """Euclidean distance between landmarks; to a region, from its nearest
    cell; to an arm, from the edge it stands at (its base spans it)."""
    if a is ROBOT:
        a, b = b, a
    if b is ROBOT and robot_base(world) is not None:
        return point(world, a)[1]
    if isinstance(b, Place) and not isinstance(a, Place):
        a, b = b, a
    if isinstance(a, Place):
        pb = point(world, b)
        return min(math.dist(_cell_point(world, c, a.level), pb) for c in a.cells)
    return math.dist(point(world, a), point(world, b))


def _cell_point(world: World, c: Cell, level: int | None) -> tuple[float, float]:
    return (c[0], level or 0) if world.view is View.SIDE else c


def members(world: World, lm: Landmark) -> tuple[str, ...]:
    if isinstance(lm, str):
        return (lm,)
    if isinstance(lm, Group):
        return lm.ids
    return ()


# ----- regions ---------------------------------------------------------------------
def region(world: World, noun: str, positions: tuple[str, ...] = ()) -> list[Place]:
    """The places a region noun names, narrowed by position words
    ("the top left corner", "the left edge", "the centre of the board")."""
    w, d = world.width, world.depth
    side = world.view is View.SIDE
    pos = set(positions)
    if noun == "board":
        return [Place(frozenset(world.cells()), "the board")]
    if noun == "corner":
        corners = {(1, 1): {"left", "back", "bottom", "west", "south"},
                   (w, 1): {"right", "back", "bottom", "east", "south"},
                   (1, d): {"left", "front", "top", "west", "north"},
                   (w, d): {"right", "front", "top", "east", "north"}}
        if side:
            corners = {(1, 1): {"left", "west", "front", "back"}, (w, 1): {"right", "east", "front", "back"}}
        out = [Place(frozenset([c]), _corner_name(tags)) for c, tags in corners.items() if pos <= tags]
        return _unique(out)
    if noun in ("edge", "side"):
        return [p for p in _edges(world) if pos <= _EDGE_TAGS[p.name]] if pos else _edges(world)
    if noun == "centre":
        return [Place(frozenset(_middle(world)), "the centre")]
    if noun == "half":
        halves = _halves(world)
        return [p for name, p in halves.items() if name in pos] if pos else list(halves.values())
    if noun in ("row", "column"):
        return _lines(world, noun, pos)
    return []


def _lines(world: World, noun: str, pos: set[str]) -> list[Place]:
    """Rows run east-west and are counted from the viewer (south); columns
    run north-south and are counted from the left. "The back row" is the one
    nearest the viewer, "the left column" the westmost."""
    w, d = world.width, world.depth
    if noun == "row":
        rows = {y: Place(frozenset((x, y) for x in range(1, w + 1)), f"row {y}") for y in range(1, d + 1)}
        if pos & {"back", "bottom", "south"}:
            return [rows[1]]
        if pos & {"front", "top", "north"}:
            return [rows[d]]
        if "centre" in pos:
            return [rows[y] for y in sorted({(d + 1) // 2, d // 2 + 1})]
        return list(rows.values())
    cols = {x: Place(frozenset((x, y) for y in range(1, d + 1)), f"column {x}") for x in range(1, w + 1)}
    if pos & {"left", "west"}:
        return [cols[1]]
    if pos & {"right", "east"}:
        return [cols[w]]
    if "centre" in pos:
        return [cols[x] for x in sorted({(w + 1) // 2, w // 2 + 1})]
    return list(cols.values())


def _corner_name(tags: set[str]) -> str:
    if "north" not in tags and "south" not in tags:
        return f"the {'left' if 'left' in tags else 'right'} corner"
    fb = "top" if "north" in tags else "bottom"
    lr = "left" if "left" in tags else "right"
    return f"the {fb} {lr} corner"


def _unique(places: list[Place]) -> list[Place]:
    seen, out = set(), []
    for p in places:
        if p.cells not in seen:
            seen.add(p.cells)
            out.append(p)
    return out


_EDGE_TAGS = {"the left edge": {"left", "west"}, "the right edge": {"right", "east"},
              "the top edge": {"front", "top", "north"}, "the bottom edge": {"back", "bottom", "south"}}


def _edges(world: World) -> list[Place]:
    w, d = world.width, world.depth
    edges = {
        "the left edge": frozenset((1, y) for y in range(1, d + 1)),
        "the right edge": frozenset((w, y) for y in range(1, d + 1)),
    }
    if world.view is not View.SIDE:
        edges["the bottom edge"] = frozenset((x, 1) for x in range(1, w + 1))
        edges["the top edge"] = frozenset((x, d) for x in range(1, w + 1))
    return [Place(c, n) for n, c in edges.items()]


def _middle(world: World) -> set[Cell]:
    def mids(n: int) -> list[int]:
        return [(n + 1) // 2] if n % 2 else [n // 2, n // 2 + 1]
    return {(x, y) for x in mids(world.width) for y in mids(world.depth)}


def _halves(world: World) -> dict[str, Place]:
    w, d = world.width, world.depth
    cells = list(world.cells())
    out = {"left": Place(frozenset(c for c in cells if c[0] <= w / 2), "the left half"),
           "right": Place(frozenset(c for c in cells if c[0] > w / 2), "the right half")}
    if world.view is not View.SIDE:
        out["front"] = out["top"] = Place(frozenset(c for c in cells if c[1] > d / 2), "the top half")
        out["back"] = out["bottom"] = Place(frozenset(c for c in cells if c[1] <= d / 2), "the bottom half")
    return out


# ----- tests -------------------------------------------------------------------
def _dxdy(world: World, x: str, lm: Landmark) -> tuple[float, float]:
    px, py = point(world, x)
    lx, ly = point(world, lm)
    return px - lx, py - ly


def holds(world: World, concept: str, x: str, lm: Landmark) -> bool:
    """Does thing x stand in relation `concept` to landmark lm?"""
    if isinstance(lm, str) and lm == x:
        return False
    if isinstance(lm, Group) and x in lm.ids:
        return concept in ("in", "from")  # a member of the stack is in it
    if isinstance(lm, Place) and lm.name == "the board":
        # "the pyramid on the floor" stands on it; "from the board" is anywhere on it
        return on_floor(world, x) if concept in ("at", "on", "above") else concept in ("from", "in")
    test = _TESTS.get(concept)
    return bool(test and test(world, x, lm))


def _in_place(world: World, x: str, lm: Landmark) -> bool:
    return isinstance(lm, Place) and world.cell_of(x) in lm.cells


def on_floor(world: World, x: str) -> bool:
    return world.below(x) is None and world.container_of(x) is None and not world.is_held(x)


def _on(world: World, x: str, lm: Landmark) -> bool:
    if isinstance(lm, Place):
        if lm.name == "the board":
            return on_floor(world, x)
        return _in_place(world, x, lm)
    if isinstance(lm, Group):
        return world.below(x) == lm.ids[-1]
    if isinstance(lm, str):
        return world.below(x) == lm or world.container_of(x) == lm
    return world.is_held(x)


def _in(world: World, x: str, lm: Landmark) -> bool:
    if isinstance(lm, str):
        return world.container_of(x) == lm
    if isinstance(lm, Place):
        return _in_place(world, x, lm)
    if isinstance(lm, Group):
        return x in lm.ids
    return world.is_held(x)


def _same_column(world: World, x: str, lm: Landmark) -> bool:
    return not isinstance(lm, (Place, _Robot)) and world.cell_of(x) == cell_of(world, lm)


def _above(world: World, x: str, lm: Landmark) -> bool:
    if isinstance(lm, Place):
        return _in_place(world, x, lm)
    if isinstance(lm, _Robot):
        return False
    top = members(world, lm)[-1]
    return _same_column(world, x, lm) and world.level_of(x) > world.level_of(top)


def _below(world: World, x: str, lm: Landmark) -> bool:
    if isinstance(lm, (Place, _Robot)):
        return False
    bottom = members(world, lm)[0]
    return _same_column(world, x, lm) and world.level_of(x) < world.level_of(bottom)


def _at(world: World, x: str, lm: Landmark) -> bool:
    if isinstance(lm, Place):
        return _in_place(world, x, lm)
    return world.cell_of(x) == cell_of(world, lm)


def _ahead(world: World, x: str, lm: Landmark, concept: str) -> bool:
    """Left of, in front of, ...: further that way than the landmark, within
    the quarter-turn that opens that way. The way is `direction_delta`'s, the
    same one the places of these concepts are found by (front is north in a
    top view, along Karel's heading in a side view)."""
    step = direction_delta(world, concept)
    dx, dy = _dxdy(world, x, lm)
    along = dx * step[0] + dy * step[1]
    across = abs(dx * step[1]) + abs(dy * step[0])
    return along > 0 and across <= along


def _neighbours(world: World, c: Cell) -> list[Cell]:
    x, y = c
    if world.view is View.SIDE:
        cand = [(x - 1, 1), (x + 1, 1)]
    else:
        cand = [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)]
    return [n for n in cand if world.in_bounds(n)]


def _next_to(world: World, x: str, lm: Landmark) -> bool:
    if isinstance(lm, Place):
        # Next to an edge or a corner is also along it.
        return _in_place(world, x, lm) or any(world.cell_of(x) in _neighbours(world, c) for c in lm.cells)
    c = cell_of(world, lm)
    return world.cell_of(x) in _neighbours(world, c)


def _near(world: World, x: str, lm: Landmark) -> bool:
    if isinstance(lm, Place):
        return distance(world, x, lm) <= 2.01
    cx, cy = world.cell_of(x)
    lx, ly = cell_of(world, lm)
    return (cx, cy) != (lx, ly) and max(abs(cx - lx), abs(cy - ly)) <= 2


def between(world: World, x: str, a: Landmark, b: Landmark) -> bool:
    (ax, ay), (bx, by) = cell_of(world, a), cell_of(world, b)
    cx, cy = world.cell_of(x)
    inside_x = min(ax, bx) <= cx <= max(ax, bx)
    inside_y = min(ay, by) <= cy <= max(ay, by)
    return inside_x and inside_y and (cx, cy) not in ((ax, ay), (bx, by))


def _centre(world: World, x: str, lm: Landmark) -> bool:
    if isinstance(lm, Place):
        return world.cell_of(x) in _middle(world) and _in_place(world, x, lm)
    return _at(world, x, lm)


def _align(world: World, x: str, lm: Landmark) -> bool:
    cx, cy = world.cell_of(x)
    lx, ly = cell_of(world, lm)
    return cx == lx or (world.view is not View.SIDE and cy == ly)


def _way(concept: str):
    def test(world: World, x: str, lm: Landmark) -> bool:
        return _ahead(world, x, lm, concept)
    return test


def _from(world: World, x: str, lm: Landmark) -> bool:
    return _on(world, x, lm) or _in(world, x, lm) or _above(world, x, lm)


_TESTS = {
    "on": _on, "in": _in, "above": _above, "below": _below, "at": _at, "overlap": _at,
    "left": _way("left"), "right": _way("right"), "front": _way("front"), "back": _way("back"),
    "next to": _next_to, "beside": _next_to, "near": _near,
    "centre": _centre, "align": _align, "parallel": _align,
    "north": _way("north"), "south": _way("south"), "east": _way("east"), "west": _way("west"),
    "from": _from, "to": _at,
}


# ----- places that make a concept true -------------------------------------------
def surface(world: World, cell: Cell) -> tuple[int, int]:
    """Display coordinates of the place on top of a cell's stack."""
    return world.display(cell, world.height_at(cell))


def top_display(world: World, lm: Landmark) -> tuple[int, int]:
    """Display coordinates of a landmark's top: the reference point of Figure 4."""
    if isinstance(lm, str):
        t = world.thing(lm)
        return world.display(world.cell_of(lm), world.level_of(lm) + t.height - 1)
    if isinstance(lm, Group):
        return top_display(world, lm.ids[-1])
    if isinstance(lm, Place):
        return world.display(cell_of(world, lm), lm.level or 0)
    return world.display(world.robot.cell, world.robot.level)


def _offset_cell(world: World, c: Cell, concept: str, n: int) -> Cell | None:
    d = direction_delta(world, concept)
    if d is None:
        return None
    out = (c[0] + d[0] * n, c[1] + d[1] * n)
    return out if world.in_bounds(out) else None


def direction_delta(world: World, concept: str) -> Cell | None:
    """The cell step of a direction word in this world's view."""
    side = world.view is View.SIDE
    table = {"left": (-1, 0), "right": (1, 0), "west": (-1, 0), "east": (1, 0)}
    if not side:
        table.update({"front": (0, 1), "back": (0, -1), "north": (0, 1), "south": (0, -1)})
    else:
        toward = 1 if world.robot.facing.value == "east" else -1
        table.update({"front": (toward, 0), "back": (-toward, 0), "north": (0, 1), "south": (0, -1)})
    return table.get(concept)


def places(world: World, concept: str, lm: Landmark, mover: str | None, n: int | None = None) -> list[Target]:
    """Where `mover` can go so that concept(mover, lm) holds, nearest to the
    landmark first. Empty when the concept gives no place (e.g. below)."""
    ref = top_display(world, lm)

    def on_top(c: Cell, onto: str | None = None, into: str | None = None) -> Target:
        return Target(c, ref, surface(world, c), into=into, onto=onto)

    if concept in ("on", "above", "to") and not isinstance(lm, (Place, _Robot)):
        top = members(world, lm)[-1]
        c = world.cell_of(top)
        if concept == "on":
            t = world.thing(top)
            exact = world.display(c, world.level_of(top) + t.height)
            return [Target(c, ref, exact, onto=top)]
        column_top = world.top(c)
        return [Target(c, ref, surface(world, c), indirect=column_top is not None and column_top != top)]
    if concept == "in" and isinstance(lm, str):
        return [Target(world.cell_of(lm), ref, top_display(world, lm), into=lm)]
    if isinstance(lm, Place):
        cells = sorted(lm.cells)
        if concept in ("on", "in", "at", "overlap", "to", "above", "centre"):
            if concept == "centre":
                cells = sorted(set(cells) & _middle(world)) or sorted(_middle(world))
            return [Target(c, world.display(c, lm.level or 0), surface(world, c)) for c in cells]
        if concept in ("next to", "beside", "near"):
            around = sorted({nb for c in cells for nb in _neighbours(world, c)} - set(cells))
            return [Target(c, ref, surface(world, c)) for c in around]
    if isinstance(lm, _Robot):
        c = world.robot.cell
        turn = {"front": lambda h: h, "back": lambda h: h.opposite, "left": lambda h: h.left,
                "right": lambda h: h.right}.get(concept)
        if turn is not None and world.robot.kind == "karel":
            # "behind you", "to your left": as Karel faces
            dx, dy = turn(world.robot.facing).delta
            if world.view is View.SIDE:
                dy = 0
            nc = (c[0] + dx * (n or 1), c[1] + dy * (n or 1))
            return [Target(nc, ref, surface(world, nc))] if world.in_bounds(nc) else []
        if concept in ("next to", "beside", "near"):
            return [Target(nb, ref, surface(world, nb)) for nb in _neighbours(world, c)]
        return [Target(c, ref, surface(world, c))]
    c = cell_of(world, lm)
    if concept in ("left", "right", "front", "back", "north", "south", "east", "west"):
        target = _offset_cell(world, c, concept, n or 1)
        return [on_top(target)] if target else []
    if concept in ("next to", "beside", "near"):
        ns = _neighbours(world, c)
        if concept == "near":
            ns = [(x, y) for x in range(c[0] - 2, c[0] + 3) for y in range(c[1] - 2, c[1] + 3)
                  if world.in_bounds((x, y)) and (x, y) != c] if world.view is not View.SIDE else \
                [(x, 1) for x in range(c[0] - 2, c[0] + 3) if 1 <= x <= world.width and x != c[0]]
        return [on_top(nb) for nb in sorted(ns, key=lambda nb: (abs(nb[0] - c[0]) + abs(nb[1] - c[1]), nb))]
    if concept in ("at", "overlap"):
        return [on_top(c)]
    if concept in ("align", "parallel"):
        return [on_top(c)]
    return []


def between_places(world: World, a: Landmark, b: Landmark) -> list[Target]:
    (ax, ay), (bx, by) = cell_of(world, a), cell_of(world, b)
    cells = [(x, y) for x in range(min(ax, bx), max(ax, bx) + 1) for y in range(min(ay, by), max(ay, by) + 1)
             if (x, y) not in ((ax, ay), (bx, by)) and world.in_bounds((x, y))]
    mid = ((ax + bx) / 2, (ay + by) / 2)
    cells.sort(key=lambda c: (abs(c[0] - mid[0]) + abs(c[1] - mid[1]), c))
    ref = top_display(world, a)
    return [Target(c, ref, surface(world, c)) for c in cells]
