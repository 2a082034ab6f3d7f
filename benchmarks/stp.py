"""STP speed: parse time per sentence over the 2500 Train Robots training
commands, the share of them that parse at all, and the start-up cost of
`karel parse` next to a bare `import nltk`. Prints figures next to their
targets; asserts nothing.

    python benchmarks/stp.py [--data ../shared/trainrobots/train] [--runs 7] [--limit N]
                             [--chains 2 4 6 8]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
DEFAULT_DATA = HERE.parent.parent / "shared" / "trainrobots" / "train"

TARGET_MEDIAN_MS, TARGET_P95_MS, TARGET_MAX_MS, TARGET_STARTUP_RATIO = 5, 25, 250, 1.3


def read_sentences(path: Path) -> list[str]:
    """The third tab-separated field of each line of commands.txt (CRLF lines)."""
    out = []
    for line in path.read_text(encoding="utf-8").splitlines():
        fields = line.rstrip("\r").split("\t")
        if len(fields) >= 3 and fields[2].strip():
            out.append(fields[2])
    return out


def spread(ms: list[float]) -> tuple[float, float, float]:
    """Median, 95th percentile and maximum."""
    ordered = sorted(ms)
    p95 = ordered[min(len(ordered) - 1, round(0.95 * (len(ordered) - 1)))]
    return statistics.median(ordered), p95, ordered[-1]


def verdict(value: float, target: float) -> str:
    return "ok" if value <= target else "MISSED"


def parse_times(sentences: list[str]) -> None:
    from karel_nlu.stp.convert import convert

    t0 = time.perf_counter()
    convert("lift the ball")  # builds the lexicon, grammar and parser once
    warm = (time.perf_counter() - t0) * 1000
    times, parsed, slowest = [], 0, []
    for text in sentences:
        t0 = time.perf_counter()
        conv = convert(text)
        ms = (time.perf_counter() - t0) * 1000
        times.append(ms)
        parsed += conv.error is None
        slowest.append((ms, text))
    median, p95, worst = spread(times)
    print(f"== parse time per sentence ({len(sentences)} Train Robots commands; "
          f"first call, building the grammar: {warm:.0f} ms, not counted)")
    for name, value, target in (("median", median, TARGET_MEDIAN_MS), ("p95", p95, TARGET_P95_MS),
                                ("maximum", worst, TARGET_MAX_MS)):
        print(f"  {name:8} {value:8.2f} ms   target <= {target:3} ms   {verdict(value, target)}")
    print(f"  over {TARGET_MAX_MS} ms: {sum(ms > TARGET_MAX_MS for ms in times)} sentences")
    print(f"  parsed   {parsed} of {len(sentences)} = {100 * parsed / max(1, len(sentences)):.1f}%")
    print("  slowest:")
    for ms, text in sorted(slowest, reverse=True)[:5]:
        print(f"    {ms:8.1f} ms  {text[:90]}")


def chains(lengths: list[int]) -> None:
    """Long chains of places, grammatical and not: the Train Robots data has
    none this long, but a person may type one, and the time must not explode."""
    from karel_nlu.stp.convert import convert

    print(f"== chains of places (every sentence <= {TARGET_MAX_MS} ms)")
    for k in lengths:
        for text in ("put the block " + "left of the block " * k, "left of the block " * k):
            t0 = time.perf_counter()
            conv = convert(text)
            ms = (time.perf_counter() - t0) * 1000
            what = "parsed" if conv.error is None else "refused"
            print(f"  {len(text.split()):3} words  {ms:9.1f} ms  {what:8} {verdict(ms, TARGET_MAX_MS):6}  "
                  f"{text[:40]}...")


def wall_time(cmd: list[str], runs: int) -> float:
    """Median wall time of a command, in seconds."""
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def startup(runs: int) -> None:
    py = sys.executable
    bare = wall_time([py, "-c", "import nltk"], runs)
    commands = {"python -m karel_nlu parse": [py, "-m", "karel_nlu", "parse", "lift the ball"]}
    script = Path(py).parent / "karel"
    if script.exists():
        commands["karel parse"] = [str(script), "parse", "lift the ball"]
    print(f"== start-up (median of {runs} runs)")
    print(f"  {'python -c import nltk':40} {bare * 1000:7.0f} ms")
    for name, cmd in commands.items():
        t = wall_time(cmd, runs)
        ratio = t / bare
        label = f"{name} 'lift the ball'"
        print(f"  {label:40} {t * 1000:7.0f} ms   {ratio:.2f} x the bare import   "
              f"target <= {TARGET_STARTUP_RATIO} x   {verdict(ratio, TARGET_STARTUP_RATIO)}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=str(DEFAULT_DATA),
                    help="the Train Robots folder with commands.txt, or the file itself")
    ap.add_argument("--runs", type=int, default=7, help="runs of each start-up command")
    ap.add_argument("--limit", type=int, help="time only the first N sentences")
    ap.add_argument("--chains", type=int, nargs="*", default=[2, 4, 6, 8],
                    help="lengths of the chains of places to time (in 'left of the block's)")
    args = ap.parse_args()
    data = Path(args.data)
    commands = data / "commands.txt" if data.is_dir() else data
    if not commands.exists():
        print(f"no Train Robots commands at {commands}", file=sys.stderr)
        return 1
    sentences = read_sentences(commands)[:args.limit]
    parse_times(sentences)
    chains(args.chains)
    startup(max(1, args.runs))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
