"""One conversation with Karel: the world, its history (undo/redo), the
discourse memory and a pending clarifying question. The REPL, scripted
instruction files, dialogue replay and the benchmarks all go through
`Session.handle`, so they behave alike."""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from karel_nlu.errors import KarelError
from karel_nlu.ptr.interpret import Outcome, execute
from karel_nlu.ptr.memory import Memory
from karel_nlu.ptr.referents import Ambiguous, Context, candidates
from karel_nlu.stp.convert import convert
from karel_nlu.stp.predicate import Entity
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


class Session:
    def __init__(self, world: World, *, ask: bool = True):
        self.initial = world
        self.world = world
        self.memory = Memory()
        self.ask = ask
        self.undo_stack: list[tuple[World, Memory]] = []
        self.redo_stack: list[tuple[World, Memory]] = []
        self.pending: Pending | None = None
        self.history: list[Outcome] = []

    # ----- history -----------------------------------------------------------
    def _commit(self, outcome: Outcome) -> None:
        if outcome.world is not self.world:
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

    # ----- one line ------------------------------------------------------------
    def handle(self, line: str) -> Response:
        if self.pending is not None:
            answered = self._answer(line)
            if answered is not None:
                return answered
        out = execute(line, self.world, self.memory, ask=self.ask)
        return self._respond(out, line)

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
        if out.status in ("done", "answer"):
            self._commit(out)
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
        choice = _pick_by_number(line, len(options))
        if choice is None:
            choice = self._pick_by_words(line, options, p.question.entity)
        if choice is None:
            conv = convert(line)
            if conv.error is None and any(_is_command(r) for r in conv.readings):
                self.pending = None
                return None  # a new instruction
            asked = _numbered(p.question, self.world)
            if asked == p.asked:
                asked = "I still can't tell which you mean. Please answer with a number: " + asked.split(": ", 1)[-1]
            p.asked = asked
            return Response("clarify", asked)
        choices = {**p.choices, p.question.entity: options[choice]}
        out = execute(p.text, self.world, self.memory, ask=self.ask, choices=choices)
        return self._respond(out, p.text, choices)

    def _pick_by_words(self, line: str, options: list, entity: Entity) -> int | None:
        conv = convert(line)
        if conv.error is not None:
            conv = convert(f"the {line} one")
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


def _fragment(reading) -> Entity | None:
    preds = reading.predicates
    if len(preds) == 1 and preds[0].verb == "fragment" and isinstance(preds[0].object, Entity):
        return preds[0].object
    return None


def _is_command(reading) -> bool:
    return not (len(reading.predicates) == 1 and reading.predicates[0].verb == "fragment")


_ORDINAL_WORDS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "last": -1,
                  "one": 1, "two": 2, "three": 3, "four": 4, "five": 5}


def _pick_by_number(line: str, n: int) -> int | None:
    words = re.findall(r"[a-z0-9]+", line.lower())
    words = [w for w in words if w not in ("the", "one", "number", "no", "please")] or words
    if len(words) != 1:
        return None
    w = words[0]
    k = int(w) if w.isdigit() else _ORDINAL_WORDS.get(w)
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
    world_cats = {"N", "COLOR", "P", "DIR", "NUM"}
    for w in (conv.words if conv else ()):
        if any(s.cat in world_cats for s in lex.lookup(w)):
            return False
    return True


def _outside_reason(out: Outcome) -> str:
    if out.error is not None and out.error.kind == "unknown_word":
        return f"I don't know the word '{out.error.word}', and I think that is outside my world."
    return "I can't do that."
