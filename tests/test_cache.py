"""The start-up cache: used when the knowledge files are unchanged, rebuilt
when one changes, ignored when it cannot be read."""

from __future__ import annotations

import os
import time

from karel_nlu.cache import cached, signature


def test_cached_values_are_reused_and_rebuilt_on_change(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("KAREL_CACHE", str(tmp_path / "cache"))
    kdir = tmp_path / "k"
    kdir.mkdir()
    f = kdir / "a.yaml"
    f.write_text("x: 1\n")
    calls = []

    def build():
        calls.append(1)
        return {"n": len(calls)}

    key = signature(kdir)
    assert cached("t", key, build) == {"n": 1}
    assert cached("t", key, build) == {"n": 1} and len(calls) == 1  # from disk
    time.sleep(0.01)
    f.write_text("x: 22\n")
    os.utime(f, None)
    assert signature(kdir) != key
    assert cached("t", signature(kdir), build) == {"n": 2}


def test_an_unreadable_cache_is_rebuilt(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("KAREL_CACHE", str(tmp_path))
    (tmp_path / "t-k.pickle").write_bytes(b"not a pickle")
    assert cached("t", "k", lambda: 42) == 42
