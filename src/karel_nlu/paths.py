"""Where the installed data lives: the knowledge base and the example worlds.

Both directories sit at the top of the repository and are installed inside
the package as karel_nlu/knowledge and karel_nlu/worlds (see pyproject.toml).
An editable install or a plain checkout finds them next to src/.
"""

from __future__ import annotations

import os
from pathlib import Path

_PKG = Path(__file__).resolve().parent
_REPO = _PKG.parent.parent


def _data_dir(name: str) -> Path:
    installed = _PKG / name
    if installed.is_dir():
        return installed
    return _REPO / name


def knowledge_dir() -> Path:
    return _data_dir("knowledge")


def worlds_dir() -> Path:
    return _data_dir("worlds")


def default_world() -> Path:
    return worlds_dir() / "demo.yaml"


def user_dir() -> Path:
    """Per-user state: taught words, REPL history. KAREL_HOME overrides."""
    env = os.environ.get("KAREL_HOME")
    if env:
        return Path(env)
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "karel-nlu"
