"""`karel eval trainrobots DIR`: the Train Robots commands executed end to
end, scored by the final board.

For each command the world is built from its before-board (the scene
mapping of shared/trainrobots/README.md), the whole pipeline runs with no
questions asked, and the final board is recorded. The after-board is read
only to score: nothing that decides what to do sees it, annotation.txt
(used only to break the score down by gold action) or the command's id.
"""

from __future__ import annotations

import json
import re
import statistics
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from karel_nlu.errors import FileError, KarelError
from karel_nlu.world.formats import trainrobots as tr

OUTCOMES = ("done and right", "done and wrong", "not understood", "no plan", "ambiguous", "no referent")


@dataclass(frozen=True)
class Command:
    id: int
    scene: int
    text: str


@dataclass
class Result:
    id: int
    status: str
    message: str
    final: dict | None
    predicate: str
    outcome: str
    seconds: float


def read_commands(path: Path) -> list[Command]:
    out = []
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise FileError(str(path), None, exc.strerror or str(exc)) from None
    for n, line in enumerate(text.replace("\r", "").split("\n"), start=1):
        if not line.strip():
            continue
        parts = line.split("\t")
        if len(parts) != 3 or not parts[0].isdigit() or not parts[1].isdigit():
            raise FileError(str(path), n, "expected ID<TAB>SCENE<TAB>sentence")
        out.append(Command(int(parts[0]), int(parts[1]), parts[2]))
    return out


def read_actions(path: Path) -> dict[int, str]:
    """Gold action types from annotation.txt, only to break the score down."""
    out: dict[int, str] = {}
    if not path.exists():
        return out
    for line in path.read_text(encoding="utf-8").replace("\r", "").split("\n"):
        parts = line.split("\t")
        if len(parts) == 3:
            acts = re.findall(r"\(action: (\w+)", parts[2])
            out[int(parts[0])] = "+".join(acts) if acts else "?"
    return out


# ----- running one command ----------------------------------------------------------
_BOARDS: dict = {}


def _outcome_of(status: str, kind: str | None) -> str:
    if status == "done":
        return "done"
    if kind in ("unknown_word", "ungrammatical", "input"):
        return "not understood"
    if kind == "ambiguous" or status == "clarify":
        return "ambiguous"
    if kind == "no_referent":
        return "no referent"
    return "no plan"


def run_command(cmd: Command) -> Result:
    from karel_nlu.ptr.interpret import execute

    before_key, _ = tr.scene_configs(cmd.scene)
    t0 = time.perf_counter()
    world = tr.board_to_world(_BOARDS[before_key], name=f"{tr.NAME_PREFIX} {before_key[0]}.{before_key[1]}")
    try:
        out = execute(cmd.text, world, ask=False)
        status, message, kind = out.status, out.message, out.error.kind if out.error else None
        final = tr.board_final_json(out.world) if status == "done" else None
        predicate = out.reading.text() if out.reading else ""
    except KarelError as exc:  # a bug would show here as a wrong outcome, never as a crash
        status, message, kind, final, predicate = "error", exc.message, exc.kind, None, ""
    return Result(cmd.id, status, message, final, predicate, _outcome_of(status, kind),
                  time.perf_counter() - t0)


def _run_chunk(cmds: list[Command]) -> list[Result]:
    return [run_command(c) for c in cmds]


def run_all(cmds: list[Command], boards: dict, jobs: int = 1) -> list[Result]:
    _BOARDS.clear()
    _BOARDS.update(boards)
    from karel_nlu.stp.grammar import compiled
    from karel_nlu.stp.lexicon import lexicon

    lexicon(), compiled()  # loaded once, before any fork
    if jobs <= 1 or len(cmds) < 20:
        return _run_chunk(cmds)
    import multiprocessing as mp

    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
    size = max(1, len(cmds) // (jobs * 8))
    chunks = [cmds[i:i + size] for i in range(0, len(cmds), size)]
    with ctx.Pool(jobs) as pool:
        parts = pool.map(_run_chunk, chunks)
    return [r for part in parts for r in part]


# ----- scoring ---------------------------------------------------------------------
def score(results: list[Result], cmds: list[Command], boards: dict) -> list[Result]:
    """Mark each done result right or wrong against its after-board."""
    by_id = {c.id: c for c in cmds}
    for r in results:
        if r.outcome != "done":
            continue
        _, after_key = tr.scene_configs(by_id[r.id].scene)
        got = tr.Board(tuple(r.final["gripper"]), True, tuple(tr.Block(*b) for b in r.final["blocks"]))
        r.outcome = "done and right" if tr.boards_equal(got, boards[after_key]) else "done and wrong"
    return results


def report(results: list[Result], actions: dict[int, str]) -> str:
    n = len(results)
    right = sum(r.outcome == "done and right" for r in results)
    counts = Counter(r.outcome for r in results)
    times = sorted(r.seconds for r in results)
    lines = [f"Train Robots: {right} of {n} commands executed correctly: {100 * right / max(n, 1):.1f}%"]
    for o in OUTCOMES:
        if counts.get(o):
            lines.append(f"  {o:16} {counts[o]:5}")
    if actions:
        lines.append("By gold action:")
        by: dict[str, list[Result]] = {}
        for r in results:
            by.setdefault(actions.get(r.id, "?"), []).append(r)
        for act, rs in sorted(by.items(), key=lambda kv: -len(kv[1])):
            ok = sum(r.outcome == "done and right" for r in rs)
            lines.append(f"  {act:16} {ok:5} of {len(rs):5}  {100 * ok / len(rs):5.1f}%")
    if times:
        med = statistics.median(times) * 1000
        p95 = times[min(len(times) - 1, int(0.95 * len(times)))] * 1000
        lines.append(f"Per command: median {med:.1f} ms, p95 {p95:.1f} ms, max {times[-1] * 1000:.1f} ms")
    return "\n".join(lines)


def write_predictions(results: list[Result], path: Path) -> None:
    with path.open("w", encoding="utf-8") as f:
        for r in sorted(results, key=lambda r: r.id):
            f.write(json.dumps({"id": r.id, "final": r.final, "status": r.status, "message": r.message}) + "\n")


def write_errors(results: list[Result], cmds: list[Command], path: Path) -> None:
    by_id = {c.id: c for c in cmds}
    with path.open("w", encoding="utf-8") as f:
        for r in sorted(results, key=lambda r: r.id):
            if r.outcome == "done and right":
                continue
            f.write(f"{r.id}\t{r.outcome}\t{by_id[r.id].text}\n  predicate: {r.predicate or '-'}\n"
                    f"  {r.status}: {r.message}\n")


def evaluate(directory: str, predictions: str | None = None, errors: str | None = None, jobs: int = 1,
             only: set[int] | None = None) -> tuple[list[Result], str]:
    d = Path(directory)
    if not d.is_dir():
        raise FileError(directory, None, "not a directory (it should hold commands.txt and configuration.txt)")
    cmds = read_commands(d / "commands.txt")
    if only is not None:
        cmds = [c for c in cmds if c.id in only]
    conf = d / "configuration.txt"
    try:
        boards = tr.parse_configurations(conf.read_text(encoding="utf-8"), str(conf))
    except OSError as exc:
        raise FileError(str(conf), None, exc.strerror or str(exc)) from None
    t0 = time.perf_counter()
    results = run_all(cmds, boards, jobs)
    wall = time.perf_counter() - t0
    results = score(results, cmds, boards)
    text = report(results, read_actions(d / "annotation.txt"))
    text += f"\nWall time: {wall:.1f} s for {len(cmds)} commands with {jobs} job{'s' if jobs != 1 else ''}"
    if predictions:
        write_predictions(results, Path(predictions))
    if errors:
        write_errors(results, cmds, Path(errors))
    return results, text

