"""Drawing a world in a terminal.

One layout engine builds the picture as lines of (text, style) segments;
`render_text` joins them into plain text without touching rich (so the ASCII
path stays as light as `karel parse` needs), and `render_world` turns them
into a rich `Text` (rich is imported only then, it costs ~70 ms).

A top view is a floor plan, north up: each cell shows the glyph of the top
thing of its stack, in its colour, and the stack height when it is over 1.
A side view (the paper's Figure 3) has one row per level, so a tower of
height 3 fills three rows. Without colour each cell also carries the
colour's letter, because a plain-text board of identical '#' blocks would
hide what people talk about ("the red block"). The robot is never hidden:
it has its own slot in the cell, an arrow for its heading. Worlds larger
than the screen are cropped around the robot, never wrapped.
"""

from __future__ import annotations

import os
import re
import shutil
import sys
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING, TextIO

from karel_nlu.knowledge import knowledge
from karel_nlu.world import physics
from karel_nlu.world.model import Cell, Heading, Thing, View, Wall, World

if TYPE_CHECKING:
    from rich.console import Console
    from rich.text import Text

Segment = tuple[str, str]  # text and a rich style ("" for none)
Line = list[Segment]

_WALL = "bold"
_CUT = "dim"
_DIM = "dim"
_ROBOT = "bold black on bright_white"

_UNICODE = {"h": "─", "v": "│", "h_cut": "┈", "v_cut": "┊", "empty": "·", "fill": "░", "times": "×"}
_ASCII = {"h": "-", "v": "|", "h_cut": "~", "v_cut": ":", "empty": ".", "fill": "%", "times": "x"}
_ARROWS = {
    True: {Heading.NORTH: "↑", Heading.EAST: "→", Heading.SOUTH: "↓", Heading.WEST: "←"},
    False: {Heading.NORTH: "^", Heading.EAST: ">", Heading.SOUTH: "v", Heading.WEST: "<"},
}
# Box-drawing junctions keyed by which arms (up, down, left, right) meet there.
_JUNCTIONS = {
    (False, True, False, True): "┌", (False, True, True, False): "┐",
    (True, False, False, True): "└", (True, False, True, False): "┘",
    (True, True, False, True): "├", (True, True, True, False): "┤",
    (False, True, True, True): "┬", (True, False, True, True): "┴",
    (True, True, True, True): "┼", (False, False, True, True): "─",
    (True, True, False, False): "│", (False, False, False, False): " ",
    (True, False, False, False): "╵", (False, True, False, False): "╷",
    (False, False, True, False): "╴", (False, False, False, True): "╶",
}


# ----- public API ----------------------------------------------------------
def glyph(thing: Thing, unicode: bool = True) -> str:
    """The one character that stands for a thing, from knowledge/things.yaml."""
    kinds = knowledge().types
    if thing.type not in kinds:
        return "?"
    k = kinds[thing.type]
    return k.glyph if unicode else k.ascii


def render_world(world: World, *, color: bool | None = None, unicode: bool | None = None,
                 max_width: int | None = None, max_height: int | None = None,
                 title: str | None = None) -> Text:
    """The picture as a rich Text (colour None: decide from stdout and NO_COLOR)."""
    from rich.text import Text

    pen = _pen(color, unicode, sys.stdout)
    lines = _picture(world, pen, *_limits(max_width, max_height, sys.stdout), title)
    text = Text(no_wrap=True, overflow="crop")
    for i, line in enumerate(lines):
        if i:
            text.append("\n")
        for part, style in line:
            text.append(part, style if pen.color and style else None)
    return text


def render_text(world: World, color: bool = False, unicode: bool | None = None,
                max_width: int | None = None, max_height: int | None = None,
                title: str | None = None) -> str:
    """The picture as text: plain (ASCII unless unicode=True) without colour,
    with ANSI escape codes with colour."""
    if color:
        return _ansi(render_world(world, color=True, unicode=unicode, max_width=max_width,
                                  max_height=max_height, title=title))
    pen = _Pen(color=False, unicode=bool(unicode))
    lines = _picture(world, pen, *_limits(max_width, max_height, sys.stdout), title)
    return "\n".join("".join(part for part, _ in line).rstrip() for line in lines)


def print_world(world: World, color: bool | None = None, console: Console | None = None) -> None:
    """Print the picture, in colour only on a terminal that wants it (not
    NO_COLOR, not TERM=dumb); otherwise plain ASCII, so piped output and
    logs stay readable."""
    if console is None:
        use_color = _auto_color(sys.stdout) if color is None else color
        if not use_color:
            print(render_text(world, color=False))
            return
        from rich.console import Console

        console = Console(force_terminal=True if color else None)
    elif color is None:
        use_color = console.is_terminal and not console.no_color and not console.is_dumb_terminal
    else:
        use_color = color
    console.print(render_world(world, color=use_color,
                               unicode=use_color and "utf" in console.encoding.lower(),
                               max_width=console.width, max_height=console.height - 1))


def legend(world: World, unicode: bool = True, color: bool = True) -> str:
    """The legend of the whole world as one line of text (no styles)."""
    pen = _Pen(color=color, unicode=unicode)
    units = _legend_units(world, pen, _full_window(world))
    return "  ".join("".join(part for part, _ in unit) for unit in units)


# ----- choosing how to draw -------------------------------------------------
@dataclass(frozen=True)
class _Pen:
    """How to draw. Without colour a cell is one character wider, for the
    colour's letter; the cell's slots are robot, glyph, [letter,] count."""

    color: bool
    unicode: bool

    @property
    def cw(self) -> int:
        return 3 if self.color else 4

    def ch(self, name: str) -> str:
        return (_UNICODE if self.unicode else _ASCII)[name]

    def arrow(self, heading: Heading) -> str:
        return _ARROWS[self.unicode][heading]


def _auto_color(stream: TextIO) -> bool:
    if os.environ.get("NO_COLOR") or os.environ.get("TERM") == "dumb":
        return False
    isatty = getattr(stream, "isatty", None)
    return bool(isatty and isatty())


def _utf(stream: TextIO) -> bool:
    """Box drawing only where the output can encode it."""
    return "utf" in (getattr(stream, "encoding", None) or "").lower()


def _pen(color: bool | None, unicode: bool | None, stream: TextIO) -> _Pen:
    use_color = _auto_color(stream) if color is None else color
    use_unicode = (use_color and _utf(stream)) if unicode is None else unicode
    return _Pen(color=use_color, unicode=use_unicode)


def _limits(max_width: int | None, max_height: int | None, stream: TextIO) -> tuple[int, int]:
    """The space to fit: as given, else the terminal's, else 80 x 24."""
    if max_width is None or max_height is None:
        cols, rows = shutil.get_terminal_size((80, 24))
        max_width = max_width or cols
        max_height = max_height or rows - 1
    return max(max_width, 20), max(max_height, 8)


def _ansi(text: Text) -> str:
    import io

    from rich.console import Console

    out = io.StringIO()
    Console(file=out, force_terminal=True, color_system="256", width=10_000,
            legacy_windows=False).print(text)
    return out.getvalue().rstrip("\n")


# ----- which part of the world is shown ------------------------------------
@dataclass(frozen=True)
class _Window:
    xs: range
    rows: range  # y in a top view, level in a side view (0 = floor)
    cropped: bool


def _all_rows(world: World) -> range:
    if world.view is View.SIDE:
        return range(world.levels)
    return range(1, world.depth + 1)


def _full_window(world: World) -> _Window:
    return _Window(range(1, world.width + 1), _all_rows(world), False)


def _around(center: int, full: range, n: int) -> range:
    """n consecutive values of `full` with `center` as near the middle as the edges allow."""
    n = max(1, min(n, len(full)))
    start = min(max(center - n // 2, full.start), full.stop - n)
    return range(start, start + n)


def _window(world: World, columns: int, rows: int) -> _Window:
    r = world.robot
    robot_row = r.level if world.view is View.SIDE else r.cell[1]
    full = _full_window(world)
    xs = _around(r.cell[0], full.xs, columns)
    ys = _around(robot_row, full.rows, rows)
    return _Window(xs, ys, len(xs) < len(full.xs) or len(ys) < len(full.rows))


def _separated(world: World) -> bool:
    """Rows need lines between them only when some wall runs east-west inside the world."""
    return world.view is View.TOP and any(
        w.side is Heading.NORTH and w.cell[1] < world.depth for w in world.walls)


def _grid_height(rows: int, separated: bool) -> int:
    return rows * 2 + 1 if separated else rows + 2


def _picture(world: World, pen: _Pen, max_width: int, max_height: int,
             title: str | None) -> list[Line]:
    """The whole picture fitted into max_width x max_height, cropping around
    the robot: fewer columns first by width, then fewer rows until the
    footer (which depends on what is shown) fits too."""
    margin = _margin(world)
    columns = (max_width - margin - 1) // (pen.cw + 1)
    rows = len(_all_rows(world))
    sep = _separated(world)
    while True:
        win = _window(world, columns, rows)
        footer = _footer(world, pen, win, max_width)
        spare = max_height - 2 - _grid_height(len(win.rows), sep) - len(footer)
        if spare >= 0 or len(win.rows) == 1:
            break
        rows = len(win.rows) + spare // (2 if sep else 1)  # spare < 0: fewer rows
    grid = _grid(world, pen, win, margin, sep)
    # On a tiny screen the footer's tail goes first: it is ordered by importance.
    footer = footer[:max(0, max_height - 2 - len(grid))]
    return [_title(world, pen, title, max_width), *grid, _x_labels(pen, win, margin), *footer]


# ----- the grid ----------------------------------------------------------
def _margin(world: World) -> int:
    """Room for the y labels on the left (the widest label, then a space)."""
    last = _all_rows(world)[-1]
    return len(str(_row_label(world, last))) + 1


def _row_label(world: World, row: int) -> int:
    return world.display((1, 1), row)[1] if world.view is View.SIDE else row


def _cell_of(world: World, x: int, row: int) -> Cell:
    return (x, 1) if world.view is View.SIDE else (x, row)


def _grid(world: World, pen: _Pen, win: _Window, margin: int, sep: bool) -> list[Line]:
    rows = list(reversed(win.rows))  # north (or the highest level) at the top
    lines = [_boundary(world, pen, win, margin, rows[0], None)]
    for i, row in enumerate(rows):
        lines.append(_row_line(world, pen, win, margin, row))
        below = rows[i + 1] if i + 1 < len(rows) else None
        if sep and below is not None:
            lines.append(_boundary(world, pen, win, margin, below, row))
    lines.append(_boundary(world, pen, win, margin, None, rows[-1]))
    return lines


def _v_kind(world: World, win: _Window, i: int, row: int) -> str | None:
    """What stands left of the i-th visible column (i = len: right of the
    last): a wall, a cut edge of a cropped picture, filled cells or nothing."""
    xs = win.xs
    if i == 0:
        return "wall" if xs[0] == 1 else "cut"
    if i == len(xs):
        return "wall" if xs[-1] == world.width else "cut"
    a, b = _cell_of(world, xs[i - 1], row), _cell_of(world, xs[i], row)
    if world.is_wall(a) and world.is_wall(b):
        return "fill"
    return "wall" if Wall(a, Heading.EAST) in world.walls else None


def _h_kind(world: World, x: int, below: int | None, above: int | None) -> str | None:
    """What stands between two rows of one column (None: past the picture's edge)."""
    full = _all_rows(world)
    if above is None:
        return "wall" if below == full[-1] else "cut"
    if below is None:
        return "wall" if above == full[0] else "cut"
    a, b = _cell_of(world, x, below), _cell_of(world, x, above)
    if world.is_wall(a) and world.is_wall(b):
        return "fill"
    return "wall" if Wall(a, Heading.NORTH) in world.walls else None


def _edge(pen: _Pen, kind: str | None, horizontal: bool, width: int = 1) -> Segment:
    if kind is None:
        return (" " * width, "")
    if kind == "fill":
        return (pen.ch("fill") * width, _DIM)
    name = ("h" if horizontal else "v") + ("_cut" if kind == "cut" else "")
    return (pen.ch(name) * width, _WALL if kind == "wall" else _CUT)


def _corner(pen: _Pen, arms: tuple[str | None, str | None, str | None, str | None]) -> Segment:
    """The character where edges meet, from its arms (up, down, left, right)."""
    up, down, left, right = arms
    if left == right == "fill" and up in ("fill", None) and down in ("fill", None):
        return (pen.ch("fill"), _DIM)
    present = tuple(a in ("wall", "cut") for a in arms)
    straight = {(True, True, False, False): "v", (False, False, True, True): "h"}.get(present)
    if straight and "wall" not in arms:
        return (pen.ch(straight + "_cut"), _CUT)
    style = _WALL if "wall" in arms else _CUT
    if pen.unicode:
        return (_JUNCTIONS[present], style)
    if straight:
        return (pen.ch(straight), style)
    return ("+" if any(present) else " ", style)


def _boundary(world: World, pen: _Pen, win: _Window, margin: int,
              below: int | None, above: int | None) -> Line:
    """A line between two rows (or the top or bottom edge): walls and corners."""
    kinds = [_h_kind(world, x, below, above) for x in win.xs]
    line: Line = [(" " * margin, "")]
    for i in range(len(win.xs) + 1):
        up = _v_kind(world, win, i, above) if above is not None else None
        down = _v_kind(world, win, i, below) if below is not None else None
        left = kinds[i - 1] if i > 0 else None
        right = kinds[i] if i < len(kinds) else None
        line.append(_corner(pen, (up, down, left, right)))
        if i < len(kinds):
            line.append(_edge(pen, right, True, pen.cw))
    return line


def _row_line(world: World, pen: _Pen, win: _Window, margin: int, row: int) -> Line:
    line: Line = [(str(_row_label(world, row)).rjust(margin - 1) + " ", _DIM)]
    for i, x in enumerate(win.xs):
        line.append(_edge(pen, _v_kind(world, win, i, row), False))
        line.extend(_cell(world, pen, x, row))
    line.append(_edge(pen, _v_kind(world, win, len(win.xs), row), False))
    return line


def _cell(world: World, pen: _Pen, x: int, row: int) -> Line:
    """One cell, exactly pen.cw characters wide."""
    cell = _cell_of(world, x, row)
    r = world.robot
    robot_here = r.cell == cell and (world.view is View.TOP or r.level == row)
    if world.is_wall(cell) and not robot_here:
        return [(pen.ch("fill") * pen.cw, _DIM)]
    tid, count = _shown_at(world, x, row)
    robot = [(pen.arrow(r.facing), _ROBOT)] if robot_here else []
    paint = getattr(world, "paint", {}).get(cell) if world.view is View.TOP else None
    if tid is None:
        parts = [(" ", "")] + (robot or [(pen.ch("empty"), _DIM)])
        if paint and not pen.color:
            parts.append((_letter(paint), ""))
        return _painted(_fit(parts, pen.cw), paint if pen.color else None)
    thing = world.things[tid]
    style = _style(thing)
    parts = (robot or [(" ", "")]) + [(glyph(thing, pen.unicode), style)]
    if not pen.color:
        parts.append((_letter(thing.color), ""))
    if count > 1:
        parts.append((str(count) if len(str(count)) == 1 else "+", "bold"))
    return _painted(_fit(parts, pen.cw), paint if pen.color else None)


def _painted(parts: Line, paint: str | None) -> Line:
    """A painted corner (Stanford Karel's paint_corner) as the cell's background."""
    colors = knowledge().colors
    if paint not in colors:
        return parts
    return [(text, f"{style} on {colors[paint].style}".strip()) for text, style in parts]


def _shown_at(world: World, x: int, row: int) -> tuple[str | None, int]:
    """The thing drawn in a cell and the stack height written beside it:
    the top of the stack in a top view, whatever fills the level in a side view."""
    if world.view is View.SIDE:
        return world.occupant((x, 1), row), 1
    stack = world.stack((x, row))
    return (stack[-1] if stack else None), len(stack)


def _fit(parts: Line, width: int) -> Line:
    used = sum(len(p) for p, _ in parts)
    return parts + [(" " * (width - used), "")] if used < width else parts


def _style(thing: Thing) -> str:
    colors = knowledge().colors
    if thing.color in colors:
        return "bold " + colors[thing.color].style
    return "bold"


@cache
def _letters() -> dict[str, str]:
    """A letter per colour for plain text: the Train Robots letter where
    there is one, else the first letter of the name not yet taken."""
    colors = knowledge().colors
    out = {name: c.letter.lower() for name, c in colors.items() if c.letter}
    for name in colors:
        if name not in out:
            out[name] = next((ch for ch in name if ch not in out.values()), "?")
    return out


def _letter(color: str | None) -> str:
    return _letters().get(color, "?") if color else " "


def _x_labels(pen: _Pen, win: _Window, margin: int) -> Line:
    """x numbers ending under each cell's glyph; a number that would touch
    its left neighbour is left out (only for huge x)."""
    out = ""
    for i, x in enumerate(win.xs):
        end = margin + 1 + i * (pen.cw + 1) + 2
        label = str(x)
        start = end - len(label)
        if start > len(out):
            out = out.ljust(start) + label
    return [(out, _DIM)]


# ----- words around the grid ---------------------------------------------
def _title(world: World, pen: _Pen, title: str | None, max_width: int) -> Line:
    size = f"{world.width} {pen.ch('times')} {world.size[1]}"
    head = (title or world.name)[:max_width]
    info = f" ({world.view.value} view, {size})"
    return [(head, "bold"), (info[:max(0, max_width - len(head))], _DIM)]


def _footer(world: World, pen: _Pen, win: _Window, width: int) -> list[Line]:
    """The lines under the grid, most important first."""
    lines: list[Line] = []
    if win.cropped:
        lines += _wrap(_words(_crop_note(world, win)), width)
    lines += _wrap(_words_of(_robot_line(world)), width)
    for note in _notes(world, win):
        lines += _wrap(_words_of(note), width)
    lines += _wrap([[("Legend:", _DIM)], *_legend_units(world, pen, win)], width, sep="  ")
    return lines


def _crop_note(world: World, win: _Window) -> str:
    labels = [_row_label(world, win.rows[0]), _row_label(world, win.rows[-1])]
    return (f"Cropped to x {win.xs[0]}-{win.xs[-1]}, y {labels[0]}-{labels[1]} of "
            f"{world.width} x {world.size[1]}, around {world.robot.name}.")


def describe(thing: Thing, article: str = "the") -> str:
    """'the large red block': how a thing is named in the picture's notes."""
    words = [w for w in (thing.size, thing.color, thing.type) if w]
    if article == "a" and words[0][:1] in ("a", "e", "i", "o", "u"):
        article = "an"
    return " ".join([article, *words]) if article else " ".join(words)


def _described(thing: Thing, article: str = "the") -> Segment:
    return (describe(thing, article), _style(thing) if thing.color else "")


def _robot_line(world: World) -> Line:
    r = world.robot
    x, y = world.display(r.cell, r.level)
    name = r.name[:1].upper() + r.name[1:]
    line: Line = [(name, "bold"), (f" at ({x}, {y}) facing {r.facing.value}, holding ", "")]
    line.append(_described(world.things[r.holding]) if r.holding else ("nothing", ""))
    if r.bag or r.kind != "arm":
        line.append((", bag: " + _bag(r.bag) + ".", ""))
    else:
        line.append((".", ""))
    return line


def _count(n: int | None, kind: str) -> str:
    if n is None:
        return f"infinite {physics.plural(kind)}"
    return f"{n} {kind if n == 1 else physics.plural(kind)}"


def _bag(bag: dict) -> str:
    if not bag:
        return "empty"
    return " and ".join(_count(n, item) for item, n in bag.items())


def _shown_cells(world: World, win: _Window) -> set[Cell]:
    return {_cell_of(world, x, row) for row in win.rows for x in win.xs}


def _notes(world: World, win: _Window, most: int = 6) -> list[Line]:
    """What the grid cannot show: whole stacks in a top view, and what is
    inside containers; only for the cells shown, at most `most` of each."""
    cells = _shown_cells(world, win)
    notes: list[Line] = []
    if world.view is View.TOP:
        stacks = [c for c in sorted(cells, key=lambda c: (-c[1], c[0])) if len(world.stack(c)) > 1]
        if stacks:
            notes.append(_stacks_note(world, stacks, most))
    boxes = [t for t in world.things if world.inside(t) and t != world.robot.holding
             and world.cell_of(t) in cells]
    for box in boxes[:most]:
        notes.append(_inside_note(world, box))
    paint = _paint_note(world, cells)
    return notes + [paint] if paint else notes


def _stacks_note(world: World, cells: list[Cell], most: int) -> Line:
    line: Line = [("Stacks, bottom to top:", "")]
    for i, cell in enumerate(cells[:most]):
        line.append((" " if i == 0 else "; ", ""))
        line.append((str(world.display(cell)), ""))
        line.append((" ", ""))
        line += _listing(_runs([world.things[t] for t in world.stack(cell)]), "", ", ")
    more = len(cells) - most
    line.append((f"; and {more} more." if more > 0 else ".", ""))
    return line


def _inside_note(world: World, box: str) -> Line:
    x, y = world.display(world.cell_of(box), world.level_of(box))
    inside = [world.things[t] for t in world.inside(box)]
    order = {(t.type, t.color, t.size): -i for i, t in enumerate(reversed(inside))}
    alike_together = sorted(inside, key=lambda t: order[(t.type, t.color, t.size)])
    name = describe(world.things[box])
    line: Line = [(name[:1].upper() + name[1:], _style(world.things[box])),
                  (f" at ({x}, {y}) holds ", "")]
    return line + _listing(_runs(alike_together), "a", " and ") + [(".", "")]


def _paint_note(world: World, cells: set[Cell]) -> Line | None:
    painted = sorted((c, p) for c, p in getattr(world, "paint", {}).items() if c in cells)
    if not painted:
        return None
    line: Line = [("Painted:", "")]
    for i, (cell, color) in enumerate(painted):
        line += [("," if i else "", ""), (f" {world.display(cell)} ", ""),
                 (color, _style(Thing("", "", color)))]
    return line + [(".", "")]


def _runs(things: list[Thing]) -> list[tuple[Thing, int]]:
    """Neighbouring alike things (same type, colour and size) counted together."""
    out: list[tuple[Thing, int]] = []
    for t in things:
        if out and (out[-1][0].type, out[-1][0].color, out[-1][0].size) == (t.type, t.color, t.size):
            out[-1] = (out[-1][0], out[-1][1] + 1)
        else:
            out.append((t, 1))
    return out


def _listing(groups: list[tuple[Thing, int]], article: str, last: str) -> Line:
    """'2 diamonds, a blue ball and a red block' as styled segments."""
    line: Line = []
    for i, (thing, n) in enumerate(groups):
        if i:
            line.append((last if i == len(groups) - 1 else ", ", ""))
        text = describe(thing, article) if n == 1 else f"{n} {physics.plural(describe(thing, ''))}"
        line.append((text, _style(thing) if thing.color else ""))
    return line


def _legend_units(world: World, pen: _Pen, win: _Window) -> list[Line]:
    """One entry per glyph the grid shows (the robot, each type with its
    colours, filled walls, stack heights, colour letters without colour)."""
    r = world.robot
    units: list[Line] = [[(pen.arrow(r.facing), _ROBOT), (" " + r.name, "")]]
    types: dict[str, dict[str, None]] = {}
    stacked = filled = False
    for row in win.rows:
        for x in win.xs:
            if world.is_wall(_cell_of(world, x, row)):
                filled = True
                continue
            tid, count = _shown_at(world, x, row)
            if tid is not None:
                t = world.things[tid]
                types.setdefault(t.type, {})[t.color or ""] = None
                stacked = stacked or count > 1
    for kind in (k for k in knowledge().types if k in types):
        unit: Line = [(glyph(Thing("", kind), pen.unicode), "bold"), (" " + kind, "")]
        colors = [c for c in types[kind] if c]
        if pen.color and colors:
            unit.append((" (", ""))
            for i, c in enumerate(colors):
                unit += [(", " if i else "", ""), (c, _style(Thing("", kind, c)))]
            unit.append((")", ""))
        units.append(unit)
    if filled:
        units.append([(pen.ch("fill"), _DIM), (" filled by a wall", "")])
    if stacked:
        units.append([("2", "bold"), (" stack height", "")])
    if not pen.color:
        painted = getattr(world, "paint", {})
        used = sorted({c for cs in types.values() for c in cs if c}
                      | {painted[c] for c in _shown_cells(world, win) & set(painted)})
        if used:
            units.append([("colours: " + ", ".join(f"{_letter(c)} {c}" for c in used), "")])
    return units


# ----- wrapping words to the width -----------------------------------------
def _words(text: str, style: str = "") -> list[Line]:
    return [[(w, style)] for w in text.split()]


def _words_of(line: Line) -> list[Line]:
    """Split styled text into words, each word keeping its styles (a word may
    span segments, as 'block,' does with its comma)."""
    units: list[Line] = [[]]
    for part, style in line:
        pieces = re.split(r" (?![^(]*\))", part)  # "(8, 1)" stays whole
        for i, piece in enumerate(pieces):
            if i:
                units.append([])
            if piece:
                units[-1].append((piece, style))
    return [u for u in units if u]


def _wrap(units: Iterable[Line], width: int, sep: str = " ") -> list[Line]:
    """Greedy line filling; continuation lines are indented by two spaces and
    a unit wider than a line is cut, so no line is ever wider than `width`."""
    lines: list[Line] = []
    line: Line = []
    used = 0
    for unit in units:
        size = sum(len(p) for p, _ in unit)
        gap = len(sep) if line else 0
        if line and used + gap + size > width:
            lines.append(line)
            line, used, gap = [("  ", "")], 2, 0
        if gap:
            line.append((sep, ""))
        line.extend(unit)
        used += gap + size
    if line:
        lines.append(line)
    return [_cut(ln, width) for ln in lines]


def _cut(line: Line, width: int) -> Line:
    out: Line = []
    room = width
    for part, style in line:
        if room <= 0:
            break
        out.append((part[:room], style))
        room -= len(part[:room])
    return out
