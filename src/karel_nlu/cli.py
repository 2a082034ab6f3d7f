"""The `karel` command: the REPL by default, and subcommands
show / parse / run / eval. Every user-caused problem ends as a one-line
message and an exit status, never a traceback."""

from __future__ import annotations

import argparse
import json
import sys

from karel_nlu import __version__
from karel_nlu.errors import FileError, KarelError

EXIT_OK, EXIT_FAIL, EXIT_BAD_FILE = 0, 1, 2


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="karel",
        description="Karel, a robot in a grid world that understands English. "
                    "With no command, starts the interactive REPL.",
    )
    p.add_argument("--version", action="version", version=f"karel-nlu {__version__}")
    p.add_argument("--world", metavar="FILE", help="world file for the REPL (default: the paper's demo world)")
    p.add_argument("--no-color", action="store_true", help="plain ASCII output, no colour")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    show = sub.add_parser("show", help="draw a world file (YAML, Stanford Karel .w, Train Robots .txt)")
    show.add_argument("world", metavar="WORLD")
    show.add_argument("--json", action="store_true", help="print the state as JSON")
    # SUPPRESS: without it the subcommand's default False would undo `karel --no-color show`
    show.add_argument("--no-color", action="store_true", default=argparse.SUPPRESS,
                      help="plain ASCII, no colour")
    pa = sub.add_parser("parse", help="show how a sentence is understood: tokens, tree, predicates")
    pa.add_argument("sentence", metavar="SENTENCE")
    pa.add_argument("--json", action="store_true", help="print the result as data")
    pa.add_argument("--parser", choices=["nltk", "stanza"], default="nltk",
                    help="the parser: NLTK's chart over our grammar (default), or Stanza's dependency parse")

    run = sub.add_parser("run", help="run a file of instructions (one per line, expect: lines check)")
    run.add_argument("file", metavar="FILE")
    run.add_argument("--world", metavar="W", help="world file (default: the file's 'world:' line, else the demo)")
    run.add_argument("--final-json", metavar="OUT", help="write the final world state as JSON")
    run.add_argument("--jsonl", action="store_true", help="one JSON object per line of the file")
    run.add_argument("--dialogue", action="store_true",
                     help="replay a conversation: questions Karel asks are answered by the next line")

    ev = sub.add_parser("eval", help="execute a benchmark's commands and score them")
    ev.add_argument("benchmark", choices=["trainrobots"], help="which benchmark")
    ev.add_argument("dir", metavar="DIR", help="folder with commands.txt and configuration.txt")
    ev.add_argument("--predictions", metavar="OUT.jsonl", help="write each command's final board")
    ev.add_argument("--errors", metavar="ERRORS.txt", help="write each failure with its reading")
    ev.add_argument("--jobs", type=int, default=1, help="processes to use (default 1)")
    return p


def cmd_parse(args: argparse.Namespace) -> int:
    from karel_nlu.parse_view import show_parse

    return show_parse(args.sentence, as_json=args.json, parser=args.parser)


def cmd_run(args: argparse.Namespace) -> int:
    from karel_nlu.script import read_script, run

    _, named = read_script(args.file)
    world = _load(args.world or named)
    code, final = run(args.file, world, dialogue=args.dialogue, jsonl=args.jsonl)
    if args.final_json:
        from pathlib import Path

        try:
            Path(args.final_json).write_text(json.dumps(final.to_json(), indent=2) + "\n", encoding="utf-8")
        except OSError as exc:
            raise FileError(args.final_json, None, f"cannot write: {exc.strerror or exc}") from None
    return code


def cmd_eval(args: argparse.Namespace) -> int:
    from karel_nlu.evaluation import evaluate

    if args.jobs < 1:
        print("--jobs must be 1 or more", file=sys.stderr)
        return EXIT_FAIL
    _, text = evaluate(args.dir, args.predictions, args.errors, args.jobs)
    print(text)
    return EXIT_OK


def _load(path: str | None):
    from karel_nlu.paths import default_world
    from karel_nlu.world.formats import load_world

    return load_world(path or default_world())


def cmd_show(args: argparse.Namespace) -> int:
    world = _load(args.world)
    if args.json:
        print(json.dumps(world.to_json(), indent=2))
        return EXIT_OK
    from karel_nlu import render

    render.print_world(world, color=False if args.no_color else None)
    return EXIT_OK


def cmd_repl(args: argparse.Namespace) -> int:
    world = _load(args.world)
    from karel_nlu.repl import Repl

    return Repl(world, color=False if args.no_color else None).run()


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    handlers = {"show": cmd_show, "parse": cmd_parse, "run": cmd_run, "eval": cmd_eval, None: cmd_repl}
    try:
        return handlers[args.command](args)
    except FileError as exc:
        print(exc.message, file=sys.stderr)
        return EXIT_BAD_FILE
    except KarelError as exc:
        print(exc.message, file=sys.stderr)
        return EXIT_FAIL
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK
