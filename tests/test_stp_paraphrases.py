"""Paraphrases: sentences that mean the same in English must give the same
predicates. Each group's first sentence is its canonical form; every other
sentence of the group is compared with it, on the predicates of the first
reading (frozen dataclasses: surface words take no part in equality).

Groups are chosen to really share one meaning; near-synonyms that the
notation keeps apart on purpose ("to the left of" is a path, printed
to(, , left(...)); "two squares" and "two steps" are different units) are
not grouped.
"""

from __future__ import annotations

import pytest

from karel_nlu.stp.convert import convert
from karel_nlu.stp.predicate import Predicate

GROUPS: list[list[str]] = [
    # --- the issue's own
    ["pick up the ball", "pick the ball up", "could you lift the ball", "grab the ball, please",
     "lift the ball", "take the ball"],
    ["put down the ball", "put the ball down", "set the ball down", "lay the ball down",
     "place the ball down", "set down the ball"],
    # --- colours and their synonyms
    ["pick up the grey cube", "pick up the gray block", "pick up the grey brick",
     "pick up the silver cube"],
    ["pick up the magenta pyramid", "pick up the purple pyramid", "pick up the pink prism",
     "pick up the violet tetrahedron"],
    ["pick up the cyan block", "pick up the sky blue block", "pick up the turquoise cube",
     "pick up the light blue brick", "pick up the sky-blue block"],
    ["pick up the red block", "pick up the crimson block", "pick up the scarlet block",
     "pick up the red cube"],
    # --- kinds of things and their nouns
    ["pick up the cube", "pick up the block", "pick up the brick"],
    ["pick up the pyramid", "pick up the prism", "pick up the tetrahedron"],
    ["pick up the diamond", "pick up the gem", "pick up the jewel"],
    ["put the ball in the box", "put the ball in the crate", "put the ball into the box",
     "put the ball inside the crate", "put the ball in the bin"],
    ["put the ball on the table", "put the ball on the desk", "put the ball onto the desk"],
    ["put the ball on the floor", "put the ball on the ground", "put the ball on the board"],
    # --- plural nouns
    ["pick up the blocks", "pick the blocks up", "lift the blocks", "grab the blocks",
     "pick up the cubes", "pick up the bricks"],
    ["put the blocks in the box", "put the cubes in the crate", "place the bricks in the box",
     "put the blocks into the crate"],
    # --- support: on, onto, on top of
    ["put the ball on top of the box", "put the ball onto the box", "put the ball on the box",
     "put the ball atop the box", "put the ball upon the box"],
    ["put the red block on the yellow one", "put the red block on top of the yellow one",
     "put the red block onto the yellow one", "place the red block on the yellow one"],
    # --- polite forms
    ["put the diamond on the box", "can you put the diamond on the box",
     "could you put the diamond on the box", "would you put the diamond on the box",
     "please put the diamond on the box", "kindly put the diamond on the box",
     "could you please put the diamond on the box", "I want you to put the diamond on the box",
     "I would like you to put the diamond on the box", "Karel, put the diamond on the box"],
    ["pick up the box, please", "please pick up the box", "pick up the box please",
     "just pick up the box", "pick up the box, thank you"],
    # --- inflections
    ["pick up the green sphere", "picks up the green sphere", "picked up the green sphere",
     "picking up the green sphere"],
    # --- verbs and their synonyms
    ["move the ball to the left of the box", "shift the ball to the left of the box",
     "slide the ball to the left of the box", "push the ball to the left of the box"],
    ["drop the ball", "release the ball", "let go of the ball", "dump the ball"],
    ["go to the box", "walk to the box", "travel to the box", "drive to the box",
     "head to the box"],
    ["put the block on the pyramid", "place the block on the pyramid",
     "set the block on the pyramid", "lay the block on the pyramid"],
    ["carry the ball to the box", "carry the ball to the crate", "carry the sphere to the box"],
    ["hold the ball", "keep the ball", "hold on to the ball", "keep hold of the ball"],
    ["take the block from the box", "take the block out of the box",
     "take the block off the box"],
    ["collect all the blocks", "gather all the blocks", "collect all blocks",
     "round up all the blocks"],
    ["bring the ball to me", "give the ball to me", "hand the ball to me",
     "pass the ball to me", "bring me the ball", "give me the ball"],
    ["align the claw to the ball", "line up the claw to the ball",
     "line the claw up to the ball", "align the claw with the ball"],
    # --- turning and going
    ["turn left", "rotate left", "spin left"],
    ["turn right", "rotate right", "spin right"],
    ["turn around", "spin around", "rotate around"],
    ["go north", "head north", "walk north", "go northwards"],
    ["go forward three steps", "go three steps forward", "walk forward three steps",
     "travel three steps forward", "go forward 3 steps"],
    ["go to the corner", "walk to the corner", "travel to the corner", "head to the corner"],
    ["go to the centre", "go to the center", "go to the middle"],
    # --- spatial words
    ["move the ball forward", "move the ball forwards", "move the ball ahead"],
    ["move the ball backward", "move the ball backwards", "move the ball back"],
    ["move the ball next to the box", "move the ball adjacent to the box",
     "move the ball alongside the box", "shift the ball next to the box"],
    ["put the ball near the box", "put the ball close to the box", "put the ball near to the box"],
    ["put the ball under the box", "put the ball below the box", "put the ball beneath the box",
     "put the ball underneath the box"],
    ["put the ball behind the box", "put the ball in back of the box",
     "put the ball at the back of the box"],
    ["put the ball on the left of the box", "put the ball left of the box",
     "put the ball on the left side of the box", "put the ball on the left hand side of the box"],
    ["put the ball in the centre of the box", "put the ball in the center of the box",
     "put the ball in the middle of the box"],
    ["put the ball in front of the box", "put the ball at the front of the box",
     "place the ball in front of the box"],
    ["put the ball above the box", "put the ball over the box", "place the ball above the box",
     "set the ball above the box"],
    ["put the ball beside the box", "put the ball by the box", "place the ball beside the box"],
    ["move the ball two squares to the left", "move the ball 2 squares to the left",
     "shift the ball two squares to the left", "slide the ball 2 squares to the left"],
    # --- sizes, ordinals, superlatives, cardinals
    ["pick up the big ball", "pick up the large ball", "pick up the huge ball"],
    ["pick up the small ball", "pick up the little ball", "pick up the tiny ball"],
    ["pick up the first block", "pick up the 1st block", "pick up the first cube"],
    ["pick up the second block", "pick up the 2nd block", "pick up the second cube",
     "pick up the second brick"],
    ["pick up the last block", "pick up the final block", "pick up the last cube"],
    ["pick up the leftmost block", "pick up the left most block",
     "pick up the furthest left block", "pick up the farthest left cube"],
    ["pick up the rightmost pyramid", "pick up the right most pyramid",
     "pick up the furthest right pyramid", "pick up the rightmost prism"],
    ["pick up the nearest ball", "pick up the closest ball", "pick up the nearest sphere"],
    ["pick up the farthest ball", "pick up the furthest ball", "pick up the most distant ball"],
    ["pick up the highest block", "pick up the topmost block", "pick up the top most block"],
    ["pick up two blocks", "pick up 2 blocks", "pick up a pair of blocks",
     "pick up a couple of blocks"],
    ["pick up three diamonds", "pick up 3 diamonds", "pick up three gems",
     "pick up three jewels"],
    # --- relative clauses and what Karel holds
    ["pick up the block on the table", "pick up the block that is on the table",
     "pick up the block sitting on the table", "pick up the block which is on the table",
     "pick up the block lying on the table"],
    ["pick up the ball that is on the box", "pick up the ball on top of the box",
     "pick up the ball sitting on top of the box", "pick up the ball which is on the box"],
    ["pick up the red ball", "pick up the red sphere", "pick up the crimson ball",
     "pick up the ball that is red"],
    ["pick up the pyramid you are holding", "pick up the pyramid that you are holding",
     "pick up the pyramid that you hold", "pick up the pyramid in your hand"],
    # --- pronouns
    ["drop them", "drop those", "release them"],
    ["drop that", "drop this", "drop that one", "drop this one"],
    # --- sequences
    ["pick up the ball and drop it in the box", "pick up the ball then drop it in the box",
     "pick up the ball, then drop it in the box", "pick up the ball and then drop it in the box",
     "pick up the ball. Then drop it in the box.", "pick up the ball; drop it in the box"],
]

# Paraphrases the product does not yet read as their group's canonical form.
XFAIL = {
}


def _cases():
    for group in GROUPS:
        canonical = group[0]
        for other in group[1:]:
            marks = ()
            if other in XFAIL:
                marks = (pytest.mark.xfail(reason=XFAIL[other], strict=True),)
            yield pytest.param(canonical, other, id=f"{canonical} ~ {other}", marks=marks)


def predicates(sentence: str) -> tuple[Predicate, ...]:
    conv = convert(sentence)
    assert conv.error is None, f"{sentence!r}: {conv.error.message}"
    return conv.readings[0].predicates


@pytest.mark.parametrize("canonical, paraphrase", list(_cases()))
def test_paraphrase_gives_the_same_predicates(canonical: str, paraphrase: str) -> None:
    assert predicates(paraphrase) == predicates(canonical)


def test_the_groups_are_many_and_distinct() -> None:
    """At least 40 groups of 3 or more; and no two groups mean the same, so
    a converter that gave every sentence one predicate would fail."""
    assert len(GROUPS) >= 40
    assert all(len(g) >= 3 for g in GROUPS)
    meanings = [predicates(g[0]) for g in GROUPS]
    assert len(set(meanings)) == len(meanings)
    assert not set(XFAIL) - {s for g in GROUPS for s in g}
