"""What a conversation adds to the world: words people teach (synonyms,
names, kinds defined by their parts), who owns what, and the memory of what
Karel did and why. Taught words are kept in a user knowledge file
(`$KAREL_HOME/knowledge.yaml`, by default ~/.local/share/karel-nlu/) in the
same YAML style as the built-in knowledge, and join the lexicon at once.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from karel_nlu import yamlfile
from karel_nlu.errors import FileError, KarelError
from karel_nlu.paths import user_dir
from karel_nlu.stp.lexicon import Lexicon, Noun, Sense, lexicon, plural_forms, verb_forms

KINDS_OF_STACK = ("stack", "tower", "pile", "heap", "column")


@dataclass
class Part:
    """One level of a defined kind: "a green block", bottom first."""

    kind: str
    color: str | None = None

    def to_yaml(self) -> dict:
        return {"kind": self.kind, **({"color": self.color} if self.color else {})}


@dataclass
class Taught:
    synonyms: dict[str, str] = field(default_factory=dict)  # "grab" -> "pick up"
    kinds: dict[str, list[Part]] = field(default_factory=dict)  # "steeple" -> parts, bottom to top
    names: dict[str, dict[str, str]] = field(default_factory=dict)  # world name -> {name: thing id}

    # ----- the user knowledge file -----------------------------------------------------
    @staticmethod
    def path() -> Path:
        return user_dir() / "knowledge.yaml"

    @classmethod
    def load(cls, path: Path | None = None) -> Taught:
        p = path or cls.path()
        if not p.exists():
            return cls()
        data = yamlfile.load(p) or {}
        if not isinstance(data, dict):
            raise FileError(str(p), 1, "the user knowledge file must be a mapping")
        t = cls()
        for key in data:
            if key not in ("synonyms", "kinds", "names"):
                raise FileError(str(p), data.key_line(key), f"unknown key '{key}' (known: synonyms, kinds, names)")
        syn = data.get("synonyms", {}) or {}
        if not isinstance(syn, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in syn.items()):
            raise FileError(str(p), data.key_line("synonyms"), "synonyms must map a word to a known word")
        t.synonyms = dict(syn)
        for name, parts in (data.get("kinds", {}) or {}).items():
            if not isinstance(parts, list) or not all(isinstance(x, dict) and "kind" in x for x in parts):
                raise FileError(str(p), data["kinds"].key_line(name), f"kind '{name}' must be a list of parts")
            t.kinds[name] = [Part(x["kind"], x.get("color")) for x in parts]
        for world, names in (data.get("names", {}) or {}).items():
            if not isinstance(names, dict):
                raise FileError(str(p), data["names"].key_line(world), "names must map a name to a thing id")
            t.names[str(world)] = {str(k): str(v) for k, v in names.items()}
        return t

    def save(self, path: Path | None = None) -> None:
        import yaml

        p = path or self.path()
        data = {"synonyms": self.synonyms,
                "kinds": {k: [part.to_yaml() for part in v] for k, v in self.kinds.items()},
                "names": self.names}
        try:
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text("# Words taught to Karel (karel-nlu). Edit freely.\n"
                         + yaml.safe_dump(data, sort_keys=True, allow_unicode=True), encoding="utf-8")
        except OSError as exc:
            raise KarelError(f"I could not save what you taught me to {p}: {exc.strerror or exc}") from None

    # ----- the lexicon with taught words -------------------------------------------------
    def lexicon(self, base: Lexicon | None = None, world_name: str = "") -> Lexicon:
        base = base or lexicon()
        if not self.synonyms and not self.kinds and not self.names.get(world_name):
            return base
        lex = Lexicon(senses={k: list(v) for k, v in base.senses.items()}, fillers=set(base.fillers),
                      verbs=dict(base.verbs), atomic=dict(base.atomic), concepts=dict(base.concepts),
                      superlatives=dict(base.superlatives), particles=set(base.particles))
        for word, known in self.synonyms.items():
            add_synonym(lex, word, known)
        for kind in self.kinds:
            n = Noun(kind="defined", noun=kind)
            lex.add(kind, Sense("N", n))
            for p in plural_forms(kind):
                lex.add(p, Sense("N", n, plural=True))
        for name in self.names.get(world_name, {}):
            lex.add(name, Sense("N", Noun(kind="name", noun=name)))
        return lex


def add_synonym(lex: Lexicon, word: str, known: str) -> None:
    """`word` gets every sense of `known`, inflected the same way."""
    senses = lex.lookup(known)
    if not senses:
        raise KarelError(f"I don't know '{known}' either, so I can't learn '{word}' from it.")
    for s in senses:
        lex.add(word, s)
        if s.cat == "V":
            lex.verbs[word] = s.value
            for form, inflected in verb_forms(word).items():
                for f in inflected:
                    lex.add(f, Sense("V", s.value, form=form))
        elif s.cat == "N" and not s.plural:
            for p in plural_forms(word):
                lex.add(p, Sense("N", s.value, plural=True))


# ----- recognising teaching sentences ---------------------------------------------------
_Q = r"['\"\u2018\u2019\u201c\u201d]?"
SYNONYM = re.compile(rf"^\s*(?:let\s+)?{_Q}([a-z][a-z -]*?){_Q}\s+(?:means?|is the same as|is another word for|"
                     rf"is a synonym for|stands for)\s+{_Q}([a-z][a-z -]*?){_Q}\s*[.!]?\s*$", re.I)
NAME = re.compile(rf"^\s*(?:please\s+)?(?:call|name)\s+(.+?)\s+{_Q}([a-z][a-z0-9_-]*){_Q}\s*[.!]?\s*$", re.I)
KIND = re.compile(r"^\s*(?:an?\s+)?([a-z]+)\s+is\s+(?:an?|the)\s+(" + "|".join(KINDS_OF_STACK)
                  + r")\s+of\s+(.+?)\s*[.!]?\s*$", re.I)
UNDO = re.compile(r"^\s*(?:please\s+)?(?:undo|take back|revert)(?:\s+(?:that|it|this|the last (?:thing|step|"
                  r"instruction|move|command)))?\s*[.!]?\s*$", re.I)


def parse_parts(text: str) -> list[tuple[int, str]]:
    """"two green blocks and a pyramid" -> [(2, "green blocks"), (1, "pyramid")]."""
    numbers = {"a": 1, "an": 1, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6}
    out = []
    for chunk in re.split(r"\s*,\s*(?:and\s+)?|\s+and\s+|\s+on top of\s+|\s+then\s+", text.strip()):
        words = chunk.split()
        if not words:
            continue
        n = 1
        if words[0].lower() in numbers:
            n = numbers[words[0].lower()]
            words = words[1:]
        elif words[0].isdigit():
            n = int(words[0])
            words = words[1:]
        if not words:
            continue
        out.append((n, " ".join(words)))
    return out


@dataclass
class Ownership:
    owned: dict[str, set[str]] = field(default_factory=dict)  # owner -> thing ids

    def give(self, owner: str, ids: list[str]) -> None:
        self.owned.setdefault(owner, set()).update(ids)

    def of(self, owner: str) -> set[str]:
        return self.owned.get(owner, set())


@dataclass
class DialogueState:
    """Everything a conversation remembers besides the world itself."""

    taught: Taught = field(default_factory=Taught)
    ownership: Ownership = field(default_factory=Ownership)
    history: list = field(default_factory=list)  # Outcomes of instructions carried out, oldest first
    world_name: str = ""
    last_why: tuple | None = None  # (step, instruction, depth) of the last "why" answered

    @property
    def names(self) -> dict[str, str]:
        return self.taught.names.get(self.world_name, {})

    @property
    def kinds(self) -> dict[str, list[Part]]:
        return self.taught.kinds
