"""One conversation with Karel: the world, its history (undo/redo), the
discourse memory and a pending clarifying question. The REPL, scripted
instruction files, dialogue replay and the benchmarks all go through
`Session.handle`, so they behave alike."""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field

from karel_nlu import dialogue as dlg
from karel_nlu.errors import KarelError
from karel_nlu.ptr.interpret import Outcome, execute
from karel_nlu.ptr.memory import Memory
from karel_nlu.ptr.referents import Ambiguous, Context, candidates
from karel_nlu.stp.convert import Conversion, Reading, convert
from karel_nlu.stp.predicate import Entity, Predicate
from karel_nlu.world.model import World

OUTSIDE = ("I am Karel, a robot in this grid world: I can move around, pick things up, put them "
           "down and answer questions about what is here. Try: put the diamond on the blue tower.")


@dataclass
class Pending:
    """A question Karel asked and the instruction waiting for its answer."""

    text: str
    question: Ambiguous
    choices: dict = field(default_factory=dict)
    asked: str = ""


@dataclass
class Response:
    status: str  # done / answer / clarify / error
    message: str
    outcome: Outcome | None = None
    world_changed: bool = False


CORRECTION = re.compile(r"^\s*(?:no|nope|not that(?: one)?|wrong one|i meant|i mean)\s*[,.;:!]*\s+(?:i meant\s+|i mean\s+)?(.+?)\s*[.!]?\s*$",
                        re.I)


class Session:
    def __init__(self, world: World, *, ask: bool = True, taught: dlg.Taught | None = None,
                 learn: bool = True):
        self.initial = world
        self.world = world
        self.memory = Memory()
        self.ask = ask
        self.undo_stack: list[tuple[World, Memory]] = []
        self.redo_stack: list[tuple[World, Memory]] = []
        self.pending: Pending | None = None
        self.history: list[Outcome] = []
        self.learn = learn  # save taught words to the user knowledge file
        if taught is None:
            try:
                taught = dlg.Taught.load() if learn else dlg.Taught()
            except KarelError:
                taught = dlg.Taught()  # a broken user file must not stop Karel; `karel` reports it
        self.dialogue = dlg.DialogueState(taught=taught, history=self.history, world_name=world.name)
        self.lex = taught.lexicon(world_name=world.name)

    def _relearn(self) -> None:
        self.lex = self.dialogue.taught.lexicon(world_name=self.world.name)
        if self.learn:
            self.dialogue.taught.save()

    # ----- history -----------------------------------------------------------
    def _commit(self, outcome: Outcome) -> None:
        self.undo_stack.append((self.world, self.memory))
        self.redo_stack.clear()
        self.world, self.memory = outcome.world, outcome.memory
        self.history.append(outcome)

    def undo(self) -> str:
        if not self.undo_stack:
            return "There is nothing to undo."
        self.redo_stack.append((self.world, self.memory))
        self.world, self.memory = self.undo_stack.pop()
        return "Undone: the world is as it was before the last instruction."

    def redo(self) -> str:
        if not self.redo_stack:
            return "There is nothing to redo."
        self.undo_stack.append((self.world, self.memory))
        self.world, self.memory = self.redo_stack.pop()
        return "Redone."

    def reset(self, world: World | None = None) -> None:
        if world is not None:
            self.initial = world
        self.undo_stack.append((self.world, self.memory))
        self.world, self.memory = self.initial, Memory()
        self.pending = None
        self.dialogue.world_name = self.world.name
        self.lex = self.dialogue.taught.lexicon(world_name=self.world.name)

    # ----- one line ------------------------------------------------------------
    def handle(self, line: str) -> Response:
        if self.pending is not None:
            answered = self._answer(line)
            if answered is not None:
                return answered
        special = self._special(line)
        if special is not None:
            return special
        return self._respond(self._execute(line), line)

    def _execute(self, text, choices: dict | None = None) -> Outcome:
        return execute(text, self.world, self.memory, ask=self.ask, choices=choices, lex=self.lex,
                       dialogue=self.dialogue)

    # ----- what a conversation adds: teaching, undo, corrections -------------------------
    def _special(self, line: str) -> Response | None:
        if dlg.UNDO.match(line):
            return Response("done", self.undo(), None, True)
        m = dlg.SYNONYM.match(line)
        if m and not convert(line, self.lex).readings:
            return self._teach_synonym(m.group(1).lower().strip(), m.group(2).lower().strip())
        m = dlg.KIND.match(line)
        if m:
            return self._teach_kind(m.group(1).lower(), m.group(3))
        m = dlg.NAME.match(line)
        if m and all(s.cat == "N" and s.value.kind == "name" for s in self.lex.lookup(m.group(2).lower())):
            return self._teach_name(m.group(1), m.group(2).lower())  # a new name, or a name given again
        m = CORRECTION.match(line)
        if m and self.history:
            return self._correct(m.group(1))
        return None

    def _fits_world(self, e: Entity) -> bool:
        try:
            return bool(candidates(e.with_(det="a"), Context(self.world, self.memory, dialogue=self.dialogue)))
        except KarelError:
            return False

    def _teach_synonym(self, word: str, known: str) -> Response:
        if word == known:
            return Response("error", "A word that means itself teaches me nothing.")
        if not self.lex.lookup(known):
            return Response("error", f"I don't know '{known}' either, so I can't learn '{word}' from it.")
        self.dialogue.taught.synonyms[word] = known
        self._relearn()  # a new lexicon: the built-in one is never changed
        return Response("done", f"I understand: '{word}' means '{known}'.")

    def _teach_name(self, description: str, name: str) -> Response:
        conv = convert(description if description.split()[0] in ("the", "a", "that", "this", "it")
                       else f"the {description}", self.lex)
        desc = next((_fragment(r) for r in conv.readings if _fragment(r) is not None), None)
        if desc is None:
            return Response("error", f"I don't understand which thing '{description}' is.")
        from karel_nlu.ptr.referents import ground

        try:
            g = ground(desc, Context(self.world, self.memory, dialogue=self.dialogue))
        except Ambiguous as exc:
            return Response("error", exc.message + " Please name one thing at a time.")
        except KarelError as exc:
            return Response("error", exc.message)
        if g.mode != "one" or not isinstance(g.single, str):
            return Response("error", "I can only give a name to one thing.")
        from karel_nlu.ptr.describe import describe

        self.dialogue.taught.names.setdefault(self.world.name, {})[name] = g.single
        self._relearn()
        self.memory = self.memory.mention([g.single])
        return Response("done", f"OK: I will call {describe(self.world, g.single)} '{name}'.")

    def _teach_kind(self, kind: str, parts_text: str) -> Response:
        parts: list[dlg.Part] = []
        for n, words in dlg.parse_parts(parts_text):
            conv = convert(f"the {words}", self.lex)
            desc = next((_fragment(r) for r in conv.readings if _fragment(r) is not None), None)
            from karel_nlu.knowledge import knowledge

            if desc is None or desc.kind not in knowledge().types:
                return Response("error", f"I don't know what '{words}' is, so I can't learn '{kind}'.")
            color = desc.colors[0] if desc.colors else None
            parts.extend(dlg.Part(desc.kind, color) for _ in range(n))
        if len(parts) < 2:
            return Response("error", f"A {kind} needs at least two parts.")
        from karel_nlu.world import physics
        from karel_nlu.world.model import Thing

        for below, above in itertools.pairwise(parts):
            why = physics.support_problem(Thing("a", below.kind), Thing("b", above.kind))
            if why:
                return Response("error", f"That can't be built: {why}.")
        self.dialogue.taught.kinds[kind] = parts
        self._relearn()
        listed = ", ".join(f"a {p.color + ' ' if p.color else ''}{p.kind}" for p in parts)
        return Response("done", f"I understand: a {kind} is a stack of, from the bottom up: {listed}.")

    def _correct(self, text: str) -> Response:
        """"No, the blue one": do the last instruction again, with this
        description in place of the one it corrects."""
        last = self.history[-1]
        conv = convert(text if text.split()[0] in ("the", "a", "that", "this") else f"the {text}", self.lex)
        new = next((_fragment(r) for r in conv.readings if _fragment(r) is not None), None)
        if new is None or last.reading is None:
            return Response("error", "I don't understand what you want me to change.")
        old = _correctable(last.reading.predicates, new, self._fits_world)
        if old is None:
            return Response("error", "I don't know which part of the last instruction that corrects.")
        merged = _merge(old, new)
        reading = Reading(tuple(_replace_entity(p, old, merged) for p in last.reading.predicates),
                          last.reading.cost)
        self.undo()
        self.history.pop()
        out = self._execute(Conversion(f"{last.conversion.text} ({text})", last.conversion.words, (reading,)))
        if out.status != "done":
            self.redo()
            self.history.append(last)
        return self._respond(out, text)

    def _respond(self, out: Outcome, line: str, choices: dict | None = None) -> Response:
        if out.status == "clarify" and out.question is not None:
            asked = out.message
            if self.pending is not None and self.pending.asked == asked:
                asked = _numbered(out.question, self.world)
                out.message = asked
            self.pending = Pending(line, out.question, dict(choices or {}), asked)
            return Response("clarify", out.message, out)
        self.pending = None
        if out.status == "error" and _outside(out):
            out.message = f"{_outside_reason(out)} {OUTSIDE}"
        changed = out.status == "done" and out.world is not self.world
        if out.status == "done":
            self._commit(out)
        elif out.status == "answer":
            self.memory = out.memory
        msg = out.message
        if out.guesses:
            msg = " ".join(out.guesses) + " " + msg
        return Response(out.status, msg, out, changed)

    # ----- answers to a clarifying question ---------------------------------------
    def _answer(self, line: str) -> Response | None:
        """The reply to "Which box do you mean: ...?": "the red one", "red",
        "the first", "2"; or a new instruction, which drops the question."""
        p = self.pending
        assert p is not None
        options = list(p.question.options)
        choice = _pick_by_number(line, len(options), self.lex)
        if choice is None:
            choice = self._pick_by_words(line, options, p.question.entity)
        if choice is None:
            conv = convert(line, self.lex)
            if conv.error is None and any(_is_command(r) for r in conv.readings):
                self.pending = None
                return None  # a new instruction
            asked = _numbered(p.question, self.world)
            if asked == p.asked:
                asked = "I still can't tell which you mean. Please answer with a number: " + asked.split(": ", 1)[-1]
            p.asked = asked
            return Response("clarify", asked)
        choices = {**p.choices, p.question.entity: options[choice]}
        return self._respond(self._execute(p.text, choices), p.text, choices)

    def _pick_by_words(self, line: str, options: list, entity: Entity) -> int | None:
        conv = convert(line, self.lex)
        if conv.error is not None:
            conv = convert(f"the {line} one", self.lex)
            if conv.error is not None:
                return None
        for r in conv.readings:
            desc = _fragment(r)
            if desc is None:
                continue
            if desc.pronoun == "one" and desc.kind == "thing":
                desc = desc.with_(kind=entity.kind, noun=entity.noun, pronoun=None)
            try:
                fits = candidates(desc.with_(det="a"), Context(self.world, self.memory))
            except KarelError:
                continue
            hit = [i for i, o in enumerate(options) if o in fits]
            if len(hit) == 1:
                return hit[0]
        return None


def _entities(p: Predicate):
    for x in (p.object, p.goal):
        if isinstance(x, Entity):
            yield x
            for r in x.relations:
                for lm in r.landmarks:
                    if isinstance(lm, Entity):
                        yield lm
        elif isinstance(x, Predicate):
            yield from _entities(x)


def _correctable(preds: tuple[Predicate, ...], new: Entity, fits) -> Entity | None:
    """The description a correction replaces: the first (object first, then
    landmarks) that, corrected, still describes something in the world."""
    all_e = [e for p in preds for e in _entities(p) if e.kind not in ("robot",) and not e.pronoun]
    if new.kind != "thing" or new.pronoun != "one":
        all_e = [e for e in all_e if e.kind == new.kind] or all_e
    for e in all_e:
        if fits(_merge(e, new)):
            return e
    return None


def _merge(old: Entity, new: Entity) -> Entity:
    if new.pronoun == "one" and new.kind == "thing":
        return old.with_(colors=new.colors or old.colors, size=new.size or old.size,
                         positions=new.positions or old.positions, relations=new.relations or old.relations,
                         superlative=new.superlative or old.superlative, ordinal=new.ordinal)
    return new.with_(det=new.det or old.det)


def _replace_entity(p: Predicate, old: Entity, new: Entity) -> Predicate:
    from dataclasses import replace

    def fix(x):
        if isinstance(x, Entity):
            if x == old:
                return new
            return x.with_(relations=tuple(replace(r, landmarks=tuple(fix(lm) for lm in r.landmarks))
                                           for r in x.relations))
        if isinstance(x, Predicate):
            return replace(x, object=fix(x.object), goal=fix(x.goal))
        return x

    return fix(p)


def _fragment(reading) -> Entity | None:
    preds = reading.predicates
    if len(preds) == 1 and preds[0].verb == "fragment" and isinstance(preds[0].object, Entity):
        return preds[0].object
    return None


def _is_command(reading) -> bool:
    return not (len(reading.predicates) == 1 and reading.predicates[0].verb == "fragment")


def _pick_by_number(line: str, n: int, lex) -> int | None:
    """"2", "the second", "number two", "the last": an option by its number,
    with the numbers and ordinals of the lexicon."""
    words = re.findall(r"[a-z0-9]+", line.lower())
    words = [w for w in words if w not in ("the", "one", "number", "no", "please")] or words
    if len(words) != 1:
        return None
    w = words[0]
    if w.isdigit():
        k = int(w)
    else:
        k = next((s.value for s in lex.lookup(w) if s.cat in ("ORD", "NUM") and isinstance(s.value, int)), None)
    if k is None:
        return None
    if k == -1:
        return n - 1
    return k - 1 if 1 <= k <= n else None


def _numbered(q: Ambiguous, world: World) -> str:
    from karel_nlu.ptr.describe import distinguish

    names = distinguish(world, list(q.options))
    listed = "; ".join(f"{i + 1}: {name}" for i, name in enumerate(names))
    return f"Which one do you mean? {listed}"


def _outside(out: Outcome) -> bool:
    """A request outside Karel's world: nothing in it names a thing, place,
    colour or direction Karel knows, and it could not be understood."""
    from karel_nlu.stp.lexicon import lexicon

    if out.error is None or out.error.kind not in ("unknown_word", "ungrammatical"):
        return False
    conv = out.conversion
    lex = lexicon()
    world_cats = {"N", "COLOR", "P", "DIR", "NUM", "V"}
    people = {"speaker", "robot", "thing"}
    for w in (conv.words if conv else ()):
        if any(s.cat in world_cats and not (s.cat == "N" and s.value.kind in people) for s in lex.lookup(w)):
            return False
    return True


def _outside_reason(out: Outcome) -> str:
    from karel_nlu.knowledge import knowledge

    words = out.conversion.words if out.conversion else ()
    if words and " ".join(words).startswith(tuple(knowledge().words("greetings"))):
        return "Hello!"
    if out.error is not None and out.error.kind == "unknown_word":
        return f"I don't know the word '{out.error.word}', and I think that is outside my world."
    return "I can't do that."
