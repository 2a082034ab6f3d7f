"""PTR speed: the time from predicate to executed plan per instruction, over
a few hundred instructions generated on the example worlds (each converted
once by the STP, untimed), and the planner's path time across worlds of
50x50 to 400x400 cells with random walls. Prints figures next to their
targets; asserts nothing.

    python benchmarks/ptr.py [--instructions 300] [--sizes 50 100 200 400] [--runs 3] [--seed 1]
"""

from __future__ import annotations

import argparse
import random
import statistics
import time
from dataclasses import replace
from pathlib import Path

from karel_nlu.ptr.interpret import execute
from karel_nlu.ptr.planner import NoPlan, path
from karel_nlu.stp.convert import convert
from karel_nlu.world.formats import load_world
from karel_nlu.world.model import Heading, Robot, Wall, World

HERE = Path(__file__).resolve().parent
WORLDS = ("demo.yaml", "room.yaml", "blocks.yaml")
TARGET_MEDIAN_MS, TARGET_PATH_200_S = 5, 0.5

TEMPLATES = [
    "pick up the {thing}", "take the {thing}", "put the {thing} on the {other}",
    "move the {thing} to ({x}, {y})", "put the {thing} in the corner nearest to you",
    "pick up the {thing} and put it on the {other}", "go to ({x}, {y})", "go to the {thing}",
    "move {n} cells {direction}", "turn {side}", "put a diamond on the {thing}",
    "put a diamond at ({x}, {y})", "drop a diamond", "where is the {thing}",
    "how many {plural} are there", "is the {thing} on the {other}", "put the {thing} left of the {other}",
    "stack the {thing} on top of the {other}", "collect all the diamonds", "lift the {thing}",
]


def names(world: World) -> list[str]:
    """Ways to name the things of a world: "red block", "block", "tower"."""
    out = set()
    for t in world.things.values():
        out.add(t.type)
        if t.color:
            out.add(f"{t.color} {t.type}")
    return sorted(out)


def instructions(world: World, n: int, rnd: random.Random) -> list[str]:
    things = names(world) or ["block"]
    out = []
    for _ in range(n):
        form = rnd.choice(TEMPLATES)
        out.append(form.format(
            thing=rnd.choice(things), other=rnd.choice(things), x=rnd.randint(1, world.width),
            y=rnd.randint(1, world.size[1]), n=rnd.randint(1, 4), side=rnd.choice(["left", "right"]),
            direction=rnd.choice(["north", "east", "south", "west"]),
            plural=rnd.choice(["blocks", "pyramids", "things", "diamonds"])))
    return out


def spread(ms: list[float]) -> tuple[float, float, float]:
    """Median, 95th percentile and maximum."""
    ordered = sorted(ms)
    return statistics.median(ordered), ordered[round(0.95 * (len(ordered) - 1))], ordered[-1]


def instruction_times(total: int, rnd: random.Random) -> None:
    worlds = {name: load_world(HERE.parent / "worlds" / name) for name in WORLDS}
    jobs = []
    for name, world in worlds.items():
        for text in instructions(world, total // len(worlds), rnd):
            jobs.append((name, world, convert(text)))  # the STP's part, not timed
    times, statuses = [], {}
    per_world: dict[str, list[float]] = {name: [] for name in worlds}
    slowest = []
    for name, world, conv in jobs:
        fresh = replace(world)  # a new world object: no derived values cached from earlier runs
        t0 = time.perf_counter()
        outcome = execute(conv, fresh, ask=False)
        ms = (time.perf_counter() - t0) * 1000
        times.append(ms)
        per_world[name].append(ms)
        statuses[outcome.status] = statuses.get(outcome.status, 0) + 1
        slowest.append((ms, name, conv.text))
    median, p95, worst = spread(times)
    mark = "ok" if median <= TARGET_MEDIAN_MS else "MISSED"
    print(f"== predicate to executed plan ({len(jobs)} instructions on {', '.join(worlds)})")
    print(f"  median   {median:7.2f} ms   target <= {TARGET_MEDIAN_MS} ms   {mark}")
    print(f"  p95      {p95:7.2f} ms")
    print(f"  maximum  {worst:7.2f} ms")
    print("  outcomes: " + ", ".join(f"{k} {v}" for k, v in sorted(statuses.items())))
    for name, ms in per_world.items():
        print(f"  {name:12} median {statistics.median(ms):6.2f} ms, maximum {max(ms):7.2f} ms")
    print("  slowest:")
    for ms, name, text in sorted(slowest, reverse=True)[:5]:
        print(f"    {ms:8.1f} ms  {name:12} {text}")


def walled_world(n: int, seed: int, share: float = 0.2) -> World:
    """An n x n floor plan where about `share` of the cells have a wall on
    one random side; Karel at (1, 1) facing east."""
    rnd = random.Random(seed)
    walls = set()
    for x in range(1, n + 1):
        for y in range(1, n + 1):
            if rnd.random() < share:
                walls.add(Wall((x, y), rnd.choice(list(Heading))).normal())
    return World(f"{n}x{n}", (n, n), Robot((1, 1), Heading.EAST), walls=frozenset(walls))


def reachable_world(n: int, seed: int) -> tuple[World, int]:
    """A walled world whose far corner can be reached (trying seeds in turn)."""
    for s in range(seed, seed + 100):
        world = walled_world(n, s)
        try:
            return world, len(path(world, (n, n), None))
        except NoPlan:
            continue
    raise SystemExit(f"no {n}x{n} world with a way across in 100 seeds")


def path_times(sizes: list[int], runs: int, seed: int) -> None:
    print(f"== planner: a path from (1, 1) to (n, n), 20% of cells walled on one side "
          f"(median of {runs} runs)")
    print(f"  {'cells':>12} {'actions':>8} {'time':>10} {'per cell':>10}")
    for n in sizes:
        world, length = reachable_world(n, seed)
        times = []
        for _ in range(runs):
            fresh = replace(world)
            t0 = time.perf_counter()
            path(fresh, (n, n), None)
            times.append(time.perf_counter() - t0)
        t = statistics.median(times)
        note = ""
        if n == 200:
            note = f"   target <= {TARGET_PATH_200_S} s   {'ok' if t <= TARGET_PATH_200_S else 'MISSED'}"
        print(f"  {f'{n}x{n}':>12} {length:8} {t * 1000:8.1f} ms {t * 1e6 / (n * n):7.2f} us{note}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--instructions", type=int, default=300)
    ap.add_argument("--sizes", type=int, nargs="+", default=[50, 100, 200, 400])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    instruction_times(args.instructions, random.Random(args.seed))
    path_times(args.sizes, max(1, args.runs), args.seed)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
