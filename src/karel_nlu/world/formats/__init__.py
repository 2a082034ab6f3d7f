"""World files: the project's YAML, Stanford Karel `.w` files and Train
Robots board configurations. `load_world` picks the format by the file name
and `save_world` writes the format the name asks for."""

from __future__ import annotations

from pathlib import Path

from karel_nlu.errors import FileError
from karel_nlu.world.model import World


def _split_selector(path: str) -> tuple[str, str | None]:
    # "configuration.txt#12.3" picks board (group 12, index 3) of a Train Robots file
    if "#" in path and not Path(path).exists():
        base, sel = path.rsplit("#", 1)
        return base, sel
    return path, None


def format_of(path: str) -> str:
    suffix = Path(path).suffix.lower()
    if suffix in (".yaml", ".yml"):
        return "yaml"
    if suffix == ".w":
        return "karel"
    if suffix == ".txt":
        return "trainrobots"
    raise FileError(path, None, "unknown world format: use .yaml, .w (Stanford Karel) or .txt (Train Robots boards)")


def load_world(path: str | Path) -> World:
    path, selector = _split_selector(str(path))
    fmt = format_of(path)
    p = Path(path)
    if not p.exists():
        raise FileError(path, None, "no such file")
    if p.is_dir():
        raise FileError(path, None, "is a directory, not a world file")
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise FileError(path, None, f"not UTF-8 text ({exc.reason})") from None
    if fmt == "yaml":
        from karel_nlu.world.formats.yaml_world import load_text
        return load_text(text, path)
    if fmt == "karel":
        from karel_nlu.world.formats.karel_w import load_text
        return load_text(text, path)
    from karel_nlu.world.formats.trainrobots import load_board
    return load_board(text, path, selector)


def dump_world(world: World, fmt: str) -> str:
    if fmt == "yaml":
        from karel_nlu.world.formats.yaml_world import dump
        return dump(world)
    if fmt == "karel":
        from karel_nlu.world.formats.karel_w import dump
        return dump(world)
    from karel_nlu.world.formats.trainrobots import dump_board
    return dump_board(world)


def save_world(world: World, path: str | Path) -> None:
    text = dump_world(world, format_of(str(path)))
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as exc:
        raise FileError(str(path), None, f"cannot write: {exc.strerror or exc}") from None
