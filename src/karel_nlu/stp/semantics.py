"""Semantic actions: the meaning of each grammar rule (grammar.py), built
from the meanings of its parts. An action returns a value, None to reject
a reading that the words allow but the meaning does not (a particle the
verb does not take, a relation on "it"), or a list of (value, extra cost).

Values: lexical `Lex`; `Mods` for adjectives; `Entity` for noun phrases;
`Relation` for modifiers; `Predicate` for goals and verb phrases; a tuple
of predicates for a sequence of commands.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from karel_nlu.stp.lexicon import Lexicon, Noun, Rel, Sense, Verb
from karel_nlu.stp.predicate import Cell, Entity, Measure, Predicate, Relation
from karel_nlu.stp.tokens import Edge


@dataclass(frozen=True)
class Lex:
    sense: Sense
    text: str  # the lexicon entry matched

    @property
    def cat(self) -> str:
        return self.sense.cat

    @property
    def value(self) -> Any:
        return self.sense.value


@dataclass(frozen=True)
class Mods:
    colors: tuple[str, ...] = ()
    size: str | None = None
    positions: tuple[str, ...] = ()
    superlative: str | None = None
    ordinal: int | None = None
    single: bool = False
    other: bool = False
    clear: bool = False


@dataclass(frozen=True)
class Held:
    """A relative clause "that you are holding"."""


@dataclass(frozen=True)
class Sequence:
    predicates: tuple[Predicate, ...] = field(default=())


def leaf(edge: Edge) -> Lex:
    return Lex(edge.sense, edge.text)


class Actions:
    """The semantic actions, by name; bound to a lexicon for verb lookups."""

    def __init__(self, lex: Lexicon):
        global _THING_KINDS
        self.lex = lex
        if not _THING_KINDS:
            from karel_nlu.knowledge import knowledge

            _THING_KINDS = frozenset(knowledge().types)  # the kinds of things, from the knowledge base

    def table(self) -> dict[str, Any]:
        out = {name: getattr(QueryActions, name) for name in dir(QueryActions) if not name.startswith("_")}
        out.update({name: getattr(self, name) for name in dir(self)
                    if not name.startswith("_") and name not in ("table", "lex")})
        return out

    # ----- structure -----------------------------------------------------------
    @staticmethod
    def first(a, *rest):
        return a

    @staticmethod
    def second(a, b, *rest):
        return b

    @staticmethod
    def third(a, b, c, *rest):
        return c

    @staticmethod
    def fourth(a, b, c, d, *rest):
        return d

    @staticmethod
    def fragment(np, *rest):
        """A bare noun phrase: the answer to "Which box do you mean?"."""
        if not isinstance(np, Entity) or (rest and rest[0].text not in (".", ",", "!")):
            return None
        return Sequence((Predicate("fragment", object=np),))

    @staticmethod
    def seq_one(cmd, *rest):
        if rest and not _is_separator(rest[0]):
            return None
        return Sequence((cmd,))

    @staticmethod
    def seq_cons(cmd, conj, more):
        if not _is_separator(conj):
            return None
        seq = Sequence((cmd, *more.predicates))
        nxt = more.predicates[0].object
        if (cmd.goal is None and cmd.object is not None and nxt is not None and nxt.pronoun in ("it", "that")
                and cmd.base and cmd.base[0] in ("move", "put", "position")):
            # "Move the red block and place it on the blue one": a move with
            # no goal is natural when the next command says where "it" goes.
            return [(seq, -0.5)]
        return seq

    @staticmethod
    def seq_cons_bare(cmd, more):
        return Sequence((cmd, *more.predicates))

    # ----- verb phrases -----------------------------------------------------------
    def _vp(self, v: Lex, obj: Entity | None, goal: Predicate | None, particle: Lex | None = None,
            goal2: Predicate | None = None) -> Any:
        verb: Verb = v.value
        if particle is not None:
            if verb.particle:
                return None
            verb = self.lex.verb_with_particle(verb.head, particle.value)
            if verb is None:
                return None
        elif verb.needs_particle:
            return None
        if goal2 is not None:
            goal = _join_goals(goal, goal2)
            if goal is None:
                return None
        frame = ("object " if obj is not None else "") + ("goal" if goal is not None else "")
        frame = frame.strip() or "none"
        # A verb's frames are listed usual first; another allowed frame costs a
        # little, so "pick up the block on the table" reads the PP as part of
        # the object, not as where to take it.
        extra = 0 if frame == verb.frames[0] or frame not in verb.frames else 0.5
        if frame not in verb.frames:
            # "put the ball" is incomplete, not meaningless: the PTR asks where.
            if frame == "object" and "object goal" in verb.frames:
                extra = 1
            elif frame == "none" and "goal" in verb.frames:
                extra = 1
            elif frame == "goal" and "object goal" in verb.frames:
                # "pick up the cube and place on the box": the object is left
                # out because it is the one just spoken of, as if "it".
                obj = Entity("thing", "", pronoun="it", word="")
                extra = 1
            else:
                return None
        if (goal is not None and particle is None and goal.goal is None and goal.measure is None
                and goal.word in self.lex.particles and self.lex.verb_with_particle(verb.head, goal.word)):
            return None  # "pick the ball up": "up" is the particle, not a direction
        if goal is None and verb.goal:
            goal = Predicate(verb.goal) if verb.goal != "robot" else Predicate("to", goal=Entity("robot", "robot"))
        if obj is not None and obj.kind == "speaker":
            return None
        if goal is not None and goal.word == "with" and not verb.takes_with:
            return None
        p = Predicate(verb=verb.predicate_verb, object=obj, goal=goal, base=verb.base, word=v.text)
        return [(p, extra)]

    def vp(self, v):
        return self._vp(v, None, None)

    def vp_obj(self, v, obj):
        return self._vp(v, obj, None)

    def vp_obj_goal(self, v, obj, goal):
        return self._vp(v, obj, goal)

    def vp_obj_comma_goal(self, v, obj, comma, goal):
        return self._vp(v, obj, goal) if comma.text == "," else None

    def vp_goal(self, v, goal):
        return self._vp(v, None, goal)

    def vp_goal_obj(self, v, goal, obj):
        return self._vp(v, obj, goal)

    def vp_prt(self, v, prt):
        return self._vp(v, None, None, prt)

    def vp_prt_obj(self, v, prt, obj):
        return self._vp(v, obj, None, prt)

    def vp_obj_prt(self, v, obj, prt):
        return self._vp(v, obj, None, prt)

    def vp_prt_obj_goal(self, v, prt, obj, goal):
        return self._vp(v, obj, goal, prt)

    def vp_obj_prt_goal(self, v, obj, prt, goal):
        return self._vp(v, obj, goal, prt)

    def vp_prt_goal(self, v, prt, goal):
        return self._vp(v, None, goal, prt)

    def vp_dative(self, v, who: Entity, obj):
        """"bring me the ball", "give me the box": to the person named first."""
        if who.kind not in ("speaker", "robot") or not isinstance(obj, Entity):
            return None
        return self._vp(v, obj, Predicate("to", goal=who, word="to"))

    def vp_obj_goal_goal(self, v, obj, goal, goal2):
        return self._vp(v, obj, goal, goal2=goal2)

    @staticmethod
    def obj_and(a: Entity, conj: Lex, b: Entity):
        if conj.text not in ("and", ",", "and also"):
            return None
        if a.pronoun or b.pronoun or a.is_place or b.is_place:
            return None
        # Two things at once: the PTR treats it as "both of": a group of two.
        return Entity(kind="conj", noun="and", det="all", relations=(Relation("member", (a, b)),), plural=True)

    # ----- noun phrases -----------------------------------------------------------
    @staticmethod
    def nom(n: Lex):
        return _noun_entity(n)

    @staticmethod
    def nom_mods(mods: Mods, n: Lex):
        e = _noun_entity(n)
        if e.kind in ("robot", "speaker"):
            return None
        return _apply_mods(e, mods)

    @staticmethod
    def nom_mods_one(mods: Mods, one: Lex):
        return _apply_mods(Entity("thing", "", pronoun="one", plural=one.sense.plural, word=one.text), mods)

    @staticmethod
    def nom_one(one: Lex):
        return Entity("thing", "", pronoun="one", plural=one.sense.plural, word=one.text)

    @staticmethod
    def mods_join(a: Mods, b: Mods):
        if (a.size and b.size) or (a.superlative and b.superlative) or (a.ordinal and b.ordinal):
            return None
        return Mods(colors=a.colors + b.colors, size=a.size or b.size, positions=a.positions + b.positions,
                    superlative=a.superlative or b.superlative,
                    ordinal=a.ordinal if a.ordinal is not None else b.ordinal,
                    single=a.single or b.single, other=a.other or b.other, clear=a.clear or b.clear)

    @staticmethod
    def mod_color(c: Lex):
        return Mods(colors=(c.value,))

    @staticmethod
    def mod_colors(*parts):
        colors = tuple(p.value for p in parts if p.cat == "COLOR")
        conjs = [p for p in parts if p.cat == "CONJ"]
        if any(c.text not in ("and", ",") for c in conjs):
            return None
        return Mods(colors=colors)

    @staticmethod
    def mod_size(s: Lex):
        return Mods(size=s.value)

    @staticmethod
    def mod_pos(p: Lex):
        return Mods(positions=(p.value,))

    @staticmethod
    def mod_super(s: Lex):
        return Mods(superlative=s.value)

    @staticmethod
    def mod_ord(o: Lex):
        return Mods(ordinal=o.value)

    @staticmethod
    def mod_single(s: Lex):
        return Mods(single=True)

    @staticmethod
    def mod_other(o: Lex):
        return Mods(other=True)

    @staticmethod
    def mod_clear(c: Lex):
        return Mods(clear=True)

    @staticmethod
    def np_bare(nom: Entity):
        # "anything", "everything" carry their determiner in the word
        if nom.noun == "anything":
            return nom.with_(noun="thing", det="a")
        if nom.noun == "everything":
            return nom.with_(noun="thing", det="all", plural=True)
        return nom

    @staticmethod
    def np_det(det: Lex, nom: Entity):
        d = det.value
        if d == "any" and det.text == "anything":
            return None
        if det.text in ("these", "those") and not nom.plural:
            return None
        if d == "no":
            return nom.with_(det="a", count=0)  # "there are no diamonds": none of them
        out = nom.with_(det=d)
        if det.text == "another":
            out = out.with_(other=True)
        return out

    @staticmethod
    def np_quant(q: Lex, nom: Entity):
        if nom.kind in ("robot", "speaker") or (nom.is_place and nom.kind != "region"):
            return None
        return nom.with_(det="all", plural=nom.plural or q.text in ("all", "both"))

    @staticmethod
    def np_quant_det(q: Lex, det: Lex, nom: Entity):
        if det.value != "the" or not q.text.startswith(("all", "both", "each", "every")):
            return None
        return nom.with_(det="all")

    @staticmethod
    def np_num(num: Lex, nom: Entity):
        n = num.value
        if n is None or not 0 < n <= 100 or nom.kind in ("robot", "speaker", "cell", "board", "region", "here"):
            return None
        if n > 1 and not nom.plural:
            return [(nom.with_(count=n, det="a", plural=True), 1)]  # "two block": a slip
        return nom.with_(count=n, det="a")

    @staticmethod
    def np_det_num(det: Lex, num: Lex, nom: Entity):
        n = num.value
        if n is None or not 0 < n <= 100:
            return None
        return nom.with_(count=n, det=det.value if det.value == "the" else "a")

    @staticmethod
    def np_quant_num(q: Lex, num: Lex, nom: Entity):
        if q.text not in ("all", "all of", "all the"):
            return None
        return nom.with_(count=num.value, det="all")

    @staticmethod
    def np_other(o: Lex, nom: Entity):
        return nom.with_(other=True, det="a" if o.text == "another" else None)

    @staticmethod
    def np_det_other(det: Lex, o: Lex, nom: Entity):
        if o.text == "another":
            return None
        return nom.with_(other=True, det=det.value)

    @staticmethod
    def np_pron(p: Lex):
        return Entity("thing", "", pronoun=p.value, plural=p.value == "them", word=p.text)

    @staticmethod
    def np_quant_pron(q: Lex, p: Lex):
        if p.value != "them":
            return None
        return Entity("thing", "", pronoun="them", plural=True, det="all", word=p.text)

    @staticmethod
    def np_cell(c: Cell):
        return Entity("cell", "", cell=c)

    @staticmethod
    def np_det_n_cell(det: Lex, n: Lex, c: Cell):
        return Actions.np_n_cell(n, c)

    @staticmethod
    def np_n_cell(n: Lex, c: Cell):
        noun: Noun = n.value
        if noun.kind not in ("cell", "region"):
            return None
        return Entity("cell", noun.noun, cell=c, word=n.text)

    @staticmethod
    def cell_paren(lp, x: Lex, comma: Lex, y: Lex, rp):
        if comma.text != "," or x.value is None or y.value is None:
            return None
        return Cell(x.value, y.value)

    @staticmethod
    def cell_paren2(lp, x: Lex, y: Lex, rp):
        if x.value is None or y.value is None:
            return None
        return Cell(x.value, y.value)

    @staticmethod
    def cell_bare(x: Lex, comma: Lex, y: Lex):
        return Actions.cell_paren2(None, x, y, None) if comma.text == "," else None

    @staticmethod
    def nom_compound(n1: Lex, n2: Lex):
        return Actions.nom_mods_compound(Mods(), n1, n2)

    @staticmethod
    def nom_mods_compound(mods: Mods, n1: Lex, n2: Lex):
        """"the red and white block tower": a group of blocks; "the block
        stack"; and "the corner square" (a place named twice)."""
        a, b = _noun_entity(n1), _noun_entity(n2)
        if b.kind == "group" and a.kind in _THING_KINDS:
            member = _apply_mods(a.with_(plural=True), Mods(size=mods.size))
            g = b.with_(colors=mods.colors, relations=(Relation("of", (member,)),))
            return _apply_mods(g, replace(mods, colors=(), size=None))
        if a.kind in ("region", "cell") and b.kind in ("region", "cell"):
            return _apply_mods(b.with_(positions=()), mods)
        if a.kind == "group" and b.kind == "group":
            return _apply_mods(b, mods)  # "the red and grey combination tower"
        return None

    @staticmethod
    def np_of(np: Entity, of: Lex, other: Entity):
        """"the corner of the board", "a stack of blocks", "the top of the tower"."""
        if np.kind in ("region", "cell"):
            # "the corner of the board"; a side of a thing ("the top of the
            # block") is a relation phrase of its own, never this.
            return np if other.kind == "board" else None
        if np.kind == "group" and other.kind in _THING_KINDS and other.plural:
            return np.with_(relations=np.relations + (Relation("of", (other,)),))
        return None

    @staticmethod
    def np_side(det: Lex, pos: Lex):
        """"the left", "the top": a side of the world ("closest to the top")."""
        return Entity("region", "side", det=det.value, positions=(pos.value,), word=pos.text)

    @staticmethod
    def np_side_bare(pos: Lex):
        return Entity("region", "side", positions=(pos.value,), word=pos.text)

    @staticmethod
    def np_num_of(num: Lex, of: Lex, np: Entity):
        if num.value is None or not np.plural or np.pronoun == "it":
            return None
        return np.with_(count=num.value, det="a")

    @staticmethod
    def np_quant_of(q: Lex, of: Lex, np: Entity):
        if not np.plural or q.text.endswith(" of"):
            return None
        return np.with_(det="all")

    @staticmethod
    def rc_comma(conj: Lex, rc):
        return rc if conj.text == "," else None

    @staticmethod
    def np_rel(np: Entity, rel):
        if np.pronoun in ("it", "them", "that") or np.kind in ("robot", "speaker", "conj"):
            return None
        if isinstance(rel, Held):
            return np.with_(held=True)
        if isinstance(rel, Mods):
            if rel.superlative or rel.ordinal is not None:
                return None
            return _apply_mods(np, replace(rel, colors=np.colors + rel.colors, size=rel.size or np.size,
                                           positions=np.positions + rel.positions))
        return np.with_(relations=np.relations + (rel,))

    # ----- modifiers -----------------------------------------------------------
    @staticmethod
    def ppm(p: Lex, np: Entity):
        r: Rel = p.value
        if r.concept == "between":
            return None
        return Relation(r.concept, (np,), word=r.word)

    @staticmethod
    def ppm_two(p: Lex, a: Entity, conj: Lex, b: Entity):
        r: Rel = p.value
        if r.concept != "between" or conj.text != "and":
            return None
        return Relation("between", (a, b), word=r.word)

    @staticmethod
    def ppm_from(f: Lex, np: Entity):
        return Relation("from", (np,), word=f.text)

    @staticmethod
    def ppm_from_ppm(f: Lex, rel: Relation):
        if rel.concept in ("from", "nearest", "farthest"):
            return None
        return replace(rel, word=f"{f.text} {rel.word}")

    @staticmethod
    def ppm_measure(m: Measure, p: Lex, np: Entity):
        r: Rel = p.value
        return Relation(r.concept, (np,), measure=m, word=r.word)

    @staticmethod
    def ppm_dir(d: Lex):
        """"the green block on the left": the one furthest that way."""
        r: Rel = d.value
        if r.concept not in ("left", "right", "front", "back", "north", "south", "east", "west"):
            return None
        if not d.text.startswith(("on ", "in ", "at ")):
            return None
        return Relation(r.concept, (), word=r.word)

    @staticmethod
    def np_comma_rel(np: Entity, comma: Lex, rel: Relation):
        """"the cyan and red tower, in the top right corner"."""
        return Actions.np_rel(np, rel) if comma.text == "," else None

    @staticmethod
    def rc_held(*parts):
        return Held()

    @staticmethod
    def rc_mods(rel, cop, mods: Mods):
        """"the ball that is red": the adjectives after the noun."""
        return mods

    # ----- goals -----------------------------------------------------------
    @staticmethod
    def pp(p: Lex, np: Entity):
        r: Rel = p.value
        if r.concept == "between":
            return None
        inner = Predicate(r.concept, goal=np, word=r.word)
        out = Predicate("to", goal=inner, word="to") if r.path_to else inner
        # "nearest to X" names a thing far more often than a destination
        return [(out, 0.5)] if r.concept in ("nearest", "farthest") else out

    @staticmethod
    def pp_two(p: Lex, a: Entity, conj: Lex, b: Entity):
        r: Rel = p.value
        if r.concept != "between" or conj.text != "and":
            return None
        pair = Entity("conj", "and", det="all", relations=(Relation("member", (a, b)),), plural=True)
        return Predicate("between", goal=pair, word=r.word)

    @staticmethod
    def goal_here(np: Entity):
        """"put a diamond here": a place named by itself."""
        return Predicate("at", goal=np, word="") if np.kind == "here" else None

    @staticmethod
    def goal_with(w: Lex, np: Entity):
        """"align the claw with the ball": for the verbs knowledge/verbs.yaml marks `with`."""
        return Predicate("to", goal=np, word="with")

    @staticmethod
    def ppm_with(w: Lex, np: Entity):
        """"the block with the pyramid on it": the block under the pyramid."""
        back = [r for r in np.relations if r.landmarks and isinstance(r.landmarks[0], Entity)
                and r.landmarks[0].pronoun == "it"]
        if not back or back[0].concept not in ("on", "above"):
            return None
        kept = tuple(r for r in np.relations if r is not back[0])
        return Relation("below", (np.with_(relations=kept),), word="with")

    @staticmethod
    def goal_to_np(t: Lex, np: Entity):
        return Predicate("to", goal=np, word=t.text)

    @staticmethod
    def goal_to_pp(t: Lex, pp: Predicate):
        if pp.verb == "to":
            return None
        return Predicate("to", goal=pp, word=t.text)

    @staticmethod
    def goal_dir(d: Lex):
        r: Rel = d.value
        inner = Predicate(r.concept, word=r.word)
        return Predicate("to", goal=inner, word="to") if r.path_to else inner

    @staticmethod
    def goal_meas_dir(m: Measure, d: Lex):
        r: Rel = d.value
        inner = Predicate(r.concept, measure=m, word=r.word)
        return Predicate("to", goal=inner, word="to") if r.path_to else inner

    @staticmethod
    def goal_dir_meas(d: Lex, m: Measure):
        return Actions.goal_meas_dir(m, d)

    @staticmethod
    def goal_meas_pp(m: Measure, pp: Predicate):
        return _with_measure(pp, m)

    @staticmethod
    def goal_to_meas_dir(t: Lex, m: Measure, d: Lex):
        return Actions.goal_meas_dir(m, d)

    @staticmethod
    def goal_to_meas_pp(t: Lex, m: Measure, pp: Predicate):
        return _with_measure(pp, m)

    @staticmethod
    def goal_meas_to_pp(m: Measure, t: Lex, pp: Predicate):
        return _with_measure(Predicate("to", goal=pp, word=t.text), m)

    @staticmethod
    def meas(num: Lex, unit: Lex):
        n = num.value
        if n is None or not 0 < n <= 1000:
            return None
        return Measure(n, unit.value)

    @staticmethod
    def meas_det(det: Lex, unit: Lex):
        if det.text not in ("a", "an", "one"):
            return None
        return Measure(1, unit.value)


_THING_KINDS: frozenset[str] = frozenset()  # kinds of things: set from the lexicon
_NOUN_KINDS = frozenset({"region", "cell", "board", "group", "thing", "robot", "speaker", "here", "name",
                         "defined"})


def _is_separator(conj: Lex) -> bool:
    return conj.cat == "CONJ"


def _noun_entity(n: Lex) -> Entity:
    noun: Noun = n.value
    if noun.kind == "name":
        return Entity("name", noun.noun, det="the", name=noun.noun, word=n.text)
    if noun.kind == "robot" and n.text not in ("you", "yourself"):
        # The paper prints "align the claw to the ball" as align(, claw, ...)
        return Entity("robot", n.text, word=n.text)
    return Entity(noun.kind, noun.noun, plural=n.sense.plural, word=n.text)


def _apply_mods(e: Entity, m: Mods) -> Entity | None:
    if e.kind in ("robot", "speaker"):
        return None
    return replace(e, colors=tuple(dict.fromkeys(e.colors + m.colors)), size=m.size or e.size,
                   positions=tuple(dict.fromkeys(e.positions + m.positions)),
                   superlative=m.superlative or e.superlative,
                   ordinal=m.ordinal if m.ordinal is not None else e.ordinal, single=m.single or e.single,
                   other=m.other or e.other, clear=m.clear or e.clear)


def _with_measure(p: Predicate, m: Measure) -> Predicate | None:
    """Put a measure on the innermost spatial predicate: "two squares to the
    left of the box" is to(, , left(, , the box), 2 squares)."""
    if p.measure is not None:
        return None
    if isinstance(p.goal, Predicate):
        inner = _with_measure(p.goal, m)
        return None if inner is None else replace(p, goal=inner)
    if p.verb in ("on", "in", "to", "at", "between"):
        return None
    return replace(p, measure=m)


def _join_goals(a: Predicate, b: Predicate) -> Predicate | None:
    """Two destinations in a row ("two squares forward above the yellow
    block"): when the first is a bare direction, the place named second is
    where the object must end up."""
    if a.goal is None and isinstance(b.goal, Entity):
        return b
    return None


# ----- questions and statements -------------------------------------------------------
def _q(kind: str, verb: str, obj: Entity | None = None, goal=None, subject: Entity | None = None,
       negated: bool = False) -> Sequence:
    return Sequence((Predicate(verb, subject=subject, object=obj, goal=goal, question=kind, negated=negated),))


def _rel_goal(rel) -> Predicate | None:
    """A modifier as a predicate: "on the table" -> on(, , the table)."""
    if not isinstance(rel, Relation):
        return None
    lm = rel.landmarks[0] if rel.landmarks else None
    if len(rel.landmarks) == 2:
        lm = Entity("conj", "and", det="all", relations=(Relation("member", rel.landmarks),), plural=True)
    return Predicate(rel.concept, goal=lm, measure=rel.measure, word=rel.word)


_ROBOT = Entity("robot", "robot")


class QueryActions:
    """Semantic actions of the question and statement rules (grammar.py)."""

    @staticmethod
    def query(seq, *rest):
        return seq

    @staticmethod
    def second_query(polite, seq):
        return seq

    @staticmethod
    def q_where(w, cop, np: Entity):
        return _q("where", "be", np)

    @staticmethod
    def q_where_embedded(w, np: Entity, cop):
        """"(tell me) where the red block is"."""
        return _q("where", "be", np)

    @staticmethod
    def q_count_embedded(h, nom: Entity, there, cop):
        return _q("count", "exist", nom.with_(det="all"))

    @staticmethod
    def q_what_rel(w, cop, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("what", "be", Entity("thing", ""), g)

    @staticmethod
    def q_what_contains(w, aux, np: Entity, contain):
        """"what does the box contain?": what is in it."""
        return _q("what", "be", Entity("thing", ""), Predicate("in", goal=np, word="in"))

    @staticmethod
    def q_what_supports(w, sup, np: Entity):
        """"what supports the pyramid?": what it rests on."""
        return _q("what", "be", Entity("thing", ""), Predicate("below", goal=np, word="under")) \
            if sup.text in ("supports", "holds up", "bears") else None

    @staticmethod
    def q_what_under(w, cop, np: Entity, part, p: Lex):
        """"what is the pyramid supported by?" / "sitting on?"."""
        if part.text not in ("supported", "sitting", "standing", "resting", "lying", "placed", "sat"):
            return None
        return _q("what", "be", Entity("thing", ""), Predicate("below", goal=np, word="under"))

    @staticmethod
    def q_what_is(w, cop, np: Entity):
        if np.pronoun or np.kind == "thing":
            return None
        return _q("what-is", "be", np)

    @staticmethod
    def q_what_held(w, *rest):
        return _q("what", "hold", subject=_ROBOT)

    @staticmethod
    def q_color(w, c, cop, np: Entity):
        return _q("color", "color", np)

    @staticmethod
    def q_color_of(w, cop, det, c, np: Entity):
        return _q("color", "color", np) if c.text.endswith(" of") else None

    @staticmethod
    def q_count(h, nom: Entity, cop, there):
        return _q("count", "exist", nom.with_(det="all"))

    @staticmethod
    def q_count_bare(h, nom: Entity):
        return _q("count", "exist", nom.with_(det="all"))

    @staticmethod
    def q_count_rel(h, nom: Entity, cop, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("count", "be", nom.with_(det="all"), g)

    @staticmethod
    def q_count_there_rel(h, nom: Entity, cop, there, rel):
        return QueryActions.q_count_rel(h, nom, cop, rel)

    @staticmethod
    def q_count_not_rel(h, nom: Entity, cop, neg, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("count", "be", nom.with_(det="all"), g, negated=True)

    @staticmethod
    def q_count_have(h, nom: Entity, aux, np: Entity, have):
        return _q("count", "have", nom.with_(det="all"), subject=np)

    @staticmethod
    def q_count_held(h, nom: Entity, hold):
        return _q("count", "have", nom.with_(det="all"), subject=_ROBOT)

    @staticmethod
    def q_yn_rel(cop, np: Entity, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("yes-no", "be", np, g)

    @staticmethod
    def q_yn_not_rel(cop, np: Entity, neg, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("yes-no", "be", np, g, negated=True)

    @staticmethod
    def q_exists(cop, there, np: Entity):
        return _q("exists", "exist", np)

    @staticmethod
    def q_yn_hold(cop, np: Entity, hold, obj: Entity):
        return _q("yes-no", "hold", obj, subject=np) if hold.text in ("holding", "carrying") else None

    @staticmethod
    def q_yn_have(aux, np: Entity, have, obj: Entity):
        if np.kind == "speaker":
            return _q("own", "own", obj, subject=np)  # "do I own the box?": ownership, not the world
        return _q("yes-no", "have", obj, subject=np)

    @staticmethod
    def q_can(aux, a: Entity, sup, b: Entity):
        return _q("can", "support", b, subject=a) if aux.text in ("can", "could", "will", "would") else None

    @staticmethod
    def q_which(w, nom: Entity, cop, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("which", "be", nom, g)

    @staticmethod
    def q_which_not(w, nom: Entity, cop, neg, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("which", "be", nom, g, negated=True)

    @staticmethod
    def q_what_did(w, aux, np: Entity, v: Lex):
        if np.kind != "robot" or v.text not in ("do", "done"):
            return None
        return _q("what-did", "do", subject=np)

    @staticmethod
    def q_did(aux, np: Entity, v: Lex, obj: Entity):
        if np.kind != "robot" or v.value.needs_particle:
            return None
        return _q("did", v.value.predicate_verb, obj, subject=np)

    @staticmethod
    def q_did_prt(aux, np: Entity, v: Lex, prt: Lex, obj: Entity):
        return QueryActions.q_did(aux, np, v, obj)

    @staticmethod
    def q_past(w: Lex, aux, np: Entity, v: Lex, obj: Entity):
        """"why did you move the green block?", "when did you pick it up?"."""
        if np.kind != "robot":
            return None
        return _q(w.value, v.value.predicate_verb, obj, subject=np)

    @staticmethod
    def q_past_prt(w: Lex, aux, np: Entity, v: Lex, prt: Lex, obj: Entity):
        return QueryActions.q_past(w, aux, np, v, obj)

    @staticmethod
    def q_why_bare(w):
        """"Why?": the reason behind the last answer to a why-question."""
        return _q("why-again", "do", subject=_ROBOT)

    @staticmethod
    def q_why_that(w, aux, np: Entity, do, pron: Lex):
        """"Why did you do that?": the same."""
        if np.kind != "robot" or do.text not in ("do", "done") or pron.value not in ("that", "it"):
            return None
        return _q("why-again", "do", subject=_ROBOT)

    @staticmethod
    def q_own_rel(aux, np: Entity, have, obj: Entity, rel):
        g = _rel_goal(rel)
        if g is None or np.kind != "speaker":
            return None
        return _q("own", "own", obj.with_(relations=obj.relations + (rel,)), subject=np)

    # --- statements
    @staticmethod
    def c_rel(np: Entity, cop, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("claim", "be", np, g)

    @staticmethod
    def c_not_rel(np: Entity, cop, neg, rel):
        g = _rel_goal(rel)
        return None if g is None else _q("claim", "be", np, g, negated=True)

    @staticmethod
    def c_have(np: Entity, have, obj: Entity):
        return _q("claim", "have", obj, subject=np)

    @staticmethod
    def c_hold(np: Entity, cop, hold, obj: Entity):
        return _q("claim", "hold", obj, subject=np) if hold.text in ("holding", "carrying") else None

    @staticmethod
    def c_hold2(np: Entity, hold, obj: Entity):
        return _q("claim", "hold", obj, subject=np) if hold.text in ("holding", "carrying") else None

    @staticmethod
    def c_not_hold(np: Entity, cop, neg, hold, obj: Entity):
        if hold.text not in ("holding", "carrying"):
            return None
        return _q("claim", "hold", obj, subject=np, negated=True)

    @staticmethod
    def c_exists(there, cop, np: Entity):
        return _q("claim", "exist", np)

    @staticmethod
    def c_own(np: Entity, cop, owner: Lex):
        return _q("own-claim", "own", np, subject=Entity(owner.value, owner.value))
