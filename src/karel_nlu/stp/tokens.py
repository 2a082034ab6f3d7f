"""From text to words, and from words to the lexical entries they may be.

`words(text)` normalises and splits a sentence with NLTK's Treebank
tokenizer (which needs no downloaded data). `lattice(words)` finds every
lexicon entry that matches a span of words: single words, inflected forms
and multi-word phrases ("on top of", "pick up"), overlapping freely, so the
parser (not the tokenizer) decides whether "to the left" is one phrase or
"to" + "the left corner". Unknown words get spelling candidates: same first
letter, a small edit distance, each a visible correction at a cost.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass
from functools import lru_cache

from karel_nlu.errors import KarelError
from karel_nlu.stp.lexicon import NUMBER, Lexicon, Sense

MAX_CHARS = 1000
MAX_WORDS = 120
MAX_PHRASE = 8


class InputError(KarelError):
    """Input that is not an instruction in English words (empty, too long, ...)."""

    kind = "input"


class UnknownWord(KarelError):
    kind = "unknown_word"

    def __init__(self, word: str, nearest: list[str], close: bool = True):
        nearest = list(dict.fromkeys(nearest))
        self.word = word
        self.nearest = nearest
        if not nearest:
            hint = ""
        elif close:
            hint = f" Did you mean {_or(nearest)}?"
        else:
            hint = f" The words I know that look most like it are {_or(nearest).replace(' or ', ' and ')}."
        super().__init__(f"I don't know the word '{word}'.{hint}")


def _or(words: list[str]) -> str:
    quoted = [f"'{w}'" for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " or " + quoted[-1]


@dataclass(frozen=True)
class Word:
    text: str  # normalised (lower case, contractions expanded)
    value: int | None = None  # for numerals


@dataclass(frozen=True)
class Edge:
    """A lexical edge of the lattice: words[start:end] read as `sense`."""

    start: int
    end: int
    sense: Sense
    text: str  # the lexicon entry
    cost: int = 0  # 1 for a spelling correction
    typed: str = ""  # what was typed, when it was corrected
    read_as: str = ""  # the word it was read as (the entry may be a phrase through it)


_CONTRACTIONS = {"'re": "are", "'m": "am", "n't": "not", "'ll": "will", "'ve": "have", "'d": "would",
                 "ca": "can", "wo": "will", "'s": "is"}


@lru_cache(maxsize=1)
def _tokenizer():
    from nltk.tokenize import TreebankWordTokenizer

    return TreebankWordTokenizer()


def check_input(text: str) -> str:
    """Reject what cannot be an instruction, with a message that says why."""
    if text is None or not text.strip():
        raise InputError("Please type an instruction, for example: put the diamond on the blue tower.")
    if len(text) > MAX_CHARS:
        raise InputError(f"That is {len(text)} characters long; I read instructions of up to "
                         f"{MAX_CHARS} characters. Please say it in shorter sentences.")
    bad = [ch for ch in text if unicodedata.category(ch) in ("Cc", "Cf", "Cs", "Co") and ch not in "\t\n\r"]
    if bad:
        raise InputError(f"The instruction contains a control character (U+{ord(bad[0]):04X}); "
                         "please type plain text.")
    letters = [ch for ch in text if ch.isalpha()]
    if not letters:
        raise InputError("I can only read English words, and I found none there.")
    foreign = [ch for ch in letters if not ("a" <= ch.lower() <= "z")]
    if len(foreign) > len(letters) / 2:
        raise InputError("I only understand English, written in the Latin alphabet.")
    symbols = [ch for ch in text if unicodedata.category(ch).startswith("S") and ch not in "+$=<>^|~`"]
    if symbols and all(unicodedata.category(ch) == "So" for ch in symbols):
        raise InputError(f"I can only read words; I don't know what '{symbols[0]}' means.")
    return text


def words(text: str) -> list[Word]:
    """Normalise and split: lower case, accents folded, hyphens and dots
    between words split, contractions expanded, numerals marked."""
    check_input(text)
    t = unicodedata.normalize("NFKD", text)
    t = "".join(ch for ch in t if not unicodedata.combining(ch)).lower()
    t = t.replace("\u2019", "'").replace("\u2018", "'").replace("\u201c", '"').replace("\u201d", '"')
    t = re.sub(r"(?<=[a-z])\s*-\s*(?=[a-z])", " ", t)  # sky-blue, green -blue -> sky blue
    t = re.sub(r"(?<![a-z0-9])-(?=[a-z])", " ", t)
    t = re.sub(r"\.{2,}", " . ", t)  # "..move" -> ". move"
    t = re.sub(r"([(),;:!?\"\[\]{}])", r" \1 ", t)
    t = re.sub(r"(?<=\d)\.(?=\s|$)", " . ", t)
    t = re.sub(r"(?<=[a-z])\.(?=[a-z])", " . ", t)  # "it.then"
    out: list[Word] = []
    for tok in _tokenizer().tokenize(t):
        tok = tok.strip()
        if not tok or tok in ('"', "``", "''", "'", "`", "[", "]", "{", "}", ":", "!", "?"):
            continue
        tok = _CONTRACTIONS.get(tok, tok)
        tok = tok.strip("'")
        if not tok:
            continue
        if re.fullmatch(r"\d+", tok):
            out.append(Word(NUMBER, int(tok)))
        elif re.fullmatch(r"\d+(st|nd|rd|th)", tok):
            out.append(Word(tok))
        elif tok.endswith(".") and len(tok) > 1:
            out.extend([Word(tok[:-1]), Word(".")])
        else:
            out.append(Word(tok))
    if len(out) > MAX_WORDS:
        raise InputError(f"That is {len(out)} words; I read instructions of up to {MAX_WORDS} words.")
    return out


# ----- spelling ------------------------------------------------------------------
def edit_distance(a: str, b: str, limit: int = 3) -> int:
    """Damerau-Levenshtein distance (adjacent swaps count once), cut off at limit."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    prev2: list[int] = []
    prev = list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        cur = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        prev2, prev = prev, cur
        if min(prev) > limit:
            return limit + 1
    return prev[-1]


class Speller:
    """Spelling candidates for a word the lexicon does not know."""

    def __init__(self, lex: Lexicon):
        vocab: set[str] = set()
        for entry in lex.senses:
            if entry == NUMBER:
                continue
            vocab.update(entry.split(" "))
        vocab.update(lex.fillers)
        self.vocab = vocab
        self.by_letter: dict[str, list[str]] = {}
        for w in vocab:
            if w[:1].isalpha():
                self.by_letter.setdefault(w[0], []).append(w)

    def known(self, word: str) -> bool:
        return word in self.vocab

    def candidates(self, word: str) -> list[str]:
        """Known words this may be a misspelling of, best first: same first
        letter, edit distance 1 (2 for words of 6 letters or more). A word
        of two letters only becomes another two-letter word ("uo" -> "up");
        a single letter is never corrected: too many words are near."""
        if len(word) < 2 or not word[0].isalpha():
            return []
        limit = 1 if len(word) < 6 else 2
        swapped = word[1] + word[0] + word[2:]
        if swapped in self.vocab and swapped != word:
            return [swapped]  # "hte" -> "the", "fo" -> "of": the one slip that changes the first letter
        scored = []
        for w in self.by_letter.get(word[0], ()):
            if (len(word) < 3 and len(w) > 3) or (len(word) >= 3 and len(w) < 3):
                continue
            d = edit_distance(word, w, limit)
            if d <= limit:
                scored.append((d, abs(len(w) - len(word)), w))
        scored.sort()
        if not scored:
            return []
        best = scored[0][0]
        return [w for d, _, w in scored if d == best][:4]

    def nearest(self, word: str, n: int = 3) -> tuple[list[str], bool]:
        """For an error message: the known words most like this one, and
        whether they are close enough to be a likely slip."""
        limit = max(3, len(word))
        scored = sorted((edit_distance(word, w, limit), w) for w in self.vocab if len(w) > 2 and w.isalpha())
        best = [(d, w) for d, w in scored[:n] if d <= limit]
        close = bool(best) and best[0][0] <= max(1, len(word) // 3) and best[0][1][:1] == word[:1]
        return [w for _, w in best], close


@lru_cache(maxsize=4)
def speller(lex: Lexicon) -> Speller:
    return Speller(lex)


# ----- the lattice ----------------------------------------------------------------
@dataclass(frozen=True)
class Lattice:
    words: tuple[Word, ...]
    edges: tuple[Edge, ...]
    corrections: tuple[tuple[str, str], ...]  # (typed, read as) candidates offered
    ignored: tuple[str, ...]  # fillers dropped
    unknown: tuple[str, ...]  # words with no entry and no correction


def lattice(ws: list[Word], lex: Lexicon) -> Lattice:
    sp = speller(lex)
    kept: list[Word] = []
    ignored: list[str] = []
    for w in ws:
        if w.text in lex.fillers and not lex.lookup(w.text):
            ignored.append(w.text)
        else:
            kept.append(w)
    # Multi-word fillers ("if possible", "thank you") are dropped too.
    kept, more = _drop_filler_phrases(kept, lex)
    ignored.extend(more)
    edges: list[Edge] = []
    corrections: list[tuple[str, str]] = []
    unknown: list[str] = []
    texts = [w.text for w in kept]
    covered = [False] * len(kept)
    for i in range(len(kept)):
        for j in range(i + 1, min(len(kept), i + MAX_PHRASE) + 1):
            entry = " ".join(texts[i:j])
            for sense in lex.lookup(entry):
                if sense.cat == "NUM" and entry == NUMBER:
                    sense = Sense("NUM", kept[i].value)
                edges.append(Edge(i, j, sense, entry))
                for k in range(i, j):
                    covered[k] = True
    for i, w in enumerate(kept):
        if covered[i] or sp.known(w.text):
            continue
        cands = sp.candidates(w.text)
        if not cands:
            unknown.append(w.text)
            continue
        for c in cands:
            corrections.append((w.text, c))
            for sense in lex.lookup(c):
                edges.append(Edge(i, i + 1, sense, c, cost=1, typed=w.text, read_as=c))
            # A corrected word may complete a phrase: "on tpo of" -> "on top of".
            edges.extend(_phrases_through(kept, i, c, lex))
    return Lattice(tuple(kept), tuple(edges), tuple(corrections), tuple(ignored), tuple(unknown))


def _drop_filler_phrases(kept: list[Word], lex: Lexicon) -> tuple[list[Word], list[str]]:
    phrases = sorted((f.split(" ") for f in lex.fillers if " " in f), key=len, reverse=True)
    out: list[Word] = []
    dropped: list[str] = []
    i = 0
    while i < len(kept):
        for p in phrases:
            if [w.text for w in kept[i:i + len(p)]] == p and not lex.lookup(" ".join(p)):
                dropped.append(" ".join(p))
                i += len(p)
                break
        else:
            out.append(kept[i])
            i += 1
    return out, dropped


def _phrases_through(kept: list[Word], i: int, corrected: str, lex: Lexicon) -> list[Edge]:
    texts = [w.text for w in kept]
    texts[i] = corrected
    out = []
    for a in range(max(0, i - MAX_PHRASE + 1), i + 1):
        for b in range(i + 1, min(len(kept), a + MAX_PHRASE) + 1):
            if b - a < 2:
                continue
            entry = " ".join(texts[a:b])
            for sense in lex.lookup(entry):
                out.append(Edge(a, b, sense, entry, cost=1, typed=kept[i].text, read_as=corrected))
    return out
