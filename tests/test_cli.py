"""The `karel` command as a person uses it: exit codes, one-line errors,
the JSON shapes the issues name, scripts and their expectations."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from conftest import REPO, SHARED
from karel_nlu import __version__
from karel_nlu.cli import main


def karel(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "karel_nlu", *args], capture_output=True, text=True,
                          input=stdin, cwd=REPO, timeout=120)


def test_version_and_help(capsys) -> None:
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0 and __version__ in capsys.readouterr().out
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for sub in ("show", "parse", "run", "eval"):
        assert sub in out


def test_show_json_has_the_documented_shape(capsys) -> None:
    assert main(["show", str(REPO / "worlds" / "demo.yaml"), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) == {"name", "view", "size", "robot", "things", "walls"}
    assert set(data["robot"]) == {"cell", "level", "facing", "holding", "bag"}
    tower = next(t for t in data["things"] if t["type"] == "tower")
    assert tower["cell"] == [10, 1] and tower["level"] == 0 and tower["height"] == 3


@pytest.mark.parametrize("sentence, words", [
    ("Put the diamond on the blue tower", "The predicate output is: put(, diamond, on(, , the blue tower))"),
    ("carry the ball to the box", "carry is not atomic: lift + hold"),
    ("pick up the pryamid", "I read 'pryamid' as 'pyramid'."),
])
def test_parse_shows_the_understanding(capsys, sentence, words) -> None:
    assert main(["parse", sentence]) == 0
    assert words in capsys.readouterr().out


def test_parse_json(capsys) -> None:
    assert main(["parse", "pick the ball up", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) >= {"input", "corrections", "predicates", "error"}
    first = data["predicates"][0][0]
    assert set(first) >= {"verb", "subject", "object", "goal", "text"}
    assert first["text"] == "lift(, ball, )" and data["error"] is None


@pytest.mark.parametrize("sentence", ["", "x" * 10_000, "\U0001F600\U0001F680", "pick\x07 up", "机器人拿起球",
                                      "подними мяч", "frobnicate the ball"])
def test_parse_bad_input_exits_1_with_a_message(sentence) -> None:
    r = karel("parse", sentence)
    assert r.returncode == 1
    assert "Traceback" not in r.stdout + r.stderr
    assert r.stdout.strip() and len(r.stdout.strip().splitlines()) == 1


def test_parse_unknown_word_json(capsys) -> None:
    assert main(["parse", "frobnicate the ball", "--json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["error"]["kind"] == "unknown_word"
    assert data["error"]["message"].startswith("I don't know the word 'frobnicate'.")


def test_parse_with_stanza_falls_back(capsys) -> None:
    assert main(["parse", "lift the ball", "--parser", "stanza"]) == 0
    captured = capsys.readouterr()
    assert "lift(, ball, )" in captured.out
    assert "stanza" in captured.err.lower() or "Stanza" in captured.out


def test_run_example_scripts() -> None:
    for path in sorted((REPO / "examples").glob("*.karel")):
        r = karel("run", str(path))
        assert r.returncode == 0, (path, r.stdout, r.stderr)


def test_run_stops_at_the_first_failure_with_file_and_line(tmp_path) -> None:
    script = tmp_path / "s.karel"
    script.write_text("# a comment\n\nput a diamond on the red box\nput the box on the table\n"
                      "put a diamond on the tower\n")
    final = tmp_path / "final.json"
    r = karel("run", str(script), "--world", "worlds/demo.yaml", "--final-json", str(final))
    assert r.returncode == 1
    assert f"{script}:4: I can't: a box cannot be picked up." in r.stderr
    state = json.loads(final.read_text())  # the world after the last line that worked
    assert sum(1 for t in state["things"] if t["type"] == "diamond") == 1
    assert state["robot"]["bag"] == {"diamond": 9}


def test_run_an_ambiguous_line_fails_with_the_candidates(tmp_path) -> None:
    script = tmp_path / "s.karel"
    script.write_text("pick up the blue block\n")
    r = karel("run", str(script), "--world", "worlds/blocks.yaml")
    assert r.returncode == 1 and "ambiguous: Which blue block do you mean" in r.stderr


def test_run_failed_expectation(tmp_path) -> None:
    script = tmp_path / "s.karel"
    script.write_text("put the diamond on the blue tower\nexpect: Karel has 8 diamonds\n")
    r = karel("run", str(script), "--world", "worlds/demo.yaml")
    assert r.returncode == 1 and f"{script}:2: expectation failed" in r.stderr


def test_run_jsonl(tmp_path) -> None:
    script = tmp_path / "s.karel"
    script.write_text("put the diamond on the blue tower\nwhere is the diamond?\n")
    r = karel("run", str(script), "--world", "worlds/demo.yaml", "--jsonl")
    assert r.returncode == 0
    recs = [json.loads(x) for x in r.stdout.splitlines()]
    assert [x["status"] for x in recs] == ["done", "answer"]
    assert set(recs[0]) >= {"line", "input", "status", "predicates", "plan", "message"}
    assert recs[0]["plan"][-1] == "put(diamond)"
    assert {"stage": "ptr", "message": "The exact destination is at: [10, 4]"} in recs[0]["trace"]
    assert recs[1]["answer"]["kind"] == "place" and recs[1]["answer"]["value"] == [10, 4]


def test_dialogue_replay_goes_on_after_a_failure(tmp_path) -> None:
    script = tmp_path / "d.dialogue"
    script.write_text("put the box on the table\nput a diamond on the box\nexpect: a diamond is on the box\n")
    r = karel("run", str(script), "--world", "worlds/demo.yaml", "--dialogue")
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("args, words", [
    (["show", "nowhere.yaml"], "nowhere.yaml: no such file"),
    (["run", "nowhere.karel"], "nowhere.karel: no such file"),
    (["eval", "trainrobots", "nowhere"], "nowhere: not a directory"),
])
def test_missing_files_are_one_line_errors(args, words) -> None:
    r = karel(*args)
    assert r.returncode == 2
    assert r.stderr.strip() == words or words in r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.skipif(not (SHARED / "trainrobots" / "train").exists(), reason="../shared/trainrobots is not here")
def test_eval_on_a_few_commands(tmp_path) -> None:
    src = SHARED / "trainrobots" / "train"
    lines = (src / "commands.txt").read_text().replace("\r", "").splitlines()[:30]
    d = tmp_path / "tr"
    d.mkdir()
    (d / "commands.txt").write_text("\n".join(lines) + "\n")
    (d / "configuration.txt").write_text((src / "configuration.txt").read_text())
    preds, errs = tmp_path / "p.jsonl", tmp_path / "e.txt"
    r = karel("eval", "trainrobots", str(d), "--predictions", str(preds), "--errors", str(errs), "--jobs", "2")
    assert r.returncode == 0, r.stderr
    assert "executed correctly" in r.stdout and "Per command: median" in r.stdout
    recs = [json.loads(x) for x in preds.read_text().splitlines()]
    assert len(recs) == 30
    done = next(x for x in recs if x["final"] is not None)
    assert set(done) == {"id", "final", "status", "message"}
    assert set(done["final"]) == {"gripper", "blocks"}
    x, y, _, color, kind = done["final"]["blocks"][0]
    assert 0 <= x <= 7 and 0 <= y <= 7 and color in "BCRYGMXW" and kind in (1, 2)
