"""The PTR end to end: instructions carried out in the example worlds, the
paper's Figure 4 trace, failures that leave the world as it was, and
clarifying questions."""

from __future__ import annotations

import pytest

from conftest import world
from karel_nlu.ptr.interpret import execute
from karel_nlu.session import Session
from karel_nlu.world import physics


def _trace(out) -> list[str]:
    return [ev.message for ev in out.trace]


def test_the_paper_figure_4_trace() -> None:
    out = execute("Put the diamond on the blue tower", world("demo.yaml"))
    assert out.status == "done"
    lines = _trace(out)
    for expected in ("Sentence sent to STP: Put the diamond on the blue tower",
                     "put is an atomic verb",
                     "The predicate output is: put(, diamond, on(, , the blue tower))",
                     "Sentence sent to PTR: put(robot(inferred), diamond, on(robot(inferred), "
                     "diamond(inferred), the blue tower))",
                     "The destination reference is at: [10, 3]",
                     "The exact destination is at: [10, 4]",
                     "The displacement required is: (9, 3)"):
        assert expected in lines, (expected, lines)
    w = out.world
    d = [t for t in w.things if w.things[t].type == "diamond"]
    assert len(d) == 1 and w.display(w.cell_of(d[0]), w.level_of(d[0])) == (10, 4)
    assert w.robot.count("diamond") == 9


def test_carry_is_not_atomic() -> None:
    out = execute("carry the red block to the table", world("room.yaml"))
    assert "carry is not atomic: lift + hold" in _trace(out)


# (world, instructions in order, statement that must then hold)
DONE = [
    ("demo.yaml", ["put a diamond on the red box"], "a diamond is on the red box"),
    ("demo.yaml", ["put two diamonds next to the table"], "there are two diamonds next to the table"),
    ("demo.yaml", ["drop a diamond at (5, 2)"], "a diamond is at (5, 1)"),
    ("demo.yaml", ["put a diamond in the box"], "a diamond is in the red box"),
    ("demo.yaml", ["put a diamond on the tower", "put a diamond on the box", "collect all the diamonds"],
     "Karel has 10 diamonds"),
    ("demo.yaml", ["put a diamond on the table", "put a diamond at (2, 1)", "pick up every diamond"],
     "there are no diamonds"),
    ("room.yaml", ["put the red block in the box"], "the red block is in the box"),
    ("room.yaml", ["pick up the ball"], "Karel is holding the yellow ball"),
    ("room.yaml", ["pick up the green block"], "Karel is holding the green block"),
    ("room.yaml", ["pick up the green block"], "the red pyramid is on the floor"),
    ("room.yaml", ["go to the ball"], "Karel is at (9, 2)"),
    ("blocks.yaml", ["put the cyan block on the white block"], "the cyan block is on the white block"),
    ("blocks.yaml", ["pick up the red block", "put it on the gray block"], "the red block is on the gray block"),
    ("blocks.yaml", ["move the white block two squares to the left"], "the white block is at (5, 7)"),
    ("blocks.yaml", ["put the cyan block in the bottom left corner"], "the cyan block is at (1, 1)"),
    ("blocks.yaml", ["put the cyan block on top of the blue block"], "the cyan block is on the blue block"),
    ("blocks.yaml", ["pick up the red pyramid", "drop it"], "the red pyramid is on the gray block"),
    ("shrdlu.yaml", ["pick up a big red block"], "Karel is holding the large red block"),
]


@pytest.mark.parametrize("world_name, lines, claim", DONE, ids=[" / ".join(d[1]) for d in DONE])
def test_instructions_do_what_was_meant(world_name, lines, claim) -> None:
    s = Session(world(world_name), ask=False, learn=False)
    for line in lines:
        r = s.handle(line)
        assert r.status == "done", (line, r.message)
        assert physics.world_problems(s.world) == []
    from karel_nlu.script import expect

    check = expect(s, claim)
    assert check.status == "done", check.message


# (world, instruction, words the error message must contain)
FAILS = [
    ("demo.yaml", "put the box on the table", "a box cannot be picked up"),
    ("blocks.yaml", "put the red block on the magenta pyramid", "nothing can rest on a pyramid"),
    ("demo.yaml", "pick up the green ball", "I see no green ball"),
    ("room.yaml", "go to (20, 20)", "outside the world"),
    ("demo.yaml", "put a diamond under the box", "under"),
    ("blocks.yaml", "pick up the red block and put it on the magenta pyramid", "nothing can rest on a pyramid"),
    ("demo.yaml", "frobnicate the box", "I don't know the word 'frobnicate'"),
    ("room.yaml", "put the ball", "Where should I put"),
    ("demo.yaml", "put the diamond on the tower on the box", "I see no"),
]


@pytest.mark.parametrize("world_name, line, words", FAILS, ids=[f[1] for f in FAILS])
def test_a_failed_instruction_says_why_and_changes_nothing(world_name, line, words) -> None:
    w = world(world_name)
    s = Session(w, ask=False, learn=False)
    r = s.handle(line)
    assert r.status == "error", r.message
    assert words in r.message
    assert s.world == w and s.world.key() == w.key()


@pytest.mark.parametrize("line", ["what's the weather like?", "sing a song", "tell me a joke"])
def test_requests_outside_the_world_get_an_honest_answer(line) -> None:
    r = Session(world("demo.yaml"), learn=False).handle(line)
    assert r.status == "error"
    assert "I am Karel" in r.message and "pick things up" in r.message


def test_ambiguity_asks_and_accepts_an_answer() -> None:
    s = Session(world("blocks.yaml"), learn=False)
    r = s.handle("pick up the blue block")
    assert r.status == "clarify"
    assert r.message.startswith("Which blue block do you mean: the blue block at (6, 2)")
    assert "on the floor" in r.message and "on the blue block" in r.message
    r = s.handle("the top one")
    assert r.status == "done"
    assert s.world.robot.holding == "b2"


@pytest.mark.parametrize("answer, chosen", [("1", "r1"), ("the first", "r1"), ("2", "r2"), ("the pyramid", "r2"),
                                            ("red block", "r1"), ("the last", "r2")])
def test_clarifying_answers(answer, chosen) -> None:
    s = Session(world("blocks.yaml"), learn=False)
    r = s.handle("pick up the red thing")
    assert r.status == "clarify", r.message
    r = s.handle(answer)
    assert r.status == "done", r.message
    assert s.world.robot.holding == chosen


def test_never_the_same_question_twice_in_a_row() -> None:
    s = Session(world("blocks.yaml"), learn=False)
    first = s.handle("pick up the blue block").message
    second = s.handle("hmm").message
    assert second != first
    third = s.handle("hmm").message
    assert third != second


def test_a_new_instruction_instead_of_an_answer() -> None:
    s = Session(world("blocks.yaml"), learn=False)
    assert s.handle("pick up the blue block").status == "clarify"
    r = s.handle("pick up the white block")
    assert r.status == "done" and s.world.robot.holding == "w1"


def test_undo_and_redo() -> None:
    w = world("blocks.yaml")
    s = Session(w, learn=False)
    s.handle("pick up the white block")
    after = s.world
    s.undo()
    assert s.world == w
    s.redo()
    assert s.world == after


def test_all_or_nothing_on_the_paper_demo() -> None:
    s = Session(world("demo.yaml"), learn=False)
    before = s.world
    r = s.handle("put a diamond on the table and then put the box on the tower")
    assert r.status == "error"
    assert s.world == before
