"""From goals to Karel's primitive actions.

Paths are shortest in primitive actions (moves and turns), found by A*
over (cell, level, heading) around walls and, in a side view, over solid
things. On top of paths, macros do what a person takes for granted: to
take a block with another on top, first move the top one somewhere
sensible; to put something on a covered block, clear it first; to take
something while holding another, put that down first. Each macro is a
`Step` with a reason, so "why did you move the green block?" has an
answer. Of the alternatives of a goal the planner keeps the cheapest plan.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field

from karel_nlu.errors import KarelError
from karel_nlu.ptr import spatial
from karel_nlu.ptr.goals import (
    Conjunction,
    Created,
    Facing,
    Goal,
    Grasped,
    Holding,
    InBag,
    Literal,
    Placed,
    Released,
    RobotAt,
)
from karel_nlu.ptr.spatial import Target
from karel_nlu.world import actions as A
from karel_nlu.world import physics
from karel_nlu.world.actions import Action, ActionError
from karel_nlu.world.model import Cell, Heading, Thing, View, World

BUDGET_SECONDS = 2.0


class NoPlan(KarelError):
    kind = "no_plan"


@dataclass(frozen=True)
class Step:
    """A part of a plan that a person would name: "take the red block"."""

    text: str
    actions: tuple[Action, ...]
    reason: str | None = None  # "to clear the red block so that I could pick it up"
    moved: tuple[str, ...] = ()  # things this step moved
    kind: str = ""  # take / place / travel / turn / release / create: for questions about the past


@dataclass
class Plan:
    steps: list[Step] = field(default_factory=list)
    world: World | None = None  # the world after the plan
    option: Conjunction = ()  # the goal's option this plan achieves

    @property
    def actions(self) -> list[Action]:
        return [a for s in self.steps for a in s.actions]

    def __len__(self) -> int:
        return sum(len(s.actions) for s in self.steps)


class OutOfTime(NoPlan):
    """The planner's time budget ran out: no other option is tried."""


class _Deadline:
    def __init__(self, seconds: float):
        self.end = time.perf_counter() + seconds

    def check(self) -> None:
        if time.perf_counter() > self.end:
            raise OutOfTime("I could not find a plan in time; the world may be too large or too "
                         "closed in for this.")


# ----- paths ---------------------------------------------------------------------
_DIR_INDEX = {Heading.NORTH: 0, Heading.EAST: 1, Heading.SOUTH: 2, Heading.WEST: 3}


class _Grid:
    """The plane the robot moves in, as flat arrays: a top view's cells, or
    a side view's (x, level) places. `open[i * 4 + d]` says whether the robot
    may step from place i in direction d (north, east, south, west), so that
    searches never touch the world model in their inner loop."""

    DIRS = (Heading.NORTH, Heading.EAST, Heading.SOUTH, Heading.WEST)

    def __init__(self, world: World):
        side = world.view is View.SIDE
        self.w = world.width
        self.h = world.levels if side else world.depth
        self.y0 = 0 if side else 1  # the first row's coordinate
        blocked: set[tuple[int, int]] = set()
        if side:
            for cell, stack in world.stacks.items():
                for tid in stack:
                    t = world.things[tid]
                    if physics.blocks_path(t, world):
                        lv = world.level_of(tid)
                        blocked.update((cell[0], lv + k) for k in range(t.height))
        else:
            blocked = {wl.cell for wl in world.walls if wl.side is None}
        n = self.w * self.h
        opened = bytearray(n * 4)
        deltas = [d.delta for d in self.DIRS]
        side_walls = [wl for wl in world.walls if wl.side is not None]
        for i in range(n):
            x, y = i % self.w + 1, i // self.w + self.y0
            for k, (dx, dy) in enumerate(deltas):
                nx, ny = x + dx, y + dy
                if 1 <= nx <= self.w and self.y0 <= ny < self.y0 + self.h and (nx, ny) not in blocked:
                    opened[i * 4 + k] = 1
        # A wall on a cell side closes the step across it both ways. Walls are
        # kept in normal form (on the east or north side, see model.Wall).
        for wl in side_walls:
            (x, y), k = wl.cell, _DIR_INDEX[wl.side]
            dx, dy = deltas[k]
            for (cx, cy), kk in (((x, y), k), ((x + dx, y + dy), (k + 2) % 4)):
                if 1 <= cx <= self.w and self.y0 <= cy < self.y0 + self.h:
                    opened[self.index(cx, cy) * 4 + kk] = 0
        self.open = opened
        self.step = [self.w, 1, -self.w, -1]  # the index change of a step north, east, south, west

    def index(self, x: int, y: int) -> int:
        return (y - self.y0) * self.w + (x - 1)


_GRIDS: dict[tuple, _Grid] = {}


def _grid(world: World) -> _Grid:
    """The world's grid, shared by every world with the same walls (and, in
    a side view, the same solid things): a plan's steps change the world but
    rarely what the robot can pass, so the grid is built once, not per step."""
    grid = world.memo.get("grid")
    if grid is not None:
        return grid
    key: tuple = (world.view, world.size, world.walls)
    if world.view is View.SIDE:
        key += (tuple(sorted((c, tuple(world.things[t].height for t in s), tuple(
            physics.blocks_path(world.things[t], world) for t in s)) for c, s in world.stacks.items() if s)),)
    grid = _GRIDS.get(key)
    if grid is None:
        if len(_GRIDS) > 16:
            _GRIDS.clear()
        grid = _GRIDS[key] = _Grid(world)
    world.memo["grid"] = grid
    return grid


_LEFT = (3, 0, 1, 2)
_RIGHT = (1, 2, 3, 0)


def path(world: World, goal_cell: Cell, goal_level: int | None, deadline: _Deadline | None = None,
         facing: Heading | None = None) -> list[Action]:
    """The fewest primitives (moves and turns) that bring the robot to
    goal_cell (and, in a side view, goal_level). One breadth-first search
    backwards from the goal over (place, heading) gives every state's exact
    distance; the path then follows the distances down from the robot's
    state. Linear in the size of the world, whatever its walls. Raises
    NoPlan when walls or things make the goal unreachable."""
    r = world.robot
    side = world.view is View.SIDE
    sx, sy = (r.cell[0], r.level) if side else r.cell
    gx, gy = (goal_cell[0], goal_level if goal_level is not None else r.level) if side else goal_cell
    if (sx, sy) == (gx, gy) and (facing is None or facing == r.facing):
        return []
    grid = _grid(world)
    where = world.display(goal_cell, goal_level or 0)
    blocked = NoPlan(f"I can't get to ({where[0]}, {where[1]}): the way there is blocked.")
    if not (1 <= gx <= grid.w and grid.y0 <= gy < grid.y0 + grid.h):
        raise blocked
    goal, start = grid.index(gx, gy), grid.index(sx, sy)
    s0 = start * 4 + _DIR_INDEX[r.facing]
    dist = _state_distances(grid, goal, _DIR_INDEX[facing] if facing is not None else -1, s0, deadline)
    if dist[s0] >= _INF:
        raise blocked
    opened, step = grid.open, grid.step
    out: list[Action] = []
    s = s0
    while dist[s]:
        i, k = divmod(s, 4)
        d = dist[s] - 1
        if opened[s] and dist[(i + step[k]) * 4 + k] == d:
            s, act = (i + step[k]) * 4 + k, A.MOVE
        elif dist[i * 4 + _LEFT[k]] == d:
            s, act = i * 4 + _LEFT[k], A.TURN_LEFT
        else:
            s, act = i * 4 + _RIGHT[k], A.TURN_RIGHT
        out.append(act)
    return out


_INF = 1 << 30


def _state_distances(grid: _Grid, goal: int, want: int, stop: int, deadline: _Deadline | None) -> list[int]:
    """Primitives from every (place, heading) state to the goal (facing
    `want`, or any way when want < 0), found backwards; it stops once the
    robot's own state `stop` is reached, as nothing further is needed."""
    n = grid.w * grid.h
    dist = [_INF] * (n * 4)
    q: deque[int] = deque()
    for k in range(4):
        if want < 0 or k == want:
            dist[goal * 4 + k] = 0
            q.append(goal * 4 + k)
    opened, step = grid.open, grid.step
    count = 0
    while q:
        s = q.popleft()
        if s == stop:
            break
        d = dist[s] + 1
        i, k = divmod(s, 4)
        # who gets here in one primitive: a step from behind, or a turn on the spot
        j = i - step[k]
        if 0 <= j < n and opened[j * 4 + k]:
            p = j * 4 + k
            if dist[p] > d:
                dist[p] = d
                q.append(p)
        for p in (i * 4 + _RIGHT[k], i * 4 + _LEFT[k]):  # turning left from right-of-k gives k
            if dist[p] > d:
                dist[p] = d
                q.append(p)
        count += 1
        if deadline and count % 16384 == 0:
            deadline.check()
    return dist


# ----- the planning state ------------------------------------------------------------
class _Planner:
    def __init__(self, world: World, deadline: _Deadline):
        self.world = world
        self.steps: list[Step] = []
        self.deadline = deadline

    def run(self, acts: list[Action], text: str, reason: str | None = None, moved: tuple[str, ...] = (),
            kind: str = ""):
        w = self.world
        for a in acts:
            w = A.apply(w, a)
        self.world = w
        self.steps.append(Step(text, tuple(acts), reason, moved, kind))

    def name(self, tid: str) -> str:
        from karel_nlu.ptr.describe import describe

        return describe(self.world, tid)

    # --- getting to a stack -------------------------------------------------------
    def go_to_column(self, cell: Cell) -> list[Action]:
        """Path to where the robot reaches the top of the stack at cell."""
        level = self.world.height_at(cell) if self.world.view is View.SIDE else None
        if self.world.view is View.SIDE and self.world.robot.cell == cell:
            top = self.world.top(cell)
            if top is not None and self.world.robot.level == self.world.level_of(top):
                return []
        return path(self.world, cell, level, self.deadline)

    # --- macros ---------------------------------------------------------------
    def free_gripper(self, purpose: str) -> None:
        held = self.world.robot.holding
        if held is None:
            return
        spot = self.aside_spot(held, avoid=set())
        name = self.name(held)
        acts = self.go_to_column(spot) + [A.RELEASE]
        self.run(acts, f"put {name} down at {self.cell_text(spot)}", f"to free my gripper {purpose}", (held,),
                 "place")

    def clear(self, tid: str, purpose: str, avoid: set[Cell]) -> None:
        """Move whatever is on top of tid somewhere sensible."""
        while True:
            above = self.world.above(tid)
            if above is None:
                return
            top = self.world.top(self.world.cell_of(tid))
            self.deadline.check()
            self.free_gripper(f"before clearing {self.name(tid)}")
            spot = self.aside_spot(top, avoid | {self.world.cell_of(tid)})
            name = self.name(top)
            acts = self.go_to_column(self.world.cell_of(top)) + [A.GRAB]
            self.run(acts, f"took {name}", f"to clear {self.name(tid)} {purpose}", (top,), "take")
            acts = self.go_to_column(spot) + [A.RELEASE]
            self.run(acts, f"put {name} down at {self.cell_text(spot)}",
                     f"to clear {self.name(tid)} {purpose}", (top,), "place")

    def take(self, tid: str, purpose: str = "so that I could pick it up", avoid: set[Cell] = frozenset(),
             bag: bool = False) -> None:
        """Get tid into the gripper, or into the bag (bag=True, countable items)."""
        w = self.world
        if w.robot.holding == tid:
            return
        t = w.things[tid]
        why = physics.pick_problem(t)
        if why:
            raise NoPlan(f"I can't: {why}.")
        box = w.container_of(tid)
        if box is not None and w.above(box) is not None:
            self.clear(box, "so that I could reach inside it", set(avoid))
        if box is None:
            self.clear(tid, purpose, set(avoid))
        countable = bag and physics.is_countable(t.type)
        if not countable:
            self.free_gripper(f"to take {self.name(tid)}")
        name = self.name(tid)
        cell = self.world.cell_of(tid)
        inside = box is not None
        acts = self.go_to_column(cell)
        if countable:
            acts = acts + [Action("pick", t.type, inside=inside, thing=tid if inside else None)]
        else:
            acts = acts + [Action("grab", inside=inside, thing=tid if inside else None)]
        self.run(acts, f"picked up {name}" if countable else f"took {name}", moved=(tid,), kind="take")

    def place_held(self, target: Target) -> None:
        held = self.world.robot.holding
        assert held is not None
        t = self.world.things[held]
        self._check_target(t, target)
        name = self.name(held)
        acts = self.go_to_column(target.cell) + [Action("release", inside=target.into is not None)]
        self.run(acts, f"put {name} {self.target_text(target)}", moved=(held,), kind="place")

    def put_item(self, item: str, target: Target) -> None:
        # the item has no id until it is put down: check the target with a stand-in
        self._check_target(Thing("", item, None, None, physics.kind(item).height), target)
        acts = self.go_to_column(target.cell) + [Action("put", item, inside=target.into is not None)]
        self.run(acts, f"put a {item} {self.target_text(target)}", kind="create")

    def _check_target(self, t, target: Target) -> None:
        w = self.world
        if target.into:
            why = physics.contain_problem(w, w.things[target.into], t)
            if why:
                raise NoPlan(f"I can't: {why}.")
            return
        if target.onto is not None:
            if target.onto == t.id:
                raise NoPlan("I can't put something on top of itself.")
            top = w.top(w.cell_of(target.onto))
            if top != target.onto:
                raise NoPlan(f"{self.name(target.onto)} is not clear")
        top = w.top(target.cell)
        below = w.things[top] if top else None
        why = physics.support_problem(below, t)
        if why:
            raise NoPlan(f"I can't: {why}.")
        if w.view is View.SIDE and w.height_at(target.cell) + t.height > w.levels:
            raise NoPlan("I can't: the stack would be higher than the world.")

    def aside_spot(self, tid: str, avoid: set[Cell]) -> Cell:
        """A sensible place to set a thing down out of the way: the nearest
        empty floor cell, else the nearest stack that can hold it."""
        w = self.world
        origin = w.cell_of(tid)
        t = w.things[tid]
        best = None
        for c in w.cells():
            if c in avoid or w.is_wall(c):
                continue
            top = w.top(c)
            if top is not None and top == tid:
                continue
            below = w.things[top] if top else None
            if physics.support_problem(below, t):
                continue
            if w.view is View.SIDE and w.height_at(c) + t.height > w.levels:
                continue
            key = (0 if top is None else 1, abs(c[0] - origin[0]) + abs(c[1] - origin[1]), c)
            if best is None or key < best[0]:
                best = (key, c)
        if best is None:
            raise NoPlan("I can't: there is nowhere to put things out of the way.")
        return best[1]

    def cell_text(self, cell: Cell) -> str:
        x, y = spatial.surface(self.world, cell)
        return f"({x}, {y})"

    def target_text(self, target: Target) -> str:
        if target.into:
            return f"in {self.name(target.into)}"
        if target.onto:
            return f"on {self.name(target.onto)}"
        top = self.world.top(target.cell)
        if top:
            return f"on {self.name(top)}"
        return f"at {self.cell_text(target.cell)}"

    # --- literals -----------------------------------------------------------------
    def achieve(self, lit: Literal) -> None:
        self.deadline.check()
        w = self.world
        if isinstance(lit, Holding):
            self.take(lit.thing)
        elif isinstance(lit, InBag):
            if lit.thing in w.things:
                self.take(lit.thing, bag=True)
        elif isinstance(lit, Placed):
            target = lit.target
            if target.onto and target.onto != lit.thing:
                self.clear(target.onto, f"so that I could put {self.name(lit.thing)} on it",
                           {w.cell_of(lit.thing)} if not w.is_held(lit.thing) else set())
            if not self.world.is_held(lit.thing):
                self.take(lit.thing, avoid={target.cell})
            if lit.keep_holding:
                level = self.world.height_at(target.cell) if self.world.view is View.SIDE else None
                self.run(path(self.world, target.cell, level, self.deadline),
                         f"carried {self.name(lit.thing)} {self.target_text(target)}", moved=(lit.thing,),
                         kind="travel")
            else:
                self.place_held(target)
        elif isinstance(lit, Created):
            self.put_item(lit.item, lit.target)
        elif isinstance(lit, RobotAt):
            if lit.level is not None and w.view is View.SIDE:
                x, y = w.display(lit.cell, lit.level)
                where = f"({x}, {y})"
            else:
                where = self.cell_text(lit.cell)
            self.run(path(self.world, lit.cell, lit.level, self.deadline), f"went to {where}", kind="travel")
        elif isinstance(lit, Facing):
            self.run(_turns(w.robot.facing, lit), f"turned to face {_facing_text(w.robot.facing, lit)}",
                     kind="turn")
        elif isinstance(lit, Released):
            held = w.robot.holding
            if held is None:
                raise NoPlan("I am not holding anything.")
            name = self.name(held)
            self.run([A.RELEASE], f"let go of {name}", moved=(held,), kind="release")
        elif isinstance(lit, Grasped):
            if w.robot.holding is not None:
                raise NoPlan(f"My gripper is already closed on {self.name(w.robot.holding)}.")
            top = w.top(w.robot.cell)
            if top is None:
                raise NoPlan("There is nothing here to grasp.")
            self.take(top)


def _turns(current: Heading, lit: Facing) -> list[Action]:
    if lit.heading is None:
        n = lit.turns
        if n < 0:
            return [A.TURN_LEFT] * (-n)
        return [A.TURN_RIGHT] * n
    order = [Heading.NORTH, Heading.EAST, Heading.SOUTH, Heading.WEST]
    diff = (order.index(lit.heading) - order.index(current)) % 4
    return {0: [], 1: [A.TURN_RIGHT], 2: [A.TURN_RIGHT, A.TURN_RIGHT], 3: [A.TURN_LEFT]}[diff]


def _facing_text(current: Heading, lit: Facing) -> str:
    if lit.heading is not None:
        return lit.heading.value
    return {-1: current.left.value, 1: current.right.value, 2: current.opposite.value}.get(lit.turns, "")


def plan_conjunction(world: World, conj: Conjunction, deadline: _Deadline, reorder: bool) -> Plan:
    if reorder and len(conj) > 1:
        conj = _route(world, conj)
    p = _Planner(world, deadline)
    for lit in conj:
        p.achieve(lit)
    return Plan(p.steps, p.world)


def _route(world: World, conj: Conjunction) -> Conjunction:
    """Order pick-ups along a short route: nearest first, then 2-opt."""
    def where(lit: Literal) -> tuple[int, int]:
        if isinstance(lit, (InBag, Holding)) and lit.thing in world.things:
            return spatial.point(world, lit.thing)
        if isinstance(lit, (Placed, Created)):
            return spatial.point(world, spatial.Place(frozenset([lit.target.cell])))
        return spatial.point(world, spatial.ROBOT)

    pts = [where(lit) for lit in conj]
    start = spatial.point(world, spatial.ROBOT) if world.robot.kind != "arm" else (
        world.robot.cell if world.view is View.TOP else (world.robot.cell[0], world.robot.level))

    def d(a, b) -> float:
        return abs(a[0] - b[0]) + abs(a[1] - b[1])

    order: list[int] = []
    left = set(range(len(conj)))
    cur = start
    while left:
        i = min(left, key=lambda k: (d(cur, pts[k]), k))
        order.append(i)
        left.remove(i)
        cur = pts[i]
    improved = True
    while improved:
        improved = False
        for i in range(len(order) - 1):
            for j in range(i + 1, len(order)):
                a = [start] + [pts[k] for k in order]
                before = d(a[i], a[i + 1]) + (d(a[j + 1], a[j + 2]) if j + 2 < len(a) else 0)
                after = d(a[i], a[j + 1]) + (d(a[i + 1], a[j + 2]) if j + 2 < len(a) else 0)
                if after + 1e-9 < before:
                    order[i:j + 1] = reversed(order[i:j + 1])
                    improved = True
    return tuple(conj[k] for k in order)


def plan(world: World, goal: Goal, seconds: float = BUDGET_SECONDS) -> Plan:
    """The cheapest plan that achieves one option of the goal."""
    deadline = _Deadline(seconds)
    best: Plan | None = None
    first_error: KarelError | None = None
    for conj in goal.options:
        try:
            p = plan_conjunction(world, conj, deadline, not goal.ordered)
        except OutOfTime:
            raise
        except (NoPlan, ActionError) as exc:
            first_error = first_error or exc
            continue
        p.option = conj
        if best is None or len(p) < len(best):
            best = p
    if best is None:
        if isinstance(first_error, ActionError):
            raise NoPlan(f"I can't: {first_error.reason}.")
        raise first_error or NoPlan("I can't find a way to do that.")
    return best
