"""The project's YAML world files: the README's example, the shipped
worlds, round trips, and a bad file reported as one line FILE:LINE."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from karel_nlu import cli
from karel_nlu.paths import worlds_dir
from karel_nlu.world.formats import dump_world, format_of, load_world
from karel_nlu.world.formats.yaml_world import dump, load_text
from karel_nlu.world.model import Heading, View

README = Path(__file__).resolve().parents[1] / "README.md"
WORLDS = sorted(p.name for p in worlds_dir().iterdir() if p.is_file() and p.suffix != ".md")


def _readme_example() -> str:
    text = README.read_text(encoding="utf-8")
    section = text.split("### The project's YAML", 1)[1]
    return re.search(r"```yaml\n(.*?)```", section, re.DOTALL).group(1)


def test_the_readme_example_loads() -> None:
    w = load_text(_readme_example(), "README.md")
    assert (w.name, w.view, w.size) == ("Karel's world", View.TOP, (12, 6))
    assert w.below("p1") == "b1" and w.cell_of("p1") == (2, 3)
    assert w.wall_between((2, 2), (3, 2))
    assert w.robot.bag == {"diamond": 10}


def test_the_demo_world_is_the_papers_figure_3() -> None:
    w = load_world(worlds_dir() / "demo.yaml")
    tower = w.thing("tower")
    top = w.display(w.cell_of("tower"), w.level_of("tower") + tower.height - 1)
    assert top == (10, 3)
    assert w.display(w.robot.cell, w.robot.level) == (1, 1)
    assert w.robot.facing is Heading.EAST
    assert w.robot.count("diamond") == 10


@pytest.mark.parametrize("name", WORLDS)
def test_every_shipped_world_round_trips_through_yaml(name: str) -> None:
    world = load_world(worlds_dir() / name)
    dumped = dump(world)
    again = load_text(dumped, name + ".yaml")
    assert again == world
    assert dump(again) == dumped


@pytest.mark.parametrize("name", WORLDS)
def test_every_shipped_world_round_trips_through_its_own_format(name: str, tmp_path) -> None:
    world = load_world(worlds_dir() / name)
    copy = tmp_path / name
    copy.write_text(dump_world(world, format_of(name)), encoding="utf-8")
    assert load_world(copy) == world


HEAD = "size: [4, 4]\nrobot: {at: [1, 1]}\n"

BAD = [
    # (case, file text, line, what the message says)
    ("unknown key", "name: x\nsize: [4, 4]\ncolour: red\nrobot: {at: [1, 1]}\n", 3,
     "unknown key 'colour' (known keys: name, paint, robot, size, things, view, walls, words)"),
    ("unknown key in a thing",
     HEAD + "things:\n  - {id: b, type: block, shape: round, at: [2, 2]}\n", 4,
     "unknown key 'shape' in a thing"),
    ("unknown key in the robot", "size: [4, 4]\nrobot:\n  at: [1, 1]\n  speed: 3\n", 4,
     "unknown key 'speed' in robot"),
    ("thing out of bounds", HEAD + "things:\n  - {id: b, type: block, at: [2, 2]}\n"
                                   "  - {id: c, type: block, at: [5, 2]}\n", 5,
     "the place of 'c' [5, 2] is outside the world (size [4, 4])"),
    ("robot out of bounds", "size: [4, 4]\nrobot: {at: [0, 1]}\n", 2,
     "the robot's place [0, 1] is outside the world (size [4, 4])"),
    ("two things in one place", HEAD + "things:\n  - {id: b, type: block, at: [2, 2]}\n"
                                       "  - {id: c, type: ball, at: [2, 2]}\n", 5,
     "'c' and 'b' are both at [2, 2]: use 'on: b' to stack one on the other"),
    ("a block on a pyramid", HEAD + "things:\n  - {id: p, type: pyramid, at: [2, 2]}\n"
                                    "  - {id: c, type: block, on: p}\n", 5,
     "'c' cannot rest on 'p': nothing can rest on a pyramid"),
    ("a thing inside a wall", HEAD + "walls:\n  - {at: [3, 3]}\nthings:\n"
                                     "  - {id: b, type: block, at: [2, 2]}\n"
                                     "  - {id: c, type: block, at: [3, 3]}\n", 7,
     "'c' is inside a wall at [3, 3]"),
    ("the robot inside a wall", "size: [4, 4]\nwalls: [{at: [1, 1]}]\nrobot: {at: [1, 1]}\n", 3,
     "the robot is inside a wall at [1, 1]"),
    ("malformed YAML: indentation", "size: [4, 4]\nrobot:\n  at: [1, 1]\n things: []\n", 4,
     "malformed YAML"),
    ("malformed YAML: a colon too many", "size: [4, 4]\nname: a: b\n", 2, "malformed YAML"),
    ("a side-view thing floating", ("view: side\nsize: [6, 4]\nrobot: {at: [1, 1]}\nthings:\n"
                                   "  - {id: b, type: block, at: [2, 1]}\n"
                                   "  - {id: c, type: block, at: [3, 2]}\n"), 6,
     "'c' at [3, 2] would float"),
    ("unknown type", HEAD + "things:\n  - {id: b, type: dragon, at: [2, 2]}\n", 4,
     "unknown type 'dragon' (known: block, pyramid"),
    ("unknown colour", HEAD + "things:\n  - {id: b, type: block,\n     color: plaid, at: [2, 2]}\n",
     5, "unknown colour 'plaid' (known: red, green"),
    ("missing size", "name: x\nrobot: {at: [1, 1]}\n", 1,
     "the world needs a size, like size: [8, 8]"),
    ("missing robot", "name: x\nsize: [4, 4]\n", 1,
     "the world needs a robot, like robot: {at: [1, 1], facing: east}"),
    ("bad paint", HEAD + "paint:\n  - {at: [2, 2], colour: red}\n", 4,
     "a painted corner must look like {at: [2, 3], color: red}"),
    ("painted twice",
     HEAD + "paint:\n  - {at: [2, 2], color: red}\n  - {at: [2, 2], color: blue}\n", 5,
     "[2, 2] is painted twice"),
]


@pytest.mark.parametrize("text, line, problem", [c[1:] for c in BAD], ids=[c[0] for c in BAD])
def test_a_bad_file_says_where_and_what(text: str, line: int, problem: str, file_error) -> None:
    file_error(lambda: load_text(text, "bad.yaml"), "bad.yaml", line, problem)


BAD_FILES = [
    # (file name, text, what stderr starts with after the path)
    ("bad.yaml", BAD[0][1], ":3: unknown key 'colour'"),
    ("bad.yaml", "size: [4, 4]\nrobot:\n  at: [1, 1]\n things: []\n", ":4: malformed YAML"),
    ("bad.w", "Dimension: (3, 3)\nBeeper: (4, 1); 1\n", ":2: (4, 1) is outside the world"),
    ("bad.txt", "1\t1\n0\t0\t5\tO\n3\t3\t1\tR\t1\n", ":3: the block at (3, 3, 1) floats"),
    ("bad.txt#7.7", "1\t1\n0\t0\t5\tO\n", ": there is no board 7.7 in this file"),
    ("missing.yaml", None, ": no such file"),
    ("bad.json", "{}", ": unknown world format"),
]


@pytest.mark.parametrize("name, text, problem", BAD_FILES,
                         ids=[f"{n} {p}" for n, _, p in BAD_FILES])
def test_karel_show_a_bad_file_prints_one_line_and_exits_2(name: str, text: str | None,
                                                           problem: str, tmp_path, capsys) -> None:
    if text is not None:
        (tmp_path / name.split("#")[0]).write_text(text, encoding="utf-8")
    path = str(tmp_path / name)
    assert cli.main(["show", path]) == cli.EXIT_BAD_FILE
    out, err = capsys.readouterr()
    shown = path.split("#")[0]
    assert out == ""
    assert err.startswith(shown + problem), err
    assert err.count("\n") == 1


def test_karel_show_as_a_process_has_no_traceback(tmp_path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(BAD[0][1], encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "karel_nlu", "show", str(bad)],
                         capture_output=True, text=True, timeout=60, check=False)
    assert run.returncode == 2
    assert run.stderr.splitlines() == [f"{bad}:3: " + BAD[0][3]]
    assert "Traceback" not in run.stderr and run.stdout == ""
