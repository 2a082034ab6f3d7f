"""Fuzzing with hypothesis: whatever a person types, Karel answers with a
sentence and never a traceback, and no instruction, however garbled, breaks
the laws of the world.

STP: `convert` on arbitrary text, on lexicon words mixed with junk, and on
huge repeats; `karel parse` on weird input exits 1 with one line.
PTR: sequences of generated and mutated instructions run through a
`Session` on every example world; after each line the world keeps its
invariants and its things, and a line that fails changes nothing.

The suite's run is derandomized: the same examples every time, so that it
never fails by chance. KAREL_FUZZ_EXAMPLES=N runs N times as many random
examples, a new draw each run, to look further:

    KAREL_FUZZ_EXAMPLES=20 pytest tests/test_fuzz.py
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections import Counter
from dataclasses import dataclass
from functools import cache, lru_cache
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from karel_nlu.errors import KarelError
from karel_nlu.session import Session
from karel_nlu.stp.convert import convert
from karel_nlu.stp.lexicon import NUMBER, lexicon
from karel_nlu.stp.tokens import MAX_CHARS, MAX_WORDS, UnknownWord
from karel_nlu.world import physics
from karel_nlu.world.formats import load_world
from karel_nlu.world.model import View, World

ROOT = Path(__file__).resolve().parent.parent
SCALE = int(os.environ.get("KAREL_FUZZ_EXAMPLES", "1"))


def fuzz(examples: int):
    """Hypothesis settings for this file: no deadline (parsing a long
    sentence may take a while on a busy machine), a bounded number of
    examples so that the whole file stays quick."""
    return settings(max_examples=examples * SCALE, deadline=None, derandomize=SCALE == 1,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.filter_too_much])


@lru_cache(maxsize=1)
def lexicon_words() -> list[str]:
    return sorted(k for k in lexicon().senses if k != NUMBER)


# ===== STP =====================================================================================
def check_conversion(text: str) -> None:
    """convert() never raises; it gives readings, or an error whose message
    is one human sentence."""
    conv = convert(text)
    if conv.error is None:
        assert conv.readings, f"no readings and no error for {text!r}"
        assert all(r.predicates for r in conv.readings)
        return
    assert isinstance(conv.error, KarelError)
    assert not conv.readings
    check_sentence(conv.error.message)
    if isinstance(conv.error, UnknownWord):
        near = conv.error.nearest
        assert len(set(near)) == len(near), f"a suggestion twice: {conv.error.message!r}"


def check_sentence(message: str) -> None:
    assert isinstance(message, str) and message.strip(), "an empty message"
    assert "\n" not in message, f"a message of several lines: {message!r}"
    assert "Traceback" not in message
    assert message[0].isupper(), f"not a sentence: {message!r}"
    assert message.rstrip()[-1] in ".?!", f"not a sentence: {message!r}"


PUNCTUATION = list(".,;:!?()[]{}'\"-&$%#@*/\\+=<>^|~`") + ["...", "--", "’", "“", "”"]

junk = st.text(st.characters(codec="utf-8"), min_size=1, max_size=8)
numbers = st.one_of(st.integers(-5, 20), st.integers(-10**9, 10**12)).map(str)
token = st.one_of(st.sampled_from(lexicon_words()), st.sampled_from(lexicon_words()),
                  st.sampled_from(lexicon_words()), junk, st.sampled_from(PUNCTUATION), numbers)
mixed = st.lists(token, max_size=14).map(" ".join)


@st.composite
def huge_repeats(draw) -> str:
    """One word or phrase many times over: past the tokenizer's limits of
    words or characters, or a few times only. (Not in between: a long
    sentence that the grammar almost accepts takes minutes, see the report
    of the fuzzing.)"""
    piece = draw(st.one_of(st.sampled_from(lexicon_words()), junk, st.sampled_from(PUNCTUATION)))
    sep = draw(st.sampled_from([" ", "", ", ", " and "]))
    if draw(st.booleans()):
        times = draw(st.integers(MAX_WORDS + 1, 3 * MAX_WORDS))
    elif draw(st.booleans()):
        times = MAX_CHARS // (len(piece) + len(sep)) + 1
    else:
        times = draw(st.integers(1, 8))
    return sep.join([piece] * times)


@fuzz(400)
@given(st.text())
def test_convert_never_raises_on_any_text(text):
    check_conversion(text)


@fuzz(400)
@given(mixed)
def test_convert_never_raises_on_words_and_junk(text):
    check_conversion(text)


@fuzz(100)
@given(huge_repeats())
def test_convert_never_raises_on_huge_repeats(text):
    check_conversion(text)


@pytest.mark.parametrize("text", [
    "", " \t ", "x" * 10_000, "put " * 2_500, "🤖🟥📦", "\x00\x01\x07\x1b[31m", "把红色的方块放在桌子上",
    "положи красный блок на стол", "\u202eput the block", "put the block\u200b on the table",
    "((((((((", "1 2 3 4 5", "the the the the", "?", "pick up the 🟥 block",
])
def test_convert_weird_inputs(text):
    check_conversion(text)


WEIRD_ARGUMENTS = {
    "empty": "",
    "10,000 characters": "put the block on the table " * 370 + "x" * 10,
    "emoji only": "🤖🟥📦✨",
    "control characters": "put\x01 the\x07 block\x1b[31m",
    "Chinese": "把红色的方块放在桌子上",
    "Cyrillic": "положи красный блок на стол",
}


@pytest.mark.parametrize("text", WEIRD_ARGUMENTS.values(), ids=WEIRD_ARGUMENTS.keys())
def test_karel_parse_weird_input_exits_1_with_one_line(text):
    run = subprocess.run([sys.executable, "-m", "karel_nlu", "parse", text], capture_output=True,
                         text=True, check=False, timeout=120,
                         env={**os.environ, "PYTHONIOENCODING": "utf-8"})
    assert "Traceback" not in run.stderr + run.stdout
    assert run.returncode == 1, (run.returncode, run.stdout, run.stderr)
    lines = run.stdout.splitlines()
    assert len(lines) == 1, run.stdout
    check_sentence(lines[0])


# ===== PTR =====================================================================================
def example_worlds() -> list[Path]:
    paths = sorted((ROOT / "worlds").glob("*.yaml")) + [ROOT / "worlds" / "board.txt"]
    return paths + sorted((ROOT / "worlds").glob("*.w"))


@cache
def world_of(path: Path) -> World:
    return load_world(path)


@dataclass(frozen=True)
class Vocabulary:
    """The words instructions are made of on one world: mostly the colours
    and kinds of its own things (so that many instructions do something),
    and a few that name nothing there."""

    colors: tuple[str, ...]
    nouns: tuple[str, ...]

    @classmethod
    def of(cls, world: World) -> Vocabulary:
        colors = {t.color for t in world.things.values() if t.color}
        nouns = {t.type for t in world.things.values()} | set(world.words)
        return cls(tuple(sorted(colors)) + ABSENT_COLORS, tuple(sorted(nouns)) + GENERAL_NOUNS)


ABSENT_COLORS = ("purple", "grey", "sky blue")
GENERAL_NOUNS = ("block", "cube", "pyramid", "diamond", "beeper", "thing", "object", "stack",
                 "corner", "cell", "square", "board", "edge", "robot", "floor", "top", "middle")
SIZES = ["big", "small", "large", "tiny", "tallest", "smallest"]
SINGULAR_DETS = ["the", "the", "the", "the", "a", "any", "every", "the other", "this", "my",
                 "the 2nd", "the last", "that"]
PLURAL_DETS = ["all the", "both", "two", "3", "the", "all"]
RELATIONS = ["on", "on top of", "onto", "in", "into", "inside", "above", "below", "under", "beside",
             "next to", "near", "left of", "right of", "to the left of", "in front of", "behind",
             "between", "far from", "nearest to", "off", "from", "at", "over", "by"]
DIRECTIONS = ["left", "right", "north", "east", "south", "west", "up", "down", "forward", "back",
              "around", "ahead", "to the left", "backwards"]
UNITS = ["", "cell", "cells", "squares", "steps", "spaces", "times", "blocks"]
TAKE = ["pick up", "take", "grab", "lift", "collect", "remove", "hold", "get", "catch", "fetch"]
PLACE = ["put", "place", "move", "drop", "set", "stack", "put down", "bring", "shift", "lay",
         "position", "carry", "insert", "transfer"]
ALL_VERBS = sorted(lexicon().verbs)
GO = ["go", "move", "walk", "travel", "fly", "drive", "step", "come", "head", "proceed"]
TURNS = ["turn left", "turn right", "turn around", "face north", "face west", "turn left twice",
         "turn to face the box", "turn right 3 times", "rotate", "spin around",
         "turn towards the tower"]
QUESTIONS = ["where is {np}", "how many {plural} are there", "what is {rel} {np}",
             "is {np} {rel} {np}", "what colour is {np}", "which {noun} is {rel} {np}",
             "what are you holding", "is there {np} {rel} {np}", "how many {plural} do you have",
             "can {np} support {np}", "{np} is {rel} {np}", "why did you move {np}"]
PRONOUNS = ["it", "them", "that one", "the other one", "one", "this", "itself", "the same one"]
ITEMS = ["diamond", "diamonds", "beeper", "beepers", "coin"]
SET_PHRASES = ["drop it", "put it down", "pick it up", "release it", "let go", "let go of it",
               "open your gripper", "close the gripper", "collect all the diamonds",
               "pick up every beeper", "stack all the blocks", "tidy up",
               "build a tower of three blocks", "put all the blocks in the box",
               "put everything on the table", "clean up the board"]

number = st.one_of(st.integers(0, 14).map(str), st.sampled_from(
    ["one", "two", "three", "four", "ten", "a couple of", "99", "0", "-1"]))
coordinate = st.integers(-1, 14)


@st.composite
def cell(draw) -> str:
    x, y = draw(coordinate), draw(coordinate)
    form = draw(st.sampled_from(["({x}, {y})", "[{x}, {y}]", "cell ({x}, {y})", "{x}, {y}",
                                 "the square at ({x},{y})", "({x} {y})"]))
    return form.format(x=x, y=y)


@st.composite
def noun_phrase(draw, vocab: Vocabulary, depth: int = 1) -> str:
    if draw(st.integers(0, 7)) == 0:
        return draw(st.sampled_from(PRONOUNS))
    plural = draw(st.integers(0, 4)) == 0
    parts = [draw(st.sampled_from(PLURAL_DETS if plural else SINGULAR_DETS))]
    if draw(st.integers(0, 4)) == 0:
        parts.append(draw(st.sampled_from(SIZES)))
    if draw(st.booleans()):
        parts.append(draw(st.sampled_from(vocab.colors)))
    noun = draw(st.sampled_from(vocab.nouns))
    parts.append(physics.plural(noun) if plural else noun)
    if depth > 0 and draw(st.integers(0, 3)) == 0:
        rel = draw(st.sampled_from(RELATIONS))
        link = draw(st.sampled_from(["", "that is ", "which is ", "sitting "]))
        parts.append(f"{link}{rel} {draw(noun_phrase(vocab, depth - 1))}")
    elif depth > 0 and draw(st.integers(0, 5)) == 0:
        parts.append(draw(st.sampled_from(["nearest to you", "in the corner", "closest to the box",
                                           "you are holding", "on the left", "at the top"])))
    return " ".join(parts)


def steps(draw) -> str:
    if draw(st.booleans()):
        return ""
    return f"{draw(number)} {draw(st.sampled_from(UNITS))} ".replace("  ", " ")


@st.composite
def instruction(draw, vocab: Vocabulary) -> str:
    """One instruction from a template over the lexicon's kinds of words."""
    np = noun_phrase(vocab)

    def pick(options):
        return draw(st.sampled_from(options))

    def verb(common: list[str]) -> str:
        # now and then any verb the lexicon knows, whatever its frame
        return pick(common) if draw(st.integers(0, 3)) else pick(ALL_VERBS)

    kind = draw(st.integers(0, 11))
    if kind == 0:
        return f"{verb(TAKE)} {draw(np)}"
    if kind == 1:
        return f"{verb(PLACE)} {draw(np)} {pick(RELATIONS)} {draw(np)}"
    if kind == 2:
        return f"{pick(PLACE)} {draw(np)} {pick(['at', 'to', 'in', 'on'])} {draw(cell())}"
    if kind == 3:
        return f"{pick(PLACE + GO)} {draw(np)} {steps(draw)}{pick(DIRECTIONS)}"
    if kind == 4:
        where = draw(cell()) if draw(st.booleans()) else draw(np)
        return f"{pick(GO)} {pick(['to', 'to the', 'next to', 'above', 'onto', ''])} {where}"
    if kind == 5:
        return f"{pick(GO)} {steps(draw)}{pick(DIRECTIONS)}"
    if kind == 6:
        return pick(TURNS)
    if kind == 7:
        verb = pick(["put", "drop", "place", "make", "leave", "pick up", "collect"])
        appear = " appear" if verb == "make" else ""
        tail = draw(st.sampled_from(["", f"at {draw(cell())}", f"{pick(RELATIONS)} {draw(np)}"]))
        return f"{verb} {draw(number)} {pick(ITEMS)}{appear} {tail}".strip()
    if kind == 8:
        return pick(SET_PHRASES)
    if kind == 9:
        return pick(QUESTIONS).format(np=draw(np), rel=pick(RELATIONS), noun=pick(vocab.nouns),
                                      plural=physics.plural(pick(vocab.nouns)))
    if kind == 10:
        link = pick([" and then ", ", then ", " and ", ". ", "; "])
        return f"{draw(instruction(vocab))}{link}{draw(instruction(vocab))}"
    polite = pick(["please", "could you", "karel,", "now", "ok"])
    return f"{polite} {draw(instruction(vocab))}"


LETTERS = "abcdefghijklmnopqrstuvwxyz"


@st.composite
def misspelt(draw, word: str) -> str:
    if not word:
        return word
    i = draw(st.integers(0, len(word) - 1))
    op = draw(st.sampled_from(["replace", "insert", "delete", "swap"]))
    c = draw(st.sampled_from(LETTERS))
    if op == "replace":
        return word[:i] + c + word[i + 1:]
    if op == "insert":
        return word[:i] + c + word[i:]
    if op == "delete":
        return word[:i] + word[i + 1:]
    return word[:i] + word[i + 1:i + 2] + word[i:i + 1] + word[i + 2:]


@st.composite
def mutated(draw, text: str) -> str:
    """Slips a person makes: words dropped, doubled, swapped, misspelt, or
    a stray word put in."""
    ws = text.split()
    for _ in range(draw(st.integers(1, 3))):
        if not ws:
            break
        i = draw(st.integers(0, len(ws) - 1))
        op = draw(st.sampled_from(["drop", "duplicate", "swap", "misspell", "misspell", "insert"]))
        if op == "drop":
            del ws[i]
        elif op == "duplicate":
            ws.insert(i, ws[i])
        elif op == "swap" and i + 1 < len(ws):
            ws[i], ws[i + 1] = ws[i + 1], ws[i]
        elif op == "misspell":
            ws[i] = draw(misspelt(ws[i]))
        elif op == "insert":
            ws.insert(i, draw(stray_word))
    return " ".join(ws)


stray_word = st.one_of(st.sampled_from(lexicon_words()), st.text(LETTERS, min_size=1, max_size=6))


def instructions(vocab: Vocabulary):
    return st.one_of(instruction(vocab), instruction(vocab), instruction(vocab).flatmap(mutated))


# ----- invariants ------------------------------------------------------------------------------
def inventory(world: World) -> tuple[Counter, Counter, frozenset[str]]:
    """What must be conserved: non-countable things by (type, colour); countable
    items by type, in the world and in the bag together; and which countable
    items the bag holds without end (those may appear and vanish)."""
    things, items = Counter(), Counter()
    for t in world.things.values():
        if physics.is_countable(t.type):
            items[t.type] += 1
        else:
            things[(t.type, t.color)] += 1
    endless = frozenset(item for item, n in world.robot.bag.items() if n is None)
    for item, n in world.robot.bag.items():
        if n is not None:
            items[item] += n
    for item in endless:
        items.pop(item, None)
    return things, items, endless


def invariant_problems(world: World) -> list[str]:
    """The laws (physics.world_problems) and a few more that no instruction
    may break."""
    out = list(physics.world_problems(world))
    r = world.robot
    for item, n in r.bag.items():
        if n is not None and n < 0:
            out.append(f"the bag holds {n} {item}s")
    if r.holding is not None and r.holding not in world.things:
        out.append(f"the robot holds {r.holding}, which does not exist")
    if world.view is View.TOP and world.is_wall(r.cell):
        out.append(f"the robot is inside the wall at {r.cell}")
    if world.view is View.SIDE and not 0 <= r.level < world.levels:
        out.append(f"the robot is at level {r.level}, outside the world")
    for c, stack in world.stacks.items():
        if stack and world.is_wall(c):
            out.append(f"{stack[0]} stands inside the wall at {c}")
    return out


def check_line(session: Session, line: str, start: World) -> None:
    before = session.world
    snapshot = before.key()
    try:
        response = session.handle(line)  # must not raise
    except RecursionError:
        # Said in one line: pytest takes minutes to print a thousand frames.
        raise AssertionError(f"{line!r} recursed without end") from None
    after = session.world
    assert before.key() == snapshot, f"{line!r} changed the old world in place"
    assert response.status in ("done", "answer", "clarify", "error"), response.status
    check_sentence_like(response.message, line)
    assert invariant_problems(after) == [], f"after {line!r}: {invariant_problems(after)}"
    now, then = inventory(after), inventory(start)
    assert now == then, f"after {line!r} things are not conserved: {now} instead of {then}"
    if response.status in ("error", "clarify", "answer"):
        assert after is before or (after == before and after.key() == before.key()), \
            f"{line!r} failed ({response.status}: {response.message}) but changed the world"
        if response.outcome is not None:
            assert response.outcome.world == before


def check_sentence_like(message: str, line: str) -> None:
    assert isinstance(message, str) and message.strip(), f"an empty answer to {line!r}"
    assert "Traceback" not in message


@pytest.mark.parametrize("path", example_worlds(), ids=lambda p: p.name)
@fuzz(60)
@given(data=st.data(), ask=st.booleans())
def test_instructions_keep_the_world_lawful(path, data, ask):
    start = world_of(path)
    lines = data.draw(st.lists(instructions(Vocabulary.of(start)), min_size=1, max_size=6),
                      label="lines")
    session = Session(start, ask=ask)
    for line in lines:
        check_line(session, line, start)


# ----- what fuzzing found ----------------------------------------------------------------------
# The smallest input found for each bug, kept once it was fixed so that it stays fixed.
FOUND_STP = {
    # A misspelt word typed twice listed its correction twice: "Did you mean 'robot' or 'robot'?"
    "a suggestion twice": "robots robots",
}


@pytest.mark.parametrize("text", FOUND_STP.values(), ids=FOUND_STP.keys())
def test_convert_found_by_fuzzing(text):
    check_conversion(text)


FOUND_PTR = {
    # 'above' with a place as landmark asked spatial.holds about a Place as if it were a
    # thing: KeyError.
    "a place above a place": ("room.yaml", ["go to the cell above the cell"]),
    # 'it' could be the thing held or the last one spoken of; inside 'the block on it' the
    # choice was never used and _try and _best_choice recursed without end.
    "'it' held or mentioned, in a description": (
        "blocks.yaml", ["take the magenta pyramid", "where is the cyan block", "take the block on it"]),
    # The same choice in a question reached the person as an error with the message ''.
    "'it' held or mentioned, in a question": (
        "board.txt", ["where is the magenta cube", "where is the block on it"]),
}


@pytest.mark.parametrize("name, lines", FOUND_PTR.values(), ids=FOUND_PTR.keys())
def test_session_found_by_fuzzing(name, lines):
    start = world_of(ROOT / "worlds" / name)
    session = Session(start, ask=False)
    for line in lines:
        check_line(session, line, start)
