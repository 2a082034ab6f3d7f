"""The terminal picture of a world: golden pictures of the example worlds,
and checks of what the picture means (where the robot is, how high a tower
stands, that a cropped picture fits) that a golden file alone would let slip.

Regenerate the golden files after an intended change with
    UPDATE_GOLDEN=1 pytest tests/test_render.py
and read the diff before committing it.
"""

from __future__ import annotations

import io
import os
import re
import select
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from karel_nlu import render
from karel_nlu.paths import worlds_dir
from karel_nlu.world.formats import load_world
from karel_nlu.world.model import Heading, Robot, Thing, Wall, World

GOLDEN = Path(__file__).parent / "golden"
REPO = Path(__file__).resolve().parent.parent
ROOMY = {"max_width": 100, "max_height": 40}  # so goldens do not depend on the terminal
ESC = "\x1b"


def world(name: str) -> World:
    return load_world(worlds_dir() / name)


def big_world() -> World:
    """60 x 60 with walls both ways, a stack, a box with things inside and a held block."""
    things = {t.id: t for t in [
        Thing("b1", "block", "red"), Thing("b2", "block", "green"), Thing("bx", "box", "blue"),
        Thing("d1", "diamond"), Thing("d2", "diamond"), Thing("ba", "ball", "yellow"),
        Thing("held", "block", "cyan"), Thing("far", "pyramid", "red")]}
    walls = [Wall((30, 40), Heading.NORTH), Wall((31, 40), Heading.NORTH),
             Wall((29, 38), Heading.EAST), Wall((29, 39), Heading.EAST), Wall((33, 39)), Wall((34, 39))]
    return World(
        name="Big", size=(60, 60),
        robot=Robot((30, 40), Heading.SOUTH, holding="held", bag={"diamond": None}),
        things=things,
        stacks={(31, 40): ("b1", "b2"), (28, 41): ("bx",), (1, 1): ("far",)},
        contents={"bx": ("d1", "d2", "ba")},
        walls=frozenset(walls))


def check_golden(name: str, text: str) -> None:
    path = GOLDEN / name
    if os.environ.get("UPDATE_GOLDEN"):
        path.parent.mkdir(exist_ok=True)
        path.write_text(text + "\n", encoding="utf-8")
    assert path.exists(), f"no golden file {path}: run with UPDATE_GOLDEN=1"
    assert text + "\n" == path.read_text(encoding="utf-8"), f"picture differs from {path}"


# ----- reading a plain picture back ---------------------------------------
def grid_rows(text: str) -> dict[int, str]:
    """The picture's rows by their y label."""
    rows = {}
    for line in text.splitlines():
        m = re.match(r"^\s*(\d+) [|:│┊]", line)
        if m:
            rows[int(m.group(1))] = line
    return rows


def glyph_column(text: str, x: int) -> int:
    """The column of the glyph slot of x: where its axis label ends."""
    axis = next(ln for ln in text.splitlines() if ln.strip() and re.fullmatch(r"[ \d]+", ln))
    m = re.search(rf"(?<!\d){x}(?!\d)", axis)
    assert m, f"no x label {x} in {axis!r}"
    return m.end() - 1


def cell(text: str, x: int, y: int) -> str:
    """The 4 characters of cell (x, y) in a plain picture: robot, glyph, colour letter, count."""
    col = glyph_column(text, x)
    return grid_rows(text)[y][col - 1:col + 3]


def wall_left_of(text: str, x: int, y: int) -> str:
    return grid_rows(text)[y][glyph_column(text, x) - 2]


# ----- golden pictures ---------------------------------------------------
@pytest.mark.parametrize("name", ["demo", "room", "blocks"])
def test_ascii_golden(name):
    text = render.render_text(world(f"{name}.yaml"), **ROOMY)
    assert text.isascii() and ESC not in text
    check_golden(f"{name}.txt", text)


def test_unicode_golden_has_box_drawing_and_no_ansi():
    text = render.render_text(world("room.yaml"), unicode=True, **ROOMY)
    assert ESC not in text and "┬" in text and "┴" in text and "░" in text
    check_golden("room_unicode.txt", text)


def test_cropped_golden():
    text = render.render_text(big_world(), max_width=60, max_height=20)
    check_golden("cropped_60.txt", text)


# ----- what the picture means --------------------------------------------
ARROWS = set("<>^v")


@pytest.mark.parametrize("name", ["demo.yaml", "room.yaml", "blocks.yaml"])
def test_robot_appears_once_in_its_cell(name):
    w = world(name)
    text = render.render_text(w, **ROOMY)
    arrows = [(y, ch) for y, row in grid_rows(text).items() for ch in row if ch in ARROWS]
    x, y = w.display(w.robot.cell, w.robot.level)
    assert len(arrows) == 1 and arrows[0][0] == y
    arrow = {"north": "^", "east": ">", "south": "v", "west": "<"}[w.robot.facing.value]
    assert arrow in cell(text, x, y)[:2]


def test_side_view_tower_fills_three_levels():
    text = render.render_text(world("demo.yaml"), **ROOMY)
    assert [cell(text, 10, y)[1:3] for y in (1, 2, 3, 4)] == ["Hb", "Hb", "Hb", ". "]
    assert cell(text, 4, 1)[1:3] == "Ur" and cell(text, 4, 2)[1] == "."
    assert sorted(grid_rows(text)) == [1, 2, 3, 4, 5, 6]


def test_side_view_robot_on_the_tower_prints_level_plus_one():
    w = world("demo.yaml")
    w = replace(w, robot=replace(w.robot, cell=(10, 1), level=3))
    text = render.render_text(w, **ROOMY)
    assert cell(text, 10, 4)[1] == ">"
    assert "Karel at (10, 4) facing east" in text


def test_robot_shares_its_cell_without_hiding_the_stack():
    w = world("blocks.yaml")
    w = replace(w, robot=replace(w.robot, cell=(2, 2)))
    assert cell(render.render_text(w, **ROOMY), 2, 2) == "^Ay3"


def test_top_view_stacks_walls_and_filled_cells():
    blocks = render.render_text(world("blocks.yaml"), **ROOMY)
    assert cell(blocks, 2, 2) == " Ay3" and cell(blocks, 6, 2) == " #b2" and cell(blocks, 3, 3) == " .  "
    assert "(2, 2) green block, red block, yellow pyramid" in blocks
    assert "(6, 2) 2 blue blocks" in blocks
    room = render.render_text(world("room.yaml"), **ROOMY)
    assert wall_left_of(room, 6, 1) == "|" and wall_left_of(room, 6, 3) == " "  # the door
    assert wall_left_of(room, 5, 1) == " "
    assert cell(room, 3, 4) == "%%%%"
    assert "brown table, red block" in room


def test_held_and_contained_things_are_not_drawn():
    text = render.render_text(big_world(), max_width=60, max_height=20)
    grid = "\n".join(grid_rows(text).values())
    assert "#c" not in grid and "*" not in grid and "o" not in grid
    assert "holding the cyan block" in text
    assert "The blue box at (28, 41) holds 2 diamonds and a yellow ball." in text
    assert "infinite diamonds" in text


def test_the_arm_has_no_bag_and_the_robot_line_names_what_it_holds():
    w = world("blocks.yaml")
    assert "The arm at (4, 4) facing north, holding nothing." in render.render_text(w, **ROOMY)
    w = replace(w, stacks={**w.stacks, (2, 2): ("g1", "r1")}, robot=replace(w.robot, holding="y1"))
    text = render.render_text(w, **ROOMY)
    assert "holding the yellow pyramid." in text and cell(text, 2, 2) == " #r2"


def test_cropped_picture_says_what_it_shows():
    text = render.render_text(big_world(), max_width=60, max_height=20)
    m = re.search(r"Cropped to x (\d+)-(\d+), y (\d+)-(\d+) of 60 x 60", text)
    assert m
    x0, x1, y0, y1 = map(int, m.groups())
    assert x0 <= 30 <= x1 and y0 <= 40 <= y1
    assert sorted(grid_rows(text)) == list(range(y0, y1 + 1))
    assert "|" in wall_left_of(text, 30, 39) and cell(text, 30, 40) == " v  "


@pytest.mark.parametrize("size", [(20, 8), (40, 12), (60, 20), (80, 24), (120, 40)])
@pytest.mark.parametrize("at", [(1, 1), (100, 100), (200, 200), (3, 198)])
@pytest.mark.parametrize("unicode", [False, True])
def test_cropped_picture_fits_and_keeps_the_robot(size, at, unicode):
    width, height = size
    w = World("A very large world with a long name indeed", (200, 200),
              Robot(at, Heading.WEST, bag={"diamond": 3}))
    text = render.render_text(w, unicode=unicode, max_width=width, max_height=height)
    lines = text.splitlines()
    assert max(len(ln) for ln in lines) <= width and len(lines) <= height
    arrow = "←" if unicode else "<"
    assert sum(row.count(arrow) for row in grid_rows(text).values()) == 1
    assert "Cropped to" in text
    styled = render.render_world(w, color=True, max_width=width, max_height=height).plain
    assert max(len(ln) for ln in styled.splitlines()) <= width
    assert len(styled.splitlines()) <= height


def test_colour_picture_has_ansi_and_one_robot():
    w = world("room.yaml")
    assert ESC + "[" in render.render_text(w, color=True, **ROOMY)
    plain = render.render_world(w, color=True, unicode=True, **ROOMY).plain
    assert sum(row.count("→") for row in grid_rows(plain).values()) == 1 and "┬" in plain
    row2 = next(ln for ln in plain.splitlines() if ln.startswith("2 "))
    assert "■2" in row2 and "●" in row2  # no colour letters when colour says it


def test_glyphs_and_legend_come_from_the_knowledge_base():
    assert render.glyph(Thing("b", "block")) == "■" and render.glyph(Thing("b", "block"), False) == "#"
    assert render.glyph(Thing("u", "unicorn")) == "?"
    text = render.legend(world("demo.yaml"))
    assert "box" in text and "tower" in text and "Karel" in text


def test_print_world_to_a_console_without_a_terminal_is_ascii():
    from rich.console import Console

    out = io.StringIO()
    render.print_world(world("demo.yaml"), console=Console(file=out, width=100, height=40))
    assert out.getvalue().isascii() and "Karel at (1, 1)" in out.getvalue()
    out = io.StringIO()
    render.print_world(world("demo.yaml"), console=Console(file=out, width=100, height=40,
                                                            force_terminal=True))
    assert ESC + "[" in out.getvalue() and "→" in out.getvalue()


# ----- the command line ----------------------------------------------------
def run_show(env: dict[str, str], tty: bool, flags: tuple[str, ...] = ("show",)) -> str:
    cmd = [sys.executable, "-m", "karel_nlu", *flags, "worlds/demo.yaml"]
    env = {**os.environ, **env}
    if not tty:
        return subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True,
                              check=True).stdout
    import pty

    master, slave = pty.openpty()
    proc = subprocess.Popen(cmd, cwd=REPO, env=env, stdout=slave, stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        ready, _, _ = select.select([master], [], [], 10)
        try:
            data = os.read(master, 65536) if ready else b""
        except OSError:  # the child closed the terminal
            data = b""
        if not data:
            break
        chunks.append(data)
    os.close(master)
    assert proc.wait(timeout=10) == 0
    return b"".join(chunks).decode("utf-8")


@pytest.mark.parametrize("env,tty,flags", [
    ({}, False, ("show",)), ({"NO_COLOR": "1"}, False, ("show",)), ({"NO_COLOR": "1"}, True, ("show",)),
    ({"TERM": "dumb"}, True, ("show",)), ({}, True, ("show", "--no-color")),
    ({}, True, ("--no-color", "show"))])
def test_show_without_colour_is_plain_ascii(env, tty, flags):
    out = run_show({"TERM": "xterm-256color", **env}, tty, flags)
    assert ESC not in out and out.isascii()
    assert "Karel at (1, 1) facing east, holding nothing, bag: 10 diamonds." in out


def test_show_on_a_terminal_is_in_colour():
    out = run_show({"NO_COLOR": "", "TERM": "xterm-256color"}, tty=True)
    assert ESC + "[" in out and "│" in out


def test_importing_and_plain_rendering_do_not_load_rich():
    code = ("import sys; from karel_nlu import render; from karel_nlu.world.formats import load_world;"
            "render.render_text(load_world('worlds/blocks.yaml')); print('rich' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "False"


def test_title_names_the_view():
    assert "(side view, 12 x 6)" in render.render_text(world("demo.yaml"), **ROOMY)
