"""Karel's primitive actions: a small closed set, each applied to a world
to give a new world or a structured `ActionError`.

  move         one cell ahead (in a side view, north is up)
  turn_left    a quarter turn to the left
  turn_right   a quarter turn to the right
  pick(item)   take a countable item (diamond, beeper) from here into the bag
  put(item)    take one item out of the bag and put it down here
  grab         close the gripper on the top thing here
  release      open the gripper: what it holds goes on top of the stack here

`inside` on pick/put/grab/release means "in the container on top of the
stack here" instead of on top of it. The robot reaches the stack of the cell
it is in; in a side view it must be level with the top of that stack.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from karel_nlu.errors import KarelError
from karel_nlu.world import physics
from karel_nlu.world.model import Cell, Thing, View, World

OPS = ("move", "turn_left", "turn_right", "pick", "put", "grab", "release")


@dataclass(frozen=True)
class Action:
    op: str
    item: str | None = None
    inside: bool = False
    thing: str | None = None  # reaching inside a container: which of the things in it

    def __post_init__(self) -> None:
        if self.op not in OPS:
            raise ValueError(f"unknown action '{self.op}'")

    def __str__(self) -> str:
        arg = self.item or ""
        if self.inside:
            arg = (arg + " " if arg else "") + (f"{self.thing} inside" if self.thing else "inside")
        return f"{self.op}({arg})" if arg else self.op


MOVE = Action("move")
TURN_LEFT = Action("turn_left")
TURN_RIGHT = Action("turn_right")
GRAB = Action("grab")
RELEASE = Action("release")


class ActionError(KarelError):
    """An action the world does not allow, naming where the robot was."""

    kind = "action"

    def __init__(self, world: World, action: Action, reason: str):
        r = world.robot
        x, y = world.display(r.cell, r.level)
        self.action = action
        self.reason = reason
        self.cell = (x, y)
        self.facing = r.facing.value
        if action.op == "move":
            text = f"{r.name} cannot move {r.facing.value} from ({x}, {y}): {reason}"
        else:
            what = {"pick": f"pick up a {action.item}", "put": f"put down a {action.item}",
                    "grab": "grab anything", "release": "let go"}.get(action.op, action.op)
            text = f"{r.name} cannot {what} at ({x}, {y}) facing {r.facing.value}: {reason}"
        super().__init__(text)


def apply(world: World, action: Action) -> World:
    """The world after one primitive action (the given world is unchanged)."""
    return _HANDLERS[action.op](world, action)


def run(world: World, actions: list[Action]) -> World:
    """Apply actions in order; all or nothing (an error leaves `world` as it was,
    because worlds are never changed in place)."""
    for a in actions:
        world = apply(world, a)
    return world


# ----- motion --------------------------------------------------------------
def step_target(world: World) -> tuple[Cell, int]:
    """Where a move would take the robot: (cell, level)."""
    r = world.robot
    dx, dy = r.facing.delta
    if world.view is View.SIDE:
        return (r.cell[0] + dx, 1), r.level + dy
    return (r.cell[0] + dx, r.cell[1] + dy), r.level


def move_problem(world: World) -> str | None:
    r = world.robot
    cell, level = step_target(world)
    if world.view is View.SIDE:
        if not (1 <= cell[0] <= world.width) or not (0 <= level < world.levels):
            return "the edge of the world is in the way"
        occ = world.occupant(cell, level)
        if occ is not None and physics.blocks_path(world.things[occ], world):
            return f"the {_name(world.things[occ])} is in the way"
        return None
    if not world.in_bounds(cell):
        return "the edge of the world is in the way"
    if world.wall_between(r.cell, cell):
        return "a wall is in the way"
    return None


def _move(world: World, action: Action) -> World:
    why = move_problem(world)
    if why:
        raise ActionError(world, action, why)
    cell, level = step_target(world)
    return replace(world, robot=replace(world.robot, cell=cell, level=level))


def _turn_left(world: World, action: Action) -> World:
    return replace(world, robot=replace(world.robot, facing=world.robot.facing.left))


def _turn_right(world: World, action: Action) -> World:
    return replace(world, robot=replace(world.robot, facing=world.robot.facing.right))


# ----- reaching ----------------------------------------------------------
def reach_problem(world: World) -> str | None:
    """Can the robot reach the top of the stack in its cell?"""
    if world.view is not View.SIDE:
        return None
    r = world.robot
    top = world.top(r.cell)
    surface = world.height_at(r.cell)
    if r.level == surface or (top is not None and r.level == world.level_of(top)):
        return None
    return "it is not level with the top of the stack there"


def _name(t: Thing) -> str:
    return f"{t.color} {t.type}" if t.color else t.type


def _reach(world: World, action: Action) -> None:
    why = reach_problem(world)
    if why:
        raise ActionError(world, action, why)


def _taking(world: World, action: Action, countable: bool) -> tuple[World, str]:
    """Remove the thing the robot reaches (top of stack, or inside the container
    on top) and return the world without it and its id."""
    _reach(world, action)
    cell = world.robot.cell
    top = world.top(cell)
    if action.inside:
        if top is None or not physics.is_container(world.things[top]) or not world.inside(top):
            raise ActionError(world, action, "there is nothing inside a container here")
        inside = world.inside(top)
        # the thing asked for; else countable items by kind, or the last one put in
        candidates = list(inside)
        if action.thing is not None:
            candidates = [t for t in inside if t == action.thing]
        elif countable:
            candidates = [t for t in inside if world.things[t].type == action.item]
        if not candidates:
            raise ActionError(world, action, f"there is no {action.item or 'thing'} inside the "
                                             f"{world.things[top].type}")
        tid = candidates[-1]
        contents = dict(world.contents)
        contents[top] = tuple(t for t in inside if t != tid)
        return replace(world, contents=contents), tid
    if top is None:
        raise ActionError(world, action, "there is nothing here")
    t = world.things[top]
    if countable and t.type != action.item:
        raise ActionError(world, action, f"the {_name(t)} here is not a {action.item}")
    why = physics.pick_problem(t)
    if why:
        raise ActionError(world, action, why)
    stacks = dict(world.stacks)
    stacks[cell] = world.stack(cell)[:-1]
    return replace(world, stacks=stacks), top


def _placing(world: World, action: Action, thing: Thing) -> World:
    """Put `thing` (already in world.things) on top of the stack here, or
    inside the container on top."""
    _reach(world, action)
    cell = world.robot.cell
    top = world.top(cell)
    if action.inside:
        if top is None:
            raise ActionError(world, action, "there is no container here")
        why = physics.contain_problem(world, world.things[top], thing)
        if why:
            raise ActionError(world, action, why)
        contents = dict(world.contents)
        contents[top] = world.inside(top) + (thing.id,)
        return replace(world, contents=contents)
    below = world.things[top] if top else None
    why = physics.support_problem(below, thing)
    if why:
        raise ActionError(world, action, why)
    if world.view is View.SIDE and world.height_at(cell) + thing.height > world.levels:
        raise ActionError(world, action, "the stack would be higher than the world")
    stacks = dict(world.stacks)
    stacks[cell] = world.stack(cell) + (thing.id,)
    return replace(world, stacks=stacks)


def _pick(world: World, action: Action) -> World:
    if not action.item or not physics.is_countable(action.item):
        raise ActionError(world, action, f"'{action.item}' is not something for the bag")
    new, tid = _taking(world, action, countable=True)
    things = {k: v for k, v in new.things.items() if k != tid}
    bag = dict(world.robot.bag)
    n = world.robot.count(action.item)
    bag[action.item] = None if n is None else n + 1
    return replace(new, things=things, robot=replace(world.robot, bag=bag))


def _put(world: World, action: Action) -> World:
    item = action.item
    if not item or not physics.is_countable(item):
        raise ActionError(world, action, f"'{item}' is not something for the bag")
    n = world.robot.count(item)
    if n == 0:
        raise ActionError(world, action, f"the bag has no {physics.plural(item)} left")
    thing = Thing(world.new_id(item), item, None, None, physics.kind(item).height)
    with_thing = replace(world, things={**world.things, thing.id: thing})
    new = _placing(with_thing, action, thing)
    bag = dict(world.robot.bag)
    bag[item] = None if n is None else n - 1
    return replace(new, robot=replace(world.robot, bag=bag))


def _grab(world: World, action: Action) -> World:
    if world.robot.holding is not None:
        held = world.things[world.robot.holding]
        raise ActionError(world, action, f"it is already holding the {_name(held)}")
    new, tid = _taking(world, action, countable=False)
    return replace(new, robot=replace(world.robot, holding=tid, gripper_open=False))


def _release(world: World, action: Action) -> World:
    tid = world.robot.holding
    if tid is None:
        raise ActionError(world, action, "it is not holding anything")
    released = replace(world, robot=replace(world.robot, holding=None, gripper_open=True))
    return _placing(released, action, world.things[tid])


_HANDLERS = {"move": _move, "turn_left": _turn_left, "turn_right": _turn_right, "pick": _pick,
             "put": _put, "grab": _grab, "release": _release}
