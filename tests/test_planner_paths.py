"""planner.path: the fewest primitive actions (moves and turns) that bring
Karel to a cell, around walls and, in a side view, over solid things.

Table rows on small hand-made worlds, then every target of many tiny random
worlds against a breadth-first search of our own that steps with the
actions module itself (so the planner's fast move test is checked against
the rules that execution applies)."""

from __future__ import annotations

import random
from collections import deque

import pytest

from karel_nlu.ptr.planner import NoPlan, path
from karel_nlu.world import actions as A
from karel_nlu.world.actions import ActionError
from karel_nlu.world.model import Cell, Heading, Robot, Thing, View, Wall, World

E, N, S, W = Heading.EAST, Heading.NORTH, Heading.SOUTH, Heading.WEST


def top_world(size: tuple[int, int], at: Cell = (1, 1), facing: Heading = E,
              walls: tuple[tuple[Cell, Heading | None], ...] = ()) -> World:
    """A floor plan; walls as (cell, side), side None for a wall filling the cell."""
    return World("test", size, Robot(at, facing),
                 walls=frozenset(Wall(c, side).normal() for c, side in walls))


def side_world(width: int, height: int, things: tuple[tuple[str, str, int, int], ...],
               at: Cell = (1, 1), level: int = 0, facing: Heading = E) -> World:
    """A side view (the paper's Figure 3); things as (id, type, x, height),
    each standing on the floor of its column."""
    stacks = {(x, 1): (tid,) for tid, _, x, _ in things}
    return World("test", (width, height), Robot(at, facing, level=level),
                 things={tid: Thing(tid, kind, None, None, h) for tid, kind, _, h in things},
                 stacks=stacks, view=View.SIDE)


# The paper's demonstration world: a box, a table and a tower 3 high.
DEMO = side_world(12, 6, (("box", "box", 4, 1), ("table", "table", 7, 1), ("tower", "tower", 10, 3)))


def bfs_length(world: World, cell: Cell, level: int | None = None,
               facing: Heading | None = None) -> int | None:
    """The fewest primitives to reach the cell (and level, and heading), by
    breadth-first search over (cell, level, heading) with actions.apply."""
    def state(w: World) -> tuple:
        return (w.robot.cell, w.robot.level, w.robot.facing)

    def arrived(w: World) -> bool:
        r = w.robot
        return (r.cell == cell and (level is None or r.level == level)
                and (facing is None or r.facing == facing))

    seen = {state(world)}
    todo = deque([(world, 0)])
    while todo:
        w, n = todo.popleft()
        if arrived(w):
            return n
        for act in (A.MOVE, A.TURN_LEFT, A.TURN_RIGHT):
            try:
                nxt = A.apply(w, act)
            except ActionError:
                continue
            if state(nxt) not in seen:
                seen.add(state(nxt))
                todo.append((nxt, n + 1))
    return None


def replay(world: World, acts: list[A.Action]) -> World:
    """Run a plan one action at a time, checking that no move enters a solid thing."""
    for act in acts:
        world = A.apply(world, act)  # raises ActionError on a wall or a solid thing
        r = world.robot
        occupant = world.occupant(r.cell, r.level)
        if world.view is View.SIDE:
            assert occupant is None, f"{act} took Karel into {occupant} at {r.cell}, level {r.level}"
    return world


OPEN = top_world((5, 5))
# A wall east of (1, 1): to reach (2, 1) Karel goes round by (1, 2) and (2, 2).
WALL_EAST = top_world((3, 3), walls=(((1, 1), E),))
# Two rooms: a wall down x = 3|4 with a door at y = 4 only.
ROOMS = top_world((6, 4), walls=tuple(((3, y), E) for y in (1, 2, 3)))
# A pillar (a wall filling its cell) straight ahead.
PILLAR = top_world((5, 1), walls=(((3, 1), None),))

PATHS = [
    # name, world, target cell, level, facing, expected number of actions
    ("already there", OPEN, (1, 1), None, None, 0),
    ("straight ahead", OPEN, (4, 1), None, None, 3),
    ("one turn", OPEN, (3, 4), None, None, 6),
    ("left then ahead", OPEN, (1, 3), None, None, 3),
    ("behind: two turns", top_world((5, 5), at=(3, 1)), (1, 1), None, None, 4),
    ("there and facing north", OPEN, (2, 1), None, N, 2),
    ("turn on the spot", OPEN, (1, 1), None, W, 2),
    ("round a wall", WALL_EAST, (2, 1), None, None, 6),
    ("through the door", ROOMS, (5, 1), None, None, 13),
    ("side view: along the floor", DEMO, (3, 1), 0, None, 2),
    ("side view: over the box", DEMO, (5, 1), 0, None, 9),
    ("side view: onto the tower", DEMO, (10, 1), 3, None, 14),
    ("side view: over everything", DEMO, (12, 1), 0, None, 20),
    ("side view: level kept when not given", DEMO, (2, 1), None, None, 1),
]


@pytest.mark.parametrize("world, cell, level, facing, expected",
                         [row[1:] for row in PATHS], ids=[row[0] for row in PATHS])
def test_path_is_shortest(world, cell, level, facing, expected):
    acts = path(world, cell, level, facing=facing)
    assert len(acts) == expected, [str(a) for a in acts]
    assert len(acts) == bfs_length(world, cell, level if world.view is View.SIDE else None, facing)
    end = replay(world, acts).robot
    assert end.cell == cell
    if world.view is View.SIDE:
        assert end.level == (world.robot.level if level is None else level)
    if facing is not None:
        assert end.facing == facing
    assert all(a.op in ("move", "turn_left", "turn_right") for a in acts)


def test_side_view_flies_over_solid_things():
    acts = path(DEMO, (12, 1), 0)
    seen = []
    world = DEMO
    for act in acts:
        world = A.apply(world, act)
        seen.append((world.robot.cell[0], world.robot.level))
    # Over the box (height 1), the table (1) and the tower (3): never inside them.
    assert max(level for x, level in seen if x == 4) >= 1
    assert max(level for x, level in seen if x == 7) >= 1
    assert max(level for x, level in seen if x == 10) >= 3
    assert world.robot.cell == (12, 1) and world.robot.level == 0


UNREACHABLE = [
    # name, world, target, level, what the message names
    ("walled in", top_world((3, 3), walls=(((3, 3), W), ((3, 3), S))), (3, 3), None, "(3, 3)"),
    ("inside a pillar", PILLAR, (3, 1), None, "(3, 1)"),
    ("beyond a pillar", PILLAR, (5, 1), None, "(5, 1)"),
    ("outside the world", OPEN, (9, 9), None, "(9, 9)"),
    ("side view: under a solid thing", DEMO, (10, 1), 0, "(10, 1)"),
    ("side view: above the sky", DEMO, (3, 1), 6, "(3, 7)"),
]


@pytest.mark.parametrize("world, cell, level, where", [row[1:] for row in UNREACHABLE],
                         ids=[row[0] for row in UNREACHABLE])
def test_unreachable_target_is_no_plan_with_a_clear_message(world, cell, level, where):
    with pytest.raises(NoPlan) as err:
        path(world, cell, level)
    message = err.value.message
    assert message.startswith("I can't get to ") and where in message, message
    assert "blocked" in message and "\n" not in message
    assert bfs_length(world, cell, level if world.view is View.SIDE else None) is None


def random_top_world(seed: int) -> World:
    rnd = random.Random(seed)
    w, d = rnd.randint(1, 4), rnd.randint(1, 4)
    cells = [(x, y) for x in range(1, w + 1) for y in range(1, d + 1)]
    start = rnd.choice(cells)
    walls = []
    for c in cells:
        if c != start and rnd.random() < 0.15:
            walls.append((c, None))
        elif rnd.random() < 0.4:
            walls.append((c, rnd.choice([N, E, S, W])))
    return top_world((w, d), start, rnd.choice([N, E, S, W]), tuple(walls))


def random_side_world(seed: int) -> World:
    rnd = random.Random(seed)
    width, height = rnd.randint(2, 6), rnd.randint(2, 4)
    things = []
    for x in range(2, width + 1):
        if rnd.random() < 0.5:
            kind = rnd.choice(["block", "box", "table", "tower"])
            things.append((f"t{x}", kind, x, rnd.randint(1, height)))
    return side_world(width, height, tuple(things), facing=rnd.choice([N, E, S, W]))


def targets(world: World) -> list[tuple[Cell, int | None]]:
    if world.view is View.SIDE:
        return [((x, 1), lv) for x in range(1, world.width + 1) for lv in range(world.levels)]
    return [(c, None) for c in world.cells()]


TINY = [random_top_world(seed) for seed in range(40)] + [random_side_world(seed) for seed in range(40)]


@pytest.mark.parametrize("world", TINY, ids=[f"{w.view.value}{i % 40}" for i, w in enumerate(TINY)])
def test_path_length_equals_breadth_first_search(world):
    for cell, level in targets(world):
        for facing in (None, N):
            expected = bfs_length(world, cell, level, facing)
            if expected is None:
                with pytest.raises(NoPlan):
                    path(world, cell, level, facing=facing)
                continue
            acts = path(world, cell, level, facing=facing)
            assert len(acts) == expected, (cell, level, facing, [str(a) for a in acts])
            end = replay(world, acts).robot
            assert end.cell == cell and (level is None or end.level == level)
            assert facing is None or end.facing == facing
