"""Helpers shared by the tests of world files."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from karel_nlu.errors import FileError


def _check_file_error(load: Callable[[], object], path: str, line: int | None,
                      problem: str) -> FileError:
    """Loading must fail with one line `FILE:LINE: problem...`, the way a
    person sees it at the terminal."""
    with pytest.raises(FileError) as err:
        load()
    message = str(err.value)
    where = f"{path}:{line}" if line else path
    assert message.startswith(f"{where}: {problem}"), message
    assert "\n" not in message
    return err.value


@pytest.fixture
def file_error() -> Callable[..., FileError]:
    """`file_error(load, path, line, problem)`: see `_check_file_error`."""
    return _check_file_error


@pytest.fixture(autouse=True)
def _private_karel_home(tmp_path, monkeypatch):
    """Every test gets its own KAREL_HOME: taught words and REPL history
    never touch the real user's files, nor leak from one test to another."""
    monkeypatch.setenv("KAREL_HOME", str(tmp_path / "karel-home"))


REPO = Path(__file__).resolve().parent.parent
SHARED = REPO.parent / "shared"


def world(name: str):
    """One of the example worlds, by file name."""
    from karel_nlu.world.formats import load_world

    return load_world(REPO / "worlds" / name)
