"""`karel run FILE`: instructions from a file, one per line.

  # comments and blank lines are ignored
  world: ../worlds/demo.yaml        (optional, relative to the file)
  put the diamond on the blue tower
  expect: the diamond is on the blue tower
  expect reply: diamond          (Karel's last reply contains these words)

As a script (the default), the run stops at the first line that fails,
reporting FILE:LINE: reason, and an ambiguous line fails with its
candidates listed. With --dialogue, the lines are a conversation replayed
as if typed at the REPL: a question Karel asks is answered by the next
line, and a failing line does not stop the replay.
"""

from __future__ import annotations

import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from karel_nlu import jsonout
from karel_nlu.errors import FileError, KarelError
from karel_nlu.session import Response, Session
from karel_nlu.world.model import World


@dataclass
class Line:
    number: int
    text: str


def read_script(path: str) -> tuple[list[Line], str | None]:
    """The instruction lines of a file, and the world it names (if any)."""
    p = Path(path)
    try:
        raw = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FileError(path, None, "no such file") from None
    except IsADirectoryError:
        raise FileError(path, None, "is a directory, not a script") from None
    except UnicodeDecodeError as exc:
        raise FileError(path, None, f"not UTF-8 text ({exc.reason})") from None
    lines, world = [], None
    for n, text in enumerate(raw.splitlines(), start=1):
        t = text.strip()
        if not t or t.startswith("#"):
            continue
        if t.lower().startswith("world:") and not lines:
            world = str((p.parent / t.split(":", 1)[1].strip()).resolve())
            continue
        lines.append(Line(n, t))
    return lines, world


def _record(line: Line, r: Response, world_after: World) -> dict:
    out = r.outcome
    rec = {"line": line.number, "input": line.text, "status": r.status,
           "predicates": [jsonout.predicate(p) for p in (out.reading.predicates if out and out.reading else ())],
           "plan": [str(a) for a in out.actions] if out and out.status == "done" else [],
           "message": r.message,
           "trace": [{"stage": ev.stage, "message": ev.message} for ev in (out.trace if out else ())]}
    if out is not None and out.answer is not None:
        rec["answer"] = {"kind": out.answer.kind, "value": out.answer.value, "things": out.answer.things,
                         "message": r.message}
    return rec


def expect(session: Session, claim: str) -> Response:
    """Check an `expect:` line against the world; it never changes the world."""
    from karel_nlu.ptr.interpret import execute

    out = execute(claim, session.world, session.memory, ask=False, lex=session.lex, dialogue=session.dialogue)
    if out.status == "answer" and out.answer is not None:
        held = out.answer.kind in ("yes",) or (out.answer.kind not in ("no",) and out.answer.value not in (0, [], None))
        return Response("done" if held else "error", out.message, out)
    return Response("error", f"I can't check that: {out.message}", out)


def run(path: str, world: World, *, dialogue: bool = False, jsonl: bool = False,
        out: TextIO | None = None) -> tuple[int, World]:
    out = out or sys.stdout
    lines, _ = read_script(path)
    session = Session(world, ask=True)
    expect_failures = 0
    last = ""
    for line in lines:
        lower = line.text.lower()
        is_expect = lower.startswith("expect:") or lower.startswith("expect reply:")
        try:
            if lower.startswith("expect reply:"):
                want = line.text.split(":", 1)[1].strip()
                ok = " ".join(want.lower().split()) in " ".join(last.lower().split())
                r = Response("done" if ok else "error", f"the reply was: {last}" if ok else
                             f"expected a reply containing '{want}', but the reply was: {last}")
            elif is_expect:
                r = expect(session, line.text.split(":", 1)[1].strip())
                if r.status != "done":
                    r = Response("error", f"expectation failed: {line.text.split(':', 1)[1].strip()} ({r.message})",
                                 r.outcome)
            else:
                r = session.handle(line.text)
        except KarelError as exc:  # nothing should reach here; never let one line crash the run
            r = Response("error", exc.message)
        if not dialogue and r.status == "clarify":
            session.pending = None
            r = Response("error", f"ambiguous: {r.message}", r.outcome)
        if not is_expect:
            last = r.message
        if jsonl:
            print(json.dumps(_record(line, r, session.world)), file=out)
        elif not dialogue:
            mark = {"done": "ok", "answer": "ok", "error": "FAILED"}.get(r.status, r.status)
            print(f"{path}:{line.number}: {mark}: {line.text} -> {r.message}", file=out)
        else:
            print(f"> {line.text}\n{r.message}", file=out)
        if r.status == "error":
            if not dialogue:
                print(f"{path}:{line.number}: {r.message}", file=sys.stderr)
                return 1, session.world
            if is_expect:
                expect_failures += 1
                print(f"{path}:{line.number}: {r.message}", file=sys.stderr)
    return (1 if expect_failures else 0), session.world
