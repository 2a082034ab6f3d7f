"""Robustness: what people really type. Misspelt words are read as the
word meant and the correction is reported; fillers are ignored; a word the
program does not know is said to be unknown, never silently read as some
other word; and input that is no English sentence at all is refused with a
message that says why.
"""

from __future__ import annotations

import pytest

from karel_nlu.stp.convert import Conversion, convert
from karel_nlu.stp.lexicon import lexicon
from karel_nlu.stp.tokens import speller, words


def xfail(*values, reason: str):
    return pytest.param(*values, marks=pytest.mark.xfail(reason=reason, strict=True))


def _first(case) -> str:
    """The sentence of a table row, whether a plain tuple or a pytest.param."""
    return case.values[0] if hasattr(case, "marks") else case[0]


def understood(sentence: str) -> Conversion:
    conv = convert(sentence)
    assert conv.error is None, f"{sentence!r}: {conv.error.message}"
    return conv


# ----- misspellings --------------------------------------------------------------------
# (typed, first reading, corrections reported)
MISSPELT = [
    ("pick up the pryamid", "lift(, pyramid, )", [("pryamid", "pyramid")]),
    ("pick up the pyrmid", "lift(, pyramid, )", [("pyrmid", "pyramid")]),
    ("pick up the blokc", "lift(, block, )", [("blokc", "block")]),
    ("pick up the blcok", "lift(, block, )", [("blcok", "block")]),
    ("pick up hte ball", "lift(, ball, )", [("hte", "the")]),
    ("pick up teh ball", "lift(, ball, )", [("teh", "the")]),
    ("pikc up the ball", "lift(, ball, )", [("pikc", "pick")]),
    ("pcik up the ball", "lift(, ball, )", [("pcik", "pick")]),
    ("pick up the red bal", "lift(, red ball, )", [("bal", "ball")]),
    ("pick up the sphear", "lift(, ball, )", [("sphear", "sphere")]),
    ("pick up the yelow block", "lift(, yellow block, )", [("yelow", "yellow")]),
    ("pick up the grene block", "lift(, green block, )", [("grene", "green")]),
    ("pick up the blu block", "lift(, blue block, )", [("blu", "blue")]),
    ("put the ball in the boxx", "put(, ball, in(, , the box))", [("boxx", "box")]),
    ("move the ball bhind the box", "move(, ball, back(, , the box))", [("bhind", "behind")]),
    ("grab teh red cueb", "lift(, red block, )", [("teh", "the"), ("cueb", "cube")]),
    ("pick up the red blck and put it on the grean one",
     "lift(, red block, ); put(, it, on(, , the green one))",
     [("blck", "block"), ("grean", "green")]),
    ("move the ball to the lfet of the box", "move(, ball, to(, , left(, , the box)))",
          [("lfet", "left")]),
    ("put the ball on tpo of the box", "put(, ball, on(, , the box))", [("tpo", "top")]),
    ("put the ball on top fo the box", "put(, ball, on(, , the box))", [("fo", "of")]),
]


SPELT_RIGHT = [c for c in MISSPELT if not hasattr(c, "marks")]


@pytest.mark.parametrize("typed, printed, corrections", MISSPELT, ids=[_first(c) for c in MISSPELT])
def test_a_misspelt_word_is_read_as_the_word_meant(typed: str, printed: str,
                                                   corrections: list) -> None:
    r = understood(typed).readings[0]
    assert r.text() == printed
    assert list(r.corrections) == corrections
    assert not r.skipped
    assert r.cost >= len(corrections)  # a correction is never free


@pytest.mark.parametrize("typed, printed, corrections", SPELT_RIGHT,
                         ids=[_first(c) for c in SPELT_RIGHT])
def test_a_correction_costs_more_than_the_word_spelt_right(typed: str, printed: str,
                                                           corrections: list) -> None:
    right = typed
    for wrong, meant in corrections:
        right = " ".join(meant if w == wrong else w for w in right.split())
    r = understood(right).readings[0]
    assert r.text() == printed and r.cost < understood(typed).readings[0].cost


# Every word the lexicon does not know must show in each reading as a
# correction or a skip: nothing is read as another word behind the person's
# back, even when the guess is poor ('bottle' as 'bottom').
SILENT_CHECK = [_first(c) for c in MISSPELT] + [
    "pick up the bottle", "pick up the bell", "pick up the rod", "pleas pick up the ball",
    "cafe", "plase pick up the ball",
]


@pytest.mark.parametrize("sentence", SILENT_CHECK)
def test_no_correction_is_silent(sentence: str) -> None:
    sp = speller(lexicon())
    unknown = {w.text for w in words(sentence)} - sp.vocab
    assert unknown, "the sentence must contain a word the lexicon does not know"
    for r in understood(sentence).readings:
        shown = {typed for typed, _ in r.corrections} | set(r.skipped)
        assert unknown <= shown, (r.text(), r.corrections, r.skipped)


# ----- fillers -----------------------------------------------------------------------------
@pytest.mark.parametrize("sentence, ignored", [
    ("pick up the ball please", ["please"]),
    ("please pick up the ball", ["please"]),
    ("just pick up the ball", ["just"]),
    ("carefully pick up the ball", ["carefully"]),
    ("pick up the ball carefully", ["carefully"]),
    ("please just carefully pick up the ball", ["please", "just", "carefully"]),
    ("gently pick up the ball", ["gently"]),
    ("pick up the ball quickly", ["quickly"]),
    ("uh pick up the ball", ["uh"]),
    ("pick up the ball um", ["um"]),
    ("pick up the ball thank you", ["thank you"]),
    ("pick up the ball if possible", ["if possible"]),
    ("pick up the ball pls", ["pls"]),
    ("plz pick up the ball", ["plz"]),
    ("pick up the ball asap", ["asap"]),
    ("pick up the ball as soon as possible", ["as soon as possible"]),
])
def test_fillers_are_ignored(sentence: str, ignored: list[str]) -> None:
    conv = understood(sentence)
    r = conv.readings[0]
    assert list(conv.ignored) == ignored
    assert not r.corrections and not r.skipped and r.cost == 0
    assert r.predicates == understood("pick up the ball").readings[0].predicates


@pytest.mark.parametrize("text", [
    "please thanks",
    ("please, thanks"),
])
def test_only_fillers_is_no_instruction(text: str) -> None:
    conv = convert(text)
    assert conv.error is not None and conv.error.kind == "input"
    assert conv.error.message == ("There is no instruction there, only words I ignore "
                                  "(please, thanks).")


# ----- unknown words -------------------------------------------------------------------------
@pytest.mark.parametrize("sentence, word", [
    ("frobnicate the ball", "frobnicate"),
    ("pick up the xylophone", "xylophone"),
    ("pick up the blorp", "blorp"),
    ("defenestrate the ball", "defenestrate"),
    ("pick up the dog", "dog"),
    ("put the ball on the chair", "chair"),
    ("move the ball to the left of the mouse", "mouse"),
    ("pick up the car", "car"),
    ("pick up the tree", "tree"),
])
def test_an_unknown_word_is_reported(sentence: str, word: str) -> None:
    conv = convert(sentence)
    assert not conv.readings
    assert conv.error is not None and conv.error.kind == "unknown_word"
    assert conv.error.word == word
    assert conv.error.message.startswith(f"I don't know the word '{word}'.")


def test_the_unknown_word_message() -> None:
    err = convert("frobnicate the ball").error
    assert err.message.startswith("I don't know the word 'frobnicate'.")
    assert "\n" not in err.message


def test_a_known_word_is_not_corrected() -> None:
    """'cell' is a word for a tile: read as it is, not as a near word."""
    r = understood("go to the cell").readings[0]
    assert not r.corrections and not r.skipped
    assert r.predicates[0].goal.goal.kind == "cell"


# ----- input that is no instruction ---------------------------------------------------------
INPUT = [
    ("", "Please type an instruction"),
    ("   \t ", "Please type an instruction"),
    ("x" * 1001, "That is 1001 characters long"),
    ("pick up the ball " * 70, "characters long"),
    (" ".join(["ball"] * 121), "That is 121 words"),
    ("🙂", "I can only read English words"),
    ("🙂🙂🙂", "I can only read English words"),
    ("pick up the 🙂", "I can only read words; I don't know what '🙂' means."),
    ("pick up the ball ☃", "I don't know what '☃' means."),
    ("pick up\x07 the ball", "control character (U+0007)"),
    ("pick up\x00 the ball", "control character (U+0000)"),
    ("\x1b[31mpick up the ball", "control character (U+001B)"),
    ("pick up the ball\u200b", "control character (U+200B)"),
    ("pick up the ball\u202e", "control character (U+202E)"),
    ("12345", "I can only read English words"),
    ("!!! ???", "I can only read English words"),
    ("把球捡起来", "I only understand English"),
    ("подними мяч", "I only understand English"),
    ("σήκωσε την μπάλα", "I only understand English"),
    ("ارفع الكرة", "I only understand English"),
    ("ボールを拾って", "I only understand English"),
]


@pytest.mark.parametrize("text, message", INPUT,
                         ids=[repr(t[:20]) + f"-{len(t)}" for t, _ in INPUT])
def test_input_that_is_no_instruction(text: str, message: str) -> None:
    conv = convert(text)
    assert not conv.readings
    assert conv.error is not None and conv.error.kind == "input"
    assert message in conv.error.message
    assert "\n" not in conv.error.message


@pytest.mark.parametrize("text", ["ramasse la balle", "hebe den Ball auf"])
def test_another_language_in_latin_letters_is_refused(text: str) -> None:
    """Without a dictionary of English these look like unknown English words;
    what matters is that nothing is understood from them."""
    conv = convert(text)
    assert not conv.readings
    assert conv.error is not None and conv.error.kind == "unknown_word"


@pytest.mark.parametrize("text", [
    "PICK UP THE BALL", "Pick up the ball.", "pick up the ball!", "pick up the ball?",
    "pick up\tthe ball", "pick up\nthe ball", "  pick   up  the   ball  "
])
def test_case_spacing_and_punctuation_do_not_matter(text: str) -> None:
    r = understood(text).readings[0]
    assert r.text() == "lift(, ball, )" and not r.corrections and not r.skipped


def test_a_long_sequence_is_read_whole() -> None:
    text = " and ".join(["pick up the ball", "drop it"] * 10)
    preds = understood(text).readings[0].predicates
    assert [p.verb for p in preds] == ["lift", "drop"] * 10
