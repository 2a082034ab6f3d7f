"""The physical laws of every world, in one place.

World-file validation, grounding, planning and execution all ask these
functions; the properties behind them (what supports what, what can be
picked up, contained, passed through) are data in knowledge/things.yaml.
Each check returns None when the law allows it, or the reason it does not,
worded to finish the sentence "I can't: ...".
"""

from __future__ import annotations

from karel_nlu.knowledge import ThingType, knowledge
from karel_nlu.world.model import Thing, View, World


def kind(type_name: str) -> ThingType:
    try:
        return knowledge().types[type_name]
    except KeyError:
        raise KeyError(f"unknown kind of thing '{type_name}'") from None


def plural(type_name: str) -> str:
    return type_name + ("es" if type_name.endswith(("s", "x", "ch", "sh")) else "s")


def support_problem(below: Thing | None, above: Thing) -> str | None:
    """Can `above` rest on `below` (None: the floor)?"""
    if below is None:
        return None
    rule = kind(below.type).supports
    if rule == "all":
        return None
    if rule == "none":
        return f"nothing can rest on a {below.type}"
    if above.type not in rule:
        return f"only {' or '.join(plural(k) for k in rule)} can rest on a {below.type}"
    return None


def pick_problem(thing: Thing) -> str | None:
    if not kind(thing.type).pickable:
        return f"a {thing.type} cannot be picked up"
    return None


def is_countable(type_name: str) -> bool:
    """Countable items (diamonds, beepers) go into the robot's bag."""
    return type_name in knowledge().types and kind(type_name).countable


def is_container(thing: Thing) -> bool:
    return kind(thing.type).container


def contain_problem(world: World, box: Thing, thing: Thing) -> str | None:
    """Can `thing` be put inside `box` as the world stands now?"""
    k = kind(box.type)
    if not k.container:
        return f"a {box.type} cannot hold things inside it"
    if box.id == thing.id:
        return "a thing cannot go inside itself"
    if is_container(thing):
        return f"a {thing.type} does not fit inside a {box.type}"
    if len(world.inside(box.id)) >= k.capacity:
        return f"the {box.type} is full (it holds {k.capacity})"
    return None


def blocks_path(thing: Thing, world: World) -> bool:
    """Does this thing stop the robot from entering the space it fills?

    Only in a side view: there the robot flies through the vertical plane and
    must go over solid things. In a top view the robot reaches the stack of
    the cell it stands in (Karel stands by a table, the arm hovers above the
    board), so things never block; walls do."""
    if world.robot.kind == "arm":
        return False
    return world.view is View.SIDE and kind(thing.type).solid


def world_problems(world: World) -> list[str]:
    """Every way a world breaks the laws (used to validate files and to
    check after each instruction that nothing impossible happened)."""
    out: list[str] = []
    seen: set[str] = set()
    for cell, stack in world.stacks.items():
        if stack and not world.in_bounds(cell):
            out.append(f"{world.things[stack[0]].id} is outside the world at {cell}")
        below = None
        for tid in stack:
            if tid in seen:
                out.append(f"{tid} is in two places")
            seen.add(tid)
            t = world.things[tid]
            why = support_problem(below, t)
            if why:
                out.append(f"{tid} rests on {below.id}: {why}")
            below = t
        if world.view is View.SIDE and world.height_at(cell) > world.levels:
            out.append(f"the stack at x={cell[0]} is higher than the world")
    for box, inside in world.contents.items():
        for tid in inside:
            if tid in seen:
                out.append(f"{tid} is in two places")
            seen.add(tid)
        if box not in world.things or not is_container(world.things[box]):
            out.append(f"{box} holds things but is not a container")
        elif len(inside) > kind(world.things[box].type).capacity:
            out.append(f"{box} holds more than it can")
    held = world.robot.holding
    if held is not None:
        if held in seen:
            out.append(f"{held} is held and placed at once")
        seen.add(held)
    for tid in world.things:
        if tid not in seen:
            out.append(f"{tid} is nowhere")
    for item, n in world.robot.bag.items():
        if n is not None and n < 0:
            out.append(f"the bag holds a negative number of {item}s")
    if not world.in_bounds(world.robot.cell):
        out.append(f"{world.robot.name} is outside the world")
    elif world.view is View.SIDE:
        occ = world.occupant(world.robot.cell, world.robot.level)
        if occ and blocks_path(world.things[occ], world) and occ not in _just_placed(world):
            out.append(f"{world.robot.name} is inside {occ}")
    return out


def _just_placed(world: World) -> set[str]:
    # The robot shares its space with the top thing of its own cell: that is
    # where it stands after putting something down (as Karel shares a corner
    # with a beeper it has just put).
    top = world.top(world.robot.cell)
    return {top} if top else set()
