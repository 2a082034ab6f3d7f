"""A small on-disk cache for what is derived from the knowledge files (the
parsed knowledge base, the lexicon), so that `karel` starts quickly: YAML
parsing is most of the start-up cost after importing NLTK.

The key is the content of every knowledge file (name, size, modification
time) and the program's version; anything that changes a file makes a new
key. A cache that cannot be read or written is simply not used.
"""

from __future__ import annotations

import os
import pickle
import zlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

from karel_nlu import __version__


def cache_dir() -> Path:
    env = os.environ.get("KAREL_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "karel-nlu"


def signature(directory: Path, *extra: str) -> str:
    # crc32 rather than a cryptographic hash: hashlib would cost start-up
    # time, and a cache key needs no more than to change with the files.
    parts = [__version__, str(directory)]
    for p in sorted(directory.glob("*.yaml")):
        st = p.stat()
        parts.append(f"{p.name}:{st.st_size}:{st.st_mtime_ns}")
    parts.extend(extra)
    text = ";".join(parts).encode()
    return f"{zlib.crc32(text):08x}{zlib.adler32(text):08x}"


def cached(name: str, key: str, build: Callable[[], Any]) -> Any:
    """build(), or its pickled result from an earlier run with the same key."""
    if os.environ.get("KAREL_NO_CACHE"):
        return build()
    path = cache_dir() / f"{name}-{key}.pickle"
    try:
        with path.open("rb") as f:
            return pickle.load(f)
    except Exception:  # missing, stale or unreadable: build it again
        pass
    value = build()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        with tmp.open("wb") as f:
            pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, path)
    except OSError:
        pass
    return value
