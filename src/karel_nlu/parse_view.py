"""`karel parse SENTENCE`: how a sentence is understood, step by step: the
words with their categories (the paper's Table 3), corrections, the parse
tree, the atomic-verb check and the predicates of every reading."""

from __future__ import annotations

import json
import sys

from karel_nlu.stp.convert import Conversion, convert
from karel_nlu.stp.lexicon import describe, lexicon


def _leaves(alt) -> list[tuple[str, str]]:
    if alt is None:
        return []
    if not alt.kids:
        return [(" ".join(alt.words), alt.label)]
    return [leaf for k in alt.kids for leaf in _leaves(k)]


def conversion_json(conv: Conversion) -> dict:
    from karel_nlu import jsonout

    best = conv.best
    return {
        "input": conv.text,
        "corrections": [{"typed": t, "read_as": r} for t, r in (best.corrections if best else ())],
        "skipped": list(best.skipped) if best else [],
        "ignored": list(conv.ignored),
        "predicates": [[jsonout.predicate(p) for p in r.predicates] for r in conv.readings],
        "error": None if conv.error is None else {"kind": conv.error.kind, "message": conv.error.message},
    }


def _convert(sentence: str, parser: str) -> Conversion:
    if parser == "stanza":
        from karel_nlu.stp.stanza_backend import StanzaUnavailable, convert_with_stanza

        try:
            return convert_with_stanza(sentence)
        except StanzaUnavailable as exc:
            print(exc.message, file=sys.stderr)
    return convert(sentence)


def show_parse(sentence: str, as_json: bool = False, parser: str = "nltk") -> int:
    conv = _convert(sentence, parser)
    if as_json:
        print(json.dumps(conversion_json(conv), indent=2))
        return 1 if conv.error else 0
    if conv.error:
        print(conv.error.message)
        return 1
    best = conv.best
    lex = lexicon()
    leaves = _leaves(best.alt)
    print("Words and their categories:")
    if leaves:
        for word, cat in leaves:
            print(f"  {word:18} {cat:8} {describe(lex, word)}")
    else:
        for w in conv.words:
            print(f"  {w:18} {describe(lex, w)}")
    for typed, read in best.corrections:
        print(f"I read '{typed}' as '{read}'.")
    for s in best.skipped:
        print(f"I left out the word '{s}' to make sense of the sentence.")
    if conv.ignored:
        print(f"Ignored: {', '.join(conv.ignored)}")
    if best.alt is not None:
        print("Parse tree:")
        encoding = (getattr(sys.stdout, "encoding", None) or "").lower()
        best.alt.tree().pretty_print(unicodelines=encoding.startswith("utf"))
    for p in best.predicates:
        if p.question:
            print(f"This is a question ({p.question}).")
        elif p.is_atomic:
            print(f"{p.verb} is an atomic verb")
        else:
            print(f"{p.word or p.verb} is not atomic: {' + '.join(p.base)}")
        print(f"The predicate output is: {p.text(inferred=False)}")
    if len(conv.readings) > 1:
        print(f"Other readings ({len(conv.readings) - 1}), for the world to choose from:")
        for r in conv.readings[1:8]:
            print(f"  {r.text()}")
    return 0
