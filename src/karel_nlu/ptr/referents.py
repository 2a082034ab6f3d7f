"""Grounding descriptions in the world: which things, stacks or places an
`Entity` of the STP means, here and now.

`ground(entity, ctx)` returns a `Grounding`: the candidate referents and
how many of them the words ask for (exactly one for "the", any one for "a",
all for "every"/plurals). Relations are tested with spatial.py, with the
landmark grounded the same way (any landmark that fits will do: "the block
on the red block" is fine when only one of two red blocks has a block on
it). Superlatives, ordinals and position words pick among what is left.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from karel_nlu.errors import KarelError
from karel_nlu.ptr import spatial
from karel_nlu.ptr.memory import Memory
from karel_nlu.ptr.spatial import ROBOT, Group, Landmark, Place
from karel_nlu.stp.predicate import Entity, Relation
from karel_nlu.world.model import View, World

Referent = Landmark


class GroundingError(KarelError):
    kind = "no_referent"


class Ambiguous(KarelError):
    """The words fit more than one thing and "the" asks for one."""

    kind = "ambiguous"

    def __init__(self, entity: Entity, options: list[Referent], message: str):
        self.entity = entity
        self.options = options
        super().__init__(message)


class PronounChoice(Ambiguous):
    """'It' could be the thing last spoken of or the thing held: not worth a
    question. The interpreter takes whichever makes the simpler plan, and
    says which it took."""


@dataclass
class Context:
    world: World
    memory: Memory = field(default_factory=Memory)
    mentioned: list[str] = field(default_factory=list)  # ids named earlier in this instruction
    trajector: str | None = None  # the thing being moved, for "the nearest block"
    guesses: list[str] = field(default_factory=list)  # "By 'it', I assume you mean ..."
    choices: dict = field(default_factory=dict)  # entity -> chosen referent (after a question)
    then_it: bool = False  # the next command of the sentence acts on "it"
    dialogue: Any = None  # dialogue.DialogueState: taught names and kinds, ownership, history
    # landmarks of relations, grounded once per context, not once per candidate
    landmark_cache: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Grounding:
    entity: Entity
    options: tuple[Referent, ...]
    mode: str  # "one" (the), "any" (a), "all" (every, plurals), "count" (two)
    count: int = 1

    @property
    def single(self) -> Referent:
        return self.options[0]


def kind_of(world: World, e: Entity) -> str:
    """The entity's kind in this world: a world may say that "box" means a block."""
    return world.words.get(e.noun, e.kind) if e.noun else e.kind


def things_of(world: World, kind: str) -> list[str]:
    if kind == "thing":
        return list(world.things)
    return [t for t, th in world.things.items() if th.type == kind]


def columns(world: World) -> list[Group]:
    """Every stack of two or more things standing on the floor, as a group:
    whole columns and their lower parts ("the red and green tower" under the
    pyramid on top of it), tallest first."""
    out = []
    for _, s in sorted(world.stacks.items()):
        for n in range(len(s), 1, -1):
            out.append(Group(s[:n]))
    return out


# ----- the main entry ------------------------------------------------------------
def ground(e: Entity, ctx: Context) -> Grounding:
    """What the description means in ctx.world, with how many it asks for."""
    if e in ctx.choices:
        choice = ctx.choices[e]
        if e.pronoun in ("it", "that") and choice != ctx.memory.it:
            from karel_nlu.ptr.describe import describe

            note = f"By '{e.word or e.pronoun}', I assume you mean {describe(ctx.world, choice)}."
            if note not in ctx.guesses:
                ctx.guesses.append(note)
        return Grounding(e, (choice,), "one")
    cands = _whole(candidates(e, ctx), ctx.world)
    mode, count = _mode(e)
    _note_landmarks(e, cands, ctx)
    if not cands:
        raise GroundingError(no_referent_message(e, ctx))
    if mode == "one" and len(cands) > 1:
        raise Ambiguous(e, cands, ambiguity_message(e, cands, ctx.world))
    if mode == "count" and len(cands) < count:
        raise GroundingError(f"I see only {len(cands)} {_noun(e, len(cands))} "
                             f"{_matching(e)}, not {count}.")
    return Grounding(e, tuple(cands), mode, count)


def _note_landmarks(e: Entity, cands: list[Referent], ctx: Context) -> None:
    """The things a description leans on count as mentioned: after "the
    pyramid on the blue block", "the other blue block" is another one."""
    things = [c for c in cands if isinstance(c, str)]
    for r in e.relations:
        if r.concept in _SUPERLATIVE_RELATIONS or r.concept in ("of", "member", "part of"):
            continue
        for lm in _landmarks(r, ctx):
            if isinstance(lm, str) and any(spatial.holds(ctx.world, r.concept, t, lm) for t in things):
                if lm not in ctx.mentioned:
                    ctx.mentioned.append(lm)
    ctx.mentioned.extend(t for t in things[:1] if t not in ctx.mentioned)


def _mode(e: Entity) -> tuple[str, int]:
    if e.pronoun == "them":
        return "all", 1
    if e.det == "all":
        return "all", 1
    if e.count is not None and e.count > 1:
        return "count", e.count
    if e.det in ("a", "any"):
        return "any", 1
    if e.plural and e.det in ("the", None) and e.kind not in ("region",):
        return "all", 1
    return "one", 1


def candidates(e: Entity, ctx: Context) -> list[Referent]:
    """Everything the description fits, before "the"/"a"/"all" are applied."""
    if e in ctx.choices:  # chosen already: by the person, or for the simpler plan
        return [ctx.choices[e]]
    world = ctx.world
    if e.pronoun in ("it", "that", "them") and e.kind == "thing":
        return _pronoun(e, ctx)
    kind = kind_of(world, e)
    if e.pronoun == "one" and kind == "thing" and ctx.memory.kind:
        # "the large one" after "the small red block": a large red block
        kind = ctx.memory.kind
        if not e.colors and e.size and ctx.memory.colors:
            e = e.with_(colors=ctx.memory.colors)
    if kind == "robot":
        return [ROBOT]
    if kind == "speaker":
        raise GroundingError("I can't see you: you are not in my world.")
    if kind == "here":
        return [Place(frozenset([world.robot.cell]), "here", world.robot.level)]
    if kind in ("region", "board", "cell"):
        return _places(e, kind, ctx)
    if kind == "name":
        names = ctx.dialogue.names if ctx.dialogue is not None else {}
        tid = names.get(e.name or e.noun)
        return [tid] if tid in world.things else []
    if kind == "defined":
        return _pick(e, [g for g in _defined(e, ctx) if _relations_hold(g, e.relations, ctx)], ctx)
    if kind == "conj":
        return _conj(e, ctx)
    pool = _pool(e, kind, ctx)
    if not pool and e.colors:
        # Nothing of that colour: people call a white block grey, a cyan one
        # blue. Try the colours the knowledge base says look alike.
        similar = tuple(dict.fromkeys(c2 for c in e.colors for c2 in _similar(c)))
        if similar:
            pool = _pool(e.with_(colors=similar), kind, ctx)
    return _pick(e, pool, ctx)


def _similar(color: str) -> tuple[str, ...]:
    from karel_nlu.knowledge import knowledge

    c = knowledge().colors.get(color)
    return c.similar if c else ()


def _whole(pool: list[Referent], world: World) -> list[Referent]:
    """A tower is a whole column when one fits; its lower part only if not
    ("the red and green tower" under a pyramid)."""
    groups = [g for g in pool if isinstance(g, Group)]
    if len(groups) < 2 or len(groups) != len(pool):
        return pool
    whole = [g for g in groups if world.stack(world.cell_of(g.ids[0])) == g.ids]
    return whole or pool


def _pool(e: Entity, kind: str, ctx: Context) -> list[Referent]:
    world = ctx.world
    if kind == "group":
        return [r for r in _groups(e, ctx) if _relations_hold(r, e.relations, ctx)]
    if len(e.colors) > 1:
        # "the red and blue block": one block cannot be two colours, so
        # people mean the stack of a red and a blue block.
        pool: list[Referent] = _groups(e.with_(relations=()), ctx, member_kind=kind)
        return [r for r in pool if _relations_hold(r, e.relations, ctx)]
    else:
        pool = [t for t in things_of(world, kind) if _fits(t, e, ctx)]
        if e.plural and e.det in ("the", None) and kind != "thing":
            # "on top of the red blocks": the stack they form, too.
            pool = pool + [g for g in _member_groups(pool, world)]
    return [r for r in pool if _relations_hold(r, e.relations, ctx)]


def _pronoun(e: Entity, ctx: Context) -> list[Referent]:
    """"it", "that", "them" from the discourse memory: the last thing
    mentioned or acted on; failing that, the thing held. Across turns, when
    something else was just as near at hand, it is a guess, and Karel says so."""
    m = ctx.memory
    world = ctx.world
    if e.pronoun == "them":
        return [t for t in m.them if t in world.things]
    it = m.it if m.it in world.things else world.robot.holding
    if it is None:
        return []
    held = world.robot.holding
    if it in ctx.mentioned:
        return [it]  # spoken of earlier in this very sentence: no guess
    if held is not None and held != it:
        from karel_nlu.ptr.describe import describe

        raise PronounChoice(e, [it, held], f"By '{e.word or e.pronoun}', do you mean {describe(world, it)} "
                                           f"or {describe(world, held)}, which I am holding?")
    others = [t for t in m.last_turn if t in world.things and t != it]
    if others and it != held:
        from karel_nlu.ptr.describe import describe

        note = f"By '{e.word or e.pronoun}', I assume you mean {describe(world, it)}."
        if note not in ctx.guesses:
            ctx.guesses.append(note)
    return [it]


def _conj(e: Entity, ctx: Context) -> list[Referent]:
    out: list[Referent] = []
    for r in e.relations:
        for part in r.landmarks:
            g = ground(part, ctx)
            out.extend(g.options if g.mode != "one" else [g.single])
    return out


def _fits(tid: str, e: Entity, ctx: Context) -> bool:
    world = ctx.world
    t = world.things[tid]
    if e.colors and t.color not in e.colors:
        return False
    if e.size and not _size_fits(t.size, e.size):
        return False
    if e.held and not world.is_held(tid):
        return False
    if e.single and (world.is_held(tid) or len(world.stack(world.cell_of(tid))) != 1):
        return False
    if e.clear and (world.is_held(tid) or world.above(tid) is not None):
        return False
    if e.other and tid in ctx.mentioned:
        return False
    return True


def _size_fits(have: str | None, want: str) -> bool:
    # both canonical: world files and the lexicon map size words through knowledge/words.yaml
    return have is not None and have == want


def _groups(e: Entity, ctx: Context, member_kind: str | None = None) -> list[Referent]:
    world = ctx.world
    kinds = {member_kind} if member_kind else set()
    for r in e.relations:
        if r.concept == "of":
            for m in r.landmarks:
                if isinstance(m, Entity):
                    kinds.add(kind_of(world, m))
                    if m.colors and not e.colors:
                        e = e.with_(colors=m.colors)
    out = []
    for g in columns(world):
        types = {world.things[t].type for t in g.ids}
        if kinds - {"thing"} and not types <= kinds:
            continue
        if e.colors:
            colors = {world.things[t].color for t in g.ids}
            if colors != set(e.colors):
                continue
        if e.other and any(t in ctx.mentioned for t in g.ids):
            continue
        out.append(g)
    return out


def _defined(e: Entity, ctx: Context) -> list[Referent]:
    """Stacks that fit a kind the user defined ("a steeple is a stack of two
    green blocks and a pyramid"): the parts bottom to top, nothing else."""
    parts = ctx.dialogue.kinds.get(e.noun, []) if ctx.dialogue is not None else []
    world = ctx.world
    out = []
    for _, stack in sorted(world.stacks.items()):
        for start in range(0, len(stack) - len(parts) + 1):
            run = stack[start:start + len(parts)]
            if all(world.things[t].type == p.kind and (p.color is None or world.things[t].color == p.color)
                   for t, p in zip(run, parts)) and len(run) == len(parts):
                out.append(Group(run))
    return out


def _member_groups(ids: list[str], world: World) -> list[Group]:
    by_cell: dict = {}
    for t in ids:
        if not world.is_held(t):
            by_cell.setdefault(world.cell_of(t), []).append(t)
    out = []
    for cell, ts in by_cell.items():
        stack = world.stack(cell)
        if len(ts) >= 2:
            run = tuple(x for x in stack if x in ts)
            out.append(Group(run))
    return out


def _places(e: Entity, kind: str, ctx: Context) -> list[Referent]:
    world = ctx.world
    if e.colors or e.size:
        return []  # "the red square" is a red block, not a tile
    if e.cell is not None:
        coords = (e.cell.x, e.cell.y)
        cell, level = world.from_display(coords)
        if not world.in_bounds(cell):
            raise GroundingError(f"({e.cell.x}, {e.cell.y}) is outside the world, which is "
                                 f"{world.width} by {world.size[1]}.")
        pool: list[Referent] = [Place(frozenset([cell]), e.cell.text(), level if world.view is View.SIDE else None)]
    elif kind == "board":
        pool = spatial.region(world, "board")
    elif kind == "cell":
        pool = [Place(frozenset([c]), f"({c[0]}, {c[1]})") for c in world.cells()]
    else:
        pool = spatial.region(world, e.noun or "board", e.positions)
    plain = [r for r in e.relations if r.concept not in ("part of",)]
    out = []
    for p in pool:
        if all(_place_relation(p, r, ctx) for r in plain if r.concept not in _SUPERLATIVE_RELATIONS):
            out.append(p)
    return _pick(e.with_(positions=() if kind == "region" else e.positions), out, ctx)


def _place_relation(p: Place, r: Relation, ctx: Context) -> bool:
    """A place fits "left of the box", "near the tower": some cell of it is
    among the places that make the relation true."""
    world = ctx.world
    for lm in _landmarks(r, ctx):
        if r.concept in ("in", "on", "at", "part of"):
            if isinstance(lm, Place) and p.cells & lm.cells:
                return True
            continue
        targets = spatial.places(world, r.concept, lm, None, r.measure.count if r.measure else None)
        if any(t.cell in p.cells for t in targets):
            return True
    return False


_SUPERLATIVE_RELATIONS = ("nearest", "farthest")
# Relations that pick among the candidates rather than test each one.
_POOL_RELATIONS = _SUPERLATIVE_RELATIONS + ("near",)


def _landmarks(r: Relation, ctx: Context) -> list[Referent]:
    key = (r, tuple(ctx.mentioned))  # "the other block" depends on what was mentioned
    cached = ctx.landmark_cache.get(key)
    if cached is not None:
        return cached
    out: list[Referent] = []
    for lm in r.landmarks:
        if isinstance(lm, Entity):
            try:
                out.extend(candidates(lm, ctx))
            except GroundingError:
                continue
    ctx.landmark_cache[key] = out
    return out


def _relations_hold(ref: Referent, relations: tuple[Relation, ...], ctx: Context) -> bool:
    world = ctx.world
    x = ref if isinstance(ref, str) else (ref.ids[0] if isinstance(ref, Group) else None)
    if x is None:
        return not relations
    for r in relations:
        if r.concept in _POOL_RELATIONS or r.concept in ("of", "member", "part of") or not r.landmarks:
            continue
        lms = _landmarks(r, ctx)
        if r.concept == "between":
            ok = len(lms) >= 2 and any(spatial.between(world, x, a, b) for a in lms for b in lms if a != b)
        elif r.concept in ("from", "in") and any(isinstance(lm, Group) and x in lm.ids for lm in lms):
            ok = True  # "a blue block from the blue tower": one of its members
        elif isinstance(ref, Group) and r.concept in ("on", "above", "from"):
            ok = any(spatial.holds(world, r.concept, ref.ids[0], lm) for lm in lms)
        else:
            ok = any(spatial.holds(world, r.concept, x, lm) for lm in lms)
        if r.negated:
            ok = not ok
        if not ok:
            return False
    return True


def _near(pool: list[Referent], lms: list[Referent], ctx: Context) -> list[Referent]:
    """"Near" is graded: those within two cells if any are, else the nearest."""
    world = ctx.world
    dist = []
    for r in pool:
        ds = [spatial.distance(world, r, lm) for lm in lms if lm != r and not _overlaps(r, lm)]
        if ds:
            dist.append((min(ds), r))
    close = [r for d, r in dist if d <= 2.01]
    if close or not dist:
        return close
    best = min(d for d, _ in dist)
    return [r for d, r in dist if d <= best + 1e-9]


def _overlaps(r: Referent, lm: Referent) -> bool:
    return isinstance(r, Group) and isinstance(lm, str) and lm in r.ids


# ----- picking among candidates ----------------------------------------------------
def _pick(e: Entity, pool: list[Referent], ctx: Context) -> list[Referent]:
    world = ctx.world
    positions = list(e.positions)
    for r in e.relations:
        if not r.landmarks and r.concept in _SIDE_SUPERLATIVE:
            positions.append(r.concept)  # "the green block on the left"
    for r in e.relations:
        if r.concept == "near" and r.landmarks and pool:
            pool = _near(pool, _landmarks(r, ctx), ctx)
        elif r.concept in _DIRECTIONS and r.landmarks and pool and not e.plural and e.det != "all":
            # "the blue block left of the prism": of those on that side, the
            # one just beside it.
            lms = _landmarks(r, ctx)
            pool = _extreme(pool, lambda ref: min(spatial.distance(world, ref, lm) for lm in lms))
        elif r.concept == "above" and r.landmarks and len(pool) > 1 and all(isinstance(x, (str, Group))
                                                                             for x in pool):
            lms = _landmarks(r, ctx)
            direct = [ref for ref in pool if any(spatial.holds(world, "on", _bottom(ref), lm) for lm in lms)]
            pool = direct or pool
    for r in e.relations:
        if r.concept in _SUPERLATIVE_RELATIONS and pool:
            lms = _landmarks(r, ctx)
            if not lms:
                return []
            sign = 1 if r.concept == "nearest" else -1
            pool = _extreme(pool, lambda ref: sign * min(spatial.distance(world, ref, lm) for lm in lms))
    if e.superlative and pool:
        pool = _superlative(e.superlative, pool, ctx)
    if positions and pool and e.kind not in ("region",) and len(pool) > 1:
        for p in positions:
            sup = _SIDE_SUPERLATIVE.get(p)
            if sup:
                pool = _superlative(sup, pool, ctx)
    if e.ordinal is not None and pool:
        ordered = sorted(pool, key=lambda ref: _reading_order(world, ref))
        i = e.ordinal - 1 if e.ordinal > 0 else len(ordered) + e.ordinal
        pool = [ordered[i]] if 0 <= i < len(ordered) else []
    return pool


_DIRECTIONS = ("left", "right", "front", "back", "north", "south", "east", "west")


def _bottom(ref: Referent) -> str:
    return ref.ids[0] if isinstance(ref, Group) else ref  # type: ignore[return-value]


_SIDE_SUPERLATIVE = {"left": "leftmost", "right": "rightmost", "back": "backmost", "front": "frontmost",
                     "east": "rightmost", "west": "leftmost", "north": "frontmost", "south": "backmost",
                     "top": "top", "bottom": "bottom"}



def _extreme(pool: list[Referent], key) -> list[Referent]:
    scores = [(key(r), i) for i, r in enumerate(pool)]
    best = min(s for s, _ in scores)
    return [pool[i] for s, i in scores if abs(s - best) < 1e-9]


def _superlative(name: str, pool: list[Referent], ctx: Context) -> list[Referent]:
    world = ctx.world

    def pt(r):
        return spatial.point(world, r)

    if name in ("leftmost", "rightmost"):
        sign = 1 if name == "leftmost" else -1
        return _extreme(pool, lambda r: sign * pt(r)[0])
    if name in ("frontmost", "backmost"):
        sign = -1 if name == "frontmost" else 1  # the front is north, away from the viewer
        return _extreme(pool, lambda r: sign * pt(r)[1])
    if name in ("top", "bottom"):
        # "the top one": the upper of things stacked, else the one furthest north
        sign = -1 if name == "top" else 1
        pool = _extreme(pool, lambda r: sign * _level(world, r))
        return _extreme(pool, lambda r: sign * pt(r)[1]) if world.view is not View.SIDE else pool
    if name in ("topmost", "bottommost"):
        sign = -1 if name == "topmost" else 1
        return _extreme(pool, lambda r: sign * _level(world, r))
    if name in ("nearest", "farthest"):
        sign = 1 if name == "nearest" else -1
        # "the nearest block": nearest to the thing being moved, if one is;
        # else (and between equals) nearest to the robot, to "you".
        t = ctx.trajector if ctx.trajector in world.things and not world.is_held(ctx.trajector or "") else None
        if t is not None:
            pool = _extreme([r for r in pool if r != t], lambda r: sign * spatial.distance(world, r, t))
        return _extreme(pool, lambda r: sign * spatial.distance(world, r, ROBOT))
    if name in ("biggest", "smallest"):
        sign = -1 if name == "biggest" else 1
        return _extreme(pool, lambda r: sign * _bulk(world, r))
    return pool


def _level(world: World, r: Referent) -> int:
    if isinstance(r, str):
        return world.level_of(r)
    if isinstance(r, Group):
        return world.level_of(r.ids[-1])
    return 0


_SIZE_RANK = {"small": 1, "medium": 2, "large": 3}  # the canonical sizes of knowledge/words.yaml


def _bulk(world: World, r: Referent) -> float:
    if isinstance(r, str):
        t = world.things[r]
        return _SIZE_RANK.get(t.size or "medium", 2) * t.height
    if isinstance(r, Group):
        return len(r.ids)
    return 0


def _reading_order(world: World, r: Referent) -> tuple:
    """"The second block": counted from the left, then from the top."""
    x, y = spatial.point(world, r)
    return (x, -y)


# ----- words for messages ------------------------------------------------------------
def _noun(e: Entity, n: int) -> str:
    head = e.noun or e.kind
    return head if n == 1 else head + ("es" if head.endswith(("s", "x")) else "s")


def _matching(e: Entity) -> str:
    words = []
    if e.colors:
        words.append(" and ".join(e.colors))
    return ("that are " + words[0]) if words else "here"


def no_referent_message(e: Entity, ctx: Context) -> str:
    if e.pronoun in ("it", "that"):
        return f"I don't know what '{e.word or e.pronoun}' means here: nothing has been mentioned yet."
    if e.pronoun == "them":
        return "I don't know what 'them' means here: no group of things has been mentioned yet."
    desc = e.with_(det=None, count=None).text(det=False)
    if e.other:
        return f"I see no other {desc.replace('other ', '')}."
    return f"I see no {desc}."


def ambiguity_message(e: Entity, options: list[Referent], world: World) -> str:
    from karel_nlu.ptr.describe import distinguish

    names = distinguish(world, options)
    phrase = e.with_(det=None).text(det=False)
    listed = ", ".join(names[:-1]) + " or " + names[-1] if len(names) > 1 else names[0]
    return f"Which {phrase} do you mean: {listed}?"
