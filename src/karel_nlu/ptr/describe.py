"""Naming things for people: the shortest description that picks a thing
out ("the red box"), with its place when that is what tells it apart
("the red block at (2, 3)"), for plans, questions and answers."""

from __future__ import annotations

from collections import Counter

from karel_nlu.ptr.spatial import ROBOT, Group, Place
from karel_nlu.world.model import View, World


def _words(world: World, tid: str, level: int) -> str:
    t = world.things[tid]
    parts = []
    if level >= 2 and t.size:
        parts.append(t.size)
    if level >= 1 and t.color:
        parts.append(t.color)
    parts.append(t.type)
    return " ".join(parts)


def where(world: World, tid: str) -> str:
    if world.is_held(tid):
        return "in my gripper"
    box = world.container_of(tid)
    if box:
        return f"in {describe(world, box)}"
    cell = world.cell_of(tid)
    x, y = world.display(cell, world.level_of(tid))
    if world.view is View.TOP and len(world.stack(cell)) > 1:
        below = world.below(tid)
        on = f"on {_bare(world, below)}" if below else "on the floor"
        return f"at ({x}, {y}) {on}"
    return f"at ({x}, {y})"


def _bare(world: World, tid: str) -> str:
    return f"the {_words(world, tid, 1)}"


def describe(world: World, ref, among: list | None = None) -> str:
    """"the red block", or "the red block at (2, 3)" when the words alone
    fit more than one thing (among `among`, default: the whole world)."""
    if ref is ROBOT:
        return "me"
    if isinstance(ref, Place):
        return ref.name or "there"
    if isinstance(ref, Group):
        colors = []
        for t in ref.ids:
            c = world.things[t].color
            if c and c not in colors:
                colors.append(c)
        kinds = {world.things[t].type for t in ref.ids}
        noun = (next(iter(kinds)) + "s") if len(kinds) == 1 else "things"
        x, y = world.display(world.cell_of(ref.ids[0]), 0)
        return f"the stack of {' and '.join(colors)} {noun} at ({x}, {y})".replace("  ", " ")
    if ref not in world.things:
        return str(ref)
    if among is None:
        counts = world.memo.get("describe")
        if counts is None:
            counts = world.memo["describe"] = Counter(
                (level, _words(world, t, level)) for t in world.things for level in (0, 1, 2))
    else:
        pool = [t for t in among if isinstance(t, str) and t in world.things]
        counts = Counter((level, _words(world, t, level)) for t in pool for level in (0, 1, 2))
    # Colour is always worth saying ("the blue tower"); size only when needed.
    for level in (1, 2) if world.things[ref].color else (0, 2):
        words = _words(world, ref, level)
        if counts[(level, words)] <= 1:
            return f"the {words}"
    return f"the {_words(world, ref, 2)} {where(world, ref)}"


def distinguish(world: World, refs: list) -> list[str]:
    """Each candidate by the shortest words that tell it from the others,
    with its place: "the red box at (4, 1)", "the blue box at (6, 2)"."""
    out = []
    for r in refs:
        if isinstance(r, str) and r in world.things:
            out.append(f"{describe(world, r, among=refs).split(' at (')[0]} {where(world, r)}")
        else:
            out.append(describe(world, r))
    return out
