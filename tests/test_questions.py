"""Questions answered from the world: a table of (world, what was done
first, question, words the answer must contain, kind of answer)."""

from __future__ import annotations

import pytest

from conftest import world
from karel_nlu.session import Session

CASES = [
    # where
    ("room.yaml", [], "where is the red block?", "On the brown table, at (3, 2).", "place"),
    ("shrdlu.yaml", [], "where is the blue pyramid?", "In the brown box", "place"),
    ("demo.yaml", ["put the diamond on the blue tower"], "where is the diamond?", "On the blue tower, at (10, 4).",
     "place"),
    ("room.yaml", ["pick up the ball"], "where is the ball?", "In my gripper.", "place"),
    # what
    ("room.yaml", [], "what is on the table?", "The red block.", "things"),
    ("shrdlu.yaml", [], "what is in the box?", "The blue pyramid and the blue block.", "things"),
    ("room.yaml", [], "what are you holding?", "Nothing.", "things"),
    ("room.yaml", ["pick up the ball"], "what are you holding?", "The yellow ball.", "things"),
    ("room.yaml", [], "what colour is the pyramid?", "It is red.", "text"),
    ("demo.yaml", [], "what is left of the tower?", "the green table", "things"),
    # how many
    ("room.yaml", [], "how many blocks are there?", "There are two blocks", "count"),
    ("demo.yaml", [], "how many diamonds do you have?", "I have 10 diamonds.", "count"),
    ("shrdlu.yaml", [], "how many blocks are not in the box?", "There are five blocks", "count"),
    ("shrdlu.yaml", [], "how many pyramids are in the box?", "There is one pyramid", "count"),
    ("blocks.yaml", [], "how many balls are there?", "None", "count"),
    # yes / no, with evidence
    ("room.yaml", [], "is the ball on the table?", "No, it is on the floor, at (9, 2).", "no"),
    ("room.yaml", [], "is the red block on the table?", "Yes.", "yes"),
    ("room.yaml", [], "is there a block left of the ball?", "Yes, the green block.", "yes"),
    ("demo.yaml", [], "is there a pyramid on the table?", "No.", "no"),
    ("blocks.yaml", [], "can a pyramid support a block?", "No: nothing can rest on a pyramid.", "no"),
    ("blocks.yaml", [], "can a block support a pyramid?", "Yes", "yes"),
    ("room.yaml", [], "are you holding the ball?", "No, I am not holding anything.", "no"),
    # which
    ("shrdlu.yaml", [], "which pyramid is on a green block?", "The red pyramid", "things"),
    ("shrdlu.yaml", [], "which block is on the large red block?", "The small green block.", "things"),
    ("shrdlu.yaml", [], "which block is under the red pyramid?",
     "The large green block, which supports the red pyramid.", "things"),
]


@pytest.mark.parametrize("world_name, setup, question, words, kind", CASES, ids=[c[2] for c in CASES])
def test_questions(world_name, setup, question, words, kind) -> None:
    s = Session(world(world_name), learn=False)
    for line in setup:
        assert s.handle(line).status == "done"
    before = s.world
    r = s.handle(question)
    assert r.status == "answer", r.message
    assert words in r.message, r.message
    assert r.outcome.answer.kind == kind
    assert s.world == before  # a question never changes the world


def test_an_answer_names_the_things_it_means() -> None:
    r = Session(world("shrdlu.yaml"), learn=False).handle("what is in the box?")
    assert sorted(r.outcome.answer.things) == ["blue_pyramid", "blue_small"]
    assert r.outcome.answer.to_json()["kind"] == "things"


def test_a_question_about_an_ambiguous_thing_asks_back() -> None:
    r = Session(world("blocks.yaml"), learn=False).handle("where is the blue block?")
    assert r.status == "clarify" and r.message.startswith("Which blue block do you mean")


@pytest.mark.parametrize("question, words", [
    ("what does the box contain?", "The blue pyramid and the blue block."),
    ("what supports the red pyramid?", "The large green block."),
    ("what is the red pyramid supported by?", "The large green block."),
    ("could you tell me where the red pyramid is?", "On the large green block, at (6, 3)."),
])
def test_more_ways_of_asking(question, words) -> None:
    r = Session(world("shrdlu.yaml"), learn=False).handle(question)
    assert r.status == "answer" and r.message == words, r.message


def test_taking_one_thing_out_of_a_box_takes_that_thing() -> None:
    s = Session(world("shrdlu.yaml"), learn=False)
    assert s.handle("pick up the blue pyramid").status == "done"
    assert s.world.robot.holding == "blue_pyramid"
    assert s.world.inside("box") == ("blue_small",)
