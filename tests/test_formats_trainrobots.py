"""Train Robots board configurations: the orientation of the board, reading
and writing, the task's scene mapping and success criterion, and every
configuration of the public data round-tripping."""

from __future__ import annotations

from pathlib import Path

import pytest

from karel_nlu.errors import FileError, KarelError
from karel_nlu.paths import worlds_dir
from karel_nlu.world import actions
from karel_nlu.world.formats import load_world, yaml_world
from karel_nlu.world.formats.trainrobots import (
    Block,
    Board,
    board_final_json,
    board_to_world,
    boards_equal,
    dump_board,
    load_board,
    parse_configurations,
    scene_configs,
    to_file,
    to_world,
    world_to_board,
)
from karel_nlu.world.model import Robot

REPO = Path(__file__).resolve().parents[1]
# CI lays shared/ beside the clone; a developer's checkout sits in /work/main.
DATA_DIRS = [REPO.parent / "shared" / "trainrobots", Path("/work/shared/trainrobots")]

# Board 3.2 of the data set (also worlds/board.txt): the arm holds a magenta
# prism; 3.1 is the same board with the prism put down below the gripper.
BOARD_3_1 = "3\t1\r\n3\t5\t4\tO\r\n1\t5\t0\tM\t2\r\n2\t1\t0\tY\t1\r\n6\t3\t0\tG\t1\r\n"
BOARD_3_2 = "3\t2\r\n1\t5\t4\tC\r\n1\t5\t4\tM\t2\r\n2\t1\t0\tY\t1\r\n6\t3\t0\tG\t1\r\n"


def _data_file(name: str) -> Path:
    for d in DATA_DIRS:
        if (d / "train" / name).is_file():
            return d / "train" / name
    pytest.skip(f"the Train Robots data (shared/trainrobots/train/{name}) is not on this machine")


@pytest.fixture(scope="module")
def data_boards() -> dict:
    path = _data_file("configuration.txt")
    return parse_configurations(path.read_text(encoding="utf-8"), str(path))


# ----- orientation --------------------------------------------------------------------
@pytest.mark.parametrize("file_xy, cell, where", [
    ((7, 7), (1, 8), "the far left (top left) corner is the north-west corner"),
    ((7, 0), (8, 8), "the far right corner is the north-east corner"),
    ((0, 7), (1, 1), "the back left corner, by the arm, is the south-west corner"),
    ((0, 0), (8, 1), "the back right corner is the south-east corner"),
    ((3, 5), (3, 4), "file y 5 is world x 3, file x 3 is world y 4"),
    ((6, 2), (6, 7), "file y 2 is world x 6, file x 6 is world y 7"),
    ((7, 3), (5, 8), "the far (front) edge is the north row"),
    ((0, 3), (5, 1), "the arm's own (back) edge is the south row"),
])
def test_the_board_is_seen_from_the_arms_side(file_xy, cell, where) -> None:
    assert to_world(*file_xy) == cell, where
    assert to_file(cell) == file_xy


def test_board_becomes_a_world_of_an_arm_over_stacks() -> None:
    w = load_board(BOARD_3_2, "boards.txt", None)
    assert (w.name, w.size, w.view.value) == ("Train Robots board 3.2", (8, 8), "top")
    assert (w.robot.name, w.robot.kind, w.robot.gripper_open) == ("the arm", "arm", False)
    assert (w.robot.cell, w.robot.level, w.robot.holding) == (to_world(1, 5), 4, "b1")
    assert [(t.id, t.type, t.color) for t in w.things.values()] == [
        ("b1", "pyramid", "magenta"), ("b2", "block", "yellow"), ("b3", "block", "green")]
    assert w.stack(to_world(2, 1)) == ("b2",) and w.stack(to_world(6, 3)) == ("b3",)


def test_stacks_follow_z_whatever_the_line_order() -> None:
    text = "1\t1\n0\t0\t5\tO\n4\t4\t1\tR\t2\n4\t4\t0\tX\t1\n"
    w = load_board(text, "b.txt", None)
    assert [w.things[t].color for t in w.stack(to_world(4, 4))] == ["gray", "red"]


# ----- the whole public data set -------------------------------------------------------
def test_every_configuration_round_trips(data_boards) -> None:
    assert len(data_boards) == 625
    wrong = []
    for (group, index), board in data_boards.items():
        world = board_to_world(board, name=f"Train Robots board {group}.{index}")
        back = world_to_board(world)
        reread = parse_configurations(dump_board(world), "dumped.txt")
        if back != board or reread != {(group, index): board}:
            wrong.append(f"{group}.{index}")
    assert not wrong, f"boards that do not round-trip: {', '.join(wrong[:10])}"


def test_the_data_set_has_one_closed_empty_gripper(data_boards) -> None:
    """The one anomaly of the data: board 117.4's gripper is closed on
    nothing. It loads as it is, and is written back as it was."""
    odd = [k for k, b in data_boards.items() if not b.open and b.held() is None]
    assert odd == [(117, 4)]
    world = board_to_world(data_boards[(117, 4)])
    assert (world.robot.gripper_open, world.robot.holding) == (False, None)
    assert world_to_board(world) == data_boards[(117, 4)]


def test_scene_mapping_agrees_with_pick_up_commands(data_boards) -> None:
    """A bare "pick up the X" goes from an empty gripper to a held block."""
    path = _data_file("commands.txt")
    others = {"and", "on", "onto", "place", "put", "drop", "then", "to", "in", "into", "over",
              "move", "top"}
    checked = 0
    for line in path.read_text(encoding="utf-8").splitlines():
        _, scene, text = line.split("\t")
        words = text.lower().replace(".", " ").split()
        if words[:1] in (["pick"], ["take"], ["grab"], ["lift"]) and not set(words) & others:
            before, after = scene_configs(int(scene))
            assert data_boards[before].held() is None, (scene, text)
            assert data_boards[after].held() is not None, (scene, text)
            checked += 1
    assert checked > 100


def test_the_sample_board_is_a_data_set_board(data_boards) -> None:
    w = load_world(worlds_dir() / "board.txt")
    assert world_to_board(w) == data_boards[(3, 2)]


# ----- scenes and success -------------------------------------------------------------
@pytest.mark.parametrize("scene, before, after", [
    (1, (1, 1), (1, 2)), (2, (1, 2), (1, 1)), (3, (1, 1), (1, 3)), (4, (1, 3), (1, 1)),
    (5, (1, 1), (1, 4)), (6, (1, 4), (1, 1)), (7, (1, 1), (1, 5)), (8, (1, 5), (1, 1)),
    (9, (2, 1), (2, 2)), (18, (3, 2), (3, 1)), (1000, (125, 5), (125, 1)),
])
def test_scene_configs(scene: int, before, after) -> None:
    assert scene_configs(scene) == (before, after)


def test_scene_numbers_start_at_one() -> None:
    with pytest.raises(ValueError):
        scene_configs(0)


HELD = Board((1, 5, 4), False, (Block(1, 5, 4, "M", 2), Block(2, 1, 0, "Y", 1)))


@pytest.mark.parametrize("other, equal, why", [
    (HELD, True, "the same board"),
    (Board((6, 6, 6), False, (Block(6, 6, 6, "M", 2), Block(2, 1, 0, "Y", 1))), True,
     "the gripper elsewhere holding the same block"),
    (Board((1, 5, 4), True, (Block(2, 1, 0, "Y", 1), Block(1, 5, 4, "M", 2))), True,
     "another order, and the O/C flag does not count"),
    (Board((1, 5, 4), False, (Block(1, 5, 4, "M", 1), Block(2, 1, 0, "Y", 1))), False,
     "a cube held instead of a prism"),
    (Board((1, 5, 4), False, (Block(1, 5, 4, "R", 2), Block(2, 1, 0, "Y", 1))), False,
     "another colour held"),
    (Board((1, 5, 4), True, (Block(1, 5, 0, "M", 2), Block(2, 1, 0, "Y", 1))), False,
     "the prism put down instead of held"),
    (Board((1, 5, 4), False, (Block(1, 5, 4, "M", 2), Block(2, 2, 0, "Y", 1))), False,
     "a block moved"),
    (Board((1, 5, 4), False, (Block(1, 5, 4, "M", 2),)), False, "a block missing"),
])
def test_boards_equal_is_the_tasks_success_criterion(other: Board, equal: bool, why: str) -> None:
    assert boards_equal(HELD, other) is equal, why
    assert boards_equal(other, HELD) is equal, why


def test_dropping_the_held_prism_gives_the_after_board() -> None:
    """Scene 18 (3.2 -> 3.1), "drop the pink pyramid", executed for real."""
    before = load_board(BOARD_3_2 + "\r\n" + BOARD_3_1, "boards.txt", "3.2")
    after = actions.apply(before, actions.RELEASE)
    expected = parse_configurations(BOARD_3_1, "b.txt")[(3, 1)]
    assert boards_equal(world_to_board(after), expected)
    assert not boards_equal(world_to_board(before), expected)


def test_final_json_is_in_the_data_sets_notation() -> None:
    w = load_board(BOARD_3_2, "b.txt", None)
    assert board_final_json(w) == {
        "gripper": [1, 5, 4],
        "blocks": [[1, 5, 4, "M", 2], [2, 1, 0, "Y", 1], [6, 3, 0, "G", 1]],
    }


# ----- writing --------------------------------------------------------------------------
def test_dump_keeps_the_boards_own_header() -> None:
    w = load_board(BOARD_3_2, "b.txt", None)
    assert dump_board(w) == BOARD_3_2.replace("\r\n", "\n")


def test_a_yaml_board_converts_with_header_1_1() -> None:
    w = load_world(worlds_dir() / "blocks.yaml")
    text = dump_board(w)
    assert text.startswith("1\t1\n")
    back = load_board(text, "b.txt", None)
    assert world_to_board(back) == world_to_board(w)


def test_the_gripper_is_written_above_the_stack_below_it() -> None:
    """A world's arm may hover at level 0 over a stack; the board file
    cannot say that, so its gripper is written on top of the stack."""
    w = load_world(worlds_dir() / "blocks.yaml")
    w = w.replace(robot=Robot(cell=(2, 2), level=0, kind="arm"))
    assert world_to_board(w).gripper == (*to_file((2, 2)), 3)


def _yaml(body: str, size: str = "[8, 8]") -> str:
    return f"size: {size}\nrobot: {{at: [1, 1], kind: arm}}\n{body}"


CANNOT_DUMP = [
    (_yaml("", size="[12, 6]"),
     ("a Train Robots board is 8 by 8 cells seen from above; "
      "this world is 12 by 6 seen from the top")),
    ("view: side\n" + _yaml(""),
     ("a Train Robots board is 8 by 8 cells seen from above; "
      "this world is 8 by 8 seen from the side")),
    (_yaml("things: [{id: t, type: table, color: green, at: [2, 2]}]\n"),
     "a Train Robots board holds only cubes and prisms; this world has a green table"),
    (_yaml("things: [{id: b, type: block, color: orange, at: [2, 2]}]\n"),
     ("a Train Robots board's blocks are red, green, blue, yellow, cyan, magenta, gray, white; "
      "this world has an orange block")),
    (_yaml("things: [{id: b, type: block, color: red, height: 2, at: [2, 2]}]\n"),
     "a Train Robots board's blocks are one level high; b is 2"),
    (_yaml("walls: [{at: [2, 2], side: west}]\n"), "a Train Robots board has no walls"),
]


@pytest.mark.parametrize("yaml_text, message", CANNOT_DUMP, ids=[m for _, m in CANNOT_DUMP])
def test_dump_refuses_what_a_board_cannot_say(yaml_text: str, message: str) -> None:
    world = yaml_world.load_text(yaml_text, "w.yaml")
    with pytest.raises(KarelError) as err:
        dump_board(world)
    assert err.value.message == message


# ----- choosing a board and bad files ------------------------------------------------
def test_a_board_is_chosen_with_file_hash_group_dot_index(tmp_path) -> None:
    path = tmp_path / "configuration.txt"
    path.write_text(BOARD_3_1 + "\r\n" + BOARD_3_2, encoding="utf-8", newline="")
    assert load_world(path).name == "Train Robots board 3.1"
    assert load_world(f"{path}#3.2").robot.holding == "b1"
    with pytest.raises(FileError) as err:
        load_world(f"{path}#9.9")
    assert err.value.message == f"{path}: there is no board 9.9 in this file (it has 3.1, 3.2)"


@pytest.mark.parametrize("selector, problem", [
    ("9.9", "there is no board 9.9 in this file (it has 3.1, 3.2)"),
    ("three", ("'three' does not name a board: write FILE.txt#GROUP.INDEX, "
              "like configuration.txt#12.3")),
])
def test_bad_selectors(selector: str, problem: str) -> None:
    with pytest.raises(FileError) as err:
        load_board(BOARD_3_1 + "\n" + BOARD_3_2, "c.txt", selector)
    assert err.value.message == f"c.txt: {problem}"


def test_a_missing_board_in_a_big_file_is_summarised(data_boards) -> None:
    text = _data_file("configuration.txt").read_text(encoding="utf-8")
    with pytest.raises(FileError) as err:
        load_board(text, "c.txt", "126.1")
    assert err.value.problem == ("there is no board 126.1 in this file "
                                 "(it has 625 boards, from 1.1 to 125.5)")


GOOD_HEAD = "1\t1\n0\t0\t5\tO\n"

BAD = [
    # (text, line, what the message says)
    ("", 1, "no board configurations in this file"),
    ("1\n0 0 5 O\n", 1, "expected 2 fields like '12 3', not '1'"),
    ("one two\n0 0 5 O\n", 1, "GROUP and INDEX must be whole numbers, not 'one two'"),
    ("0 1\n0 0 5 O\n", 1, "GROUP and INDEX start at 1, not 0 1"),
    ("1 1\n", 1, "board 1.1 has no gripper line (like '6 5 4 O')"),
    ("1 1\n0 0 5\n", 2, "expected 4 fields like '6 5 4 O', not '0 0 5'"),
    ("1 1\n0 0 5 X\n", 2, "the gripper is O (open) or C (closed), not 'X'"),
    ("1 1\n0 8 5 O\n", 2, "the gripper at (0, 8, 5) is off the board"),
    (GOOD_HEAD + "3 3 0 R\n", 3, "expected 5 fields like '3 3 0 B 1', not '3 3 0 R'"),
    (GOOD_HEAD + "3 a 0 R 1\n", 3, "a block's x y z must be whole numbers, not '3 a 0'"),
    (GOOD_HEAD + "3 3 0 R cube\n", 3, "a block's type must be whole numbers, not 'cube'"),
    (GOOD_HEAD + "3 3 0 Q 1\n", 3, "unknown colour letter 'Q' (known: R G B Y C M X W)"),
    (GOOD_HEAD + "3 3 0 R 3\n", 3, "unknown block type 3 (1 is a cube, 2 a prism)"),
    (GOOD_HEAD + "3 8 0 R 1\n", 3,
     "the block at (3, 8, 0) is off the board (x and y go from 0 to 7)"),
    (GOOD_HEAD + "3 3 -1 R 1\n", 3, "the block at (3, 3, -1) is below the board"),
    (GOOD_HEAD + "3 3 0 R 1\n3 3 0 G 1\n", 4, "two blocks at (3, 3, 0)"),
    (GOOD_HEAD + "3 3 0 R 1\n3 3 2 G 1\n", 4,
     "the block at (3, 3, 2) floats: nothing is at (3, 3, 1) below it"),
    (GOOD_HEAD + "3 3 1 R 1\n", 3, "the block at (3, 3, 1) floats: nothing is at (3, 3, 0)"),
    (GOOD_HEAD + "3 3 0 R 2\n3 3 1 G 1\n", 4,
     "the block at (3, 3, 1) cannot rest on the block below it: nothing can rest on a pyramid"),
    ("1 1\n3 3 0 C\n3 3 0 R 1\n3 3 1 G 1\n", 4,  # R is held, out of the stack
     "the block at (3, 3, 1) floats: nothing is at (3, 3, 0) below it"),
    (GOOD_HEAD + "\n1 1\n0 0 5 O\n", 4, "board 1.1 is given twice (first on line 1)"),
    (GOOD_HEAD + "\r\n\r\n2 1\r\n0 0 5 O\r\n2 2 0 Y 9\r\n", 7, "unknown block type 9"),
]


@pytest.mark.parametrize("text, line, problem", BAD, ids=[p for _, _, p in BAD])
def test_bad_files_are_reported_at_their_line(text: str, line: int, problem: str,
                                              file_error) -> None:
    file_error(lambda: parse_configurations(text, "bad.txt"), "bad.txt", line, problem)


def test_a_bad_board_built_in_code_is_refused() -> None:
    floating = Board((0, 0, 5), True, (Block(3, 3, 1, "R", 1),))
    with pytest.raises(KarelError, match="floats"):
        board_to_world(floating, name="b")
