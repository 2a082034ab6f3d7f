"""Questions and statements, answered from the world (SHRDLU's questions).

A question is a predicate with `question` set (stp/semantics.py); this
module grounds its descriptions exactly as instructions are grounded and
reads the answer off the world: where things are, what stands where, how
many there are, yes or no with the evidence, what the physical laws allow.
A statement ("the diamond is on the blue tower") is checked the same way:
that is what `expect:` lines of scripts are.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from karel_nlu.errors import KarelError
from karel_nlu.ptr import spatial
from karel_nlu.ptr.describe import describe, distinguish
from karel_nlu.ptr.referents import Context, GroundingError, candidates, ground, kind_of
from karel_nlu.ptr.spatial import ROBOT, Group, Place
from karel_nlu.stp.predicate import Entity, Predicate, Relation
from karel_nlu.world import physics
from karel_nlu.world.model import Thing, World


@dataclass
class Answer:
    kind: str  # yes / no / count / things / place / text
    value: Any
    message: str
    things: list[str] = field(default_factory=list)

    def to_json(self) -> dict:
        return {"kind": self.kind, "value": self.value, "things": self.things}


class Unanswerable(KarelError):
    kind = "unanswerable"


def _relation(goal) -> Relation | None:
    """The goal of a question predicate back as a relation."""
    if not isinstance(goal, Predicate):
        return None
    if goal.verb == "to" and isinstance(goal.goal, Predicate):
        return _relation(goal.goal)
    lms = ()
    if isinstance(goal.goal, Entity):
        lms = goal.goal.relations[0].landmarks if goal.goal.kind == "conj" else (goal.goal,)
    return Relation(goal.verb, lms, goal.measure, word=goal.word)


def _with_relation(e: Entity, goal, negated: bool = False) -> Entity:
    r = _relation(goal)
    if r is None:
        return e
    if negated:
        r = Relation(r.concept, r.landmarks, r.measure, negated=True, word=r.word)
    return e.with_(relations=e.relations + (r,))


def _list(world: World, ids: list) -> str:
    """"the blue pyramid and the blue block": each named as briefly as tells
    it from the others listed, with its place only when words cannot."""
    if len(ids) == 1:
        names = [describe(world, ids[0])]  # one thing: the words that pick it out in the world
    else:
        names = [describe(world, i, among=ids) for i in ids]
        if len(set(names)) < len(names):
            names = distinguish(world, ids)
    if not names:
        return "nothing"
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _cap(s: str) -> str:
    return s[:1].upper() + s[1:]


def place_of(world: World, ref) -> tuple[str, tuple[int, int]]:
    """"on the green table, at (7, 1)": what it rests on, and where."""
    if ref is ROBOT:
        r = world.robot
        x, y = world.display(r.cell, r.level)
        return f"at ({x}, {y}), facing {r.facing.value}", (x, y)
    if isinstance(ref, Group):
        ref = ref.ids[0]
    if isinstance(ref, Place):
        x, y = world.display(spatial.cell_of(world, ref), ref.level or 0)
        return f"at ({x}, {y})", (x, y)
    if world.is_held(ref):
        x, y = world.display(world.robot.cell, world.robot.level)
        return "in my gripper", (x, y)
    x, y = world.display(world.cell_of(ref), world.level_of(ref))
    box = world.container_of(ref)
    if box:
        return f"in {describe(world, box)}, at ({x}, {y})", (x, y)
    below = world.below(ref)
    if below:
        return f"on {describe(world, below)}, at ({x}, {y})", (x, y)
    floor = "the board" if world.robot.kind == "arm" else "the floor"
    return f"on {floor}, at ({x}, {y})", (x, y)


def answer(p: Predicate, ctx: Context) -> Answer:
    handler = _HANDLERS.get(p.question or "")
    if handler is None:
        raise Unanswerable("I don't know how to answer that.")
    return handler(p, ctx)


def _where(p: Predicate, ctx: Context) -> Answer:
    g = ground(p.object, ctx)
    if g.mode != "one":
        parts = [f"{describe(ctx.world, r)} is {place_of(ctx.world, r)[0]}" for r in g.options[:8]]
        return Answer("place", [place_of(ctx.world, r)[1] for r in g.options[:8]], _cap("; ".join(parts)) + ".",
                      [r for r in g.options if isinstance(r, str)])
    text, xy = place_of(ctx.world, g.single)
    things = [g.single] if isinstance(g.single, str) else []
    return Answer("place", list(xy), _cap(text) + ".", things)


def _matching(e: Entity, ctx: Context) -> list:
    try:
        return candidates(e if e.det == "all" else e.with_(det="a"), ctx)
    except GroundingError:
        return []


def _what(p: Predicate, ctx: Context) -> Answer:
    world = ctx.world
    if p.verb == "hold":
        held = world.robot.holding
        if held is None:
            return Answer("things", [], "Nothing.", [])
        return Answer("things", [held], _cap(describe(world, held)) + ".", [held])
    # The landmark must be one thing; what stands in the relation to it is the answer.
    r = _relation(p.goal)
    if r is not None:
        for lm in r.landmarks:
            if isinstance(lm, Entity):
                ground(lm, ctx)  # raises when it matches nothing or is ambiguous
    everything = Entity("thing", "", det="all", plural=True)
    found = [x for x in _matching(_with_relation(everything, p.goal), ctx) if isinstance(x, str)]
    if not found:
        return Answer("things", [], "Nothing.", [])
    return Answer("things", found, _cap(_list(world, found)) + ".", found)


def _color(p: Predicate, ctx: Context) -> Answer:
    g = ground(p.object, ctx)
    world = ctx.world
    refs = [r for r in g.options if isinstance(r, str)]
    if not refs:
        raise Unanswerable("That has no colour.")
    colors = sorted({world.things[r].color or "no colour" for r in refs})
    if len(refs) == 1:
        return Answer("text", colors[0], f"It is {colors[0]}.", refs)
    return Answer("text", colors, f"They are {' and '.join(colors)}.", refs)


def _count(p: Predicate, ctx: Context) -> Answer:
    world = ctx.world
    obj = p.object
    if p.verb == "have" and p.subject is not None and kind_of(world, p.subject) == "robot":
        kind = kind_of(world, obj)
        if physics.is_countable(kind):
            n = world.robot.count(kind)
            held = 1 if world.robot.holding and world.things[world.robot.holding].type == kind else 0
            if n is None:
                return Answer("count", "infinite", f"I have an endless supply of {physics.plural(kind)}.", [])
            total = n + held
            noun = kind if total == 1 else physics.plural(kind)
            return Answer("count", total, f"I have {total} {noun}.", [])
        held = world.robot.holding
        ids = [held] if held and held in _matching(obj.with_(det="a"), ctx) else []
        return Answer("count", len(ids), f"I am holding {len(ids)}.", ids)
    e = _with_relation(obj.with_(det="a", count=None), p.goal, p.negated)
    found = [x for x in _matching(e, ctx) if isinstance(x, str)]
    noun = obj.with_(det=None, count=None, relations=(), plural=len(found) != 1).text(det=False)
    if not found:
        return Answer("count", 0, f"None: there are no {obj.with_(det=None, plural=True, relations=()).text(det=False)}.", [])
    verb = "is" if len(found) == 1 else "are"
    return Answer("count", len(found), f"There {verb} {_number(len(found))} {noun}: {_list(world, found)}.", found)


def _number(n: int) -> str:
    words = ["no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"]
    return words[n] if n < len(words) else str(n)


def _yes_no(p: Predicate, ctx: Context) -> Answer:
    world = ctx.world
    if p.verb in ("hold", "have") and p.subject is not None and kind_of(world, p.subject) == "robot":
        held = world.robot.holding
        fits = held is not None and held in _matching(p.object, ctx)
        if p.verb == "have" and physics.is_countable(kind_of(world, p.object)):
            n = world.robot.count(kind_of(world, p.object))
            if n is None or n > 0:
                return Answer("yes", True, "Yes.", [])
        if fits:
            return Answer("yes", True, f"Yes, I am holding {describe(world, held)}.", [held])
        if held is None:
            return Answer("no", False, "No, I am not holding anything.", [])
        return Answer("no", False, f"No, I am holding {describe(world, held)}.", [held])
    g = ground(p.object, ctx) if p.object.det in ("the", None) and not p.object.plural else None
    e = _with_relation(p.object, p.goal, p.negated)
    if g is not None:
        x = g.single
        ok = x in _matching(e, ctx)
        if ok:
            return Answer("yes", True, "Yes.", [x] if isinstance(x, str) else [])
        text, _ = place_of(world, x)
        return Answer("no", False, f"No, it is {text}.", [x] if isinstance(x, str) else [])
    found = [x for x in _matching(e, ctx) if isinstance(x, str)]
    if found:
        return Answer("yes", True, f"Yes, {_list(world, found)}.", found)
    return Answer("no", False, "No.", [])


def _exists(p: Predicate, ctx: Context) -> Answer:
    world = ctx.world
    found = [x for x in _matching(p.object, ctx) if isinstance(x, (str, Group))]
    ids = [x for x in found if isinstance(x, str)] or [t for g in found if isinstance(g, Group) for t in g.ids]
    if found:
        named = _list(world, [x for x in found if isinstance(x, str)]) if ids and all(
            isinstance(x, str) for x in found) else ", ".join(describe(world, g) for g in found[:4])
        return Answer("yes", True, f"Yes, {named}.", ids)
    return Answer("no", False, "No.", [])


def _can(p: Predicate, ctx: Context) -> Answer:
    world = ctx.world
    below, above = kind_of(world, p.subject), kind_of(world, p.object)
    for k in (below, above):
        if k not in _types():
            raise Unanswerable(f"I only know about kinds of things, like blocks and pyramids, not '{k}'.")
    why = physics.support_problem(Thing("a", below), Thing("b", above))
    if why:
        return Answer("no", False, f"No: {why}.", [])
    return Answer("yes", True, f"Yes: a {above} can rest on a {below}.", [])


def _types():
    from karel_nlu.knowledge import knowledge

    return knowledge().types


def _which(p: Predicate, ctx: Context) -> Answer:
    world = ctx.world
    e = _with_relation(p.object.with_(det="a"), p.goal, p.negated)
    found = [x for x in _matching(e, ctx) if isinstance(x, str)]
    if not found:
        return Answer("things", [], "None.", [])
    out = []
    for x in found:
        # the words that pick it out in the whole world, as SHRDLU answered:
        # "the large green one, which supports the red pyramid"
        words = describe(world, x)
        above = world.above(x)
        if above:
            words += f", which supports {describe(world, above)}"
        out.append(words)
    return Answer("things", found, _cap("; ".join(out)) + ".", found)


def _what_is(p: Predicate, ctx: Context) -> Answer:
    g = ground(p.object, ctx)
    world = ctx.world
    x = g.single
    if isinstance(x, str):
        text, _ = place_of(world, x)
        return Answer("things", [x], f"It is {describe(world, x)}, {text}.", [x])
    return Answer("text", describe(world, x), _cap(describe(world, x)) + ".", [])


def check(p: Predicate, ctx: Context) -> tuple[bool, str]:
    """Is a statement true of the world? With what was found, for a message."""
    world = ctx.world
    if p.verb == "have" and p.subject is not None and kind_of(world, p.subject) == "robot":
        a = _count(Predicate("have", subject=p.subject, object=p.object, question="count"), ctx)
        want = p.object.count if p.object.count is not None else None
        if want is None:
            ok = a.value == "infinite" or a.value > 0
        else:
            ok = a.value == want
        return ok, a.message
    if p.verb == "hold":
        a = _yes_no(Predicate("hold", subject=p.subject, object=p.object, question="yes-no"), ctx)
        ok = a.kind == "yes"
        return (not ok if p.negated else ok), a.message
    if p.verb == "exist":
        want = p.object.count
        found = [x for x in _matching(p.object.with_(count=None), ctx)]
        ok = len(found) == want if want is not None else bool(found)
        names = _list(world, [x for x in found if isinstance(x, str)])
        return ok, f"I see {len(found)}: {names}." if found else "I see none."
    if p.verb == "be":
        e = p.object
        rel_e = _with_relation(e.with_(count=None), p.goal, p.negated)
        if e.det == "all" or e.plural:
            every = _matching(e.with_(count=None), ctx)
            fit = set(_matching(rel_e, ctx))
            ok = bool(every) and all(x in fit for x in every)
            if e.count is not None:
                ok = len(fit) == e.count
            return ok, f"{len(fit)} of {len(every)} fit."
        if kind_of(world, e) == "robot":
            text, _ = place_of(world, ROBOT)
            r = _relation(p.goal)
            ok = _robot_at(world, r, ctx)
            return (not ok if p.negated else ok), f"I am {text}."
        g = ground(e, ctx) if e.det in ("the", None) else None
        if g is not None:
            ok = g.single in _matching(rel_e, ctx)
            text, _ = place_of(world, g.single)
            return ok, f"{_cap(describe(world, g.single))} is {text}."
        found = _matching(rel_e, ctx)
        return bool(found), f"I see {len(found)}."
    raise Unanswerable("I can't check that kind of statement.")


def _robot_at(world: World, r: Relation | None, ctx: Context) -> bool:
    if r is None:
        return False
    for lm in r.landmarks:
        if isinstance(lm, Entity):
            for ref in _matching(lm, ctx):
                if isinstance(ref, Place):
                    cell = world.robot.cell
                    if cell in ref.cells and (ref.level is None or ref.level == world.robot.level):
                        return True
                elif isinstance(ref, str) and r.concept in ("at", "on", "above"):
                    if world.cell_of(ref) == world.robot.cell:
                        return True
    return False


# ----- the past and the people ---------------------------------------------------------
_TAKE_VERBS = ("lift", "hold", "take", "collect")


def _events(ctx: Context):
    """(outcome, step) pairs of everything done so far, most recent first."""
    history = ctx.dialogue.history if ctx.dialogue is not None else []
    for out in reversed(history):
        for d in reversed(out.done):
            for step in reversed(d.plan.steps):
                yield out, step


def _what_did(p: Predicate, ctx: Context) -> Answer:
    history = ctx.dialogue.history if ctx.dialogue is not None else []
    if not history:
        return Answer("text", None, "I haven't done anything yet.", [])
    last = history[-1]
    ids = [m for d in last.done for s in d.plan.steps for m in s.moved]
    said = last.conversion.text.strip() if last.conversion else ""
    return Answer("text", said, f"{last.message} (You said: '{said}'.)", ids)


def _past_match(p: Predicate, step) -> bool:
    if p.verb in _TAKE_VERBS:
        return step.kind == "take"
    return step.kind in ("take", "place", "travel", "release")


def _last_event(p: Predicate, ctx: Context):
    """The most recent step that did what the question asks about (took,
    moved) to a thing the question describes, with the instruction it was
    part of and the things it touched; None if nothing like it happened."""
    wanted = {x for x in _matching(p.object.with_(det="a"), ctx) if isinstance(x, str)}
    for out, step in _events(ctx):
        hit = [m for m in step.moved if m in wanted]
        if hit and _past_match(p, step):
            said = out.conversion.text.strip() if out.conversion else ""
            return step, said, hit
    return None


_PAST = {"lift": "picked up", "hold": "held", "put": "put down", "drop": "dropped", "move": "moved"}


def _did(p: Predicate, ctx: Context) -> Answer:
    found = _last_event(p, ctx)
    if found:
        step, said, hit = found
        return Answer("yes", True, f"Yes: I {step.text} when you said '{said}'.", hit)
    return Answer("no", False, f"No, I have not {_PAST.get(p.verb, p.verb + 'd')} {p.object.text()}.", [])


def _why(p: Predicate, ctx: Context) -> Answer:
    found = _last_event(p, ctx)
    if found:
        step, said, hit = found
        if ctx.dialogue is not None:
            ctx.dialogue.last_why = (step, said, 0)  # for a following "why?"
        if step.reason:
            return Answer("text", step.reason, _cap(step.reason) + ".", hit)
        return Answer("text", said, f"Because you asked me to: '{said}'.", hit)
    verb = _PAST.get(p.verb, p.verb + "d")
    return Answer("no", False, f"I haven't {verb} {p.object.text()}, so there is no reason to give.", [])


def _when(p: Predicate, ctx: Context) -> Answer:
    found = _last_event(p, ctx)
    if found:
        _, said, hit = found
        return Answer("text", said, f"When you said '{said}'.", hit)
    return Answer("no", False, f"I have not {_PAST.get(p.verb, p.verb + 'd')} {p.object.text()}.", [])


def _why_again(p: Predicate, ctx: Context) -> Answer:
    """SHRDLU's "Why?" after "To clear the red block ...": the instruction
    that the step served, and, asked again, that it was asked for."""
    d = ctx.dialogue
    last = getattr(d, "last_why", None) if d is not None else None
    if last is None:
        return Answer("text", None, "Why what? Ask me why I did something, like 'why did you move the "
                                    "green block?'.", [])
    step, said, level = last
    if level == 0 and step.reason:
        d.last_why = (step, said, 1)
        return Answer("text", said, f"Because you asked me to: '{said}'.", list(step.moved))
    return Answer("text", said, "Because you asked me to. That is all the reason I have.", [])


def _own(p: Predicate, ctx: Context) -> Answer:
    owner = "speaker" if p.subject is None or p.subject.kind == "speaker" else "robot"
    owned = ctx.dialogue.ownership.of(owner) if ctx.dialogue is not None else set()
    found = [x for x in _matching(p.object.with_(det="a"), ctx) if isinstance(x, str) and x in owned]
    if found:
        return Answer("yes", True, f"Yes, {_list(ctx.world, found)}.", found)
    if not owned:
        return Answer("no", False, "No: you haven't told me that anything is yours.", [])
    return Answer("no", False, "No.", [])


def _own_claim(p: Predicate, ctx: Context) -> Answer:
    """"The blue pyramid is mine": not a fact the world can check, so it is
    remembered, not acted on."""
    g = ground(p.object, ctx)
    ids = [x for x in g.options if isinstance(x, str)]
    owner = p.subject.kind if p.subject is not None else "speaker"
    if ctx.dialogue is None:
        return Answer("text", None, "I can't remember that here.", ids)
    ctx.dialogue.ownership.give(owner, ids)
    whose = "yours" if owner == "speaker" else "mine"
    return Answer("text", whose, f"I'll remember that {_list(ctx.world, ids)} {'is' if len(ids) == 1 else 'are'} {whose}.",
                  ids)


_HANDLERS = {"what-did": _what_did, "did": _did, "why": _why, "why-again": _why_again, "when": _when, "own": _own, "own-claim": _own_claim,
             "where": _where, "what": _what, "color": _color, "count": _count, "yes-no": _yes_no,
             "exists": _exists, "can": _can, "which": _which, "what-is": _what_is}

