"""The STP against tables of cases: the paper's Table 1 (higher-level verbs
reduce to atomic ones), its Table 2 (spatial words name base concepts), its
printed examples (sections 4.2 and 4.4), and rows of our own for the parts
of English the paper only mentions: descriptions, relative clauses, PP
chains, measures, sequences, pronouns and polite forms.

Where the knowledge base and the paper differ, the test follows the
knowledge base and says so; a case the product gets wrong is kept with the
right expectation and marked xfail, so that it shows up when it is fixed.
"""

from __future__ import annotations

import pytest

from karel_nlu.knowledge import knowledge
from karel_nlu.parse_view import show_parse
from karel_nlu.stp.convert import Reading, convert
from karel_nlu.stp.lexicon import lexicon
from karel_nlu.stp.predicate import Entity, Predicate, infer


def best(sentence: str) -> Reading:
    """The first (cheapest) reading, which must exist."""
    conv = convert(sentence)
    assert conv.error is None, f"{sentence!r}: {conv.error.message}"
    return conv.readings[0]


def only(sentence: str) -> Predicate:
    """The one predicate of the first reading of a one-command sentence."""
    preds = best(sentence).predicates
    assert len(preds) == 1, [p.text() for p in preds]
    return preds[0]


def xfail(*values, reason: str):
    return pytest.param(*values, marks=pytest.mark.xfail(reason=reason, strict=True))


# ----- Table 1: verbs ----------------------------------------------------------------
# (word, the atomic verbs it reduces to, a sentence using it), as the
# paper's Table 1 has them: go reduces to move.
TABLE_1 = [
    ("position", ("position",), "position the ball on the box"),
    ("move", ("move",), "move the ball to the box"),
    ("close", ("close",), "close the gripper"),
    ("rotate", ("rotate",), "rotate left"),
    ("appear", ("appear",), "make a diamond appear on the box"),
    ("go", ("move",), "go to the box"),
    ("open", ("open",), "open the gripper"),
    ("carry", ("lift", "hold"), "carry the ball to the box"),
    ("hold", ("hold",), "hold the ball"),
    ("lift", ("lift",), "lift the ball"),
    ("pick", ("lift",), "pick the ball"),
    ("pick up", ("lift",), "pick up the ball"),
]


@pytest.mark.parametrize("word, base, sentence", TABLE_1, ids=[r[0] for r in TABLE_1])
def test_table_1_in_the_lexicon(word: str, base: tuple[str, ...], sentence: str) -> None:
    lex = lexicon()
    verb = lex.verbs[word]
    assert verb.base == base
    assert all(b in lex.atomic for b in verb.base)
    # A word is atomic exactly when it reduces to itself.
    assert (word in lex.atomic) == (base == (word,))


@pytest.mark.parametrize("word, base, sentence", TABLE_1, ids=[r[0] for r in TABLE_1])
def test_table_1_through_convert(word: str, base: tuple[str, ...], sentence: str) -> None:
    p = only(sentence)
    assert p.base == base
    # One atomic verb: the predicate says it ("pick up" prints as lift);
    # several: the predicate keeps the word and is not atomic.
    assert p.verb == (base[0] if len(base) == 1 else word)
    assert p.is_atomic is (len(base) == 1)


@pytest.mark.parametrize("sentence, line", [
    ("pick up the ball", "lift is an atomic verb"),
    ("put the diamond on the blue tower", "put is an atomic verb"),
    ("carry the ball to the box", "carry is not atomic: lift + hold"),
])
def test_table_1_in_the_trace(sentence: str, line: str, capsys) -> None:
    assert show_parse(sentence) == 0
    assert line in capsys.readouterr().out.splitlines()


def test_go_is_move_of_the_robot_itself() -> None:
    """Table 1 reduces go to move: with no object, a move is the robot's own."""
    lex = lexicon()
    assert "go" not in lex.atomic and lex.atomic["move"] == "place"
    assert only("go to the box") == only("move to the box")


# ----- Table 2: spatial words --------------------------------------------------------
# (Table 2 word, base concept, phrase as typed, used as a direction).
TABLE_2 = [
    ("parallel", "parallel", "parallel to", False),
    ("align", "align", "aligned with", False),
    ("left", "left", "left of", False),
    ("right", "right", "right of", False),
    ("next to", "next to", "next to", False),
    ("centre", "centre", "in the centre of", False),
    ("front", "front", "in front of", False),
    ("back", "back", "behind", False),
    ("forward", "front", "forward", True),
    ("backward", "back", "backward", True),
    ("above", "above", "above", False),
    ("below", "below", "below", False),
    ("at", "at", "at", False),
    ("coincides", "overlap", "coincides with", False),
    ("beside", "beside", "beside", False),
    ("overlap", "overlap", "overlapping", False),
]
TABLE_2_IDS = [r[0] for r in TABLE_2]


@pytest.mark.parametrize("word, concept, phrase, direction", TABLE_2, ids=TABLE_2_IDS)
def test_table_2_in_the_knowledge(word: str, concept: str, phrase: str, direction: bool) -> None:
    relations, _ = knowledge().sections["relations"]
    assert relations[word]["concept"] == concept
    assert phrase in relations[word]["words"]


@pytest.mark.parametrize("word, concept, phrase, direction", TABLE_2, ids=TABLE_2_IDS)
def test_table_2_in_the_lexicon(word: str, concept: str, phrase: str, direction: bool) -> None:
    lex = lexicon()
    relations, _ = knowledge().sections["relations"]
    for w in relations[word]["words"]:
        concepts = {s.value.concept for s in lex.lookup(w) if s.cat in ("P", "DIR")}
        assert concept in concepts, (w, lex.lookup(w))
    cats = {s.cat for s in lex.lookup(phrase)
            if s.cat in ("P", "DIR") and s.value.concept == concept}
    assert cats == ({"DIR"} if direction else {"P"})


@pytest.mark.parametrize("word, concept, phrase, direction", TABLE_2, ids=TABLE_2_IDS)
def test_table_2_through_convert(word: str, concept: str, phrase: str, direction: bool) -> None:
    sentence = f"move the ball {phrase}" + ("" if direction else " the box")
    goal = only(sentence).goal
    assert isinstance(goal, Predicate)
    assert goal.verb == concept
    if direction:
        assert goal.goal is None
    else:
        assert isinstance(goal.goal, Entity) and goal.goal.kind == "box"


# ----- the paper's examples, printed as the paper prints them ------------------------
PAPER = [
    ("move the ball to beside the box", "move(, ball, to(, , beside(, , the box)))"),
    ("move the ball above the box", "move(, ball, above(, , the box))"),
    ("align the claw to the ball", "align(, claw, to(, , the ball))"),
    ("lift the ball", "lift(, ball, )"),
    ("Put the diamond on the blue tower", "put(, diamond, on(, , the blue tower))"),
    ("move the ball to the right of the box", "move(, ball, to(, , right(, , the box)))"),
]


@pytest.mark.parametrize("sentence, printed", PAPER)
def test_the_papers_examples(sentence: str, printed: str) -> None:
    assert only(sentence).text(inferred=False) == printed


def test_section_4_4_inference() -> None:
    p = infer(only("Put the diamond on the green table"))
    assert p.text() == ("put(robot(inferred), diamond, "
                        "on(robot(inferred), diamond(inferred), the green table))")
    # Without the marks, inference changes nothing the sentence said.
    assert p.text(inferred=False) == "put(, diamond, on(, , the green table))"


# ----- rows of our own: what the first reading prints ------------------------------------
PRINTED = [
    # descriptions: colour, size, type, ordinals, superlatives, cardinals
    ("pick up the red block", "lift(, red block, )"),
    ("pick up the big red block", "lift(, large red block, )"),
    ("pick up the small green pyramid", "lift(, small green pyramid, )"),
    ("pick up the second block", "lift(, second block, )"),
    ("pick up the last block", "lift(, last block, )"),
    ("pick up the leftmost pyramid", "lift(, leftmost pyramid, )"),
    ("pick up the rightmost blue pyramid", "lift(, rightmost blue pyramid, )"),
    ("pick up the biggest block", "lift(, biggest block, )"),
    ("pick up two diamonds", "lift(, 2 diamonds, )"),
    ("pick up the two red blocks", "lift(, 2 red blocks, )"),
    ("pick up the other block", "lift(, other block, )"),
    # relative clauses
    ("pick up the block that is on the box", "lift(, block on the box, )"),
    ("pick up the pyramid sitting on the red cube", "lift(, pyramid on the red block, )"),
    ("pick up the block that you are holding", "lift(, block that I am holding, )"),
    ("drop the one you are holding", "drop(, one that I am holding, )"),
    # measures
    ("move the ball two squares to the left", "move(, ball, to(, , left(, , , 2 squares)))"),
    ("go two squares to the left", "move(, , to(, , left(, , , 2 squares)))"),
    ("go forward three steps", "move(, , front(, , , 3 steps))"),
    ("move the ball forward three squares", "move(, ball, front(, , , 3 squares))"),
    ("put the ball two squares to the left of the box",
     "put(, ball, to(, , left(, , the box, 2 squares)))"),
    # places
    ("go to (3, 4)", "move(, , to(, , (3, 4)))"),
    ("go to the top left corner", "move(, , to(, , the top left corner))"),
    ("put the ball between the box and the tower",
          "put(, ball, between(, , the box and the tower))"),
    # sequences
    ("pick up the ball and put it in the box", "lift(, ball, ); put(, it, in(, , the box))"),
    ("pick up the ball then put it in the box", "lift(, ball, ); put(, it, in(, , the box))"),
    ("pick up the ball, put it in the box", "lift(, ball, ); put(, it, in(, , the box))"),
    ("pick up the ball, then put it in the box", "lift(, ball, ); put(, it, in(, , the box))"),
    ("pick up the ball. Then drop it.", "lift(, ball, ); drop(, it, )"),
    ("pick up the ball, move left and drop it",
     "lift(, ball, ); move(, , left(, , )); drop(, it, )"),
    # pronouns and "one"
    ("drop it", "drop(, it, )"),
    ("pick them up", "lift(, them, )"),
    ("pick that up", "lift(, that, )"),
    ("put it on them", "put(, it, on(, , them))"),
    ("pick up the yellow one", "lift(, yellow one, )"),
    ("put the red block on the yellow one", "put(, red block, on(, , the yellow one))"),
    # polite forms
    ("can you pick up the ball", "lift(, ball, )"),
    ("could you please pick up the ball", "lift(, ball, )"),
    ("I want you to pick up the ball", "lift(, ball, )"),
    ("Karel, pick up the ball", "lift(, ball, )"),
    ("would you put the ball in the box, please", "put(, ball, in(, , the box))"),
]


@pytest.mark.parametrize("sentence, printed", PRINTED)
def test_first_reading_prints(sentence: str, printed: str) -> None:
    r = best(sentence)
    assert r.text() == printed
    assert not r.corrections and not r.skipped


# ----- rows of our own: what the first reading means ---------------------------------------
def _get(p: Predicate, path: str):
    value = p
    for part in path.split("."):
        value = value[int(part)] if part.isdigit() else getattr(value, part)
    return value


FIELDS = [
    ("pick up the red block", "object.kind", "block"),
    ("pick up the red block", "object.colors", ("red",)),
    ("pick up the big ball", "object.size", "large"),
    ("pick up the tiny ball", "object.size", "small"),
    ("pick up the second block", "object.ordinal", 2),
    ("pick up the last block", "object.ordinal", -1),
    ("pick up the leftmost pyramid", "object.superlative", "leftmost"),
    ("pick up the nearest ball", "object.superlative", "nearest"),
    ("pick up two diamonds", "object.count", 2),
    ("pick up two diamonds", "object.plural", True),
    ("pick up three red blocks", "object.count", 3),
    ("lift all the blocks", "object.det", "all"),
    ("pick up a block", "object.det", "a"),
    ("pick up the block", "object.det", "the"),
    ("pick up the block that is on the box", "object.relations.0.concept", "on"),
    ("pick up the block that is on the box", "object.relations.0.landmarks.0.kind", "box"),
    ("pick up the pyramid sitting on the red cube", "object.relations.0.landmarks.0.colors",
     ("red",)),
    ("pick up the pyramid sitting on the red cube", "object.relations.0.landmarks.0.kind", "block"),
    ("drop the one you are holding", "object.held", True),
    ("drop the one you are holding", "object.pronoun", "one"),
    ("drop it", "object.pronoun", "it"),
    ("pick them up", "object.pronoun", "them"),
    ("pick them up", "object.plural", True),
    ("pick that up", "object.pronoun", "that"),
    # "the yellow one" takes the kind of the last thing named
    ("put the red block on the yellow one", "goal.goal.kind", "block"),
    ("put the red block on the yellow one", "goal.goal.colors", ("yellow",)),
    ("put the red block on the yellow one", "goal.goal.pronoun", "one"),
    ("move the ball two squares to the left", "goal.goal.measure.count", 2),
    ("move the ball two squares to the left", "goal.goal.measure.unit", "square"),
    ("go forward three steps", "goal.measure.count", 3),
    ("go forward three steps", "goal.verb", "front"),
    ("go to (3, 4)", "goal.goal.cell.x", 3),
    ("go to (3, 4)", "goal.goal.cell.y", 4),
]


@pytest.mark.parametrize("sentence, path, value", FIELDS)
def test_first_reading_means(sentence: str, path: str, value) -> None:
    assert _get(only(sentence), path) == value


def test_a_pp_chain_keeps_both_attachments() -> None:
    """"on the yellow one" modifies the blue cube, or it is where to put the
    red block; only the world can tell, so both readings must be there."""
    conv = convert("put the red block on top of the blue cube on the yellow one")
    assert conv.error is None
    assert len(conv.readings) >= 2
    shapes = set()
    for r in conv.readings:
        (p,) = r.predicates
        if not isinstance(p.goal, Predicate) or p.goal.verb != "on":
            continue
        obj, landmark = p.object, p.goal.goal
        if not obj.relations and landmark.kind == "block" and landmark.colors == ("blue",):
            # put the red block on [the blue cube on the yellow one]
            (rel,) = landmark.relations
            assert rel.concept == "on" and rel.landmarks[0].colors == ("yellow",)
            shapes.add("to the cube")
        elif len(obj.relations) == 1 and landmark.colors == ("yellow",):
            # put [the red block on top of the blue cube] on the yellow one
            assert obj.relations[0].landmarks[0].colors == ("blue",)
            shapes.add("to the verb")
    assert shapes == {"to the cube", "to the verb"}


def test_a_measure_without_an_object_is_one_reading() -> None:
    """"move two squares to the left": the robot moves, or it moves two
    blocks (square is a word for a block); the world decides, so the
    robot's move must be among the readings."""
    texts = [r.text() for r in convert("move two squares to the left").readings]
    assert "move(, , to(, , left(, , , 2 squares)))" in texts


@pytest.mark.parametrize("sentence", [
    "pick up the ball and put it in the box",
    "pick up the ball then put it in the box",
    "pick up the ball, then put it in the box",
    "pick up the ball and then put it in the box",
    "pick up the ball; put it in the box",
    "pick up the ball. Put it in the box.",
])
def test_sequences(sentence: str) -> None:
    first, second = best(sentence).predicates
    assert (first.verb, first.object.kind) == ("lift", "ball")
    assert (second.verb, second.object.pronoun, second.goal.verb) == ("put", "it", "in")


@pytest.mark.parametrize("polite", [
    "can you", "could you", "could you please", "would you please", "please",
    "I want you to", "I would like you to", "Karel,", "robot,", "hey Karel,", "okay,",
])
def test_polite_forms_add_nothing(polite: str) -> None:
    assert best(f"{polite} put the ball in the box").predicates == \
        best("put the ball in the box").predicates
