"""The knowledge base as data: a bad knowledge file is reported as
PATH:LINE: problem, and a word added to the files is understood with no
change to the code.

Each case works on a copy of knowledge/ and breaks one thing in it. The
copies are edited next to a section's key line, found by reading the file
with its line numbers, so the cases keep working while the real files grow;
the bad line is the one marked `# <-`.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from karel_nlu import yamlfile
from karel_nlu.errors import FileError
from karel_nlu.knowledge import read_knowledge
from karel_nlu.paths import knowledge_dir
from karel_nlu.stp.convert import convert
from karel_nlu.stp.lexicon import Lexicon, build_lexicon

MARK = "# <-"
# Lexicons built in these tests stay alive for the whole run: the STP caches
# work per lexicon, and a lexicon freed early could hand its cache to another.
_LEXICONS: list[Lexicon] = []


@pytest.fixture
def kb(tmp_path: Path) -> Path:
    copy = tmp_path / "knowledge"
    shutil.copytree(knowledge_dir(), copy)
    return copy


def load(directory: Path) -> Lexicon:
    lex = build_lexicon(read_knowledge(directory))
    _LEXICONS.append(lex)
    return lex


def _lines(path: Path) -> list[str]:
    return path.read_text(encoding="utf-8").splitlines(keepends=True)


def insert_into(path: Path, section: str, snippet: str) -> None:
    """Put `snippet` first in a block-style top-level section."""
    line = yamlfile.load(path).key_line(section)
    lines = _lines(path)
    assert lines[line - 1].rstrip() == f"{section}:", f"{path.name}: '{section}' is not a block"
    lines[line:line] = [s + "\n" for s in snippet.splitlines()]
    path.write_text("".join(lines), encoding="utf-8")


def replace_section(path: Path, section: str, snippet: str) -> None:
    """Replace a top-level section, up to the next one, with `snippet`."""
    data = yamlfile.load(path)
    starts = sorted(data.key_line(k) for k in data)
    start = data.key_line(section)
    later = [s for s in starts if s > start]
    lines = _lines(path)
    end = later[0] - 1 if later else len(lines)
    lines[start - 1:end] = [s + "\n" for s in snippet.splitlines()]
    path.write_text("".join(lines), encoding="utf-8")


def add_word(path: Path, keys: tuple[str, ...], word: str) -> None:
    """Add a word to the flow list at data[keys...] (e.g. colors: red: words)."""
    data = yamlfile.load(path)
    parent = data
    for k in keys[:-1]:
        parent = parent[k]
    line = parent.key_line(keys[-1])
    lines = _lines(path)
    text = lines[line - 1]
    at = text.index(f"{keys[-1]}:")
    bracket = text.index("[", at)
    lines[line - 1] = text[:bracket + 1] + f"{word}, " + text[bracket + 1:]
    path.write_text("".join(lines), encoding="utf-8")


def marked_line(path: Path) -> int:
    lines = _lines(path)
    found = [i + 1 for i, text in enumerate(lines) if MARK in text]
    assert len(found) == 1, found
    return found[0]


# ----- one thing broken at a time ------------------------------------------------------------
def entry(name: str, *lines: str) -> str:
    """A block-style entry of a section, its last line marked as the bad one."""
    body = [f"  {name}:"] + [f"    {x}" for x in lines]
    return "\n".join(body) + f"  {MARK}"


# (file, section, snippet inserted first in it, the problem reported). YAML
# syntax errors are worded by the YAML library, so only their start is fixed.
INSERTED = [
    ("verbs.yaml", "verbs", entry("zzverb", "words: [zzverb]", "base: [move]", "colour: red"),
     "unknown key 'colour' in verb 'zzverb' (known keys: base, forms, frame, goal, with, words)"),
    ("verbs.yaml", "verbs", entry("zzverb", "words: [zzverb]", "frame: [object]", "base: [pick]"),
     "verb 'zzverb' reduces to 'pick', which is not an atomic verb"),
    ("verbs.yaml", "verbs", entry("zzverb", "words: [zzverb]", "base: [lift]", "frame: [sideways]"),
     "unknown frame 'sideways' (known: goal, none, object, object goal)"),
    ("verbs.yaml", "verbs", entry("zzverb", "base: [lift]", "words: {zz: verb}"),
     "'words' of verb 'zzverb' must be a list of words"),
    ("verbs.yaml", "verbs",
     f"  zzverb: {{words: [zzverb], base: [lift]}}\n  zzverb: {{words: [zz], base: [move]}}  {MARK}",
     "'zzverb' is given twice"),
    ("verbs.yaml", "verbs", f"  zzverb: {{words: [zzverb, base: [move]}}  {MARK}",
     "malformed YAML: "),
    ("verbs.yaml", "atomic", entry("zzatom", "action: take", "speed: 3"),
     "unknown key 'speed' in atomic verb 'zzatom' (known keys: action)"),
    ("spatial.yaml", "relations", entry("zzrel", 'words: ["zz of"]', "concept: sideways"),
     "relation 'zzrel' names unknown concept 'sideways'"),
    ("spatial.yaml", "relations", entry("zzrel", 'words: ["zz of"]', "concept: left", "landmark: box"),
     "unknown key 'landmark' in relation 'zzrel' (known keys: concept, direction, words)"),
    ("spatial.yaml", "relations", entry("zzrel", "concept: left", "words: 7.5e3x: 1"),
     "malformed YAML: "),
    ("things.yaml", "types", entry("zzthing", "words: [zzthing]", "supports: [unicorn]"),
     "'supports' names unknown kind 'unicorn'"),
    ("things.yaml", "types", entry("zzthing", "words: [zzthing]", "supports: some"),
     "'supports' must be all, none or a list of kinds"),
    ("things.yaml", "types", entry("zzthing", "words: [zzthing]", "wheels: 4"),
     ("unknown key 'wheels' in type 'zzthing' (known keys: ascii, capacity, container, "
      "countable, glyph, height, pickable, solid, supports, words)")),
    ("things.yaml", "types", entry("zzthing", "words: [zzthing]", "pickable: maybe"),
     "'pickable' must be true or false, not 'maybe'"),
    ("colors.yaml", "colors", entry("zzcolour", "style: red", "words: {zz: colour}"),
     "'words' of colour 'zzcolour' must be a list of words"),
    ("colors.yaml", "colors", entry("zzcolour", "words: [zzcolour]", "similar: [ultraviolet]"),
     "'similar' names unknown colour 'ultraviolet'"),
    ("nouns.yaml", "nouns", entry("zznoun", "words: [zznoun]", "kind: place"),
     "noun 'zznoun' needs a kind: one of board, cell, group, here, region, robot, speaker, thing"),
]


# (file, section, what replaces it, the problem reported)
REPLACED = [
    ("words.yaml", "of", "of: {zz: of}  # <-", "'of' must be a list of words"),
    ("words.yaml", "fillers", "fillers: {zz: filler}  # <-", "'fillers' must be a list of words"),
    ("words.yaml", "ordinals", "ordinals:\n  first: [first]  # <-",
     "'first' is not a valid entry of 'ordinals'"),
    ("words.yaml", "questions", "questions:\n  whence: [whence]  # <-",
     "unknown question word kind 'whence' (known: where, what, which, how many, why, when)"),
    ("spatial.yaml", "concepts", "concepts:\n  left: {landmarks: -1}  # <-",
     "'landmarks' must be a whole number >= 0, not -1"),
]


BROKEN = ([pytest.param(insert_into, *c, id=f"{c[0]}-{c[3][:40]}") for c in INSERTED]
          + [pytest.param(replace_section, *c, id=f"{c[0]}-{c[1]}") for c in REPLACED])


@pytest.mark.parametrize("edit, file, section, snippet, problem", BROKEN)
def test_a_bad_entry_is_reported_at_its_line(kb: Path, edit, file: str, section: str,
                                             snippet: str, problem: str) -> None:
    path = kb / file
    edit(path, section, snippet)
    with pytest.raises(FileError) as err:
        load(kb)
    expected = f"{path}:{marked_line(path)}: {problem}"
    if problem == "malformed YAML: ":
        assert str(err.value).startswith(expected) and "\n" not in str(err.value)
    else:
        assert str(err.value) == expected


def test_a_section_defined_twice(kb: Path) -> None:
    extra = kb / "zz_more.yaml"
    extra.write_text("# more colours\ncolors:  # <-\n  pink: {words: [rose]}\n", encoding="utf-8")
    with pytest.raises(FileError) as err:
        load(kb)
    assert str(err.value) == (f"{extra}:2: section 'colors' is already defined in "
                              f"{kb / 'colors.yaml'}")


def test_a_knowledge_file_must_be_a_mapping(kb: Path) -> None:
    extra = kb / "zz_list.yaml"
    extra.write_text("- pick\n- lift\n", encoding="utf-8")
    with pytest.raises(FileError) as err:
        load(kb)
    assert str(err.value) == f"{extra}:1: a knowledge file must be a mapping"


@pytest.mark.parametrize("text", [
    "zz:\n  a: [one]\n\tb: [two]  # <-\n",
    "zz:\n  a: [one]\n  b: c: [two]  # <-\n",
    "zz:\n  a: [one]\n - b  # <-\n",
], ids=["tab", "two colons", "indentation"])
def test_malformed_yaml_is_reported_at_its_line(kb: Path, text: str) -> None:
    extra = kb / "zz_bad.yaml"
    extra.write_text(text, encoding="utf-8")
    with pytest.raises(FileError) as err:
        load(kb)
    assert str(err.value).startswith(f"{extra}:3: malformed YAML: ")
    assert "\n" not in str(err.value)


def test_the_copy_itself_is_good(kb: Path) -> None:
    """The cases above fail because of what they break, not because a copy
    of the knowledge is unreadable."""
    lex = load(kb)
    assert set(lex.senses) == set(load(knowledge_dir()).senses)


# ----- words added to the files are understood ------------------------------------------------
# (file, keys to the list, new word, a sentence with it, the same said with known words)
ADDED = [
    ("colors.yaml", ("colors", "red", "words"), "vermilion",
     "pick up the vermilion block", "pick up the red block"),
    ("colors.yaml", ("colors", "cyan", "words"), "cerulean",
     "put the cerulean ball in the box", "put the cyan ball in the box"),
    ("verbs.yaml", ("verbs", "take", "words"), "snaffle",
     "snaffle the ball", "take the ball"),
    ("verbs.yaml", ("verbs", "take", "words"), "snaffle",
     "snaffled the red ball", "took the red ball"),
    ("verbs.yaml", ("verbs", "put", "words"), "plonk",
     "plonk the ball on the box", "put the ball on the box"),
    ("things.yaml", ("types", "pyramid", "words"), "obelisk",
     "pick up the obelisks", "pick up the pyramids"),
    ("spatial.yaml", ("relations", "near", "words"), "in proximity to",
     "put the ball in proximity to the box", "put the ball near the box"),
]


@pytest.mark.parametrize("file, keys, word, sentence, known", ADDED,
                         ids=[f"{c[2]}: {c[3]}" for c in ADDED])
def test_a_word_added_to_the_knowledge_is_understood(kb: Path, file: str, keys: tuple[str, ...],
                                                     word: str, sentence: str, known: str) -> None:
    before = convert(sentence)
    assert before.error is not None and before.error.kind == "unknown_word"
    add_word(kb / file, keys, word)
    lex = load(kb)
    after = convert(sentence, lex=lex)
    assert after.error is None, after.error.message
    r = after.readings[0]
    assert not r.corrections and not r.skipped
    assert r.predicates == convert(known, lex=lex).readings[0].predicates


def test_a_filler_added_to_the_knowledge_is_ignored(kb: Path) -> None:
    add_word(kb / "words.yaml", ("fillers",), "pronto")
    lex = load(kb)
    conv = convert("pick up the ball pronto", lex=lex)
    assert conv.ignored == ("pronto",)
    assert conv.readings[0].predicates == convert("pick up the ball").readings[0].predicates
