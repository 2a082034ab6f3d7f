"""Conversation: the SHRDLU-style transcript, pronouns across turns,
corrections, words people teach (kept in the user knowledge file), memory
of what happened and why, ownership."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from conftest import REPO, world
from karel_nlu.cli import main
from karel_nlu.dialogue import Taught
from karel_nlu.session import Session


def test_the_shrdlu_conversation_holds_every_expectation(capsys) -> None:
    path = REPO / "examples" / "shrdlu.dialogue"
    lines = [ln for ln in path.read_text().splitlines() if ln.strip() and not ln.startswith(("#", "world:"))]
    turns = [ln for ln in lines if not ln.lower().startswith("expect")]
    assert len(turns) >= 30
    # every turn is followed by at least one expectation
    for i, ln in enumerate(lines):
        if not ln.lower().startswith("expect"):
            assert lines[i + 1].lower().startswith("expect"), ln
    code = main(["run", str(path), "--dialogue"])
    assert code == 0, capsys.readouterr().err


def test_pronouns_across_turns_and_the_guess_said_aloud() -> None:
    s = Session(world("blocks.yaml"), learn=False)
    assert s.handle("pick up the white block").status == "done"
    r = s.handle("now put it on the cyan block")
    assert r.status == "done" and s.world.below("w1") == "c1"
    r = s.handle("pick it up again")
    assert r.message.startswith("By 'it', I assume you mean the white block.")
    assert s.world.robot.holding == "w1"


def test_them_and_the_yellow_one() -> None:
    s = Session(world("shrdlu.yaml"), learn=False)
    r = s.handle("what is in the box?")
    assert r.status == "answer"
    r = s.handle("how many of them are pyramids?")  # not supported: must fail honestly, not crash
    assert r.status in ("answer", "error")
    r = s.handle("pick up the small red block")
    assert r.status == "done"
    r = s.handle("put it on the large one")
    assert r.status == "done" and s.world.below("red_small") == "red_big"


def test_correction_redoes_the_last_instruction() -> None:
    s = Session(world("shrdlu.yaml"), learn=False)
    assert s.handle("put the green pyramid on the large red block").status == "done"
    r = s.handle("no, the small one")
    assert r.status == "done", r.message
    assert s.world.below("green_pyramid") == "red_small"
    assert s.world.above("red_big") is None or s.world.above("red_big") == "green_cube"


def test_taught_synonym_is_used_at_once_and_kept(tmp_path, monkeypatch) -> None:
    home = tmp_path / "home"
    monkeypatch.setenv("KAREL_HOME", str(home))
    s = Session(world("blocks.yaml"))
    r = s.handle("'yoink' means 'pick up'")
    assert r.status == "done"
    assert s.handle("yoink the white block").status == "done"
    saved = (home / "knowledge.yaml").read_text()
    assert "yoink" in saved and "pick up" in saved
    again = Session(world("blocks.yaml"))  # a new session reads the user file
    assert again.handle("yoinked the cyan block" if False else "yoink the cyan block").status == "done"
    assert Taught.load(home / "knowledge.yaml").synonyms == {"yoink": "pick up"}


def test_teaching_from_an_unknown_word_is_refused() -> None:
    s = Session(world("blocks.yaml"), learn=False)
    r = s.handle("'yoink' means 'zorbify'")
    assert r.status == "error" and "zorbify" in r.message


def test_names_and_kinds() -> None:
    s = Session(world("shrdlu.yaml"), learn=False)
    assert s.handle("call the biggest green block superblock").status == "done"
    assert "at (6, 3)" in s.handle("where is superblock?").message
    assert s.handle("a steeple is a stack of two green blocks and a pyramid").status == "done"
    assert s.handle("are there any steeples?").message == "No."
    assert s.handle("build a steeple").status == "done"
    assert s.handle("are there any steeples?").message.startswith("Yes")


def test_a_kind_that_cannot_stand_is_refused() -> None:
    s = Session(world("shrdlu.yaml"), learn=False)
    r = s.handle("a spire is a stack of a pyramid and a block")
    assert r.status == "error" and "nothing can rest on a pyramid" in r.message


def test_memory_of_what_happened() -> None:
    s = Session(world("blocks.yaml"), learn=False)
    assert s.handle("what did you just do?").message == "I haven't done anything yet."
    s.handle("pick up the red block")
    assert "the red block" in s.handle("what did you just do?").message
    assert s.handle("why did you move the yellow pyramid?").message == \
        "To clear the red block so that I could pick it up."
    assert s.handle("have you picked up the red block?").message.startswith("Yes")
    assert s.handle("have you picked up the white block?").message.startswith("No")
    assert "haven't moved" in s.handle("why did you move the white block?").message
    s.handle("why did you move the yellow pyramid?")
    assert s.handle("why?").message == "Because you asked me to: 'pick up the red block'."
    assert s.handle("when did you pick up the red block?").message == "When you said 'pick up the red block'."
    assert s.handle("undo that").status == "done"
    assert s.world.robot.holding is None


def test_ownership_is_remembered_not_acted_on() -> None:
    s = Session(world("shrdlu.yaml"), learn=False)
    before = s.world
    assert "remember" in s.handle("the blue pyramid is mine").message
    assert s.world == before
    assert s.handle("do I own anything in the box?").message == "Yes, the blue pyramid."
    assert s.handle("do I own the box?").message.startswith("No")


def test_dialogue_replay_jsonl(capsys) -> None:
    import json

    code = main(["run", str(REPO / "examples" / "shrdlu.dialogue"), "--dialogue", "--jsonl"])
    out = capsys.readouterr().out.strip().splitlines()
    assert code == 0
    records = [json.loads(x) for x in out]
    statuses = {r["status"] for r in records}
    assert {"done", "answer", "clarify"} <= statuses
    clar = next(r for r in records if r["status"] == "clarify")
    assert clar["message"].startswith("Which")
    ans = next(r for r in records if r["status"] == "answer")
    assert set(ans["answer"]) == {"kind", "value", "things", "message"}
    assert os.environ["KAREL_HOME"]
    _ = Path, pytest
