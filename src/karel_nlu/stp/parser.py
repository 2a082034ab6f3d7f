"""Chart parsing of a word lattice with NLTK, and reading meanings off the
packed chart without ever enumerating trees.

The lattice's lexical edges (tokens.py) go straight into an NLTK `Chart` as
complete preterminal edges, one per (span, category); NLTK's bottom-up
predict-combine and fundamental rules do the rest. The chart is a packed
forest: `chart.child_pointer_lists(edge)` gives every way an edge was built.
`Forest.values(edge)` computes each edge's meanings bottom-up, memoised,
keeping the cheapest few per edge, so a PP chain with a million readings
costs what its chart costs.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from karel_nlu.errors import KarelError
from karel_nlu.stp.grammar import START, compiled
from karel_nlu.stp.tokens import Edge, Lattice

PER_EDGE = 24  # meanings kept per chart edge (cheapest first)
PER_EDGE_WORK = 3000  # combinations of the parts' meanings tried per edge, at most
PARSE_SECONDS = 1.0  # past this, a sentence is too tangled: see TooTangled


class TooTangled(KarelError):
    kind = "ungrammatical"

    def __init__(self):
        super().__init__("That sentence has too many ways to be read for me to work through: "
                         "please say it in shorter sentences.")


@dataclass(frozen=True)
class Alt:
    """One meaning of a chart edge, with what it cost to get it and how it
    was built (for drawing the parse tree)."""

    cost: int
    value: Any
    corrections: tuple[tuple[str, str], ...] = ()
    label: str = ""
    kids: tuple[Alt, ...] = ()
    words: tuple[str, ...] = ()

    def tree(self):
        """This reading as an nltk.Tree."""
        from nltk.tree import Tree

        if not self.kids:
            return Tree(self.label, [" ".join(self.words)])
        return Tree(self.label, [k.tree() for k in self.kids])


@lru_cache(maxsize=1)
def _rules():
    """NLTK's bottom-up predict-combine and fundamental rules with a
    one-category lookahead: an edge whose next symbol cannot begin with any
    category the lattice has at that position is never built. Same chart
    of complete edges, a fraction of the dead ends."""
    from nltk.parse.chart import BottomUpPredictCombineRule, SingleEdgeFundamentalRule, TreeEdge

    first = first_sets()
    initial = initial_only()

    class Predict(BottomUpPredictCombineRule):
        starts: list = []
        initial_starts: set = {0}

        def apply(self, chart, grammar, edge):
            if edge.is_incomplete():
                return
            end = edge.end()
            here = self.starts[end] if end < len(self.starts) else frozenset()
            at_start = edge.start() in self.initial_starts
            for prod in grammar.productions(rhs=edge.lhs()):
                rhs = prod.rhs()
                if len(rhs) > 1 and not (first[rhs[1]] & here):
                    continue
                if not at_start and prod.lhs() in initial:
                    continue  # a question or a whole utterance only starts at the first word
                new_edge = TreeEdge(edge.span(), prod.lhs(), rhs, 1)
                if chart.insert(new_edge, (edge,)):
                    yield new_edge

    class Fundamental(SingleEdgeFundamentalRule):
        starts: list = []

        def _ok(self, edge) -> bool:
            if edge.is_complete():
                return True
            end = edge.end()
            return end < len(self.starts) and bool(first[edge.nextsym()] & self.starts[end])

        def _apply_complete(self, chart, grammar, right_edge):
            for left_edge in chart.select(end=right_edge.start(), is_complete=False, nextsym=right_edge.lhs()):
                new_edge = left_edge.move_dot_forward(right_edge.end())
                if self._ok(new_edge) and chart.insert_with_backpointer(new_edge, left_edge, right_edge):
                    yield new_edge

        def _apply_incomplete(self, chart, grammar, left_edge):
            for right_edge in chart.select(start=left_edge.end(), is_complete=True, lhs=left_edge.nextsym()):
                new_edge = left_edge.move_dot_forward(right_edge.end())
                if self._ok(new_edge) and chart.insert_with_backpointer(new_edge, left_edge, right_edge):
                    yield new_edge

    return Predict(), Fundamental()


@lru_cache(maxsize=1)
def initial_only() -> frozenset:
    """Symbols that can only begin at the first word (or right after an
    opening "could you"): the start symbol and those found only at the left
    edge of rules for such symbols (QUERY, CLAIM). Predicting them inside a
    sentence is wasted work."""
    grammar, _ = compiled()
    out = {grammar.start()}
    changed = True
    while changed:
        changed = False
        for sym in {p.lhs() for p in grammar.productions()} - out:
            uses = [(p, i) for p in grammar.productions() for i, r in enumerate(p.rhs()) if r == sym]
            # at the left edge of an initial symbol, or right after its leading POLITE
            if uses and all(p.lhs() in out and (i == 0 or (i == 1 and p.rhs()[0].symbol() == "POLITE"))
                            for p, i in uses):
                out.add(sym)
                changed = True
    return frozenset(out)


@lru_cache(maxsize=1)
def first_sets() -> dict:
    """For each grammar symbol, the lexical categories it can begin with."""

    grammar, _ = compiled()
    first: dict = {}
    lhs_syms = {p.lhs() for p in grammar.productions()}
    for p in grammar.productions():
        for sym in p.rhs():
            if sym not in lhs_syms:
                first[sym] = {sym.symbol()}
    for sym in lhs_syms:
        first.setdefault(sym, set())
    changed = True
    while changed:
        changed = False
        for p in grammar.productions():
            head = p.rhs()[0]
            add = first[head] - first[p.lhs()]
            if add:
                first[p.lhs()] |= add
                changed = True
    return {k: frozenset(v) for k, v in first.items()}


def build_chart(lat: Lattice):
    """Run NLTK's bottom-up chart parser over the lattice."""
    from nltk.grammar import Nonterminal
    from nltk.parse.chart import Chart, TreeEdge

    grammar, _ = compiled()
    n = len(lat.words)
    chart = Chart([w.text for w in lat.words])
    lexical: dict[tuple[int, int, str], list[Edge]] = {}
    for e in lat.edges:
        lexical.setdefault((e.start, e.end, e.sense.cat), []).append(e)
    starts: list[set] = [set() for _ in range(n)]
    for (i, _, cat) in lexical:
        starts[i].add(cat)
    agenda = []
    for (i, j, cat) in lexical:
        edge = TreeEdge((i, j), Nonterminal(cat), tuple(w.text for w in lat.words[i:j]), dot=j - i)
        if chart.insert(edge, ()):
            agenda.append(edge)
    rules = _rules()
    initial_starts = {0} | {j for (i, j, cat) in lexical if i == 0 and cat == "POLITE"}
    for r in rules:
        r.starts = starts
        r.initial_starts = initial_starts
    agenda.reverse()
    deadline = time.perf_counter() + PARSE_SECONDS
    done = 0
    while agenda:
        done += 1
        if done % 2048 == 0 and time.perf_counter() > deadline:
            raise TooTangled()
        edge = agenda.pop()
        for rule in rules:
            agenda.extend(rule.apply(chart, grammar, edge))
    roots = [e for e in chart.select(start=0, end=n, is_complete=True) if _lhs(e) == START]
    return chart, lexical, roots


def _lhs(edge) -> str:
    return edge.lhs().symbol()


class Forest:
    """Meanings of chart edges, computed on demand with the semantic actions."""

    def __init__(self, chart, lexical: dict, actions: dict[str, Callable], leaf: Callable,
                 deadline: float | None = None):
        self.chart = chart
        self.lexical = lexical
        self.actions = actions
        self.leaf = leaf
        self.rules = compiled()[1]
        self.memo: dict[Any, list[Alt]] = {}
        self.deadline = deadline if deadline is not None else time.perf_counter() + PARSE_SECONDS

    def values(self, edge) -> list[Alt]:
        key = edge
        if key in self.memo:
            return self.memo[key]
        self.memo[key] = []  # guards against cycles (the grammar has no unary loops)
        lhs = _lhs(edge)
        lex = self.lexical.get((edge.start(), edge.end(), lhs))
        out: list[Alt] = []
        if lex is not None and all(not isinstance(s, type(edge.lhs())) for s in edge.rhs()):
            for e in lex:
                v = self.leaf(e)
                if v is not None:
                    corr = ((e.typed, e.read_as or e.text),) if e.typed else ()
                    out.append(Alt(e.cost + e.sense.cost, v, corr, lhs, (), (e.text,)))
        else:
            rule = self.rules[(lhs, tuple(s.symbol() for s in edge.rhs()))]
            act = self.actions[rule.action]
            work = 0
            if time.perf_counter() > self.deadline:
                raise TooTangled()
            for cpl in self.chart.child_pointer_lists(edge):
                kids = [self.values(c) for c in cpl]
                if any(not k for k in kids):
                    continue
                if work > PER_EDGE_WORK:
                    break  # the cheapest ways are in; the rest cannot matter
                work += _product_size(kids)
                for combo in itertools.product(*kids):
                    result = act(*[a.value for a in combo])
                    if result is None:
                        continue
                    cost = rule.cost + sum(a.cost for a in combo)
                    corr = tuple(c for a in combo for c in a.corrections)
                    if isinstance(result, list):
                        out.extend(Alt(cost + extra, v, corr, lhs, combo) for v, extra in result)
                    else:
                        out.append(Alt(cost, result, corr, lhs, combo))
        out = _best(out, PER_EDGE)
        self.memo[key] = out
        return out


def _product_size(kids: list[list[Alt]]) -> int:
    n = 1
    for k in kids:
        n *= len(k)
    return n


def _best(alts: list[Alt], k: int) -> list[Alt]:
    seen: dict[Any, Alt] = {}
    for a in sorted(alts, key=lambda a: a.cost):
        if a.value not in seen:
            seen[a.value] = a
    return list(seen.values())[:k]
