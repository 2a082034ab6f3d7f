"""Predicates: the language-independent meaning of an instruction.

`verb(subject, object, goal)` as in the paper (section 4.2), where the goal
is itself a predicate when it is complex: "move the ball to beside the box"
is `move(, ball, to(, , beside(, , the box)))`. Empty arguments print empty;
a missing subject is the robot, and a nested goal inherits the subject and
object of the predicate around it (section 4.4), which `infer()` fills in.

Descriptions of things (`Entity`) carry what the words said: kind, colours,
size, determiner, count, ordinal, superlative and relations to other things;
the PTR grounds them in the world. Everything here is a frozen dataclass,
so readings can be compared, hashed and deduplicated; surface words are
kept for messages but do not take part in equality, which is how
"pick up the ball" and "lift the ball" come out as one predicate.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Union


@dataclass(frozen=True)
class Cell:
    """An explicit place: "(5, 2)" as the person wrote it (display coordinates)."""

    x: int
    y: int

    def text(self) -> str:
        return f"({self.x}, {self.y})"


@dataclass(frozen=True)
class Measure:
    """A distance: "two squares", "3 steps"."""

    count: int
    unit: str = "square"

    def text(self) -> str:
        return f"{self.count} {self.unit}{'s' if self.count != 1 else ''}"


@dataclass(frozen=True)
class Relation:
    """A spatial relation from a description to a landmark: "on the table",
    "nearest to the box", "between the box and the tower"."""

    concept: str
    landmarks: tuple[Landmark, ...] = ()
    measure: Measure | None = None
    negated: bool = False
    word: str = field(default="", compare=False)

    def text(self) -> str:
        lm = " and ".join(landmark_text(x) for x in self.landmarks)
        head = ("not " if self.negated else "") + (self.word or self.concept)
        m = f"{self.measure.text()} " if self.measure else ""
        return f"{m}{head} {lm}".strip()


@dataclass(frozen=True)
class Entity:
    """A description of a thing, a group of things, a place, or the robot.

    kind: a type of thing from knowledge/things.yaml (block, pyramid, ...) or
    a noun kind from nouns.yaml (region, cell, board, group, thing, robot,
    speaker); `noun` the canonical noun (corner, edge, stack, ...)."""

    kind: str
    noun: str = ""
    det: str | None = None  # the / a / any / all
    colors: tuple[str, ...] = ()
    size: str | None = None
    count: int | None = None
    ordinal: int | None = None
    superlative: str | None = None
    positions: tuple[str, ...] = ()  # left, back, centre ... ("the top left corner")
    relations: tuple[Relation, ...] = ()
    pronoun: str | None = None  # it / them / that / one
    plural: bool = False
    single: bool = False  # standing alone, not in a stack
    clear: bool = False  # nothing on top of it
    other: bool = False  # "the other block", "another block"
    held: bool = False  # "the one you are holding"
    cell: Cell | None = None  # "(5, 2)"
    name: str | None = None  # a name the user taught ("superblock")
    word: str = field(default="", compare=False)  # the head word as typed

    @property
    def is_place(self) -> bool:
        return self.kind in ("region", "cell", "board") or self.cell is not None

    def with_(self, **changes) -> Entity:
        return replace(self, **changes)

    def text(self, det: bool = True) -> str:
        """The description in words, as the paper prints arguments."""
        if self.kind == "conj":
            parts = [x.text() for r in self.relations for x in r.landmarks if isinstance(x, Entity)]
            return " and ".join(parts)
        if (self.pronoun and self.kind == "thing" and not (self.colors or self.size or self.relations)
                and not self.held):
            return self.pronoun
        if self.cell is not None and self.kind == "cell" and not self.noun:
            return self.cell.text()
        words: list[str] = []
        if det and self.det:
            words.append(self.det)
        if self.count is not None and not (self.count == 1 and self.det in ("a", "the")):
            words.append(str(self.count))
        if self.other:
            words.append("other")
        if self.ordinal is not None:
            words.append("last" if self.ordinal == -1 else _ORDINALS.get(self.ordinal, f"#{self.ordinal}"))
        if self.superlative:
            words.append(self.superlative)
        if self.single:
            words.append("single")
        if self.clear:
            words.append("clear")
        words.extend(self.positions)
        if self.size:
            words.append(self.size)
        if self.colors:
            words.append(" and ".join(self.colors) if len(self.colors) > 1 else self.colors[0])
        head = self.name or self.noun or self.kind
        if self.pronoun == "one":
            head = "ones" if self.plural else "one"
        elif self.plural and not self.name:
            head = _plural(head)
        words.append(head)
        if self.cell is not None:
            words.append(self.cell.text())
        if self.held:
            words.append("that I am holding")
        for r in self.relations:
            words.append(r.text())
        return " ".join(words)


_ORDINALS = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth", 6: "sixth", 7: "seventh",
             8: "eighth", 9: "ninth", 10: "tenth"}


def _plural(noun: str) -> str:
    if noun.endswith(("s", "x", "ch", "sh")):
        return noun + "es"
    if noun.endswith("y") and noun[-2:-1] not in "aeiou":
        return noun[:-1] + "ies"
    return noun + "s"


Landmark = Union[Entity, "Predicate"]


def landmark_text(x: Landmark | None) -> str:
    if x is None:
        return ""
    if isinstance(x, Entity):
        return x.text()
    return x.text()


@dataclass(frozen=True)
class Predicate:
    """verb(subject, object, goal). For a spatial predicate (a goal) the verb
    is the relation's base concept and the landmark sits in the goal slot:
    on(, , the blue tower). `measure` holds "two squares" and is printed as a
    fourth argument only when present."""

    verb: str
    subject: Entity | None = None
    object: Entity | None = None
    goal: Predicate | Entity | None = None
    measure: Measure | None = None
    base: tuple[str, ...] = ()  # the atomic verbs this verb reduces to
    inferred: frozenset[str] = frozenset()  # which arguments were filled in by inference
    word: str = field(default="", compare=False)  # the verb as typed
    # Questions and statements are predicates too: `question` says which
    # kind (where, what, which, count, yes-no, exists, color, can, did, why,
    # what-did, claim) and `negated` holds "not".
    question: str | None = None
    negated: bool = False

    @property
    def is_atomic(self) -> bool:
        return self.base == (self.verb,)

    def text(self, inferred: bool = True) -> str:
        """The paper's notation. With inferred=True, arguments filled in by
        inference print as the paper's section 4.4 does: robot(inferred)."""
        def arg(value: Entity | None, name: str, det: bool) -> str:
            if value is None:
                return ""
            if name in self.inferred:
                return f"{value.text(det=False)}(inferred)" if inferred else ""
            return value.text(det=det)

        goal = ""
        if isinstance(self.goal, Predicate):
            goal = self.goal.text(inferred)
        elif isinstance(self.goal, Entity):
            goal = arg(self.goal, "goal", True)
        parts = [arg(self.subject, "subject", True), arg(self.object, "object", False), goal]
        if self.measure:
            parts.append(self.measure.text())
        head = ("not " if self.negated else "") + self.verb
        mark = "?" if self.question and self.question != "claim" else ""
        return f"{head}({', '.join(parts)}){mark}"

    def __str__(self) -> str:
        return self.text()


ROBOT = Entity(kind="robot", noun="robot")


def infer(p: Predicate, subject: Entity | None = None, obj: Entity | None = None) -> Predicate:
    """Fill in what the sentence left out (section 4.4): a missing subject is
    the robot; a nested goal inherits the subject and object of the predicate
    around it."""
    inferred = set(p.inferred)
    subj = p.subject
    if subj is None:
        subj = subject or ROBOT
        inferred.add("subject")
    o = p.object
    if o is None and obj is not None:
        o = obj
        inferred.add("object")
    goal = p.goal
    if isinstance(goal, Predicate):
        goal = infer(goal, subj, o)
    return replace(p, subject=subj, object=o, goal=goal, inferred=frozenset(inferred))
