"""Train Robots end to end: accuracy on the development part and on the
held-out part of the 2500 training commands, and time per command.

The held-out part (every fifth group of scenes, about a fifth of the
commands, boards included) is kept aside when tuning: only the development
part's failures are written out (--errors) to be read.

    python benchmarks/trainrobots.py [--data ../shared/trainrobots/train] [--jobs 2] [--errors dev_errors.txt]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from karel_nlu.evaluation import read_actions, read_commands, report, run_all, score, write_errors
from karel_nlu.world.formats import trainrobots as tr

HERE = Path(__file__).resolve().parent


def held_out(scene: int) -> bool:
    group = (scene - 1) // 8 + 1
    return group % 5 == 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=str(HERE.parent.parent / "shared" / "trainrobots" / "train"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--errors", help="write the development part's failures here")
    args = ap.parse_args()
    d = Path(args.data)
    if not (d / "commands.txt").exists():
        print(f"no Train Robots data at {d}", file=sys.stderr)
        return 1
    cmds = read_commands(d / "commands.txt")
    boards = tr.parse_configurations((d / "configuration.txt").read_text(encoding="utf-8"))
    actions = read_actions(d / "annotation.txt")
    t0 = time.perf_counter()
    results = score(run_all(cmds, boards, args.jobs), cmds, boards)
    wall = time.perf_counter() - t0
    by_id = {c.id: c for c in cmds}
    dev = [r for r in results if not held_out(by_id[r.id].scene)]
    held = [r for r in results if held_out(by_id[r.id].scene)]
    print("== all 2500 training commands")
    print(report(results, actions))
    print(f"Wall time: {wall:.1f} s with {args.jobs} jobs")
    for name, part in (("development", dev), ("held out (not read when tuning)", held)):
        ok = sum(r.outcome == "done and right" for r in part)
        print(f"== {name}: {ok} of {len(part)} = {100 * ok / max(1, len(part)):.1f}%")
    if args.errors:
        write_errors(dev, cmds, Path(args.errors))
        print(f"development failures written to {args.errors}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
