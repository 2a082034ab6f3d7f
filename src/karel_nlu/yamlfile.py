"""YAML loading that remembers line numbers, so that a bad world or knowledge
file can be reported as FILE:LINE: problem.

`load(path)` returns plain Python data made of `Map` (a dict) and `Seq` (a
list) that also know the line of each key and item; scalars stay plain.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from karel_nlu.errors import FileError

# PyYAML is imported only when a file is read: Map and Seq come back from
# the start-up cache without it (see cache.py), and `karel` starts faster.


class Map(dict):
    """A mapping from a YAML file: `line` is where it starts, `key_line(k)` where key k is."""

    line: int = 0

    def __init__(self, *args: Any, **kw: Any):
        super().__init__(*args, **kw)
        self.key_lines: dict[Any, int] = {}

    def key_line(self, key: Any) -> int:
        return self.key_lines.get(key, self.line)


class Seq(list):
    """A sequence from a YAML file: `item_line(i)` is where item i is."""

    line: int = 0

    def __init__(self, *args: Any):
        super().__init__(*args)
        self.item_lines: list[int] = []

    def item_line(self, i: int) -> int:
        return self.item_lines[i] if i < len(self.item_lines) else self.line


def line_of(value: Any, default: int = 0) -> int:
    return getattr(value, "line", default) or default


def _convert(node, path: str, scalars) -> Any:
    import yaml

    line = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out = Map()
        out.line = line
        for knode, vnode in node.value:
            # Keys stay text: YAML 1.1 would read the key `on:` (as in
            # "on: b1") as the boolean true.
            if not isinstance(knode, yaml.ScalarNode):
                raise FileError(path, knode.start_mark.line + 1, "a key must be a plain word")
            key = knode.value
            if key in out:
                raise FileError(path, knode.start_mark.line + 1, f"'{key}' is given twice")
            out[key] = _convert(vnode, path, scalars)
            out.key_lines[key] = knode.start_mark.line + 1
        return out
    if isinstance(node, yaml.SequenceNode):
        seq = Seq()
        seq.line = line
        for item in node.value:
            seq.append(_convert(item, path, scalars))
            seq.item_lines.append(item.start_mark.line + 1)
        return seq
    # Scalars: the safe constructor decides int/float/bool/null/str from the
    # tag, except that only true/false are booleans (as in YAML 1.2): "on",
    # "off", "yes" and "no" are words in this project's files.
    if node.tag == "tag:yaml.org,2002:bool" and node.value.lower() not in ("true", "false"):
        return node.value
    return scalars.construct_object(node, deep=True)


def loads(text: str, path: str = "<string>") -> Any:
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    try:
        node = yaml.compose(text, Loader=loader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        problem = exc.problem or exc.context or "malformed YAML"
        raise FileError(path, line, f"malformed YAML: {problem}") from None
    except yaml.YAMLError as exc:  # pragma: no cover - other YAML errors carry no mark
        raise FileError(path, None, f"malformed YAML: {exc}") from None
    if node is None:
        return None
    scalars = yaml.SafeLoader("")
    try:
        return _convert(node, path, scalars)
    finally:
        scalars.dispose()


def load(path: str | Path) -> Any:
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FileError(str(path), None, "no such file") from None
    except IsADirectoryError:
        raise FileError(str(path), None, "is a directory, not a file") from None
    except UnicodeDecodeError as exc:
        raise FileError(str(path), None, f"not UTF-8 text ({exc.reason})") from None
    except OSError as exc:
        raise FileError(str(path), None, exc.strerror or str(exc)) from None
    return loads(text, str(path))
