"""The knowledge base: everything the program knows about words and things,
read from the YAML files in knowledge/ (and a user file of taught words).

This module turns the files into typed records and checks them, reporting a
bad file as FILE:LINE: problem. The lexicon (stp/lexicon.py) and the physical
laws (world/physics.py) are built from these records; no word lists live in
code.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from karel_nlu import yamlfile
from karel_nlu.errors import FileError
from karel_nlu.paths import knowledge_dir
from karel_nlu.yamlfile import Map


@dataclass(frozen=True)
class ThingType:
    name: str
    words: tuple[str, ...]
    supports: str | tuple[str, ...]  # "all", "none" or the kinds that may rest on it
    pickable: bool
    countable: bool
    container: bool
    capacity: int
    solid: bool
    height: int
    glyph: str
    ascii: str


@dataclass(frozen=True)
class Color:
    name: str
    words: tuple[str, ...]
    style: str
    letter: str | None
    similar: tuple[str, ...] = ()  # colours it is easily taken for


class Checker:
    """Reads fields of one YAML file, raising FileError at the offending line."""

    def __init__(self, path: str):
        self.path = path

    def fail(self, line: int, problem: str) -> FileError:
        return FileError(self.path, line, problem)

    def mapping(self, value: Any, line: int, what: str) -> Map:
        if not isinstance(value, Map):
            raise self.fail(yamlfile.line_of(value, line), f"{what} must be a mapping")
        return value

    def keys(self, m: Map, allowed: set[str], what: str) -> None:
        for key in m:
            if key not in allowed:
                known = ", ".join(sorted(allowed))
                raise self.fail(m.key_line(key), f"unknown key '{key}' in {what} (known keys: {known})")

    def words(self, m: Map, key: str, what: str, required: bool = True) -> tuple[str, ...]:
        value = m.get(key)
        if value is None:
            if required:
                raise self.fail(m.line, f"{what} needs '{key}'")
            return ()
        if isinstance(value, str):
            value = [value]
        if not isinstance(value, list) or not all(isinstance(w, str) and w.strip() for w in value):
            raise self.fail(m.key_line(key), f"'{key}' of {what} must be a list of words")
        return tuple(" ".join(w.lower().split()) for w in value)

    def boolean(self, m: Map, key: str, default: bool) -> bool:
        value = m.get(key, default)
        if not isinstance(value, bool):
            raise self.fail(m.key_line(key), f"'{key}' must be true or false, not {value!r}")
        return value

    def integer(self, m: Map, key: str, default: int, low: int = 0) -> int:
        value = m.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int) or value < low:
            raise self.fail(m.key_line(key), f"'{key}' must be a whole number >= {low}, not {value!r}")
        return value

    def text(self, m: Map, key: str, default: str | None) -> str | None:
        value = m.get(key, default)
        if value is not None and not isinstance(value, str):
            raise self.fail(m.key_line(key), f"'{key}' must be text, not {value!r}")
        return value


_TYPE_KEYS = {"words", "supports", "pickable", "countable", "container", "capacity",
              "solid", "height", "glyph", "ascii"}


def _read_types(data: Map, c: Checker) -> dict[str, ThingType]:
    types = c.mapping(data.get("types"), data.line, "'types'")
    out: dict[str, ThingType] = {}
    for name, spec in types.items():
        what = f"type '{name}'"
        spec = c.mapping(spec, types.key_line(name), what)
        c.keys(spec, _TYPE_KEYS, what)
        supports = spec.get("supports", "all")
        if isinstance(supports, list):
            supports = tuple(supports)
        elif supports not in ("all", "none"):
            raise c.fail(spec.key_line("supports"), "'supports' must be all, none or a list of kinds")
        out[name] = ThingType(
            name=name,
            words=c.words(spec, "words", what),
            supports=supports,
            pickable=c.boolean(spec, "pickable", True),
            countable=c.boolean(spec, "countable", False),
            container=c.boolean(spec, "container", False),
            capacity=c.integer(spec, "capacity", 0),
            solid=c.boolean(spec, "solid", True),
            height=c.integer(spec, "height", 1, low=1),
            glyph=c.text(spec, "glyph", "?") or "?",
            ascii=c.text(spec, "ascii", "?") or "?",
        )
    for t in out.values():
        if isinstance(t.supports, tuple):
            for kind in t.supports:
                if kind not in out:
                    raise c.fail(types[t.name].key_line("supports"), f"'supports' names unknown kind '{kind}'")
    return out


def _read_colors(data: Map, c: Checker) -> dict[str, Color]:
    colors = c.mapping(data.get("colors"), data.line, "'colors'")
    out = {}
    for name, spec in colors.items():
        what = f"colour '{name}'"
        spec = c.mapping(spec, colors.key_line(name), what)
        c.keys(spec, {"words", "style", "letter", "similar"}, what)
        out[name] = Color(name, c.words(spec, "words", what), c.text(spec, "style", name) or name,
                          c.text(spec, "letter", None), c.words(spec, "similar", what, required=False))
    for col in out.values():
        for other in col.similar:
            if other not in out:
                raise c.fail(colors[col.name].key_line("similar"), f"'similar' names unknown colour '{other}'")
    return out


@dataclass(frozen=True)
class KnowledgeBase:
    types: dict[str, ThingType]
    colors: dict[str, Color]
    sections: dict[str, tuple[Map, str]]  # raw sections for the lexicon: name -> (data, file)

    def type(self, name: str) -> ThingType:
        return self.types[name]

    def size(self, word: str) -> str | None:
        """The canonical size a word names (small, medium, large), or None."""
        word = " ".join(word.lower().split())
        sizes, _ = self.sections.get("sizes", ({}, ""))
        for name, words in sizes.items():
            if word == name or word in [str(w).lower() for w in words]:
                return name
        return None

    def words(self, section: str) -> list[str]:
        """A plain word list of the knowledge base ("greetings")."""
        data, _ = self.sections.get(section, ([], ""))
        return [" ".join(str(w).lower().split()) for w in data] if isinstance(data, list) else []


def _files(directory: Path) -> list[Path]:
    return sorted(p for p in directory.glob("*.yaml"))


def read_knowledge(directory: Path, extra: tuple[Path, ...] = ()) -> KnowledgeBase:
    """Read every YAML file of a knowledge directory. Each top-level key is a
    section; a section may appear in one file only (one place per concept)."""
    sections: dict[str, tuple[Map, str]] = {}
    for path in [*_files(directory), *extra]:
        data = yamlfile.load(path)
        if data is None:
            continue
        c = Checker(str(path))
        data = c.mapping(data, 1, "a knowledge file")
        for key, value in data.items():
            if key in sections:
                raise c.fail(data.key_line(key), f"section '{key}' is already defined in {sections[key][1]}")
            if isinstance(value, Map):
                value.line = value.line or data.key_line(key)
            sections[key] = (value, str(path))
    for needed in ("types", "colors"):
        if needed not in sections:
            raise FileError(str(directory), None, f"no knowledge file defines '{needed}'")
    types = _read_types(Map(types=sections["types"][0]), Checker(sections["types"][1]))
    colors = _read_colors(Map(colors=sections["colors"][0]), Checker(sections["colors"][1]))
    return KnowledgeBase(types=types, colors=colors, sections=sections)


@lru_cache(maxsize=1)
def knowledge() -> KnowledgeBase:
    """The built-in knowledge base, read once per process (and kept in the
    on-disk cache between runs, see cache.py)."""
    from karel_nlu.cache import cached, signature

    d = knowledge_dir()
    return cached("knowledge", signature(d), lambda: read_knowledge(d))
