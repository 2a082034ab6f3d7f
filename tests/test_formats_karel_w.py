"""Stanford Karel `.w` world files: reading, writing and the errors a
person sees for a bad line."""

from __future__ import annotations

import pytest

from karel_nlu.errors import KarelError
from karel_nlu.paths import worlds_dir
from karel_nlu.world.formats import load_world, save_world, yaml_world
from karel_nlu.world.formats.karel_w import dump, load_text
from karel_nlu.world.model import Heading, View, Wall

# A world file as Stanford Karel ships it (3x5.w of the stanfordkarel package):
# zero-beeper corners, Tk colour names, INFINITY.
STANFORD_3X5 = """\
Dimension: (3, 5)
Beeper: (2, 1); 0
Beeper: (1, 1); 0
Beeper: (1, 3); 0
Color: (1, 3); gray80
Color: (2, 3); gray80
Color: (1, 4); orange
Karel: (1, 1); east
BeeperBag: INFINITY
"""

MESSY = (  # any case, spaces anywhere, blank lines, CRLF, Dimension last
    "\r\n  beeper :( 2 ,3 );  4 \r\n\r\nWALL: (2, 3) ; NORTH\r\nkarel: (1,1); West\r\n"
    "beeperbag: infinite\r\nCOLOR: (3, 3); Dark  Gray\r\nspeed: 0.5\r\nDIMENSION: (3, 4)\r\n"
)

WORLDS = {"stanford": STANFORD_3X5, "messy": MESSY, "minimal": "Dimension: (1, 1)\n"}


def test_demo_world_reads_as_written() -> None:
    w = load_world(worlds_dir() / "karel_demo.w")
    assert (w.size, w.view, w.robot.cell) == ((7, 5), View.TOP, (1, 1))
    assert w.robot.facing is Heading.EAST
    assert (w.robot.name, w.robot.kind, w.robot.count("beeper")) == ("Karel", "karel", None)
    assert [len(w.stack(c)) for c in [(2, 4), (4, 1), (6, 5), (1, 1)]] == [1, 3, 2, 0]
    assert all(t.type == "beeper" for t in w.things.values())
    assert w.wall_between((2, 1), (3, 1)) and w.wall_between((5, 2), (5, 3))
    assert not w.wall_between((3, 1), (4, 1))
    assert (dict(w.paint), w.speed) == ({(7, 1): "green"}, 0.75)


def test_keys_are_read_as_stanford_karel_reads_them() -> None:
    w = load_text(MESSY, "messy.w")
    assert w.size == (3, 4)
    assert len(w.stack((2, 3))) == 4
    assert Wall((2, 3), Heading.NORTH) in w.walls
    assert (w.robot.facing, w.robot.count("beeper")) == (Heading.WEST, None)
    assert (dict(w.paint), w.speed) == ({(3, 3): "dark gray"}, 0.5)


@pytest.mark.parametrize("lines, beepers", [
    ("Beeper: (2, 2); 3", 3),
    ("Beeper: (2, 2)", 1),                         # no count: one beeper
    ("Beeper: (2, 2) 2", 2),                       # Stanford's docs leave out the ';'
    ("Beeper: (2, 2); 1\nBeeper: (2, 2); 2", 3),   # lines add up, as in Stanford Karel
    ("Beeper: (2, 2); 0", 0),
])
def test_beepers_stack_on_a_corner(lines: str, beepers: int) -> None:
    w = load_text(f"Dimension: (3, 3)\n{lines}\n", "b.w")
    assert len(w.stack((2, 2))) == beepers


@pytest.mark.parametrize("bag, count", [("INFINITY", None), ("infinite", None), ("0", 0),
                                        ("12", 12)])
def test_beeper_bag(bag: str, count: int | None) -> None:
    w = load_text(f"Dimension: (2, 2)\nBeeperBag: {bag}\n", "b.w")
    assert w.robot.bag == {"beeper": count}


def test_karel_defaults_to_stanford_start_when_not_given() -> None:
    w = load_text("Dimension: (4, 4)\n", "d.w")
    assert (w.robot.cell, w.robot.facing, w.robot.count("beeper")) == ((1, 1), Heading.EAST, 0)


def test_one_wall_two_names() -> None:
    """West of (3, 2) and east of (2, 2) are one wall; dump writes it as
    Stanford Karel's editor does, on the west side."""
    west = load_text("Dimension: (4, 4)\nWall: (3, 2); west\n", "a.w")
    east = load_text("Dimension: (4, 4)\nWall: (2, 2); east\n", "b.w")
    assert west == east
    assert "Wall: (3, 2); west\n" in dump(east)


def _every_w_world() -> dict[str, str]:
    files = {p.name: p.read_text(encoding="utf-8") for p in sorted(worlds_dir().glob("*.w"))}
    return {**files, **WORLDS}


@pytest.mark.parametrize("name", sorted(_every_w_world()))
def test_round_trip(name: str) -> None:
    text = _every_w_world()[name]
    world = load_text(text, name)
    dumped = dump(world)
    again = load_text(dumped, name)
    assert again == world
    assert (again.speed, dict(again.paint)) == (world.speed, dict(world.paint))
    assert dump(again) == dumped  # stable


def test_demo_file_is_already_in_dump_form() -> None:
    path = worlds_dir() / "karel_demo.w"
    assert dump(load_world(path)) == path.read_text(encoding="utf-8")


def test_save_and_load_through_the_file_name(tmp_path) -> None:
    world = load_text(STANFORD_3X5, "3x5.w")
    path = tmp_path / "copy.w"
    save_world(world, path)
    assert load_world(path) == world


def test_paint_is_state() -> None:
    plain = load_text("Dimension: (2, 2)\n", "a.w")
    painted = load_text("Dimension: (2, 2)\nColor: (1, 2); red\n", "a.w")
    assert plain != painted
    assert "paint" not in plain.to_json()
    assert painted.to_json()["paint"] == [{"cell": [1, 2], "color": "red"}]


BAD = [
    # (text, line, what the message says)
    ("Beeper: (1, 1); 1\n", 1, "the world needs a Dimension line, like Dimension: (7, 5)"),
    ("", 1, "the world needs a Dimension line"),
    ("Dimension: (7, 5)\nRobot: (1, 1); east\n", 2,
     "unknown key 'robot' (known keys: Beeper, BeeperBag, Color, Dimension, Karel, Speed, Wall)"),
    ("Dimension: (7, 5)\n\nhello\n", 3,
     "expected KEY: VALUE, like Beeper: (6, 3); 1, not 'hello'"),
    ("Dimension: 7, 5\n", 1, "Dimension must look like (7, 5)"),
    ("Dimension: (0, 5)\n", 1, "Dimension must be between 1 and 1000 each way, not (0, 5)"),
    ("Dimension: (7, 5)\nDimension: (3, 3)\n", 2, "Dimension is given twice (first on line 1)"),
    ("Dimension: (7, 5)\nKarel: (1, 1); east\nKarel: (2, 1); east\n", 3, "Karel is given twice"),
    ("Dimension: (7, 5)\nWall: (3; 2); west\n", 2, "bad coordinates in '(3; 2); west'"),
    ("Dimension: (7, 5)\nWall: 3, 2; west\n", 2, "bad coordinates"),
    ("Dimension: (7, 5)\nBeeper: (8, 1); 1\n", 2,
     "(8, 1) is outside the world (Dimension: (7, 5))"),
    ("Dimension: (7, 5)\nKarel: (0, 1); east\n", 2, "(0, 1) is outside the world"),
    ("Beeper: (6, 1); 1\nDimension: (5, 5)\n", 1,
     "(6, 1) is outside the world (Dimension: (5, 5))"),
    ("Dimension: (7, 5)\nWall: (3, 2); up\n", 2,
     "Wall needs a direction (north, east, south or west), not 'up'"),
    ("Dimension: (7, 5)\nKarel: (1, 1)\n", 2,
     "Karel needs a direction (north, east, south or west), not nothing"),
    ("Dimension: (7, 5)\nBeeper: (1, 1); -2\n", 2,
     "the number of beepers cannot be negative (-2)"),
    ("Dimension: (7, 5)\nBeeper: (1, 1); many\n", 2,
     "the number of beepers must be a whole number"),
    ("Dimension: (7, 5)\nBeeper: (1, 1); 20000\n", 2, "more than 10000 beepers on one corner"),
    ("Dimension: (7, 5)\nBeeperBag: -1\n", 2, "BeeperBag cannot be negative (-1)"),
    ("Dimension: (7, 5)\nBeeperBag: lots\n", 2, "BeeperBag must be a whole number, not 'lots'"),
    ("Dimension: (7, 5)\nSpeed: fast\n", 2, "Speed must be a number from 0 to 1, not 'fast'"),
    ("Dimension: (7, 5)\nSpeed: 2\n", 2, "Speed must be a number from 0 to 1"),
    ("Dimension: (7, 5)\nColor: (1, 1);\n", 2, "Color needs a colour name"),
    ("Dimension: (7, 5)\nColor: (1, 1); red\nColor: (1, 1); blue\n", 3,
     "corner (1, 1) is painted twice (first on line 2)"),
]


@pytest.mark.parametrize("text, line, problem", BAD, ids=[p for _, _, p in BAD])
def test_bad_lines_are_reported_at_their_line(text: str, line: int, problem: str,
                                               file_error) -> None:
    file_error(lambda: load_text(text, "bad.w"), "bad.w", line, problem)


def _yaml(things: str, **robot: str) -> str:
    extra = "".join(f", {k}: {v}" for k, v in robot.items())
    return f"size: [4, 4]\nrobot: {{at: [1, 1]{extra}}}\nthings:\n{things}"


CANNOT_DUMP = [
    (_yaml("  - {id: b, type: block, color: red, at: [2, 2]}\n"),
     "a Stanford Karel world can only hold beepers; this world has a red block"),
    (_yaml("  - {id: b, type: ball, color: orange, at: [2, 2]}\n"),
     "a Stanford Karel world can only hold beepers; this world has an orange ball"),
    (_yaml("  - {id: d, type: diamond, at: [2, 2]}\n"),
     "a Stanford Karel world can only hold beepers; this world has a diamond"),
    (_yaml("  - {id: b, type: beeper}\n", holding="b"),
     "a Stanford Karel world cannot say that Karel holds something in a gripper"),
    (_yaml("  []\n", bag="{diamond: 3}"),
     "Karel's bag can only hold beepers; this one holds diamonds"),
    ("size: [4, 4]\nrobot: {at: [1, 1]}\nwalls: [{at: [3, 3]}]\n",
     ("a Stanford Karel world has walls only between corners; "
      "this world has a wall filling (3, 3)")),
    ("view: side\nsize: [4, 4]\nrobot: {at: [1, 1]}\n",
     "a Stanford Karel world is seen from above; this world is a side view"),
]


@pytest.mark.parametrize("yaml_text, message", CANNOT_DUMP, ids=[m for _, m in CANNOT_DUMP])
def test_dump_refuses_what_a_w_file_cannot_say(yaml_text: str, message: str) -> None:
    world = yaml_world.load_text(yaml_text, "w.yaml")
    with pytest.raises(KarelError) as err:
        dump(world)
    assert err.value.message == message


def test_a_yaml_world_with_beepers_only_converts() -> None:
    world = yaml_world.load_text(_yaml("  - {id: beeper1, type: beeper, at: [2, 3]}\n"
                                       "  - {id: beeper2, type: beeper, on: beeper1}\n",
                                       bag="{beeper: 4}"), "w.yaml")
    expected = "Dimension: (4, 4)\nBeeper: (2, 3); 2\nKarel: (1, 1); east\nBeeperBag: 4\n"
    assert dump(world) == expected
    assert load_text(dump(world), "w.w") == world
