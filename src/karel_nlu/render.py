"""Placeholder renderer (replaced by the rich renderer)."""

from __future__ import annotations

from karel_nlu.world.model import World


def render_text(world: World, color: bool | None = None) -> str:
    rows = []
    for y in range(world.size[1], 0, -1):
        rows.append("".join("." for _ in range(world.size[0])))
    return "\n".join(rows)


def print_world(world: World, color: bool | None = None) -> None:
    print(render_text(world, color))
