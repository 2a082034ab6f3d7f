"""The Stanza backend: hand-written UD parses (tests/fixtures/conllu/) must
convert to the predicate the table gives, and that predicate must be one of
the readings the default parser finds for the same words: one meaning, one
predicate, whichever parser read the sentence. No Stanza needed: where the
glue to Stanza is tested, a stand-in module plays its part."""

from __future__ import annotations

import sys
import types
from functools import lru_cache
from pathlib import Path
from types import SimpleNamespace

import pytest

from karel_nlu.stp import stanza_backend as sb
from karel_nlu.stp.convert import NotUnderstood, convert
from karel_nlu.stp.lexicon import lexicon
from karel_nlu.stp.stanza_backend import (
    ConlluError,
    StanzaUnavailable,
    UDSentence,
    available,
    convert_with_stanza,
    from_conllu,
    from_ud,
    read_conllu,
)
from karel_nlu.stp.tokens import UnknownWord, lattice, words

FIXTURES = Path(__file__).parent / "fixtures" / "conllu"
TREE_FILES = ("instructions.conllu", "shapes.conllu")

# sent_id -> the paper's notation of the predicate the tree gives.
EXPECTED = {
    # the paper's examples
    "diamond-on-tower": "put(, diamond, on(, , the blue tower))",
    "ball-above-box": "move(, ball, above(, , the box))",
    "ball-above-box-nmod": "move(, ball above the box, )",
    "to-beside": "move(, ball, to(, , beside(, , the box)))",
    "to-the-right-of": "move(, ball, to(, , right(, , the box)))",
    "lift": "lift(, ball, )",
    "align": "align(, claw, to(, , the ball))",  # as the paper prints it
    # particles, polite and discourse words
    "pick-up": "lift(, red block, )",
    "pick-block-up": "lift(, red block, )",
    "put-down": "put(, ball, down(, , ))",
    "could-you": "lift(, ball, )",
    "please": "lift(, ball, )",
    "vocative": "lift(, ball, )",
    # multi-word prepositions, measures, directions
    "on-top-of": "put(, green pyramid, on(, , the red block))",
    "measure-left-of": "move(, red pyramid, to(, , left(, , the red block, 2 squares)))",
    "one-step-forward": "move(, red block, front(, , , 1 step))",
    "turn-left": "rotate(, , left(, , ))",
    "to-the-left": "move(, ball, to(, , left(, , )))",
    "go-to-table": "move(, , to(, , the table))",
    "next-to-advmod": "put(, 2 diamonds, next to(, , the table))",
    "next-to-fixed": "put(, ball, next to(, , the box))",
    "middle-of": "put(, ball, centre(, , the board))",
    "between": "put(, it, between(, , the box and the tower))",
    "cell": "drop(, diamond, at(, , (5, 2)))",
    # sequences
    "sequence": "lift(, ball, ); put(, it, in(, , the box))",
    "parataxis": "lift(, ball, ); put(, it, on(, , the table))",
    # descriptions: relative clauses, participles, attachment, quantities
    "relative-clause": "lift(, blue block on the yellow block, )",
    "participle": "lift(, block on the box, )",
    "holding": "lift(, block that I am holding, )",
    "cube-in-corner": "put(, red block, on(, , the block in the corner))",
    "corner-nearest-to-you": "put(, ball, in(, , the corner nearest to robot))",
    "from-the-box": "lift(, ball from the box, )",
    "yellow-one": "put(, red block, on(, , the yellow one))",
    "collect-all": "collect(, diamonds, )",
    "all-of-them": "lift(, them, )",
    "two-objects": "lift(, the ball and the box, )",
    # the same instructions in other UD shapes (shapes.conllu)
    "on-top-of-fixed": "put(, green pyramid, on(, , the red block))",
    "put-down-advmod": "put(, ball, down(, , ))",
    "measure-of-direction": "move(, red pyramid, to(, , left(, , the red block, 2 squares)))",
    "step-unmarked": "move(, red block, front(, , , 1 step))",
    "please-advmod": "lift(, ball, )",
    "and-then": "lift(, ball, ); put(, it, in(, , the box))",
    "in-front-of": "put(, ball, front(, , the box))",
}


@lru_cache(maxsize=1)
def trees() -> dict[str, UDSentence]:
    out: dict[str, UDSentence] = {}
    for name in TREE_FILES:
        for s in read_conllu((FIXTURES / name).read_text(), name):
            assert s.sent_id not in out, f"{name}: sent_id {s.sent_id} twice"
            out[s.sent_id] = s
    return out


def conllu(text: str, *rows: str) -> str:
    """A tree for a test: rows of the first 8 columns, space-separated."""
    return f"# text = {text}\n" + "".join("\t".join(r.split() + ["_", "_"]) + "\n" for r in rows)


def test_every_fixture_has_an_expected_predicate():
    assert len(trees()) >= 20
    assert set(trees()) == set(EXPECTED)


@pytest.mark.parametrize("sent_id", sorted(EXPECTED))
def test_tree_gives_the_default_parsers_predicate(sent_id):
    tree = trees()[sent_id]
    got = from_ud(tree)
    assert got.error is None, got.error
    assert got.best.text() == EXPECTED[sent_id]
    default = convert(tree.text).readings
    assert EXPECTED[sent_id] in [r.text() for r in default]
    # Not only the same notation: the same Predicate objects, for every
    # reading the words leave open ("tower": a thing or a stack).
    for reading in got.readings:
        assert reading.predicates in [r.predicates for r in default], reading.text()
    # Every word the default tokenizer keeps is used: none silently dropped.
    kept = lattice(words(tree.text), lexicon()).words
    assert " ".join(got.best.alt.tree().leaves()) == " ".join(w.text for w in kept)


def test_the_tree_decides_the_attachment():
    """The default parser keeps both readings of "move the ball above the
    box"; each tree gives the one it attaches."""
    default = {r.text() for r in convert("move the ball above the box").readings}
    assert {EXPECTED["ball-above-box"], EXPECTED["ball-above-box-nmod"]} <= default
    for sent_id in ("ball-above-box", "ball-above-box-nmod"):
        assert [r.text() for r in from_ud(trees()[sent_id]).readings] == [EXPECTED[sent_id]]


def test_several_sentences_are_one_instruction():
    got = from_conllu((FIXTURES / "two_sentences.conllu").read_text())
    assert got.text == "lift the ball. put it on the box"
    assert got.best.text() == "lift(, ball, ); put(, it, on(, , the box))"
    assert got.best.predicates == convert(got.text).best.predicates


# ----- errors the person sees ---------------------------------------------------------
def test_unknown_word_is_reported_as_by_the_default_parser():
    text = "pick up the zorb"
    got = from_conllu(conllu(text, "1 pick pick VERB VB _ 0 root", "2 up up ADP RP _ 1 compound:prt",
                             "3 the the DET DT _ 4 det", "4 zorb zorb NOUN NN _ 1 obj"))
    assert isinstance(got.error, UnknownWord)
    assert got.error.word == "zorb"
    assert got.error.message == convert(text).error.message
    assert not got.readings


def test_misspelling_is_corrected_as_by_the_default_parser():
    text = "pick up the red blok"
    got = from_conllu(conllu(text, "1 pick pick VERB VB _ 0 root", "2 up up ADP RP _ 1 compound:prt",
                             "3 the the DET DT _ 5 det", "4 red red ADJ JJ _ 5 amod",
                             "5 blok blok NOUN NN _ 1 obj"))
    default = convert(text).best
    assert got.best.text() == default.text() == "lift(, red block, )"
    assert got.best.corrections == default.corrections == (("blok", "block"),)
    assert got.best.cost == default.cost


@pytest.mark.parametrize("text, rows, part", [
    ("you lift the ball",
     ("1 you you PRON PRP _ 2 nsubj", "2 lift lift VERB VB _ 0 root", "3 the the DET DT _ 4 det",
      "4 ball ball NOUN NN _ 2 obj"),
     "'you lift the ball' as an instruction"),
    ("put it on the red it",
     ("1 put put VERB VB _ 0 root", "2 it it PRON PRP _ 1 obj", "3 on on ADP IN _ 6 case",
      "4 the the DET DT _ 6 det", "5 red red ADJ JJ _ 6 amod", "6 it it PRON PRP _ 1 obl"),
     "'the red it' in 'put it on the red it'"),
])
def test_tree_the_grammar_does_not_accept(text, rows, part):
    got = from_conllu(conllu(text, *rows))
    assert isinstance(got.error, NotUnderstood)
    assert got.error.message.startswith(f"I could not make sense of {part}")


# ----- the CoNLL-U reader -------------------------------------------------------------
GOOD = ["1\tlift\tlift\tVERB\tVB\tMood=Imp\t0\troot\t_\t_", "2\tit\tit\tPRON\tPRP\t_\t1\tobj\t_\t_"]


@pytest.mark.parametrize("lines, line, problem", [
    (["1\tlift\tlift\tVERB\tVB\t_\t0\troot"], 1, "a token line needs 10 columns"),
    (["# text = lift it", "x\tlift\tlift\tVERB\tVB\t_\t0\troot\t_\t_"], 2, "'x' is not a token id"),
    (["1-x\tdon't\t_\t_\t_\t_\t_\t_\t_\t_", *GOOD], 1, "'1-x' is not a token id"),
    ([GOOD[0], "2\tit\tit\tPRON\tPRP\t_\t_\tobj\t_\t_"], 2, "the head of token 2 must be a token id"),
    ([GOOD[0], "2\tit\tit\tPRON\tPRP\t_\t7\tobj\t_\t_"], 2, "token 2 has head 7, but the sentence has 2"),
    ([GOOD[0], "3\tit\tit\tPRON\tPRP\t_\t1\tobj\t_\t_"], 2, "token ids must run 1, 2, 3 ...: expected 2"),
    ([GOOD[0], "2\tit\tit\tPRON\tPRP\t_\t2\tobj\t_\t_"], 2, "token 2 is its own head"),
    ([GOOD[0], "2\tit\tit\tPRON\tPRP\t_\t0\troot\t_\t_"], 2, "a sentence needs exactly one root"),
    (["1\tlift\tlift\tVERB\tVB\t_\t2\troot\t_\t_", "2\tit\tit\tPRON\tPRP\t_\t1\tobj\t_\t_"], 1,
     "a sentence needs exactly one root (head 0), this one has 0"),
    (["1\tlift\tlift\tVERB\tVB\tMood\t0\troot\t_\t_"], 1, "feature 'Mood' of token 1 is not Name=Value"),
    (["1\tlift\tlift\tVERB\tVB\t_\t0\t_\t_\t_"], 1, "token 1 has no dependency relation"),
    (["1\tlift\tlift\tVERB\tVB\t_\t0\troot\t_\t_", "", "1\tit\tit\tPRON\tPRP\t_\t2\tobj\t_\t_",
      "2\tgo\tgo\tVERB\tVB\t_\t3\troot\t_\t_", "3\tup\tup\tADP\tRP\t_\t2\tcompound:prt\t_\t_"], 3,
     "a sentence needs exactly one root"),
])
def test_malformed_conllu_names_the_line(file_error, lines, line, problem):
    file_error(lambda: read_conllu("\n".join(lines), "bad.conllu"), "bad.conllu", line, problem)


def test_a_text_without_sentences_is_refused(file_error):
    file_error(lambda: from_conllu("# only a comment\n\n", source="e.conllu"), "e.conllu", None,
               "there is no sentence in it")


def test_a_cycle_of_heads_is_refused(file_error):
    lines = ["1\tlift\tlift\tVERB\tVB\t_\t0\troot\t_\t_", "2\tit\tit\tPRON\tPRP\t_\t3\tobj\t_\t_",
             "3\tup\tup\tADP\tRP\t_\t2\tcompound:prt\t_\t_"]
    err = file_error(lambda: read_conllu("\n".join(lines), "c.conllu"), "c.conllu", 2, "token 2 is in a cycle")
    assert isinstance(err, ConlluError)


def test_reader_skips_ranges_and_empty_nodes_and_keeps_comments():
    text = ("# sent_id = s1\n# text = don't lift it\n"
            "1-2\tdon't\t_\t_\t_\t_\t_\t_\t_\t_\n"
            "1\tdo\tdo\tAUX\tVB\t_\t3\taux\t_\t_\n"
            "2\tn't\tnot\tPART\tRB\tPolarity=Neg\t3\tadvmod\t_\t_\n"
            "3\tlift\tlift\tVERB\tVB\tMood=Imp|VerbForm=Fin\t0\troot\t_\t_\n"
            "3.1\tit\tit\tPRON\tPRP\t_\t_\t_\t3:obj\t_\n"
            "4\tit\tit\tPRON\tPRP\t_\t3\tobj\t_\t_\n")
    (s,) = read_conllu(text)
    assert (s.sent_id, s.text, s.line) == ("s1", "don't lift it", 1)
    assert [t.form for t in s.tokens] == ["do", "n't", "lift", "it"]
    assert s.root.form == "lift" and s.root.feat("Mood") == "Imp"
    assert [t.form for t in s.children(s.root)] == ["do", "n't", "it"]


def test_hand_written_columns_may_be_spaces_and_round_trip():
    (s,) = read_conllu("1 lift lift VERB VB Mood=Imp 0 root _ _\n2 it it PRON PRP _ 1 obj _ _\n")
    assert s.text == "lift it" and s.tokens[1].head == 1
    assert read_conllu(s.conllu()) == [s]
    assert [len(line.split("\t")) for line in s.conllu().splitlines()[1:]] == [10, 10]


def test_several_sentences_in_one_text():
    text = (FIXTURES / "two_sentences.conllu").read_text()
    first, second = read_conllu(text)
    assert (first.sent_id, first.text, second.text) == ("1", "lift the ball.", "put it on the box")
    assert second.line == text.splitlines().index("# sent_id = 2") + 1


# ----- Stanza ---------------------------------------------------------------------
def test_without_stanza_it_says_how_to_install_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "stanza", None)  # import stanza fails, as when not installed
    ok, message = available()
    assert not ok
    assert "the stanza package is not installed" in message
    assert "pip install 'karel-nlu[stanza]'" in message
    assert """python -c "import stanza; stanza.download('en')\"""" in message
    assert "falls back to the default NLTK parser" in message
    with pytest.raises(StanzaUnavailable) as err:
        convert_with_stanza("lift the ball")
    assert err.value.message == message


def fake_stanza(monkeypatch, tmp_path, processors=sb.PROCESSORS, doc=None) -> list[dict]:
    """A stand-in `stanza` module whose models are in tmp_path; returns the
    keyword arguments each Pipeline was made with."""
    made: list[dict] = []

    def pipeline(lang, **kwargs):
        made.append({"lang": lang, **kwargs})
        return lambda text: doc

    module = types.ModuleType("stanza")
    module.Pipeline = pipeline
    module.__version__ = "9.9"
    monkeypatch.setitem(sys.modules, "stanza", module)
    monkeypatch.setenv("STANZA_RESOURCES_DIR", str(tmp_path))
    (tmp_path / "resources.json").write_text("{}")
    for p in processors:
        (tmp_path / "en" / p).mkdir(parents=True)
        (tmp_path / "en" / p / "model.pt").write_text("")
    sb._pipeline.cache_clear()
    return made


def test_missing_models_are_named(monkeypatch, tmp_path):
    fake_stanza(monkeypatch, tmp_path, processors=("tokenize", "pos"))
    ok, message = available()
    assert not ok
    assert f"its English models are not in {tmp_path} (missing: lemma, depparse)" in message
    assert "stanza.download('en')" in message and "falls back to the default NLTK parser" in message


def as_stanza_doc(tree: UDSentence) -> SimpleNamespace:
    words = [SimpleNamespace(id=t.id, text=t.form, lemma=t.lemma, upos=t.upos, xpos=t.xpos,
                             feats="|".join(f"{k}={v}" for k, v in t.feats) or None, head=t.head,
                             deprel=t.deprel) for t in tree.tokens]
    return SimpleNamespace(sentences=[SimpleNamespace(text=tree.text, words=words)])


def test_stanzas_parse_is_converted_and_nothing_is_downloaded(monkeypatch, tmp_path):
    tree = trees()["sequence"]
    made = fake_stanza(monkeypatch, tmp_path, doc=as_stanza_doc(tree))
    assert available() == (True, f"Stanza 9.9 with its English models in {tmp_path}")
    got = convert_with_stanza(tree.text)
    assert got.best.text() == EXPECTED["sequence"]
    assert got.best.predicates == from_ud(tree).best.predicates
    convert_with_stanza("lift the ball")  # the pipeline is made once
    assert made == [{"lang": "en", "dir": str(tmp_path), "processors": "tokenize,pos,lemma,depparse",
                     "download_method": None, "verbose": False}]


def test_a_pipeline_that_does_not_load_is_unavailable(monkeypatch, tmp_path):
    fake_stanza(monkeypatch, tmp_path)

    def broken(lang, **kwargs):
        raise RuntimeError("resources.json is for another version")

    monkeypatch.setattr(sys.modules["stanza"], "Pipeline", broken)
    with pytest.raises(StanzaUnavailable) as err:
        convert_with_stanza("lift the ball")
    assert "did not load (resources.json is for another version)" in err.value.message
    assert "falls back to the default NLTK parser" in err.value.message
