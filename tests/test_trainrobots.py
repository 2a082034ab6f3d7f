"""Train Robots in the suite: the scene mapping and scoring, and a sample
of real commands with known outcomes run end to end. The full 2500 are a
benchmark (benchmarks/trainrobots.py), not a test."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from conftest import REPO, SHARED
from karel_nlu.evaluation import Result, read_actions, read_commands, run_all, score
from karel_nlu.world.formats import trainrobots as tr

DATA = SHARED / "trainrobots" / "train"
pytestmark = pytest.mark.skipif(not DATA.exists(), reason="../shared/trainrobots is not here")

sys.path.insert(0, str(REPO / "benchmarks"))
from trainrobots import held_out  # noqa: E402

# Commands of the sample the system is known to get wrong, with why: they
# must still end cleanly, with a reason.
KNOWN_WRONG = {
    16546: "'the nearest green block' is taken as nearest to the robot; the data means nearest to the tower",
}


@pytest.fixture(scope="module")
def sample() -> tuple[list, dict]:
    cmds = [c for c in read_commands(DATA / "commands.txt") if not held_out(c.scene)][::20]
    boards = tr.parse_configurations((DATA / "configuration.txt").read_text(encoding="utf-8"))
    return cmds, boards


@pytest.fixture(scope="module")
def results(sample) -> dict[int, Result]:
    cmds, boards = sample
    return {r.id: r for r in score(run_all(cmds, boards, 2), cmds, boards)}


def test_the_sample_is_executed_correctly(sample, results) -> None:
    cmds, _ = sample
    assert len(cmds) > 100
    wrong = {i: (r.outcome, r.message) for i, r in results.items()
             if r.outcome != "done and right" and i not in KNOWN_WRONG}
    assert wrong == {}
    for i in KNOWN_WRONG:
        assert results[i].message  # a known failure still says what it did


def test_predictions_are_in_the_data_sets_notation(results) -> None:
    r = next(r for r in results.values() if r.final)
    assert set(r.final) == {"gripper", "blocks"}
    assert all(len(b) == 5 for b in r.final["blocks"])


def test_scoring_follows_the_task_definition(sample) -> None:
    _, boards = sample
    before, after = tr.scene_configs(1)
    assert (before, after) == ((1, 1), (1, 2))
    assert tr.scene_configs(2) == ((1, 2), (1, 1))
    a = boards[(1, 1)]
    assert tr.boards_equal(a, a)
    # the gripper's own place does not count
    moved_gripper = tr.Board((0, 0, 0), a.open, a.blocks)
    held = [b for b in a.blocks if (b.x, b.y, b.z) == a.gripper]
    if not held:
        assert tr.boards_equal(a, moved_gripper)
    assert not tr.boards_equal(a, boards[(1, 2)])


def test_the_after_board_is_never_read_to_decide() -> None:
    """run_command builds the world from the before-board only; the eval
    reads after-boards in score() alone."""
    import inspect

    from karel_nlu import evaluation

    src = inspect.getsource(evaluation.run_command)
    assert "after" not in src.replace("before_key, _ =", "")
    assert "annotation" not in src


def test_gold_actions_only_break_down_the_score() -> None:
    acts = read_actions(DATA / "annotation.txt")
    assert set(acts.values()) >= {"move", "take", "drop", "take+drop"}


def test_board_words_of_the_data(sample) -> None:
    """A board is seen from the arm: 'forward' moves away from it, the top
    left corner is the far left one; people call cubes boxes there."""
    from karel_nlu.ptr.interpret import execute

    _, boards = sample
    w = tr.board_to_world(boards[(1, 1)])
    assert w.words["box"] == "block"
    out = execute("move the red box one square forward", w, ask=False)
    assert out.status == "done"
    red = next(t for t in w.things if w.things[t].color == "red")
    assert out.world.cell_of(red) == (w.cell_of(red)[0], w.cell_of(red)[1] + 1)
    _ = Path
