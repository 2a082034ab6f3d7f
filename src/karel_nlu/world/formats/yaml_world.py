"""The project's own world files (YAML). See README "World files".

    name: Karel's world
    view: top             # or side; top is the default
    size: [12, 6]         # width (x), height (y)
    robot: {at: [1, 1], facing: east, bag: {diamond: 10}}   # bag counts, or infinite
    walls: [{at: [3, 2], side: west}]      # no side: the wall fills the cell
    things:
      - {id: box, type: box, color: red, at: [4, 1]}
      - {id: p1, type: pyramid, color: blue, on: b1}     # stacked on b1
      - {id: d1, type: diamond, in: box}                 # inside the box

In a side view, `at: [x, y]` means column x at level y - 1, as the paper
prints it; a thing must then stand on the floor or on the stack below it.
Every problem is reported as FILE:LINE: what is wrong.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from karel_nlu import yamlfile
from karel_nlu.errors import FileError
from karel_nlu.knowledge import knowledge
from karel_nlu.world import physics
from karel_nlu.world.model import Cell, Heading, Robot, Thing, View, Wall, World
from karel_nlu.yamlfile import Map, Seq

_TOP_KEYS = {"name", "view", "size", "robot", "walls", "things", "words", "paint"}
_ROBOT_KEYS = {"at", "facing", "bag", "holding", "name", "kind", "level"}
_THING_KEYS = {"id", "type", "color", "colour", "size", "height", "at", "on", "in", "level"}


class _Reader:
    def __init__(self, path: str):
        self.path = path

    def fail(self, line: int, problem: str) -> FileError:
        return FileError(self.path, line, problem)

    def pair(self, value: Any, line: int, what: str) -> tuple[int, int]:
        if (not isinstance(value, list) or len(value) != 2
                or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)):
            raise self.fail(line, f"{what} must be two whole numbers like [3, 2], not {value!r}")
        return value[0], value[1]


def _canonical_color(name: Any, line: int, r: _Reader) -> str | None:
    if name is None:
        return None
    if not isinstance(name, str):
        raise r.fail(line, f"a colour must be a word, not {name!r}")
    key = " ".join(name.lower().split())
    for c in knowledge().colors.values():
        if key == c.name or key in c.words:
            return c.name
    raise r.fail(line, f"unknown colour '{name}' (known: {', '.join(knowledge().colors)})")


def _canonical_type(name: Any, line: int, r: _Reader) -> str:
    if not isinstance(name, str):
        raise r.fail(line, f"a type must be a word, not {name!r}")
    key = name.lower().strip()
    types = knowledge().types
    if key in types:
        return key
    for t in types.values():
        if key in t.words:
            return t.name
    raise r.fail(line, f"unknown type '{name}' (known: {', '.join(types)})")


def load_text(text: str, path: str = "<world>") -> World:
    data = yamlfile.loads(text, path)
    r = _Reader(path)
    if not isinstance(data, Map):
        raise r.fail(yamlfile.line_of(data, 1), "a world file must be a mapping with size, robot and things")
    for key in data:
        if key not in _TOP_KEYS:
            raise r.fail(data.key_line(key), f"unknown key '{key}' (known keys: {', '.join(sorted(_TOP_KEYS))})")
    name = data.get("name", path.rsplit("/", 1)[-1])
    if not isinstance(name, str):
        name = str(name)
    view_text = data.get("view", "top")
    try:
        view = View(str(view_text).lower())
    except ValueError:
        raise r.fail(data.key_line("view"), f"view must be top or side, not '{view_text}'") from None
    if "size" not in data:
        raise r.fail(data.line or 1, "the world needs a size, like size: [8, 8]")
    w, h = r.pair(data["size"], data.key_line("size"), "size")
    if not (1 <= w <= 1000 and 1 <= h <= 1000):
        raise r.fail(data.key_line("size"), f"size must be between 1 and 1000 each way, not [{w}, {h}]")

    def place(value: Any, line: int, what: str) -> tuple[Cell, int]:
        x, y = r.pair(value, line, what)
        if not (1 <= x <= w and 1 <= y <= h):
            raise r.fail(line, f"{what} [{x}, {y}] is outside the world (size [{w}, {h}])")
        return ((x, 1), y - 1) if view is View.SIDE else ((x, y), 0)

    # ----- walls
    walls: set[Wall] = set()
    wall_list = data.get("walls", [])
    if not isinstance(wall_list, list):
        raise r.fail(data.key_line("walls"), "walls must be a list like [{at: [3, 2], side: west}]")
    for i, spec in enumerate(wall_list):
        line = wall_list.item_line(i) if isinstance(wall_list, Seq) else data.key_line("walls")
        if not isinstance(spec, Map):
            raise r.fail(line, "a wall must look like {at: [3, 2], side: west}")
        for key in spec:
            if key not in ("at", "side"):
                raise r.fail(spec.key_line(key), f"unknown key '{key}' in a wall (known keys: at, side)")
        if view is View.SIDE:
            raise r.fail(line, "walls are not supported in a side-view world")
        if "at" not in spec:
            raise r.fail(line, "a wall needs 'at'")
        cell, _ = place(spec["at"], spec.key_line("at"), "wall")
        side = None
        if spec.get("side") is not None:
            try:
                side = Heading.parse(str(spec["side"]))
            except ValueError as exc:
                raise r.fail(spec.key_line("side"), str(exc)) from None
        walls.add(Wall(cell, side).normal())

    paint = _read_paint(data, r, place)

    # ----- things
    things: dict[str, Thing] = {}
    where: dict[str, tuple[str, Any, int]] = {}  # id -> ("at"|"on"|"in", value, line)
    order: list[str] = []
    thing_list = data.get("things", [])
    if not isinstance(thing_list, list):
        raise r.fail(data.key_line("things"), "things must be a list")
    for i, spec in enumerate(thing_list):
        line = thing_list.item_line(i) if isinstance(thing_list, Seq) else data.key_line("things")
        if not isinstance(spec, Map):
            raise r.fail(line, "a thing must look like {id: b1, type: block, color: red, at: [2, 3]}")
        for key in spec:
            if key not in _THING_KEYS:
                raise r.fail(spec.key_line(key), f"unknown key '{key}' in a thing "
                                                 f"(known keys: {', '.join(sorted(_THING_KEYS - {'colour'}))})")
        if "type" not in spec:
            raise r.fail(line, "a thing needs a type")
        kind = _canonical_type(spec["type"], spec.key_line("type"), r)
        tid = spec.get("id")
        if tid is None:
            n = 1
            while f"{kind}{n}" in things or any(s.get("id") == f"{kind}{n}" for s in thing_list
                                                if isinstance(s, Map)):
                n += 1
            tid = f"{kind}{n}"
        tid = str(tid)
        if tid in things:
            raise r.fail(spec.key_line("id"), f"two things are called '{tid}'")
        color_key = "color" if "color" in spec else "colour"
        color = _canonical_color(spec.get(color_key), spec.key_line(color_key), r)
        size = spec.get("size")
        if size is not None:
            canonical = knowledge().size(size) if isinstance(size, str) else None
            if canonical is None:
                names = ", ".join(knowledge().sections["sizes"][0])
                raise r.fail(spec.key_line("size"), f"size must be one of {names}, or a word for one "
                                                    f"(big, little, ...), not {size!r}")
            size = canonical
        height = spec.get("height", physics.kind(kind).height)
        if isinstance(height, bool) or not isinstance(height, int) or height < 1:
            raise r.fail(spec.key_line("height"), f"height must be a whole number of levels, not {height!r}")
        things[tid] = Thing(tid, kind, color, size, height)
        given = [k for k in ("at", "on", "in") if k in spec]
        if len(given) > 1:
            raise r.fail(line, f"give one of at, on or in for '{tid}', not {' and '.join(given)}")
        if given:
            where[tid] = (given[0], spec[given[0]], spec.key_line(given[0]))
        order.append(tid)

    # ----- robot
    robot_spec = data.get("robot")
    if robot_spec is None:
        raise r.fail(data.line or 1, "the world needs a robot, like robot: {at: [1, 1], facing: east}")
    if not isinstance(robot_spec, Map):
        raise r.fail(data.key_line("robot"), "robot must look like {at: [1, 1], facing: east}")
    for key in robot_spec:
        if key not in _ROBOT_KEYS:
            raise r.fail(robot_spec.key_line(key), f"unknown key '{key}' in robot "
                                                   f"(known keys: {', '.join(sorted(_ROBOT_KEYS))})")
    if "at" not in robot_spec:
        raise r.fail(robot_spec.line, "the robot needs 'at'")
    rcell, rlevel = place(robot_spec["at"], robot_spec.key_line("at"), "the robot's place")
    if Wall(rcell) in walls:
        raise r.fail(robot_spec.key_line("at"),
                     f"the robot is inside a wall at {list(robot_spec['at'])}")
    if "level" in robot_spec:
        rlevel = robot_spec["level"]
        if isinstance(rlevel, bool) or not isinstance(rlevel, int) or rlevel < 0:
            raise r.fail(robot_spec.key_line("level"), "level must be a whole number >= 0")
    try:
        facing = Heading.parse(str(robot_spec.get("facing", "east")))
    except ValueError as exc:
        raise r.fail(robot_spec.key_line("facing"), str(exc)) from None
    bag = _read_bag(robot_spec, r)
    holding = robot_spec.get("holding")
    if holding is not None:
        holding = str(holding)
        if holding not in things:
            raise r.fail(robot_spec.key_line("holding"), f"the robot holds '{holding}', which is not among the things")
        if holding in where:
            raise r.fail(robot_spec.key_line("holding"), f"'{holding}' is held, so it cannot also be {where[holding][0]} somewhere")
    kind = robot_spec.get("kind", "karel")
    if kind not in ("karel", "arm"):
        raise r.fail(robot_spec.key_line("kind"), "kind must be karel or arm")
    robot = Robot(cell=rcell, facing=facing, level=rlevel, holding=holding, bag=bag,
                  name=str(robot_spec.get("name", "Karel")), kind=kind, gripper_open=holding is None)

    # ----- stacking: resolve at/on/in into stacks and contents
    stacks: dict[Cell, list[str]] = {}
    contents: dict[str, list[str]] = {}
    given_level: dict[str, tuple[int, int]] = {}
    for tid in order:
        if tid == holding:
            continue
        if tid not in where:
            raise r.fail(thing_list.item_line(order.index(tid)) if isinstance(thing_list, Seq) else 1,
                         f"'{tid}' needs a place: at: [x, y], on: another thing, or in: a container")
    for tid in order:
        if tid not in where or where[tid][0] != "at":
            continue
        _, value, line = where[tid]
        cell, level = place(value, line, f"the place of '{tid}'")
        if cell in {wl.cell for wl in walls if wl.side is None}:
            raise r.fail(line, f"'{tid}' is inside a wall at {list(value)}")
        given_level[tid] = (level, line)
        stacks.setdefault(cell, []).append(tid)
    for cell, ids in stacks.items():
        ids.sort(key=lambda t: given_level[t][0])
        if view is View.TOP and len(ids) > 1:
            line = given_level[ids[1]][1]
            raise r.fail(line, f"'{ids[1]}' and '{ids[0]}' are both at {list(cell)}: "
                               f"use 'on: {ids[0]}' to stack one on the other")
    pending = [t for t in order if t in where and where[t][0] != "at"]
    while pending:
        progressed = False
        for tid in list(pending):
            how, value, line = where[tid]
            target = str(value)
            if target not in things:
                raise r.fail(line, f"'{tid}' is {how} '{target}', which is not among the things")
            if target == tid:
                raise r.fail(line, f"'{tid}' cannot be {how} itself")
            if how == "in":
                if target not in where and target != holding:
                    continue
                contents.setdefault(target, []).append(tid)
                pending.remove(tid)
                progressed = True
                continue
            host = next((c for c, s in stacks.items() if s and s[-1] == target), None)
            if host is None:
                if any(target in s for s in stacks.values()):
                    raise r.fail(line, f"'{tid}' is on '{target}', but something else is on '{target}' already")
                continue
            stacks[host].append(tid)
            pending.remove(tid)
            progressed = True
        if not progressed:
            tid = pending[0]
            how, value, line = where[tid]
            raise r.fail(line, f"'{tid}' is {how} '{value}', which has no place of its own (a loop, or it is held)")

    world = World(name=name, size=(w, h), robot=robot, things=things,
                  stacks={c: tuple(s) for c, s in stacks.items()},
                  contents={b: tuple(s) for b, s in contents.items()},
                  walls=frozenset(walls), view=view, words=_read_words(data, r), paint=paint)
    _check_laws(world, where, given_level, r, data)
    return world


def _read_bag(spec: Map, r: _Reader) -> dict[str, int | None]:
    bag = spec.get("bag", {})
    line = spec.key_line("bag")
    if isinstance(bag, str) and bag.lower() in ("infinite", "infinity", "unlimited"):
        return {"diamond": None}
    if isinstance(bag, int) and not isinstance(bag, bool):
        bag = {"diamond": bag}
    if not isinstance(bag, dict):
        raise r.fail(line, "bag must look like {diamond: 10} or {diamond: infinite}")
    out: dict[str, int | None] = {}
    for item, n in bag.items():
        kind = _canonical_type(item, line, r)
        if not physics.is_countable(kind):
            raise r.fail(line, f"a {kind} cannot go in the bag (only countable items like diamonds)")
        if isinstance(n, str) and n.lower() in ("infinite", "infinity", "unlimited"):
            out[kind] = None
        elif isinstance(n, int) and not isinstance(n, bool) and n >= 0:
            out[kind] = n
        else:
            raise r.fail(line, f"the bag's count of {item} must be a whole number or infinite, not {n!r}")
    return out


def _read_paint(data: Map, r: _Reader,
                place: Callable[..., tuple[Cell, int]]) -> dict[Cell, str]:
    """Painted corners, as Stanford Karel's Color lines: [{at: [2, 3], color: red}]."""
    items = data.get("paint", [])
    if not isinstance(items, list):
        raise r.fail(data.key_line("paint"), "paint must be a list like [{at: [2, 3], color: red}]")
    out: dict[Cell, str] = {}
    for i, spec in enumerate(items):
        line = items.item_line(i) if isinstance(items, Seq) else data.key_line("paint")
        if (not isinstance(spec, Map) or set(spec) != {"at", "color"}
                or not isinstance(spec["color"], str)):
            raise r.fail(line, "a painted corner must look like {at: [2, 3], color: red}")
        cell, _ = place(spec["at"], spec.key_line("at"), "a painted corner")
        if cell in out:
            raise r.fail(line, f"{list(spec['at'])} is painted twice")
        out[cell] = " ".join(spec["color"].lower().split())
    return out


def _read_words(data: Map, r: _Reader) -> dict[str, str]:
    words = data.get("words", {})
    if not isinstance(words, dict):
        raise r.fail(data.key_line("words"), "words must map a word to a type, like {box: block}")
    out = {}
    for word, kind in words.items():
        out[str(word).lower()] = _canonical_type(kind, data.key_line("words"), r)
    return out


def _check_laws(world: World, where: dict, given_level: dict, r: _Reader, data: Map) -> None:
    """Physical laws and side-view levels, reported at the line of the thing at fault."""
    def line_of(tid: str) -> int:
        if tid in where:
            return where[tid][2]
        return data.key_line("things")

    for cell, stack in world.stacks.items():
        below = None
        for tid in stack:
            t = world.things[tid]
            why = physics.support_problem(below, t)
            if why:
                raise r.fail(line_of(tid), f"'{tid}' cannot rest on '{below.id}': {why}")
            if tid in given_level and world.view is View.SIDE:
                want = given_level[tid][0]
                have = world.level_of(tid)
                if want != have:
                    shown = list(world.display(cell, want))
                    if want > have:
                        raise r.fail(line_of(tid), f"'{tid}' at {shown} would float: the stack below "
                                                   f"it reaches only y = {have}")
                    raise r.fail(line_of(tid), f"'{tid}' at {shown} overlaps '{below.id if below else '?'}'")
            below = t
        if world.view is View.SIDE and world.height_at(cell) > world.levels:
            raise r.fail(line_of(stack[-1]), f"the stack at x = {cell[0]} is higher than the world")
    for box, inside in world.contents.items():
        for i, tid in enumerate(inside):
            partial = world.replace(contents={**world.contents, box: inside[:i]})
            why = physics.contain_problem(partial, world.things[box], world.things[tid])
            if why:
                raise r.fail(line_of(tid), f"'{tid}' cannot be in '{box}': {why}")
    problems = physics.world_problems(world)
    if problems:
        raise r.fail(data.line or 1, problems[0])


def dump(world: World) -> str:
    """The world as a YAML world file (loads back to an equal world)."""

    robot: dict[str, Any] = {"at": list(world.display(world.robot.cell, world.robot.level)),
                             "facing": world.robot.facing.value}
    if world.robot.bag:
        robot["bag"] = {k: ("infinite" if v is None else v) for k, v in world.robot.bag.items()}
    if world.robot.holding:
        robot["holding"] = world.robot.holding
    if world.robot.name != "Karel":
        robot["name"] = world.robot.name
    if world.robot.kind != "karel":
        robot["kind"] = world.robot.kind
    if world.view is View.TOP and world.robot.level:
        robot["level"] = world.robot.level
    things = []
    for tid, t in world.things.items():
        entry: dict[str, Any] = {"id": tid, "type": t.type}
        if t.color:
            entry["color"] = t.color
        if t.size:
            entry["size"] = t.size
        if t.height != physics.kind(t.type).height:
            entry["height"] = t.height
        if world.is_held(tid):
            pass
        elif world.container_of(tid):
            entry["in"] = world.container_of(tid)
        elif world.below(tid):
            entry["on"] = world.below(tid)
        else:
            entry["at"] = list(world.display(world.cell_of(tid), 0))
        things.append(entry)
    out: dict[str, Any] = {"name": world.name, "view": world.view.value, "size": list(world.size),
                           "robot": robot}
    if world.walls:
        out["walls"] = [{"at": list(w.cell), **({"side": w.side.value} if w.side else {})}
                        for w in sorted(world.walls, key=Wall.sort_key)]
    if world.paint:
        out["paint"] = [{"at": list(world.display(c, 0)), "color": color}
                        for c, color in sorted(world.paint.items())]
    out["things"] = things
    if world.words:
        out["words"] = dict(world.words)
    return _flow_dump(out)


def _flow_dump(out: dict) -> str:
    """Block style at the top, one flow-style line per thing and wall: the
    way people write these files by hand."""
    import yaml

    lines = []
    for key, value in out.items():
        if key in ("things", "walls", "paint"):
            lines.append(f"{key}:")
            for item in value:
                lines.append("  - " + yaml.safe_dump(item, default_flow_style=True, sort_keys=False,
                                                     width=1000, allow_unicode=True).strip())
        else:
            lines.append(yaml.safe_dump({key: value}, default_flow_style=True, sort_keys=False,
                                        width=1000, allow_unicode=True).strip()[1:-1])
    # PyYAML quotes the key `on` (a YAML 1.1 boolean); our reader keeps keys as text.
    return "\n".join(lines).replace("'on': ", "on: ") + "\n"
