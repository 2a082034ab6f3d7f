"""The REPL driven through its standard input, as a person would type."""

from __future__ import annotations

import os
import subprocess
import sys

from conftest import REPO


def repl(lines: list[str], *args: str, home=None) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    if home is not None:
        env["KAREL_HOME"] = str(home)
    return subprocess.run([sys.executable, "-m", "karel_nlu", "--no-color", *args], input="\n".join(lines) + "\n",
                          capture_output=True, text=True, cwd=REPO, env=env, timeout=120)


def test_an_instruction_with_its_trace_and_the_new_world(tmp_path) -> None:
    r = repl(["put the diamond on the blue tower", ":quit"], home=tmp_path)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "What should Karel do?" in out
    assert "The destination reference is at: [10, 3]" in out
    assert "The exact destination is at: [10, 4]" in out
    assert "The displacement required is: (9, 3)" in out
    assert "I put a diamond on the blue tower." in out
    assert "Karel at (10, 4) facing east" in out
    assert "Traceback" not in out + r.stderr


def test_explain_off_hides_the_trace(tmp_path) -> None:
    r = repl([":explain off", "put the diamond on the blue tower", ":quit"], home=tmp_path)
    assert "Explanations are off." in r.stdout
    assert "destination reference" not in r.stdout
    assert "I put a diamond on the blue tower." in r.stdout


def test_commands(tmp_path) -> None:
    saved = tmp_path / "saved.yaml"
    r = repl([":help", "put a diamond on the red box", ":undo", ":redo", ":reset", ":world", f":save {saved}",
              ":load worlds/room.yaml", ":frobnicate", ":explain maybe", ":load", ":load nowhere.yaml", ":quit"],
             home=tmp_path)
    out = r.stdout
    assert r.returncode == 0
    assert ":undo / :redo" in out
    assert "Undone: the world is as it was before the last instruction." in out
    assert "Redone." in out
    assert "The world is as it was loaded." in out
    assert f"Saved the world to {saved}." in out and saved.exists()
    assert "Loaded Two rooms." in out
    assert "I don't know the command ':frobnicate'." in out
    assert "Say ':explain on' or ':explain off'." in out
    assert "nowhere.yaml: no such file" in out


def test_a_question_asked_and_answered(tmp_path) -> None:
    r = repl(["pick up the blue block", "the top one", "what are you holding?", ":quit"], "--world",
             "worlds/blocks.yaml", home=tmp_path)
    out = r.stdout
    assert "Which blue block do you mean" in out
    assert "The blue block." in out or "the blue block" in out.lower()


def test_end_of_input_leaves_and_history_is_kept(tmp_path) -> None:
    r = repl(["lift the ball"], "--world", "worlds/room.yaml", home=tmp_path)  # no :quit: stdin ends (Ctrl-D)
    assert r.returncode == 0
    assert "I took the yellow ball." in r.stdout


def test_a_bad_world_file_is_one_line(tmp_path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("size: [3, 3]\nrobot: {at: [9, 9]}\n")
    r = repl([":quit"], "--world", str(bad), home=tmp_path)
    assert r.returncode == 2
    assert r.stderr.strip() == f"{bad}:2: the robot's place [9, 9] is outside the world (size [3, 3])"
