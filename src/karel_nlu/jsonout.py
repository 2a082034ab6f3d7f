"""Predicates, entities and outcomes as JSON-ready data, for `--json` and
`--jsonl` outputs (one place for the shape of the data)."""

from __future__ import annotations

from typing import Any

from karel_nlu.stp.predicate import Cell, Entity, Measure, Predicate, Relation


def entity(e: Entity | None) -> dict | None:
    if e is None:
        return None
    out: dict[str, Any] = {"kind": e.kind, "noun": e.noun or None, "det": e.det, "text": e.text()}
    for key in ("colors", "positions"):
        v = getattr(e, key)
        if v:
            out[key] = list(v)
    for key in ("size", "count", "ordinal", "superlative", "pronoun", "name"):
        v = getattr(e, key)
        if v is not None:
            out[key] = v
    for key in ("plural", "single", "clear", "other", "held"):
        if getattr(e, key):
            out[key] = True
    if e.cell is not None:
        out["cell"] = [e.cell.x, e.cell.y]
    if e.relations:
        out["relations"] = [relation(r) for r in e.relations]
    return out


def relation(r: Relation) -> dict:
    out: dict[str, Any] = {"concept": r.concept, "landmarks": [landmark(x) for x in r.landmarks]}
    if r.measure:
        out["measure"] = measure(r.measure)
    if r.negated:
        out["negated"] = True
    return out


def measure(m: Measure) -> dict:
    return {"count": m.count, "unit": m.unit}


def landmark(x) -> dict | None:
    if isinstance(x, Entity):
        return entity(x)
    if isinstance(x, Predicate):
        return predicate(x)
    if isinstance(x, Cell):
        return {"cell": [x.x, x.y]}
    return None


def predicate(p: Predicate) -> dict:
    out: dict[str, Any] = {"verb": p.verb, "subject": entity(p.subject), "object": entity(p.object),
                           "goal": landmark(p.goal) if p.goal is not None else None,
                           "text": p.text(inferred=False)}
    if p.measure:
        out["measure"] = measure(p.measure)
    if p.question:
        out["question"] = p.question
    if p.negated:
        out["negated"] = True
    if p.base and not p.is_atomic:
        out["base"] = list(p.base)
    return out
