"""One instruction, end to end: STP readings -> groundings -> goals ->
plans -> the new world, with the trace of the paper's Figure 4.

Every reading is tried in the world. Readings whose descriptions match
nothing, that break a physical law or that cannot be planned are dropped;
the rest are ranked: fewest repairs (corrections, skips), then readings
that do something over those that find nothing to do, then the shortest
plan. A description that fits several things under "the" becomes a
clarifying question, unless questions are off (scripts, benchmarks), where
the option with the simplest plan is taken.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from karel_nlu.errors import KarelError
from karel_nlu.ptr import planner, schemas
from karel_nlu.ptr.goals import Created, Placed, RobotAt
from karel_nlu.ptr.memory import Memory
from karel_nlu.ptr.planner import NoPlan, Plan
from karel_nlu.ptr.referents import Ambiguous, Context, GroundingError, PronounChoice
from karel_nlu.stp.convert import Conversion, Reading, convert
from karel_nlu.stp.lexicon import Lexicon, lexicon
from karel_nlu.stp.predicate import Predicate, infer
from karel_nlu.world.actions import ActionError
from karel_nlu.world.model import World


@dataclass(frozen=True)
class TraceEvent:
    stage: str  # stp / ptr / plan
    message: str
    data: Any = None


@dataclass
class Done:
    """One predicate carried out."""

    predicate: Predicate
    plan: Plan
    intent: schemas.Intent
    world_before: World
    world_after: World
    reference: tuple[int, int] | None = None
    exact: tuple[int, int] | None = None
    displacement: tuple[int, int] | None = None


@dataclass
class Outcome:
    status: str  # done / clarify / error / answer
    message: str
    world: World
    memory: Memory
    conversion: Conversion | None = None
    reading: Reading | None = None
    done: list[Done] = field(default_factory=list)
    trace: list[TraceEvent] = field(default_factory=list)
    error: KarelError | None = None
    question: Ambiguous | None = None
    guesses: list[str] = field(default_factory=list)
    answer: Any = None  # answers.Answer, for a question

    @property
    def actions(self):
        return [a for d in self.done for a in d.plan.actions]

    @property
    def predicates(self) -> list[Predicate]:
        return [d.predicate for d in self.done]


@dataclass
class _Attempt:
    reading: Reading
    done: list[Done] = field(default_factory=list)
    world: World | None = None
    memory: Memory | None = None
    error: KarelError | None = None
    guesses: list[str] = field(default_factory=list)

    @property
    def length(self) -> int:
        return sum(len(d.plan) for d in self.done)

    @property
    def steps(self) -> int:
        """How many things had to be moved: fewer is the simpler plan."""
        return sum(len(d.plan.steps) for d in self.done)

    @property
    def idle(self) -> bool:
        """Nothing changed: a reading that asks for what already is, is unlikely."""
        return bool(self.done) and self.world == self.done[0].world_before


def _try(reading: Reading, world: World, memory: Memory, lex: Lexicon, ask: bool,
         choices: dict, dialogue=None) -> _Attempt:
    att = _Attempt(reading)
    w, mem = world, memory
    mentioned: list[str] = []  # things named so far in this instruction ("the other block")
    preds = reading.predicates
    for k, pred in enumerate(preds):
        p = infer(pred)
        then_it = k + 1 < len(preds) and _acts_on_it(preds[k + 1])
        ctx = Context(w, mem, mentioned=mentioned, choices=choices, then_it=then_it, dialogue=dialogue)
        try:
            intent = schemas.build(p, ctx, lex)
            plan = planner.plan(w, intent.goal)
        except Ambiguous as exc:
            if (not ask or isinstance(exc, PronounChoice)) and exc.options:
                # No questions: take the option whose plan is simplest,
                # trying the whole reading again from the start for each.
                best = _best_choice(reading, exc, world, memory, lex, choices, dialogue)
                if best is not None:
                    return best
            att.error = exc
            return att
        except (GroundingError, NoPlan, ActionError, KarelError) as exc:
            att.error = exc
            return att
        d = Done(p, plan, intent, w, plan.world)
        _destination(d)
        att.done.append(d)
        mentions = list(dict.fromkeys(intent.mentions + [m for s in plan.steps for m in s.moved]))
        moved_last = [m for s in plan.steps for m in s.moved]
        w = plan.world
        # Landmarks are remembered too ("put it on the cyan block. now pick it
        # up": which one?), the object last, so that "it" is the object.
        mem = mem.mention([m for m in ctx.mentioned if m in w.things and m not in intent.mentions])
        mem = mem.mention([m for m in intent.mentions if m in w.things], intent.kind, intent.colors)
        if moved_last and moved_last[-1] in w.things:
            mem = mem.mention([moved_last[-1]])
        for tid in mentions:
            if tid not in w.things:
                mem = mem.forget(tid)
        att.guesses.extend(ctx.guesses)
    att.world, att.memory = w, mem.turn(mentioned + [m for d in att.done for m in d.intent.mentions])
    return att


def _acts_on_it(p: Predicate) -> bool:
    o = p.object
    return o is not None and o.pronoun in ("it", "that") and o.kind == "thing"


def _best_choice(reading: Reading, exc: Ambiguous, world: World, memory: Memory, lex: Lexicon,
                 choices: dict, dialogue=None) -> _Attempt | None:
    best = None

    def free(o) -> bool:
        return isinstance(o, str) and world.above(o) is None and not world.is_held(o)

    # Things free to take (nothing on top) make simpler plans than covered
    # ones: only when none of them works are the covered ones tried.
    options = list(exc.options)
    for group in ([o for o in options if free(o)], [o for o in options if not free(o)]):
        for option in group[:24]:
            att = _try(reading, world, memory, lex, False, {**choices, exc.entity: option}, dialogue)
            if att.error is None and (best is None or _simplicity(att) < _simplicity(best)):
                best = att
    return best


def _simplicity(att: _Attempt) -> tuple:
    indirect = sum(1 for d in att.done for lit in d.plan.option
                   if getattr(getattr(lit, "target", None), "indirect", False))
    return (att.idle, indirect, att.steps, att.length)


def _destination(d: Done) -> None:
    """Figure 4's reference point, exact destination and displacement, from
    the first literal of the plan's option that puts something (or the
    robot) somewhere."""
    for lit in d.plan.option:
        target = getattr(lit, "target", None)
        if isinstance(lit, (Placed, Created, RobotAt)) and target is not None:
            d.reference, d.exact = target.reference, target.exact
            w = d.world_before
            start = w.display(w.robot.cell, w.robot.level)
            d.displacement = (d.exact[0] - start[0], d.exact[1] - start[1])
            return


def _rank(att: _Attempt) -> tuple:
    return (att.reading.cost, *_simplicity(att))


_ERROR_ORDER = {"ambiguous": 0, "impossible": 1, "already": 1, "no_plan": 2, "action": 3, "no_referent": 4,
                "incomplete": 5}


def execute(text: str | Conversion, world: World, memory: Memory | None = None, *, ask: bool = True,
            choices: dict | None = None, lex: Lexicon | None = None, dialogue=None) -> Outcome:
    """Understand and carry out one line. The given world is never changed:
    the outcome carries the new one (all or nothing)."""
    lex = lex or lexicon()
    memory = memory or Memory()
    conv = text if isinstance(text, Conversion) else convert(text, lex)
    trace = [TraceEvent("stp", f"Sentence sent to STP: {conv.text.strip()}")]
    if conv.error:
        return Outcome("error", conv.error.message, world, memory, conv, trace=trace, error=conv.error)
    if conv.readings and any(p.question for p in conv.readings[0].predicates):
        return _ask(conv, world, memory, lex, trace, choices or {}, ask, dialogue)
    attempts = []
    for r in conv.readings:  # cheapest first: a dearer reading never beats a cheaper success
        if any(a.error is None and a.reading.cost < r.cost for a in attempts):
            break
        attempts.append(_try(r, world, memory, lex, ask, choices or {}, dialogue))
    good = [a for a in attempts if a.error is None]
    if good:
        best = min(good, key=_rank)
        # A cheaper reading that only failed for want of a choice asks first.
        cheaper = [a for a in attempts if a.error is not None and isinstance(a.error, Ambiguous)
                   and a.reading.cost < best.reading.cost]
        if ask and cheaper:
            return _clarify(conv, cheaper[0], world, memory, trace)
        return _success(conv, best, world, trace, lex)
    failed = sorted(attempts, key=lambda a: (a.reading.cost, _ERROR_ORDER.get(a.error.kind, 9)))
    first = failed[0]
    if ask and isinstance(first.error, Ambiguous):
        return _clarify(conv, first, world, memory, trace)
    trace.extend(_reading_trace(first.reading, lex))
    message = first.error.message + _repairs(first.reading)
    return Outcome("error", message, world, memory, conv, first.reading, trace=trace, error=first.error)


def _ask(conv: Conversion, world: World, memory: Memory, lex: Lexicon, trace: list, choices: dict,
         ask: bool, dialogue=None) -> Outcome:
    """A question or a statement: answered from the world, which stays as it is."""
    from karel_nlu.ptr import answers

    first: KarelError | None = None
    for r in conv.readings:
        if len(r.predicates) != 1 or not r.predicates[0].question:
            continue
        p = r.predicates[0]
        ctx = Context(world, memory, choices=choices, dialogue=dialogue)
        try:
            if p.question == "claim":
                ok, why = answers.check(p, ctx)
                a = answers.Answer("yes" if ok else "no", ok, ("Yes, that's right. " if ok else "No. ") + why)
            else:
                a = answers.answer(p, ctx)
        except PronounChoice as exc:
            # 'it' in a question: the thing last spoken of, said aloud
            return _ask(conv, world, memory, lex, trace, {**choices, exc.entity: exc.options[0]}, ask, dialogue)
        except Ambiguous as exc:
            if ask:
                return Outcome("clarify", exc.message, world, memory, conv, r, trace=trace, error=exc, question=exc)
            first = first or exc
            continue
        except KarelError as exc:
            first = first or exc
            continue
        trace.extend(_reading_trace(r, lex))
        mem = memory.mention(a.things[:1] if len(a.things) == 1 else a.things).turn(a.things)
        return Outcome("answer", a.message + _repairs(r), world, mem, conv, r, trace=trace, answer=a, guesses=ctx.guesses)
    err = first or KarelError("I don't know how to answer that.")
    return Outcome("error", err.message, world, memory, conv, conv.best, trace=trace, error=err)


def _clarify(conv: Conversion, att: _Attempt, world: World, memory: Memory, trace: list) -> Outcome:
    exc: Ambiguous = att.error  # type: ignore[assignment]
    return Outcome("clarify", exc.message, world, memory, conv, att.reading, trace=trace, error=exc,
                   question=exc)


def _repairs(reading: Reading) -> str:
    """What was corrected or left out to read the sentence: always said, in
    the answer itself, so that it shows with the explanations off too."""
    notes = [f"I read '{t}' as '{r}'" for t, r in reading.corrections]
    if reading.skipped:
        notes.append("I left out " + " and ".join(f"'{w}'" for w in reading.skipped))
    return f" ({'; '.join(notes)}.)" if notes else ""


def _success(conv: Conversion, att: _Attempt, world: World, trace: list, lex: Lexicon) -> Outcome:
    trace.extend(_reading_trace(att.reading, lex))
    for d in att.done:
        trace.extend(_done_trace(d))
    nothing = [d.intent.nothing_to_do for d in att.done if d.intent.nothing_to_do and not d.plan.steps]
    message = (nothing[0] if nothing and len(att.done) == 1 else _summary(att)) + _repairs(att.reading)
    return Outcome("done", message, att.world, att.memory, conv, att.reading, att.done, trace,
                   guesses=att.guesses)


def _reading_trace(reading: Reading, lex: Lexicon) -> list[TraceEvent]:
    out = []
    for typed, read in reading.corrections:
        out.append(TraceEvent("stp", f"I read '{typed}' as '{read}'.", {"typed": typed, "read_as": read}))
    for s in reading.skipped:
        out.append(TraceEvent("stp", f"I left out the word '{s}' to make sense of the sentence.", {"skipped": s}))
    for p in reading.predicates:
        if p.question:
            kind = "a statement to check" if p.question == "claim" else f"a question ({p.question})"
            out.append(TraceEvent("stp", f"This is {kind}."))
        elif p.is_atomic:
            out.append(TraceEvent("stp", f"{p.verb} is an atomic verb"))
        else:
            out.append(TraceEvent("stp", f"{p.word or p.verb} is not atomic: {' + '.join(p.base)}"))
        out.append(TraceEvent("stp", f"The predicate output is: {p.text(inferred=False)}", p))
    return out


def _done_trace(d: Done) -> list[TraceEvent]:
    out = [TraceEvent("ptr", f"Sentence sent to PTR: {d.predicate.text()}", d.predicate)]
    if d.reference is not None:
        out.append(TraceEvent("ptr", f"The destination reference is at: [{d.reference[0]}, {d.reference[1]}]",
                              d.reference))
        out.append(TraceEvent("ptr", f"The exact destination is at: [{d.exact[0]}, {d.exact[1]}]", d.exact))
        out.append(TraceEvent("ptr", f"The displacement required is: ({d.displacement[0]}, {d.displacement[1]})",
                              d.displacement))
    acts = d.plan.actions
    out.append(TraceEvent("plan", f"Plan ({len(acts)} step{'s' if len(acts) != 1 else ''}): {compress(acts)}",
                          [str(a) for a in acts]))
    for s in d.plan.steps:
        if s.reason:
            out.append(TraceEvent("plan", f"  {s.text}, {s.reason}", s.text))
    return out


def compress(actions) -> str:
    """"move, move, move" -> "move x3": plans read better in runs."""
    if not actions:
        return "nothing to do"
    out, prev, n = [], None, 0
    for a in map(str, actions):
        if a == prev:
            n += 1
            continue
        if prev is not None:
            out.append(prev if n == 1 else f"{prev} x{n}")
        prev, n = a, 1
    out.append(prev if n == 1 else f"{prev} x{n}")
    return ", ".join(out)


def _summary(att: _Attempt) -> str:
    steps = [st for d in att.done for st in d.plan.steps if st.text]
    return narrate(steps) if steps else "Done: nothing needed doing."


def narrate(steps) -> str:
    """The plan in sentences: a take and a put of the same thing become a
    move, and what was done for a subgoal says why first:
    "To clear the red block so that I could pick it up, I moved the yellow
    pyramid to (1, 2). Then I took the red block and put it on the white block."
    """
    merged: list[tuple[str, str | None]] = []
    i = 0
    steps = list(steps)
    while i < len(steps):
        a = steps[i]
        b = steps[i + 1] if i + 1 < len(steps) else None
        if (b is not None and a.kind == "take" and b.kind == "place" and a.moved == b.moved and a.reason == b.reason
                and a.reason):
            where = b.text.split(" down ", 1)[-1] if " down at " in b.text else b.text.split(" ", 1)[-1]
            merged.append((f"moved {a.text.split(' ', 1)[1]} to {where.replace('at ', '', 1)}", a.reason))
            i += 2
            continue
        text = a.text
        prev = steps[i - 1] if i > 0 else None
        if (prev is not None and a.kind == "place" and prev.kind == "take" and prev.moved == a.moved
                and prev.reason == a.reason and not a.reason):
            name = prev.text.split(" ", 1)[1]
            if text.startswith(f"put {name} "):
                text = "put it " + text[len(f"put {name} "):]  # "took the red block and put it on ..."
        merged.append((text, a.reason))
        i += 1
    sentences: list[str] = []
    plain: list[str] = []
    for text, reason in merged:
        if reason:
            if plain:
                sentences.append(" and ".join(plain))
                plain = []
            sentences.append(f"{reason[0].upper()}{reason[1:]}, I {text}")
        else:
            plain.append(text)
    if plain:
        sentences.append(("Then I " if sentences else "I ") + ", then ".join(plain)
                         if len(plain) > 2 else ("Then I " if sentences else "I ") + " and ".join(plain))
    out = []
    for k, s in enumerate(sentences):
        if k and not s.startswith(("Then", "To", "So")) and s[:1].islower():
            s = "Then I " + s
        elif not s.startswith(("I ", "Then", "To")) and s[:1].islower():
            s = "I " + s
        out.append(s.rstrip(".") + ".")
    return " ".join(out)
