"""What each atomic verb asks of the world: a predicate (already grounded
in the sentence's words) becomes a `Goal` over thing ids.

The action schemas named in knowledge/verbs.yaml (`atomic:`) are defined
here: take, keep, place, drop, travel, turn, release, grasp, create, align,
collect. Destinations come from spatial.py; descriptions from referents.py.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from karel_nlu.errors import KarelError
from karel_nlu.ptr import spatial
from karel_nlu.ptr.goals import (
    Created,
    Facing,
    Goal,
    Grasped,
    Holding,
    InBag,
    Placed,
    Released,
    RobotAt,
)
from karel_nlu.ptr.referents import Context, Grounding, GroundingError, ground, kind_of
from karel_nlu.ptr.spatial import ROBOT, Place, Target
from karel_nlu.stp.lexicon import Lexicon
from karel_nlu.stp.predicate import Entity, Predicate
from karel_nlu.world import physics
from karel_nlu.world.model import Heading, View, World


class Impossible(GroundingError):
    """What was asked breaks a law of the world or makes no sense in it."""

    kind = "impossible"


class Incomplete(Impossible):
    """The sentence leaves out something needed: "put the ball" (where?)."""

    kind = "incomplete"


@dataclass
class Intent:
    goal: Goal
    schema: str
    mover: str | None = None  # the thing to be moved, if one
    mentions: list[str] = field(default_factory=list)
    kind: str | None = None  # the kind of thing named last
    colors: tuple[str, ...] | None = None  # and its colours
    nothing_to_do: str | None = None  # "I am already holding the red block."


def schema_of(p: Predicate, lex: Lexicon) -> str:
    if p.verb == "fragment":
        return "fragment"
    if len(p.base) > 1:
        return "keep" if "hold" in p.base else lex.atomic.get(p.base[-1], "place")
    return lex.atomic.get(p.base[0] if p.base else p.verb, "place")


def build(p: Predicate, ctx: Context, lex: Lexicon) -> Intent:
    """The goal of one predicate in the context's world."""
    schema = schema_of(p, lex)
    obj = p.object
    if obj is not None and kind_of(ctx.world, obj) == "robot":
        obj = None  # "move yourself to the box", "align the claw to the ball"
        if schema in ("place", "keep", "drop", "take"):
            schema = "travel"
    if obj is None and schema in ("place", "drop") and p.goal is not None:
        schema = "travel"
    handler = _SCHEMAS.get(schema)
    if handler is None:
        raise Impossible(f"I don't know how to {p.verb}.")
    return handler(p, obj, ctx)


# ----- objects ---------------------------------------------------------------------
def _object(obj: Entity | None, ctx: Context, verb: str) -> Grounding:
    if obj is None:
        raise Incomplete(f"What should I {verb}?")
    g = ground(obj, ctx)
    things = [r for r in g.options if isinstance(r, str)]
    if not things:
        kinds = {type(r).__name__ for r in g.options}
        if "Group" in kinds:
            raise Impossible("I can only move one thing at a time, not a whole stack.")
        raise Impossible(f"I can't {verb} a place.")
    return Grounding(g.entity, tuple(things), g.mode, g.count)


def _bag_item(obj: Entity | None, ctx: Context) -> str | None:
    """'a diamond', 'the diamond', 'two diamonds': from the bag, when Karel
    carries such items and the words describe no thing in particular."""
    if obj is None or obj.pronoun or obj.relations or obj.colors or obj.held or obj.other:
        return None
    kind = kind_of(ctx.world, obj)
    if not physics.is_countable(kind):
        return None
    n = ctx.world.robot.count(kind)
    return kind if n is None or n > 0 else None


def _remember(intent: Intent, g: Grounding | None, e: Entity | None) -> Intent:
    if g is not None:
        intent.mentions.extend(r for r in g.options if isinstance(r, str))
    if e is not None and e.kind not in ("thing", "robot", "region", "cell", "board", "group", "conj"):
        intent.kind = e.kind
        intent.colors = e.colors
    return intent


# ----- destinations ----------------------------------------------------------------
def targets(goal: Predicate | Entity | None, mover: str | None, ctx: Context, travel: bool = False) -> list[Target]:
    """Every place the goal allows, the likeliest first."""
    world = ctx.world
    if goal is None:
        return []
    if isinstance(goal, Entity):
        return _to_entity(goal, mover, ctx, travel)
    if goal.verb == "to":
        return targets(goal.goal, mover, ctx, travel)
    concept = goal.verb
    n = goal.measure.count if goal.measure else None
    if goal.goal is None:
        return _direction(concept, mover, ctx, n, travel)
    if concept == "between":
        g = ground(goal.goal, ctx) if isinstance(goal.goal, Entity) else None
        opts = [r for r in (g.options if g else ())]
        if len(opts) != 2:
            raise Impossible("'between' needs two things.")
        return spatial.between_places(world, opts[0], opts[1])
    if isinstance(goal.goal, Predicate):
        return targets(goal.goal, mover, ctx, travel)
    if concept in ("above", "below") and n and world.view is View.TOP:
        # "one square above the pyramid" on a map: north of it.
        concept = "north" if concept == "above" else "south"
    lm_g = ground(goal.goal, ctx)
    if isinstance(goal.goal, Entity) and goal.goal.kind not in ("robot",):
        ctx.mentioned.extend(r for r in lm_g.options if isinstance(r, str))
    out: list[Target] = []
    for lm in lm_g.options:
        if isinstance(lm, str) and lm == mover:
            continue
        if isinstance(lm, Place) and lm.name == "the board" and concept in _DIRECTION_CONCEPTS:
            return _direction(concept, mover, ctx, n, travel)  # "three squares right of the board"
        if mover and concept in ("on", "above", "to") and _same_column(world, lm, mover):
            if len(lm_g.options) == 1:
                _own_column(world, lm, mover, concept)
            continue  # on top of its own stack is where it is
        if concept in ("below",):
            raise Impossible(f"I can't put something under {_name(world, lm)}: it would have to be lifted.")
        if concept == "in" and isinstance(lm, str) and not physics.is_container(world.things[lm]):
            raise Impossible(f"{_name(world, lm).capitalize()} cannot hold things inside it.")
        if concept in ("nearest", "farthest"):
            concept = "next to"
        out.extend(spatial.places(world, concept, lm, mover, n))
    return out


def _to_entity(e: Entity, mover: str | None, ctx: Context, travel: bool) -> list[Target]:
    world = ctx.world
    g = ground(e, ctx)
    out: list[Target] = []
    for lm in g.options:
        if isinstance(lm, Place):
            out.extend(spatial.places(world, "at", lm, mover))
        elif lm is ROBOT:
            out.extend(spatial.places(world, "next to" if not travel else "at", lm, mover) or
                       spatial.places(world, "at", lm, mover))
        elif isinstance(lm, str) and physics.is_container(world.things[lm]) and not travel:
            out.extend(spatial.places(world, "in", lm, mover))
        elif not travel and _supports(world, lm, mover):
            # "place it to the blue block": onto it, where it can hold things
            out.extend(spatial.places(world, "on", lm, mover))
        elif travel and world.view is View.TOP:
            out.extend(spatial.places(world, "at", lm, mover))  # Karel stands where the thing is
        else:
            out.extend(spatial.places(world, "next to", lm, mover))
    return out


_DIRECTION_CONCEPTS = ("left", "right", "front", "back", "north", "south", "east", "west")


def _same_column(world: World, lm, mover: str) -> bool:
    if isinstance(lm, (Place, type(ROBOT))) or world.is_held(mover):
        return False
    return spatial.cell_of(world, lm) == world.cell_of(mover) and mover in world.stack(world.cell_of(mover))


class AlreadyTrue(Impossible):
    kind = "already"


def _own_column(world: World, lm, mover: str, concept: str) -> None:
    """Why a thing cannot go on top of the stack it stands in: it is there
    already, or the landmark stands on it."""
    top = spatial.members(world, lm)[-1]
    if world.below(mover) == top or (concept == "above" and world.level_of(mover) > world.level_of(top)):
        raise AlreadyTrue(f"{_name(world, mover).capitalize()} is already on {_name(world, top)}.")
    raise Impossible(f"I can't put {_name(world, mover)} on {_name(world, top)}: "
                     f"{_name(world, top)} is on top of it.")


def _supports(world: World, lm, mover: str | None) -> bool:
    top = spatial.members(world, lm)[-1] if spatial.members(world, lm) else None
    if top is None or mover is None:
        return False
    return physics.support_problem(world.things[top], world.things[mover]) is None


def _direction(concept: str, mover: str | None, ctx: Context, n: int | None, travel: bool) -> list[Target]:
    world = ctx.world
    if concept in ("up", "down") and (n or travel):
        # "two squares up": north on a map, as the picture shows it; in a
        # side view, north is up anyway.
        concept = "north" if concept == "up" else "south"
    if concept == "down":
        c = world.robot.cell if travel or mover is None or world.is_held(mover) else world.cell_of(mover)
        return [Target(c, spatial.surface(world, c), spatial.surface(world, c))]
    if concept == "up" and not travel:
        raise Impossible("Up where? Things cannot float.")
    origin = world.robot.cell if travel or mover is None or world.is_held(mover) else world.cell_of(mover)
    if concept in ("front", "back") and travel:
        # Karel's own forward is where it faces; things go forward as the
        # viewer sees them (north in a top view), like "in front of".
        step = world.robot.facing.delta if concept == "front" else world.robot.facing.opposite.delta
        if world.view is View.SIDE:
            step = (step[0], step[1])
    else:
        step = spatial.direction_delta(world, concept)
    if step is None:
        raise Impossible(f"I don't know which way '{concept}' is here.")
    k = n or 1
    if world.view is View.SIDE and travel:
        # Karel flies in the side view's plane: (x, level)
        x, level = world.robot.cell[0] + step[0] * k, world.robot.level + step[1] * k
        if not (1 <= x <= world.width and 0 <= level < world.levels):
            raise Impossible("That would take me off the edge of the world.")
        there = world.display((x, 1), level)
        return [Target((x, 1), world.display(world.robot.cell, world.robot.level), there, level=level)]
    cell = (origin[0] + step[0] * k, origin[1] + step[1] * k)
    if not world.in_bounds(cell):
        raise Impossible("That would take it off the edge of the world.")
    ref = world.display(origin, world.level_of(mover) if mover and not world.is_held(mover) else 0)
    return [Target(cell, ref, spatial.surface(world, cell))]


def _name(world: World, lm) -> str:
    from karel_nlu.ptr.describe import describe

    return describe(world, lm)


# ----- the schemas -----------------------------------------------------------------
def _take(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    if p.goal is not None and not (isinstance(p.goal, Predicate) and p.goal.verb == "up"):
        return _place(p, obj, ctx)
    g = _object(obj, ctx, "pick up")
    world = ctx.world
    countable = [physics.is_countable(world.things[t].type) for t in g.options]
    if g.mode == "all" or g.mode == "count":
        if not all(countable):
            if len(g.options) == 1:
                g = Grounding(g.entity, g.options, "one")
            else:
                raise Impossible("I can only hold one thing at a time.")
        else:
            picks = g.options
            if g.mode == "count":
                return _remember(Intent(Goal(tuple(tuple(InBag(t) for t in combo)
                                                   for combo in _combos(picks, g.count)), ordered=False),
                                        "take"), g, obj)
            return _remember(Intent(Goal((tuple(InBag(t) for t in picks),), ordered=False), "take"), g, obj)
    options = []
    for t in g.options:
        lit = InBag(t) if physics.is_countable(world.things[t].type) else Holding(t)
        options.append((lit,))
    intent = Intent(Goal(tuple(options)), "take")
    if len(g.options) == 1 and world.is_held(g.options[0]):
        intent.nothing_to_do = f"I am already holding {_name(world, g.options[0])}."
    return _remember(intent, g, obj)


def _combos(items, k):
    import itertools

    return list(itertools.combinations(items, k))[:50]


def _place(p: Predicate, obj: Entity | None, ctx: Context, keep: bool = False) -> Intent:
    item = _bag_item(obj, ctx)
    verb = p.word or p.verb
    if p.goal is None:
        if ctx.then_it and obj is not None:
            # "Move the red block and place it on the blue one": the first
            # command only takes the block; the second says where it goes.
            return _take(Predicate("lift", object=obj, base=("lift",)), obj, ctx)
        raise Incomplete(f"Where should I {verb.split(' ')[0]} {obj.text() if obj else 'it'}?")
    if item is not None:
        return _create(p, obj, ctx, item)
    g = _object(obj, ctx, verb.split(" ")[0])
    ctx.mentioned.extend(g.options)
    movers = list(g.options)
    if g.mode == "all":
        conj = []
        for t in movers:
            ts = targets(p.goal, t, ctx)
            if not ts:
                raise Impossible(_no_place(p))
            conj.append(Placed(t, ts[0], keep))
        return _remember(Intent(Goal((tuple(conj),)), "place"), g, obj)
    options = []
    for t in movers:
        ctx.trajector = t
        for tg in targets(p.goal, t, ctx):
            options.append((Placed(t, tg, keep),))
    if not options:
        raise Impossible(_no_place(p))
    intent = Intent(Goal(tuple(options)), "place", mover=movers[0] if len(movers) == 1 else None)
    return _remember(intent, g, obj)


def _no_place(p: Predicate) -> str:
    goal = p.goal
    while isinstance(goal, Predicate) and goal.verb == "to" and isinstance(goal.goal, Predicate):
        goal = goal.goal
    if isinstance(goal, Predicate):
        where = f"{goal.word or goal.verb} {goal.goal.text() if isinstance(goal.goal, Entity) else ''}".strip()
        return f"I see no place {where} where it could go."
    return "I see no place where it could go."


def _keep(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    if p.goal is None:
        return _take(p, obj, ctx)
    return _place(p, obj, ctx, keep=True)


def _drop(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    world = ctx.world
    held = world.robot.holding
    if p.goal is not None and not (isinstance(p.goal, Predicate) and p.goal.verb == "down"):
        return _place(p, obj, ctx)
    if obj is None:
        if held is None:
            raise Impossible("I am not holding anything.")
        return Intent(Goal(((Released(),),)), "drop", mentions=[held])
    item = _bag_item(obj, ctx)
    if item is not None and (held is None or world.things[held].type != item):
        here = world.robot.cell
        t = Target(here, spatial.surface(world, here), spatial.surface(world, here))
        return Intent(Goal(((Created(item, t),),)), "create")
    if held is not None and _describes(obj, held, ctx):
        # "drop the cube": the one in the gripper, whatever other cubes there are.
        return _remember(Intent(Goal(((Released(),),)), "drop", mover=held),
                         Grounding(obj, (held,), "one"), obj)
    g = ground(obj, ctx)
    if held is not None and held in g.options:
        return _remember(Intent(Goal(((Released(),),)), "drop", mover=held), Grounding(g.entity, (held,), "one"), obj)
    if held is None:
        raise Impossible(f"I am not holding {obj.text()}.")
    raise Impossible(f"I am holding {_name(world, held)}, not {obj.text()}.")


def _describes(e: Entity, tid: str, ctx: Context) -> bool:
    from karel_nlu.ptr.referents import candidates

    try:
        return tid in candidates(e.with_(det="a"), ctx)
    except KarelError:
        return False


def _travel(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    world = ctx.world
    ts = targets(p.goal, None, ctx, travel=True)
    if not ts:
        raise Impossible(_no_place(p) if p.goal is not None else "Where should I go?")
    options = []
    for t in ts:
        level = None
        if world.view is View.SIDE:
            level = t.level if t.level is not None else world.height_at(t.cell)
        options.append((RobotAt(t.cell, level, t),))
    return Intent(Goal(tuple(options)), "travel")


def _turn(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    world = ctx.world
    goal = p.goal
    if obj is not None and goal is None:
        goal = Predicate("to", goal=obj)
    if goal is None:
        if p.word.endswith("around"):
            return Intent(Goal(((Facing(turns=2),),)), "turn")
        raise Impossible("Which way should I turn?")
    while isinstance(goal, Predicate) and goal.verb == "to" and isinstance(goal.goal, Predicate):
        goal = goal.goal
    if isinstance(goal, Predicate) and goal.goal is None:
        rel = {"left": -1, "right": 1, "back": 2}.get(goal.verb)
        if rel is not None:
            return Intent(Goal(((Facing(turns=rel),),)), "turn")
        compass = {"north": Heading.NORTH, "south": Heading.SOUTH, "east": Heading.EAST, "west": Heading.WEST}
        if goal.verb in compass:
            return Intent(Goal(((Facing(compass[goal.verb]),),)), "turn")
        raise Impossible(f"I can't turn {goal.verb}.")
    target = goal.goal if isinstance(goal, Predicate) else goal
    if not isinstance(target, Entity):
        raise Impossible("Which way should I turn?")
    g = ground(target, ctx)
    lm = g.options[0]
    tx, ty = spatial.cell_of(world, lm)
    rx, ry = world.robot.cell
    dx, dy = tx - rx, ty - ry
    if (dx, dy) == (0, 0):
        raise Impossible("I am right there already.")
    if abs(dx) >= abs(dy) or world.view is View.SIDE:
        heading = Heading.EAST if dx > 0 else Heading.WEST
    else:
        heading = Heading.NORTH if dy > 0 else Heading.SOUTH
    return _remember(Intent(Goal(((Facing(heading),),)), "turn"), g, target)


def _release(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    if ctx.world.robot.holding is None:
        raise Impossible("My gripper is open already: I am not holding anything.")
    return Intent(Goal(((Released(),),)), "release")


def _grasp(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    if obj is not None:
        return _take(p, obj, ctx)
    return Intent(Goal(((Grasped(),),)), "grasp")


def _create(p: Predicate, obj: Entity | None, ctx: Context, item: str | None = None) -> Intent:
    world = ctx.world
    item = item or _bag_item(obj, ctx)
    if item is None:
        kind = kind_of(world, obj) if obj else "diamond"
        if physics.is_countable(kind):
            raise Impossible(f"My bag has no {physics.plural(kind)} left.")
        raise Impossible("I can only make things appear from my bag, like diamonds.")
    ts = targets(p.goal, None, ctx)
    if not ts:
        raise Impossible(_no_place(p))
    n = obj.count if obj and obj.count else 1
    have = world.robot.count(item)
    if have is not None and have < n:
        raise Impossible(f"I have only {have} {physics.plural(item) if have != 1 else item} in my bag.")
    if n == 1:
        return Intent(Goal(tuple((Created(item, t),) for t in ts)), "create")
    # Several: one at each of the nearest places, stacked when there are too few.
    chosen = [ts[i % len(ts)] for i in range(n)]
    return Intent(Goal((tuple(Created(item, t) for t in chosen),)), "create")


def _align(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    world = ctx.world
    goal = p.goal
    while isinstance(goal, Predicate) and goal.goal is not None and not isinstance(goal.goal, Entity):
        goal = goal.goal
    lm_e = goal.goal if isinstance(goal, Predicate) else goal
    if not isinstance(lm_e, Entity):
        raise Impossible("What should I line up with?")
    g = ground(lm_e, ctx)
    lm = g.options[0]
    c = spatial.cell_of(world, lm)
    level = world.height_at(c) if world.view is View.SIDE else None
    t = Target(c, spatial.top_display(world, lm), world.display(c, level or 0))
    return _remember(Intent(Goal(((RobotAt(c, level, t),),)), "align"), g, lm_e)


def _collect(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    if obj is None:
        raise Impossible("What should I collect?")
    obj = obj.with_(det="all") if obj.det != "all" and obj.count is None else obj
    if p.goal is not None:
        return _place(p, obj, ctx)
    return _take(Predicate("lift", object=obj, base=("lift",)), obj, ctx)


def _build(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    """Build a kind the user defined: its parts, bottom to top, on one spot."""
    world = ctx.world
    kinds = ctx.dialogue.kinds if ctx.dialogue is not None else {}
    if obj is None or obj.kind != "defined" or obj.noun not in kinds:
        what = obj.text() if obj is not None else "that"
        raise Impossible(f"I don't know how to build {what}: tell me what it is made of first, "
                         f"like 'a steeple is a stack of two green blocks and a pyramid'.")
    if obj.relations:
        raise Impossible(f"A {obj.noun} to be built is not anywhere yet: say where to build it.")
    parts = kinds[obj.noun]
    used: set[str] = set()
    chosen = []
    for part in parts:
        fits = [t for t, th in world.things.items() if th.type == part.kind and t not in used
                and (part.color is None or th.color == part.color) and physics.pick_problem(th) is None]
        if not fits:
            desc = f"{part.color + ' ' if part.color else ''}{part.kind}"
            raise Impossible(f"I can't build a {obj.noun}: I have no {desc} left for it.")
        fits.sort(key=lambda t: (world.above(t) is not None, spatial.distance(world, t, ROBOT), t))
        chosen.append(fits[0])
        used.add(fits[0])
    if p.goal is not None:
        places = targets(p.goal, None, ctx)
    else:
        r = world.robot.cell
        free = [c for c in world.cells() if not world.stack(c) and not world.is_wall(c)]
        free.sort(key=lambda c: (abs(c[0] - r[0]) + abs(c[1] - r[1]), c))
        places = [Target(c, spatial.surface(world, c), spatial.surface(world, c)) for c in free[:1]]
    if not places:
        raise Impossible(f"I see no free place to build a {obj.noun}.")
    base = places[0]
    conj = tuple(Placed(t, Target(base.cell, base.reference, base.exact)) for t in chosen)
    intent = Intent(Goal((conj,)), "build")
    intent.mentions.extend(chosen)
    return intent


def _fragment(p: Predicate, obj: Entity | None, ctx: Context) -> Intent:
    raise Incomplete(f"What should I do with {obj.text() if obj else 'that'}?")


_SCHEMAS = {"fragment": _fragment, "build": _build, "take": _take, "keep": _keep, "place": _place, "drop": _drop, "travel": _travel, "turn": _turn,
            "release": _release, "grasp": _grasp, "create": _create, "align": _align, "collect": _collect}

