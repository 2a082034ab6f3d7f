"""The STP entry point: a sentence in, ranked readings (lists of
predicates) out, with the corrections and skips each reading needed.

Robustness by budget (DESIGN.md): every word first counts as typed; a
misspelt word may be read as a known word at cost 1 (always reported); if no
reading exists, one word at a time may be skipped at cost 1, then two. The
cheapest readings win; ties stay, for the world to decide.
"""

from __future__ import annotations

import itertools
import time
import weakref
from dataclasses import dataclass, field, replace

from karel_nlu.errors import KarelError
from karel_nlu.stp.lexicon import Lexicon, lexicon
from karel_nlu.stp.parser import Alt, Forest, TooTangled, build_chart
from karel_nlu.stp.predicate import Entity, Predicate
from karel_nlu.stp.semantics import Actions, Sequence, leaf
from karel_nlu.stp.tokens import InputError, Lattice, UnknownWord, Word, lattice, speller, words

MAX_READINGS = 40
MAX_SKIPS = 2
SKIP_SECONDS = 0.2  # the most spent trying sentences with words left out


class NotUnderstood(KarelError):
    kind = "ungrammatical"


@dataclass(frozen=True)
class Reading:
    predicates: tuple[Predicate, ...]
    cost: int = 0
    corrections: tuple[tuple[str, str], ...] = ()  # (typed, read as)
    skipped: tuple[str, ...] = ()
    alt: Alt | None = field(default=None, compare=False, repr=False)

    def text(self) -> str:
        return "; ".join(p.text(inferred=False) for p in self.predicates)


@dataclass(frozen=True)
class Conversion:
    text: str
    words: tuple[str, ...]
    readings: tuple[Reading, ...] = ()
    ignored: tuple[str, ...] = ()
    error: KarelError | None = None

    @property
    def best(self) -> Reading | None:
        return self.readings[0] if self.readings else None

    @property
    def corrections(self) -> tuple[tuple[str, str], ...]:
        best = self.best
        return best.corrections if best else ()


_ACTIONS: weakref.WeakKeyDictionary[Lexicon, dict] = weakref.WeakKeyDictionary()


def _actions(lex: Lexicon) -> dict:
    """The semantic actions bound to a lexicon, built once per lexicon."""
    table = _ACTIONS.get(lex)
    if table is None:
        table = _ACTIONS[lex] = Actions(lex).table()
    return table


def _parse(lat: Lattice, lex: Lexicon, keep: list | None = None) -> list[Alt]:
    """The readings of a lattice; `keep` receives the chart, for explaining a failure."""
    if not lat.words:
        return []
    chart, lexical, roots = build_chart(lat)
    if keep is not None:
        keep.append(chart)
    if not roots:
        return []
    forest = Forest(chart, lexical, _actions(lex), leaf)
    alts: list[Alt] = []
    for r in roots:
        alts.extend(forest.values(r))
    return sorted(alts, key=lambda a: a.cost)


def _readings(alts: list[Alt], skipped: tuple[str, ...], extra: int) -> list[Reading]:
    out = []
    for a in alts:
        seq: Sequence = a.value
        preds = resolve_one(seq.predicates)
        out.append(Reading(preds, a.cost + extra, a.corrections, skipped, a))
    return out


def convert(text: str, lex: Lexicon | None = None) -> Conversion:
    """Every reading of `text`, cheapest first; or an error saying why none."""
    lex = lex or lexicon()
    try:
        ws = words(text)
    except InputError as exc:
        return Conversion(text, (), error=exc)
    shown = tuple(w.text if w.value is None else str(w.value) for w in ws)
    lat = lattice(ws, lex)
    if lat.unknown:
        word = lat.unknown[0]
        near, close = speller(lex).nearest(word)
        return Conversion(text, shown, ignored=lat.ignored, error=UnknownWord(word, near, close))
    if not lat.words:
        return Conversion(text, shown, ignored=lat.ignored,
                          error=InputError("There is no instruction there, only words I ignore "
                                           f"({', '.join(lat.ignored)})."))
    if all(_punctuation(w.text, lex) for w in lat.words):
        return Conversion(text, shown, ignored=lat.ignored,
                          error=InputError("There is no instruction there, only words I ignore"
                                           + (f" ({', '.join(lat.ignored)})." if lat.ignored else ".")))
    charts: list = []
    try:
        readings = _readings(_parse(lat, lex, charts), (), 0)
    except TooTangled as exc:
        return Conversion(text, shown, ignored=lat.ignored, error=exc)
    skips = 0
    deadline = time.perf_counter() + SKIP_SECONDS
    while not readings and skips < MAX_SKIPS and len(lat.words) > 2:
        skips += 1
        readings = _skipping(lat.words, skips, lex, deadline)
    if not readings:
        if lat.corrections:
            # The near words did not fit anywhere: the word is unknown, not misspelt.
            typed = lat.corrections[0][0]
            near = [c for t, c in lat.corrections if t == typed]
            return Conversion(text, shown, ignored=lat.ignored, error=UnknownWord(typed, near, True))
        return Conversion(text, shown, ignored=lat.ignored, error=_why_not(lat, charts[0]))
    readings = _dedupe(readings)[:MAX_READINGS]
    return Conversion(text, shown, tuple(readings), lat.ignored)


def _punctuation(word: str, lex: Lexicon) -> bool:
    return all(not ch.isalnum() for ch in word) and word != "#num"


def _skip_order(kept: tuple[Word, ...], lex: Lexicon) -> list[int]:
    """Which words to try leaving out first: a word typed twice ("the the"),
    then small function words, then the rest."""
    small = {"DET", "P", "CONJ", "TO", "FROM", "REL", "COP", "PART", "PRT", "OF", "POLITE"}

    def rank(i: int) -> tuple[int, int]:
        w = kept[i].text
        if (i and kept[i - 1].text == w) or (i + 1 < len(kept) and kept[i + 1].text == w):
            return (0, i)
        if any(s.cat in small for s in lex.lookup(w)):
            return (1, i)
        return (2, i)

    return sorted(range(len(kept)), key=rank)


def _skipping(kept: tuple[Word, ...], n: int, lex: Lexicon, deadline: float) -> list[Reading]:
    """Readings with n words left out (each costs 1): the budget's last
    resort, within a time budget so that a long sentence that almost parses
    is refused quickly."""
    out: list[Reading] = []
    if n > 1 and len(kept) > 14:
        return out  # pairs of skips in a long sentence cost more than they find
    order = _skip_order(kept, lex)
    for drop in itertools.combinations(order, n):
        if time.perf_counter() > deadline:
            break
        rest = [w for i, w in enumerate(kept) if i not in drop]
        lat = lattice(rest, lex)
        if lat.unknown or not lat.words:
            continue
        skipped = tuple(kept[i].text for i in drop)
        try:
            out.extend(_readings(_parse(lat, lex), skipped, n))
        except TooTangled:
            break
    return sorted(out, key=lambda r: r.cost)


def _dedupe(readings: list[Reading]) -> list[Reading]:
    seen = {}
    for r in sorted(readings, key=lambda r: r.cost):
        if r.predicates not in seen:
            seen[r.predicates] = r
    return list(seen.values())


def _why_not(lat: Lattice, chart) -> NotUnderstood:
    """Say which part made sense, so the person knows what to rephrase: the
    longest start of the sentence that the chart holds as a whole utterance."""
    from karel_nlu.stp.grammar import START

    text = " ".join(w.text if w.value is None else str(w.value) for w in lat.words)
    ends = [e.end() for e in chart.select(start=0, is_complete=True) if e.lhs().symbol() in (START, "CMDS")]
    best_prefix = max((j for j in ends if j < len(lat.words)), default=0)
    if best_prefix:
        head = " ".join(w.text for w in lat.words[:best_prefix])
        rest = " ".join(w.text for w in lat.words[best_prefix:])
        return NotUnderstood(f"I understood '{head}' but not what follows: '{rest}'.")
    return NotUnderstood(f"I could not make sense of '{text}' as an instruction or a question.")


def resolve_one(preds: tuple[Predicate, ...]) -> tuple[Predicate, ...]:
    """'one' takes the kind of the last thing named before it ("put the red
    brick on the yellow one"); within a sentence that is grammar's business.
    Across sentences the PTR's discourse memory does it."""
    last: list[Entity] = []

    def fix(e: Entity | None) -> Entity | None:
        if e is None:
            return None
        # The head noun comes before the nouns of its modifiers, in the
        # sentence as here: "the red pyramid on the red brick ... the yellow one".
        # "One" keeps the colours when only the size is new: "the small red
        # block ... the large one" is a large red block.
        if e.pronoun == "one" and e.kind == "thing" and last:
            prev = last[-1]
            colors = prev.colors if (not e.colors and e.size) else e.colors
            e = replace(e, kind=prev.kind, noun=prev.noun or prev.kind, colors=colors)
        elif e.kind not in ("thing", "robot", "speaker", "conj", "cell", "region", "board", "group", "here",
                            "name", "defined"):
            last.append(e)
        rels = tuple(replace(r, landmarks=tuple(fix_any(x) for x in r.landmarks)) for r in e.relations)
        return replace(e, relations=rels)

    def fix_any(x):
        return fix(x) if isinstance(x, Entity) else fix_pred(x)

    def fix_pred(p: Predicate) -> Predicate:
        obj = fix(p.object)
        goal = fix_pred(p.goal) if isinstance(p.goal, Predicate) else fix(p.goal)
        return replace(p, object=obj, goal=goal)

    return tuple(fix_pred(p) for p in preds)


__all__ = ["Conversion", "NotUnderstood", "Reading", "convert"]
