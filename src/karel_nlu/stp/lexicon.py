"""The lexicon: every word the program knows, with its grammar categories,
built from the knowledge base (knowledge/*.yaml) and nothing else.

A word (or a multi-word phrase such as "on top of", matched as one token)
has one or more `Sense`s: a grammar category (a preterminal of grammar.py)
and a value the semantics needs. Inflected forms (blocks, picked, placing)
are generated here from the base forms, so the tokenizer only looks words
up. A bad entry is reported as FILE:LINE: problem.

Grammar categories:
  V verb          PRT verb particle    N noun          UNIT unit of distance
  COLOR           SIZE                 POS position    SUPER superlative
  ORD ordinal     NUM number           DET determiner  QUANT all/every/each
  SINGLE          OTHER                PRON pronoun    ONE "one"/"ones"
  P relation with a landmark           DIR direction   TO "to"   FROM "from"
  REL relative    COP copula           PART participle HOLD "you are holding"
  POLITE          CONJ                 LP RP parentheses
  OF "of"         CLEAR nothing on top
  WHERE WHAT WHICH HOWMANY WHY WHEN question words; AUX do/can; HAVE have/own;
  THERE; NOT; COLORN "colour"; SUPPORT "support"; CONTAIN "contain"; OWNER mine/yours
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

from karel_nlu.errors import FileError
from karel_nlu.knowledge import Checker, KnowledgeBase, knowledge

NUMBER = "#num"  # the token every numeral in digits becomes; its value rides along


@dataclass(frozen=True)
class Verb:
    name: str  # the entry ("pick up")
    base: tuple[str, ...]  # atomic verbs it reduces to
    frames: tuple[str, ...]  # "object goal", "object", "goal", "none"
    goal: str | None = None  # default destination ("down", "robot")
    particle: str | None = None  # "up" for "pick up"
    head: str = ""  # the verb word without its particle ("pick")
    needs_particle: bool = False  # "make" of "make ... appear" is no verb on its own
    takes_with: bool = False  # "with" may name its goal ("align the claw with the ball")

    @property
    def predicate_verb(self) -> str:
        """What the predicate prints: the atomic verb when there is one,
        so "pick up the ball" and "lift the ball" give one predicate."""
        return self.base[0] if len(self.base) == 1 else self.name.replace(" ", "_")


@dataclass(frozen=True)
class Rel:
    concept: str
    word: str
    path_to: bool = False  # "to the left of": a path to the place


@dataclass(frozen=True)
class Noun:
    kind: str  # a thing type, or region / cell / board / group / thing / robot / speaker
    noun: str  # canonical noun


@dataclass(frozen=True)
class Sense:
    cat: str
    value: Any = None
    plural: bool = False
    form: str = ""  # "past", "ing", "s" for verbs
    cost: float = 0  # a second sense of a word costs a little: "table" is first a table


@dataclass(eq=False)  # identity hash: lexicons are cached and used as cache keys
class Lexicon:
    senses: dict[str, list[Sense]] = field(default_factory=dict)
    fillers: set[str] = field(default_factory=set)
    verbs: dict[str, Verb] = field(default_factory=dict)
    atomic: dict[str, str] = field(default_factory=dict)  # atomic verb -> action schema
    concepts: dict[str, int] = field(default_factory=dict)  # spatial concept -> landmarks
    superlatives: dict[str, str] = field(default_factory=dict)  # superlative -> concept
    particles: set[str] = field(default_factory=set)

    def add(self, phrase: str, sense: Sense) -> None:
        phrase = " ".join(phrase.lower().split())
        bucket = self.senses.setdefault(phrase, [])
        if sense not in bucket:
            bucket.append(sense)

    def lookup(self, token: str) -> list[Sense]:
        return self.senses.get(token, [])

    def phrases(self) -> list[tuple[str, ...]]:
        """Multi-word entries, for the tokenizer to merge."""
        return [tuple(p.split(" ")) for p in self.senses if " " in p]

    def verb_with_particle(self, head: str, particle: str) -> Verb | None:
        """The entry for a verb whose particle came after its object."""
        return self.verbs.get(f"{head} {particle}")

    def signature(self, token: str) -> str:
        """The token the grammar sees: the sorted set of the word's categories."""
        cats = sorted({s.cat for s in self.lookup(token)})
        return "|".join(cats)


# ----- inflection ------------------------------------------------------------
_VOWELS = "aeiou"


def plural_forms(noun: str) -> list[str]:
    last = noun.split(" ")[-1]
    stem = noun[: len(noun) - len(last)]
    if last.endswith(("s", "x", "ch", "sh", "z")):
        forms = [last + "es"]
    elif last.endswith("y") and last[-2:-1] not in _VOWELS:
        forms = [last[:-1] + "ies"]
    else:
        forms = [last + "s"]
    if last in ("piece",):
        forms = ["pieces"]
    return [stem + f for f in forms]


def _double_final(word: str) -> bool:
    # stop -> stopped, drop -> dropping; but not open -> opened, visit
    return (len(word) >= 3 and word[-1] not in _VOWELS + "wxy" and word[-2] in _VOWELS
            and word[-3] not in _VOWELS and len(word) <= 4)


def verb_forms(verb: str) -> dict[str, list[str]]:
    """Regular inflections of a verb (the first word of a phrase inflects)."""
    head, *rest = verb.split(" ")
    tail = (" " + " ".join(rest)) if rest else ""
    if head.endswith("e") and not head.endswith("ee"):
        past, ing = head + "d", head[:-1] + "ing"
    elif head.endswith("y") and head[-2:-1] not in _VOWELS:
        past, ing = head[:-1] + "ied", head + "ing"
    elif _double_final(head):
        past, ing = head + head[-1] + "ed", head + head[-1] + "ing"
    else:
        past, ing = head + "ed", head + "ing"
    third = plural_forms(head)[0]
    if head in ("put", "set", "let", "cut", "shut"):
        past = head
    return {"past": [past + tail], "ing": [ing + tail], "s": [third + tail]}


# ----- building ----------------------------------------------------------------
def _words(c: Checker, value: Any, line: int, what: str) -> list[str]:
    if isinstance(value, str):
        value = [value]
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        value = [str(value)]
    if not isinstance(value, list) or not value:
        raise c.fail(line, f"{what} must be a list of words")
    out = []
    for w in value:
        if isinstance(w, (int, float)) and not isinstance(w, bool):
            w = str(w)
        if not isinstance(w, str) or not w.strip():
            raise c.fail(line, f"{what} must be a list of words, not {w!r}")
        out.append(" ".join(w.lower().split()))
    return out


def _section(kb: KnowledgeBase, name: str) -> tuple[Any, Checker]:
    if name not in kb.sections:
        raise FileError("knowledge", None, f"no knowledge file defines '{name}'")
    data, path = kb.sections[name]
    return data, Checker(path)


def _simple_list(lex: Lexicon, kb: KnowledgeBase, section: str, cat: str, value: Any = None) -> None:
    data, c = _section(kb, section)
    for w in _words(c, data, getattr(data, "line", 1), f"'{section}'"):
        lex.add(w, Sense(cat, value if value is not None else w))


def _keyed_lists(lex: Lexicon, kb: KnowledgeBase, section: str, cat: str, convert=lambda k: k) -> None:
    data, c = _section(kb, section)
    m = c.mapping(data, 1, f"'{section}'")
    for key, words in m.items():
        try:
            value = convert(key)
        except ValueError:
            raise c.fail(m.key_line(key), f"'{key}' is not a valid entry of '{section}'") from None
        for w in _words(c, words, m.key_line(key), f"'{section}: {key}'"):
            lex.add(w, Sense(cat, value))


def _add_verbs(lex: Lexicon, kb: KnowledgeBase) -> None:
    data, c = _section(kb, "particles")
    lex.particles = set(_words(c, data, getattr(data, "line", 1), "'particles'"))
    data, c = _section(kb, "atomic")
    atomic = c.mapping(data, 1, "'atomic'")
    for name, spec in atomic.items():
        spec = c.mapping(spec, atomic.key_line(name), f"atomic verb '{name}'")
        c.keys(spec, {"action"}, f"atomic verb '{name}'")
        lex.atomic[name] = c.text(spec, "action", None) or ""
    data, c = _section(kb, "verbs")
    verbs = c.mapping(data, 1, "'verbs'")
    frames_ok = {"object goal", "object", "goal", "none"}
    for name, spec in verbs.items():
        what = f"verb '{name}'"
        spec = c.mapping(spec, verbs.key_line(name), what)
        c.keys(spec, {"words", "base", "frame", "goal", "forms", "with"}, what)
        takes_with = c.boolean(spec, "with", False)
        base = tuple(_words(c, spec.get("base", [name]), spec.key_line("base"), f"'base' of {what}"))
        for b in base:
            if b not in lex.atomic:
                raise c.fail(spec.key_line("base"), f"{what} reduces to '{b}', which is not an atomic verb")
        frames = tuple(_words(c, spec.get("frame", ["object"]), spec.key_line("frame"), f"'frame' of {what}"))
        for f in frames:
            if f not in frames_ok:
                raise c.fail(spec.key_line("frame"), f"unknown frame '{f}' (known: {', '.join(sorted(frames_ok))})")
        goal = c.text(spec, "goal", None)
        forms = _words(c, spec["forms"], spec.key_line("forms"), "'forms'") if "forms" in spec else []
        for word in _words(c, spec.get("words", [name]), spec.key_line("words"), f"'words' of {what}"):
            parts = word.split(" ")
            particle = parts[1] if len(parts) == 2 and parts[1] in lex.particles else None
            entry = Verb(name=name, base=base, frames=frames, goal=goal, particle=particle, head=parts[0],
                         takes_with=takes_with)
            lex.verbs[word] = entry
            lex.add(word, Sense("V", entry))
            for form, inflected in verb_forms(word).items():
                for f in inflected:
                    lex.add(f, Sense("V", entry, form=form))
            if word == name:
                for f in forms:
                    lex.add(f, Sense("V", entry, form="past"))
    # The head of a particle verb must be a verb token of its own, so that
    # "make a diamond appear" parses as make ... appear.
    for entry in list(lex.verbs.values()):
        if entry.particle and not any(s.cat == "V" for s in lex.lookup(entry.head)):
            head = Verb(name=entry.head, base=entry.base, frames=entry.frames, head=entry.head,
                        needs_particle=True)
            lex.add(entry.head, Sense("V", head))
            for form, inflected in verb_forms(entry.head).items():
                for f in inflected:
                    lex.add(f, Sense("V", head, form=form))
    for p in lex.particles:
        lex.add(p, Sense("PRT", p))


def _add_nouns(lex: Lexicon, kb: KnowledgeBase) -> None:
    for t in kb.types.values():
        for w in (t.name, *t.words):
            n = Noun(kind=t.name, noun=t.name)
            lex.add(w, Sense("N", n))
            for p in plural_forms(w):
                lex.add(p, Sense("N", n, plural=True))
    data, c = _section(kb, "nouns")
    nouns = c.mapping(data, 1, "'nouns'")
    kinds = {"region", "cell", "board", "group", "thing", "robot", "speaker", "here"}
    for name, spec in nouns.items():
        what = f"noun '{name}'"
        spec = c.mapping(spec, nouns.key_line(name), what)
        c.keys(spec, {"words", "kind"}, what)
        kind = c.text(spec, "kind", None)
        if kind not in kinds:
            raise c.fail(spec.key_line("kind"), f"{what} needs a kind: one of {', '.join(sorted(kinds))}")
        n = Noun(kind=kind, noun=name)
        type_words = {w for t in kb.types.values() for w in (t.name, *t.words)}
        for w in _words(c, spec.get("words", [name]), spec.key_line("words"), f"'words' of {what}"):
            # "table" is a table where there is one, else the board: the
            # second sense of a word that names a kind of thing costs a little.
            extra = 0.1 if w in type_words else 0
            lex.add(w, Sense("N", n, cost=extra))
            if kind not in ("robot", "speaker", "here"):
                for p in plural_forms(w):
                    lex.add(p, Sense("N", n, plural=True, cost=extra))
    data, c = _section(kb, "units")
    units = c.mapping(data, 1, "'units'")
    for w in _words(c, units.get("words"), units.key_line("words"), "'units: words'"):
        lex.add(w, Sense("UNIT", w))
        for p in plural_forms(w):
            lex.add(p, Sense("UNIT", w, plural=True))


def _add_spatial(lex: Lexicon, kb: KnowledgeBase) -> None:
    data, c = _section(kb, "concepts")
    concepts = c.mapping(data, 1, "'concepts'")
    for name, spec in concepts.items():
        spec = c.mapping(spec, concepts.key_line(name), f"concept '{name}'")
        c.keys(spec, {"landmarks"}, f"concept '{name}'")
        lex.concepts[name] = c.integer(spec, "landmarks", 1)
    data, c = _section(kb, "relations")
    rels = c.mapping(data, 1, "'relations'")
    for name, spec in rels.items():
        what = f"relation '{name}'"
        spec = c.mapping(spec, rels.key_line(name), what)
        c.keys(spec, {"words", "concept", "direction"}, what)
        concept = c.text(spec, "concept", None)
        if concept not in lex.concepts:
            raise c.fail(spec.key_line("concept"), f"{what} names unknown concept '{concept}'")
        direction = c.boolean(spec, "direction", False)
        for w in _words(c, spec.get("words"), spec.key_line("words"), f"'words' of {what}"):
            path_to = w.startswith("to ") and w != "to"
            rel = Rel(concept=concept, word=w, path_to=path_to)
            if concept == "to":
                lex.add(w, Sense("TO", rel))
            elif concept == "from":
                lex.add(w, Sense("FROM", rel))
            elif w.endswith((" of", " to", " with", " from")) or w in ("of",):
                lex.add(w, Sense("P", rel))
            elif direction:
                lex.add(w, Sense("DIR", rel))
            else:
                lex.add(w, Sense("P", rel))


def _add_function_words(lex: Lexicon, kb: KnowledgeBase) -> None:
    _keyed_lists(lex, kb, "determiners", "DET", lambda k: {"definite": "the", "indefinite": "a"}.get(k, k))
    _keyed_lists(lex, kb, "quantifiers", "QUANT")
    number_names = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
                    "eight": 8, "nine": 9, "ten": 10}
    _keyed_lists(lex, kb, "numbers", "NUM", lambda k: number_names[k] if k in number_names else int(k))
    _keyed_lists(lex, kb, "ordinals", "ORD", int)
    _keyed_lists(lex, kb, "sizes", "SIZE")
    _keyed_lists(lex, kb, "positions", "POS")
    _keyed_lists(lex, kb, "pronouns", "PRON")
    data, c = _section(kb, "superlatives")
    sup = c.mapping(data, 1, "'superlatives'")
    for name, spec in sup.items():
        spec = c.mapping(spec, sup.key_line(name), f"superlative '{name}'")
        c.keys(spec, {"words", "concept"}, f"superlative '{name}'")
        lex.superlatives[name] = c.text(spec, "concept", name) or name
        for w in _words(c, spec.get("words"), spec.key_line("words"), f"'words' of superlative '{name}'"):
            lex.add(w, Sense("SUPER", name))
    for section, cat in (("single", "SINGLE"), ("other", "OTHER"), ("of", "OF"), ("with", "WITH"), ("clear", "CLEAR"), ("relative", "REL"), ("copula", "COP"),
                         ("participles", "PART"), ("holding", "HOLD"), ("polite", "POLITE"),
                         ("conjunctions", "CONJ")):
        _simple_list(lex, kb, section, cat)
    data, c = _section(kb, "questions")
    qs = c.mapping(data, 1, "'questions'")
    cats = {"where": "WHERE", "what": "WHAT", "which": "WHICH", "how many": "HOWMANY", "why": "WHY",
            "when": "WHEN"}
    for key, words in qs.items():
        if key not in cats:
            raise c.fail(qs.key_line(key), f"unknown question word kind '{key}' (known: {', '.join(cats)})")
        for w in _words(c, words, qs.key_line(key), f"'questions: {key}'"):
            lex.add(w, Sense(cats[key], key))
    for section, cat in (("auxiliaries", "AUX"), ("have", "HAVE"), ("there", "THERE"), ("negation", "NOT"),
                         ("colour nouns", "COLORN"), ("support", "SUPPORT"), ("contain", "CONTAIN")):
        _simple_list(lex, kb, section, cat)
    _keyed_lists(lex, kb, "owner", "OWNER")
    data, c = _section(kb, "fillers")
    lex.fillers = set(_words(c, data, getattr(data, "line", 1), "'fillers'"))
    for p in ("one", "ones"):
        lex.add(p, Sense("ONE", p, plural=p == "ones"))
    lex.add("(", Sense("LP"))
    lex.add(")", Sense("RP"))
    lex.add(NUMBER, Sense("NUM", None))


def _add_colors(lex: Lexicon, kb: KnowledgeBase) -> None:
    for col in kb.colors.values():
        for w in (col.name, *col.words):
            lex.add(w, Sense("COLOR", col.name))


def build_lexicon(kb: KnowledgeBase) -> Lexicon:
    lex = Lexicon()
    _add_verbs(lex, kb)
    _add_nouns(lex, kb)
    _add_spatial(lex, kb)
    _add_function_words(lex, kb)
    _add_colors(lex, kb)
    return lex


@lru_cache(maxsize=1)
def lexicon() -> Lexicon:
    """The lexicon of the built-in knowledge base, built once (and cached on disk)."""
    from karel_nlu.cache import cached, signature
    from karel_nlu.paths import knowledge_dir

    return cached("lexicon", signature(knowledge_dir()), lambda: build_lexicon(knowledge()))


def describe(lex: Lexicon, word: str) -> str:
    """Human-readable categories of a word, for `karel parse` (like the paper's Table 3)."""
    names = {"V": "verb", "PRT": "particle", "N": "noun", "UNIT": "unit", "COLOR": "colour",
             "SIZE": "size", "POS": "position", "SUPER": "superlative", "ORD": "ordinal", "NUM": "number",
             "DET": "determiner", "QUANT": "quantifier", "SINGLE": "single", "OTHER": "other",
             "PRON": "pronoun", "ONE": "one", "P": "spatial relation", "DIR": "direction", "TO": "to",
             "FROM": "from", "REL": "relative", "COP": "copula", "PART": "participle", "HOLD": "holding",
             "POLITE": "polite", "CONJ": "conjunction", "LP": "(", "RP": ")"}
    cats = sorted({names.get(s.cat, s.cat) for s in lex.lookup(word)})
    return "/".join(cats) or "?"

