"""Stanza's English dependency parse as a second way into the STP.

`karel --parser stanza` reads the sentence with Stanza (tokenize, pos,
lemma, depparse) when the `stanza` extra and its English models are
installed, and turns the Universal Dependencies tree into the same
predicates the default parser builds. Nothing here ever downloads: without
the package or its models `convert_with_stanza` raises `StanzaUnavailable`,
whose message says how to install them, and the caller falls back to the
default NLTK parser.

How a tree becomes predicates. The tree decides what the default parser has
to guess: which words form one noun phrase, what each prepositional phrase
belongs to, where one command ends and the next begins. The project's own
grammar (grammar.py) and semantic actions (semantics.py) do the rest, so
one meaning gives one predicate whichever parser read it:

- every noun phrase of the tree (an object, a landmark) is built bottom-up
  from its head into an opaque NP "slot": its own words (determiner,
  adjectives, numbers, noun) are derived with the grammar's NP0 rules, its
  dependents ("in the corner", "that is on the box") are attached to it and
  to nothing else;
- the other words (verbs, particles, prepositions, measures, polite words,
  conjunctions) are laid out in sentence order around the slots and derived
  with the grammar's rules from ROOT down, where NP can only be a slot.

"put the red block on the cube in the corner" thus has the one reading the
tree gives ("in the corner" belongs to "cube"), while ambiguities of the
words themselves ("tower" is a thing and a stack) stay open for the world to
decide, as they do with the default parser.

The CoNLL-U reader needs no library, so the conversion is tested on
hand-written parses without Stanza or its models.
"""

from __future__ import annotations

import importlib
import itertools
import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any

from karel_nlu.errors import FileError, KarelError
from karel_nlu.stp.convert import MAX_READINGS, Conversion, NotUnderstood, Reading, resolve_one
from karel_nlu.stp.grammar import RULES, Rule
from karel_nlu.stp.lexicon import NUMBER, Lexicon, lexicon
from karel_nlu.stp.parser import PER_EDGE, Alt
from karel_nlu.stp.semantics import Actions, leaf
from karel_nlu.stp.semantics import Sequence as Commands
from karel_nlu.stp.tokens import InputError, UnknownWord, Word, check_input, lattice, speller, words

PROCESSORS = ("tokenize", "pos", "lemma", "depparse")

INSTALL = ("To use it, install the extra and Stanza's English models on a machine with network:\n"
           "  pip install 'karel-nlu[stanza]'\n"
           "  python -c \"import stanza; stanza.download('en')\"\n"
           "Meanwhile karel falls back to the default NLTK parser.")


class StanzaUnavailable(KarelError):
    """`--parser stanza` asked for, but Stanza or its English models are missing."""

    kind = "stanza_unavailable"


class ConlluError(FileError):
    """A CoNLL-U text that is not well formed, located as SOURCE:LINE."""

    kind = "conllu"


# ----- CoNLL-U -----------------------------------------------------------------
@dataclass(frozen=True)
class UDToken:
    """One syntactic word of a Universal Dependencies tree (a CoNLL-U line)."""

    id: int
    form: str
    lemma: str
    upos: str
    xpos: str = "_"
    feats: tuple[tuple[str, str], ...] = ()
    head: int = 0
    deprel: str = "root"

    def feat(self, name: str) -> str | None:
        return dict(self.feats).get(name)

    def line(self) -> str:
        feats = "|".join(f"{k}={v}" for k, v in self.feats) or "_"
        return "\t".join((str(self.id), self.form, self.lemma, self.upos, self.xpos, feats,
                          str(self.head), self.deprel, "_", "_"))


@dataclass(frozen=True)
class UDSentence:
    """A dependency tree: tokens 1..n, each pointing at its head (0: the root)."""

    tokens: tuple[UDToken, ...]
    text: str = ""
    sent_id: str | None = None
    line: int = field(default=0, compare=False)  # its first line in its CoNLL-U text

    @property
    def root(self) -> UDToken:
        return next(t for t in self.tokens if t.head == 0)

    def children(self, tok: UDToken) -> list[UDToken]:
        return self._children.get(tok.id, [])

    def subtree(self, tok: UDToken) -> list[UDToken]:
        """The token and everything below it, in sentence order."""
        out, todo = [], [tok]
        while todo:
            t = todo.pop()
            out.append(t)
            todo.extend(self.children(t))
        return sorted(out, key=lambda t: t.id)

    @cached_property
    def _children(self) -> dict[int, list[UDToken]]:
        kids: dict[int, list[UDToken]] = {}
        for t in self.tokens:
            kids.setdefault(t.head, []).append(t)
        return kids

    def conllu(self) -> str:
        head = [f"# sent_id = {self.sent_id}"] if self.sent_id else []
        head += [f"# text = {self.text}"] if self.text else []
        return "\n".join(head + [t.line() for t in self.tokens]) + "\n"


def read_conllu(text: str, source: str = "<conllu>") -> list[UDSentence]:
    """The sentences of a CoNLL-U text. Columns are tab-separated (a line
    without tabs may use runs of spaces, for hand-written parses); comment
    lines keep `text` and `sent_id`; multiword-token ranges (1-2) and empty
    nodes (1.1) are skipped, since the tree is over syntactic words."""
    sentences: list[UDSentence] = []
    block: list[tuple[int, UDToken]] = []
    meta: dict[str, str] = {}
    start = 0
    for n, line in enumerate(text.splitlines() + [""], 1):
        if not line.strip():
            if block:
                sentences.append(_sentence(block, meta, source, start))
            block, meta, start = [], {}, 0
            continue
        start = start or n
        if line.startswith("#"):
            key, eq, value = line[1:].partition("=")
            if eq and key.strip() in ("text", "sent_id"):
                meta[key.strip()] = value.strip()
        else:
            fields = _fields(line, source, n)
            if "-" in fields[0] or "." in fields[0]:
                _check_skipped_id(fields[0], source, n)
                continue
            block.append((n, _token(fields, source, n)))
    return sentences


def _fields(line: str, source: str, n: int) -> list[str]:
    fields = line.split("\t")
    if len(fields) != 10 and "\t" not in line:
        fields = line.split()
    if len(fields) != 10:
        raise ConlluError(source, n, f"a token line needs 10 columns (ID FORM LEMMA UPOS XPOS FEATS "
                                     f"HEAD DEPREL DEPS MISC), this one has {len(fields)}")
    return fields


def _check_skipped_id(value: str, source: str, n: int) -> None:
    sep = "-" if "-" in value else "."
    parts = value.split(sep)
    if len(parts) != 2 or not all(p.isdigit() for p in parts):
        raise ConlluError(source, n, f"'{value}' is not a token id (1, 1-2 or 1.1)")


def _token(fields: list[str], source: str, n: int) -> UDToken:
    tid, form, lemma, upos, xpos, feats, head, deprel = fields[:8]
    if not tid.isdigit() or int(tid) < 1:
        raise ConlluError(source, n, f"'{tid}' is not a token id (1, 1-2 or 1.1)")
    if not head.isdigit():
        raise ConlluError(source, n, f"the head of token {tid} must be a token id or 0, not '{head}'")
    if form in ("", "_") and lemma in ("", "_"):
        raise ConlluError(source, n, f"token {tid} has no form")
    if deprel in ("", "_"):
        raise ConlluError(source, n, f"token {tid} has no dependency relation")
    pairs = []
    for item in ([] if feats == "_" else feats.split("|")):
        key, eq, value = item.partition("=")
        if not eq or not key or not value:
            raise ConlluError(source, n, f"feature '{item}' of token {tid} is not Name=Value")
        pairs.append((key, value))
    return UDToken(int(tid), form, lemma, upos, xpos, tuple(pairs), int(head), deprel)


def _sentence(block: list[tuple[int, UDToken]], meta: dict[str, str], source: str,
              start: int) -> UDSentence:
    """Check that the block is one tree: ids 1..n in order, heads among them,
    one root, no cycles."""
    tokens = tuple(t for _, t in block)
    lines = {t.id: n for n, t in block}
    for i, (n, t) in enumerate(block, 1):
        if t.id != i:
            raise ConlluError(source, n, f"token ids must run 1, 2, 3 ...: expected {i}, found {t.id}")
        if t.head > len(tokens):
            raise ConlluError(source, n, f"token {t.id} has head {t.head}, but the sentence has "
                                         f"{len(tokens)} tokens")
        if t.head == t.id:
            raise ConlluError(source, n, f"token {t.id} is its own head")
    roots = [t for t in tokens if t.head == 0]
    if len(roots) != 1:
        where = lines[roots[1].id] if roots else block[0][0]
        raise ConlluError(source, where, f"a sentence needs exactly one root (head 0), this one has "
                                         f"{len(roots)}")
    for t in tokens:
        seen, up = set(), t
        while up.head:
            if up.id in seen:
                raise ConlluError(source, lines[t.id], f"token {t.id} is in a cycle of heads")
            seen.add(up.id)
            up = tokens[up.head - 1]
    text = meta.get("text") or " ".join(t.form for t in tokens)
    return UDSentence(tokens, text, meta.get("sent_id"), start)


def merge_sentences(sentences: Sequence[UDSentence]) -> UDSentence:
    """Several sentences as one instruction ("lift the ball. put it on the
    box"): each later root hangs from the first as a parataxis, which the
    conversion reads as the next command."""
    if len(sentences) == 1:
        return sentences[0]
    tokens: list[UDToken] = []
    first_root = 0
    for s in sentences:
        offset = len(tokens)
        for t in s.tokens:
            head = t.head + offset if t.head else first_root
            tokens.append(replace(t, id=t.id + offset, head=head,
                                  deprel="parataxis" if head and not t.head else t.deprel))
        first_root = first_root or s.root.id + offset
    return UDSentence(tuple(tokens), " ".join(s.text for s in sentences), sentences[0].sent_id,
                      sentences[0].line)


# ----- from a tree to predicates ------------------------------------------------------
# Dependents that belong to the phrase above them (the preposition, the copula
# and subject of a relative clause), and measures ("two squares").
_CLAUSE = frozenset({"case", "cop", "mark", "aux", "aux:pass", "nsubj", "nsubj:pass", "expl"})
_MEASURE = frozenset({"obl:npmod", "nmod:npmod", "obl:unmarked", "nmod:unmarked", "obl:tmod",
                      "nmod:tmod", "npadvmod"})
_COMMAND = frozenset({"conj", "parataxis"})
_AFTER_HEAD = frozenset({"flat", "fixed", "compound", "goeswith"})  # still part of the noun


class _NoSense(Exception):
    """Words of the tree that no rule of the grammar accepts."""

    def __init__(self, tokens: Iterable[UDToken]):
        self.tokens = sorted(tokens, key=lambda t: t.id)
        super().__init__(" ".join(t.form for t in self.tokens))


@dataclass(frozen=True)
class _Slot:
    """A noun phrase of the tree, already built: an NP leaf for the grammar."""

    at: int  # the id of its first token, for sentence order
    alts: tuple[Alt, ...]


Piece = UDToken | _Slot


def _position(p: Piece) -> int:
    return p.id if isinstance(p, UDToken) else p.at


def _token_words(tok: UDToken) -> list[Word]:
    """The token as the default tokenizer would have it: lower case,
    contractions expanded ("n't" -> "not"), numerals marked."""
    if tok.form.isdigit():
        return [Word(NUMBER, int(tok.form))]
    try:
        return words(tok.form)
    except InputError:
        return [Word(tok.form.lower())]


def _apply(action: Callable, combo: tuple[Alt, ...], label: str, cost: int = 0) -> list[Alt]:
    """One semantic action on one combination of meanings, as the default
    parser applies it: None rejects, a list gives meanings with extra costs."""
    result = action(*(a.value for a in combo))
    if result is None:
        return []
    cost += sum(a.cost for a in combo)
    corrections = tuple(c for a in combo for c in a.corrections)
    pairs = result if isinstance(result, list) else [(result, 0)]
    return [Alt(cost + extra, value, corrections, label, combo) for value, extra in pairs]


def _cheapest(alts: Iterable[Alt], k: int = PER_EDGE) -> list[Alt]:
    seen: dict[Any, Alt] = {}
    for a in sorted(alts, key=lambda a: a.cost):
        seen.setdefault(a.value, a)
    return list(seen.values())[:k]


class _Derivation:
    """The grammar's rules over a laid-out span of words and NP slots.

    A small top-down parser with memo: grammar.py has no left recursion
    outside NP, and NP is never expanded here: it is only ever a slot, a
    noun phrase the tree has already built."""

    def __init__(self, leaves: dict[int, list[tuple[int, str, Alt]]], rules: dict[str, list[Rule]],
                 actions: dict[str, Callable]):
        self.leaves = leaves
        self.rules = rules
        self.actions = actions
        self.memo: dict[tuple[str, int], list[tuple[int, Alt]]] = {}

    def derive(self, sym: str, i: int) -> list[tuple[int, Alt]]:
        key = (sym, i)
        if key in self.memo:
            return self.memo[key]
        self.memo[key] = []  # a rule that would recurse on the same span finds nothing
        out = [(end, a) for end, cat, a in self.leaves.get(i, ()) if cat == sym]
        if sym != "NP":
            for rule in self.rules.get(sym, ()):
                for end, combo in self._sequence(rule.rhs, i):
                    out.extend((end, a) for a in _apply(self.actions[rule.action], combo, sym, rule.cost))
        by_end: dict[int, list[Alt]] = {}
        for end, a in out:
            by_end.setdefault(end, []).append(a)
        self.memo[key] = [(end, a) for end, alts in by_end.items() for a in _cheapest(alts)]
        return self.memo[key]

    def _sequence(self, rhs: tuple[str, ...], i: int) -> Iterator[tuple[int, tuple[Alt, ...]]]:
        if not rhs:
            yield i, ()
            return
        for j, a in self.derive(rhs[0], i):
            for k, rest in self._sequence(rhs[1:], j):
                yield k, (a, *rest)


class _TreeReader:
    """Builds the meanings of one dependency tree (see the module's docstring)."""

    def __init__(self, sentence: UDSentence, lex: Lexicon):
        self.s = sentence
        self.lex = lex
        self.actions = Actions(lex).table()
        self.rules: dict[str, list[Rule]] = {}
        for r in RULES:
            self.rules.setdefault(r.lhs, []).append(r)
        self.memo: dict[tuple[int, frozenset[int]], tuple[Alt, ...]] = {}

    # ----- the sentence -----------------------------------------------------------
    def readings(self) -> list[Alt]:
        root = self.s.root
        verbs = self._commands(root) if self._is_verb(root) else []
        if verbs:
            commands = {v.id for v in verbs}
            layout = sorted((p for v in verbs for p in self._clause(v, commands)), key=_position)
        else:  # no verb: a bare noun phrase, for the grammar's fragment rule if it has one
            layout = self._np_pieces(root, frozenset())
        alts = self._parse(layout, ("ROOT",))
        if not alts:
            raise _NoSense(self.s.tokens)
        return alts

    def _is_verb(self, tok: UDToken) -> bool:
        """A verb by its tag or by the lexicon. Not by Mood=Imp: a command
        after "could you" is an infinitive, and taggers miss imperatives."""
        senses = [s for w in _token_words(tok) for s in self.lex.lookup(w.text)]
        return tok.upos == "VERB" or any(s.cat == "V" for s in senses)

    def _commands(self, verb: UDToken) -> list[UDToken]:
        """The verb and the verbs coordinated with it: one command each."""
        out = [verb]
        for c in self.s.children(verb):
            if c.deprel in _COMMAND and self._is_verb(c):
                out.extend(self._commands(c))
        return sorted(out, key=lambda t: t.id)

    def _clause(self, verb: UDToken, commands: set[int]) -> list[Piece]:
        """A command's words in order, its object and its landmarks as slots.
        A phrase that cannot be a destination but describes the object
        ("take the ball from the box") goes to the object, as the default
        grammar reads it."""
        kids = [c for c in self.s.children(verb) if c.id not in commands]
        objects = [c for c in kids if c.deprel == "obj"]
        pieces: list[Piece] = [verb]
        sources: list[tuple[Alt, ...]] = []
        for c in kids:
            if c.deprel == "obj":
                continue
            if not self._has_landmark(c):
                pieces.extend(self._words(self.s.subtree(c)))
                continue
            chosen = self._choose(c, ("GOAL",))
            if chosen is None and len(objects) == 1:
                source = self._choose(c, ("PPM", "RC"))
                if source is not None:
                    sources.append(source[1])
                    continue
            if chosen is None:
                raise _NoSense(self.s.subtree(c))
            pieces.extend(chosen[0])
        for o in objects:
            pieces.extend(self._np_pieces(o, frozenset(), sources))
        return sorted(pieces, key=_position)

    def _has_landmark(self, tok: UDToken) -> bool:
        """Whether a phrase relates to a thing: "on the box", "next to it"."""
        return any(k.deprel == "case" or self._has_landmark(k) for k in self.s.children(tok)
                   if k.deprel not in _MEASURE)

    # ----- phrases with a landmark ----------------------------------------------------
    def _choose(self, tok: UDToken, starts: tuple[str, ...]) -> tuple[list[Piece], tuple[Alt, ...]] | None:
        """The first layout of the phrase under `tok` that the grammar derives
        as one of `starts`: all words ("to the left", "that you are holding");
        a relation phrase around a landmark below ("on top of | the box",
        "to the left of | the box", "next to | the table"); or `tok` itself as
        the landmark after its preposition ("on | the blue tower")."""
        error: _NoSense | None = None
        for layout in self._layouts(tok):
            try:
                pieces = layout()
            except _NoSense as exc:
                error = error or exc
                continue
            if pieces is not None and (alts := self._parse(pieces, starts)):
                return pieces, tuple(alts)
        if error is not None:
            raise error
        return None

    def _layouts(self, tok: UDToken) -> Iterator[Callable[[], list[Piece] | None]]:
        sub = self.s.subtree(tok)
        yield lambda: self._words(sub)
        for m in self.s.children(tok):
            if m.deprel.split(":")[0] in ("nmod", "obl") and m.deprel not in _MEASURE and any(
                    k.deprel == "case" for k in self.s.children(m)):
                yield lambda m=m: self._around(sub, m)
        yield lambda: self._around([], tok)

    def _around(self, outer: list[UDToken], landmark: UDToken) -> list[Piece] | None:
        """The relation's words (the outer phrase without the landmark, plus
        the landmark's own preposition, copula, subject) before the landmark."""
        own = [k for k in self.s.children(landmark) if k.deprel in _CLAUSE or k.deprel in _MEASURE]
        own_ids = frozenset(k.id for k in own)
        inner = {t.id for t in self.s.subtree(landmark)}
        rel = [t for t in outer if t.id not in inner]
        rel += [t for k in own for t in self.s.subtree(k)]
        pieces = self._np_pieces(landmark, own_ids)
        if any(t.id > _position(pieces[0]) for t in rel):
            return None
        return self._words(sorted(rel, key=lambda t: t.id)) + pieces

    # ----- noun phrases -----------------------------------------------------------
    def _np_pieces(self, head: UDToken, handled: frozenset[int],
                   extra: Sequence[tuple[Alt, ...]] = ()) -> list[Piece]:
        """A noun phrase as slots: one, or several joined by their
        conjunctions ("the box and the tower"). `handled`: dependents of the
        head that the phrase above has taken (its preposition ...)."""
        conjuncts = self._conjuncts(head)
        first = self._np(head, handled | {c.id for c in conjuncts})
        for rel in extra:
            first = self._attach(first, rel)
        pieces: list[Piece] = [_Slot(self._start(head, handled), first)]
        for c in conjuncts:
            joints = frozenset(k.id for k in self.s.children(c) if k.deprel in ("cc", "punct"))
            pieces += self._words(t for t in self.s.children(c) if t.id in joints)
            pieces.append(_Slot(self._start(c, joints), self._np(c, joints)))
        return pieces

    def _start(self, head: UDToken, handled: frozenset[int]) -> int:
        """Where a noun phrase starts, without the words the phrase above took."""
        left_out = {t.id for k in self.s.children(head) if k.id in handled for t in self.s.subtree(k)}
        return min(t.id for t in self.s.subtree(head) if t.id not in left_out)

    def _conjuncts(self, head: UDToken) -> list[UDToken]:
        if self._is_number(head):
            return []  # "(5, 2)": the numbers of a cell, not a coordination
        return [c for c in self.s.children(head) if c.deprel == "conj"]

    def _is_number(self, tok: UDToken) -> bool:
        return tok.upos == "NUM" or tok.form.isdigit()

    def _np(self, head: UDToken, handled: frozenset[int]) -> tuple[Alt, ...]:
        key = (head.id, handled)
        if key not in self.memo:
            self.memo[key] = self._build_np(head, handled)
        return self.memo[key]

    def _build_np(self, head: UDToken, handled: frozenset[int]) -> tuple[Alt, ...]:
        """The head's own words (determiner, numbers, adjectives, compounds)
        derived as NP0, then its dependents after it attached in order."""
        core, mods = [head], []
        for k in self.s.children(head):
            if k.id in handled:
                continue
            if k.deprel == "punct" and not self._is_number(head):
                continue
            if k.deprel in _CLAUSE:
                raise _NoSense(self.s.subtree(k))
            if k.id < head.id or k.deprel in _AFTER_HEAD or self._is_number(k) or k.deprel == "punct":
                core.extend(self.s.subtree(k))
            else:
                mods.append(k)
        core.sort(key=lambda t: t.id)
        alts = self._parse(self._words(core, keep_punct=self._is_number(head)), ("NP0",))
        if not alts and mods and self._of_words(mods[0]):
            # "all of them", "two of the blocks": the head is a quantity
            of, rest = mods[0], mods[1:]
            pieces = self._words(core) + self._words(self._of_words(of)) + self._np_pieces(
                of, frozenset(k.id for k in self._of_words(of)))
            alts, mods = self._parse(pieces, ("NP0",)), rest
        result = self._attach(tuple(alts))
        if not result:
            raise _NoSense(core)
        for m in mods:
            result = self._modify(result, m)
        return result

    def _of_words(self, tok: UDToken) -> list[UDToken]:
        """The "of" of "the corner of the board", if that is the dependent's only preposition."""
        cases = [k for k in self.s.children(tok) if k.deprel == "case"]
        return cases if [c.form.lower() for c in cases] == ["of"] else []

    def _modify(self, np: tuple[Alt, ...], mod: UDToken) -> tuple[Alt, ...]:
        """A dependent of a noun: a relation ("in the corner", "that is on
        the box", "nearest to you") or an "of" phrase ("the corner of the board")."""
        chosen = self._choose(mod, ("PPM", "RC"))
        if chosen is not None:
            out = self._attach(np, chosen[1])
        elif of := self._of_words(mod):
            other = self._np(mod, frozenset(k.id for k in of))
            out = self._attach(np, tuple(self._parse(self._words(of), ("OF",))), other)
        else:
            raise _NoSense(self.s.subtree(mod))
        if not out:
            raise _NoSense(self.s.subtree(mod))
        return out

    def _attach(self, *parts: tuple[Alt, ...]) -> tuple[Alt, ...]:
        """A noun phrase from its parts by the grammar's own NP rule for
        them: NP -> NP0 for its words, NP -> NP PPM, NP -> NP RC and
        NP -> NP OF NP for what the tree attaches to it."""
        out = []
        for combo in itertools.product(*parts):
            rhs = tuple(a.label for a in combo)
            for rule in self.rules["NP"]:
                if rule.rhs == rhs:
                    out.extend(_apply(self.actions[rule.action], combo, "NP", rule.cost))
        return tuple(_cheapest(out))

    # ----- laying out and deriving --------------------------------------------------------
    def _words(self, tokens: Iterable[UDToken], keep_punct: bool = False) -> list[Piece]:
        """Tokens as words for the grammar; punctuation only where the
        lexicon knows it (",", ";", "."), or all of it inside a cell."""
        return [t for t in tokens if t.upos != "PUNCT" or keep_punct
                or any(self.lex.lookup(w.text) for w in _token_words(t))]

    def _parse(self, pieces: Sequence[Piece], starts: tuple[str, ...]) -> list[Alt]:
        leaves, n = self._leaves(pieces)
        if n == 0:
            return []
        d = _Derivation(leaves, self.rules, self.actions)
        return _cheapest((a for s in starts for end, a in d.derive(s, 0) if end == n), MAX_READINGS)

    def _leaves(self, pieces: Sequence[Piece]) -> tuple[dict[int, list[tuple[int, str, Alt]]], int]:
        """Lexical leaves: each run of words through the default tokenizer's
        lattice (phrases such as "on top of", spelling corrections, fillers
        dropped), each slot one NP leaf."""
        leaves: dict[int, list[tuple[int, str, Alt]]] = {}
        pos = 0
        for is_slot, group in itertools.groupby(pieces, key=lambda p: isinstance(p, _Slot)):
            if is_slot:
                for slot in group:
                    leaves.setdefault(pos, []).extend((pos + 1, "NP", a) for a in slot.alts)
                    pos += 1
                continue
            lat = lattice([w for t in group for w in _token_words(t)], self.lex)
            for e in lat.edges:
                corrections = ((e.typed, e.text),) if e.typed else ()
                alt = Alt(e.cost, leaf(e), corrections, e.sense.cat, (), (e.text,))
                leaves.setdefault(pos + e.start, []).append((pos + e.end, e.sense.cat, alt))
            pos += len(lat.words)
        return leaves, pos


def from_ud(sentence: UDSentence, lex: Lexicon | None = None) -> Conversion:
    """The readings of a dependency tree: the predicates the default parser
    builds for the same sentence, with the one attachment the tree gives."""
    lex = lex or lexicon()
    shown = tuple(w.text if w.value is None else str(w.value) for t in sentence.tokens
                  for w in _token_words(t))
    lat = lattice([w for t in sentence.tokens if t.upos != "PUNCT" for w in _token_words(t)], lex)
    if lat.unknown:
        word = lat.unknown[0]
        return Conversion(sentence.text, shown, ignored=lat.ignored,
                          error=UnknownWord(word, *speller(lex).nearest(word)))
    try:
        alts = _TreeReader(sentence, lex).readings()
    except _NoSense as exc:
        return Conversion(sentence.text, shown, ignored=lat.ignored, error=_not_understood(sentence, exc))
    readings: dict[tuple, Reading] = {}
    for a in alts:
        commands: Commands = a.value
        predicates = resolve_one(commands.predicates)
        readings.setdefault(predicates, Reading(predicates, a.cost, a.corrections, (), a))
    return Conversion(sentence.text, shown, tuple(readings.values()), lat.ignored)


def _not_understood(sentence: UDSentence, exc: _NoSense) -> NotUnderstood:
    part = " ".join(t.form for t in exc.tokens)
    if len(exc.tokens) == len(sentence.tokens):
        return NotUnderstood(f"I could not make sense of '{sentence.text}' as an instruction, "
                             "the way the dependency parse has it.")
    return NotUnderstood(f"I could not make sense of '{part}' in '{sentence.text}', "
                         "the way the dependency parse has it.")


def from_conllu(text: str, lex: Lexicon | None = None, source: str = "<conllu>") -> Conversion:
    """The readings of a CoNLL-U text, all its sentences one instruction."""
    sentences = read_conllu(text, source)
    if not sentences:
        raise ConlluError(source, None, "there is no sentence in it")
    return from_ud(merge_sentences(sentences), lex)


# ----- Stanza -----------------------------------------------------------------
@dataclass(frozen=True)
class _Models:
    directory: Path
    missing: tuple[str, ...] = ()


def _models() -> _Models:
    """Where Stanza keeps its models ($STANZA_RESOURCES_DIR or its default)
    and which English processors are not there."""
    default = Path.home() / "stanza_resources"
    try:
        default = Path(importlib.import_module("stanza.resources.common").DEFAULT_MODEL_DIR)
    except (ImportError, AttributeError):
        pass
    directory = Path(os.environ.get("STANZA_RESOURCES_DIR") or default)
    missing = [] if (directory / "resources.json").is_file() else ["resources.json"]
    missing += [p for p in PROCESSORS if not _has_files(directory / "en" / p)]
    return _Models(directory, tuple(missing))


def _has_files(path: Path) -> bool:
    return path.is_dir() and any(path.iterdir())


def available() -> tuple[bool, str]:
    """Whether Stanza and its English models are installed, looking only at
    the disk: nothing is downloaded."""
    try:
        stanza = importlib.import_module("stanza")
    except ImportError:
        return False, f"The Stanza parser is not available: the stanza package is not installed.\n{INSTALL}"
    models = _models()
    if models.missing:
        return False, (f"The Stanza parser is not available: its English models are not in "
                       f"{models.directory} (missing: {', '.join(models.missing)}).\n{INSTALL}")
    return True, f"Stanza {getattr(stanza, '__version__', '')} with its English models in {models.directory}"


@lru_cache(maxsize=1)
def _pipeline(directory: str) -> Any:
    """Stanza's English pipeline, loaded once (it takes seconds) and never
    allowed to reach the network: download_method=None."""
    stanza = importlib.import_module("stanza")
    return stanza.Pipeline("en", dir=directory, processors=",".join(PROCESSORS),
                           download_method=None, verbose=False)


def from_stanza(sentence: Any, index: int = 1) -> UDSentence:
    """A Stanza sentence (its `words`: id, text, lemma, upos, xpos, feats,
    head, deprel) as a UDSentence."""
    tokens = []
    for w in sentence.words:
        feats = tuple(tuple(f.split("=", 1)) for f in (w.feats or "").split("|") if "=" in f)
        tokens.append(UDToken(int(w.id), w.text, w.lemma or w.text, w.upos or "X", w.xpos or "_",
                              feats, int(w.head), w.deprel or "dep"))
    return UDSentence(tuple(tokens), getattr(sentence, "text", "") or " ".join(t.form for t in tokens),
                      str(index))


def convert_with_stanza(text: str, lex: Lexicon | None = None) -> Conversion:
    """Like convert.convert, with Stanza's parse deciding the attachments.
    Raises StanzaUnavailable (its message says how to install Stanza) when
    the package or its models are missing or will not load."""
    ok, message = available()
    if not ok:
        raise StanzaUnavailable(message)
    try:
        check_input(text)
    except InputError as exc:
        return Conversion(text, (), error=exc)
    try:
        nlp = _pipeline(str(_models().directory))
    except Exception as exc:  # a broken install must not stop karel: the caller falls back
        raise StanzaUnavailable(f"The Stanza parser is not available: its English pipeline did not "
                                f"load ({exc}).\n{INSTALL}") from exc
    doc = nlp(text)
    sentences = [from_stanza(s, i) for i, s in enumerate(doc.sentences, 1)]
    if not sentences:
        return Conversion(text, (), error=InputError("There is no instruction there."))
    conversion = from_ud(merge_sentences(sentences), lex)
    return replace(conversion, text=text)


__all__ = ["ConlluError", "StanzaUnavailable", "UDSentence", "UDToken", "available", "convert_with_stanza",
           "from_conllu", "from_stanza", "from_ud", "merge_sentences", "read_conllu"]
