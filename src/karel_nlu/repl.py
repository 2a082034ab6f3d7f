"""The interactive REPL: "What should Karel do?".

Each line goes through Session.handle; the trace (the paper's Figure 4)
and the world are printed after it. Lines starting with ':' are commands.
History is kept across runs with readline; Ctrl-C abandons the line,
Ctrl-D leaves."""

from __future__ import annotations

import sys
from pathlib import Path

from karel_nlu.errors import KarelError
from karel_nlu.paths import user_dir
from karel_nlu.session import Response, Session
from karel_nlu.world.model import World

PROMPT = "What should Karel do? "

HELP = """Type an instruction in English, for example:
  put the diamond on the blue tower
  put two diamonds next to the table, then collect all the diamonds
  pick up the red block and drop it in the corner nearest to you
Commands:
  :help             this text
  :world            draw the world again
  :undo / :redo     take back the last instruction / do it again
  :reset            back to the world as it was loaded
  :load FILE        load another world (.yaml, .w, .txt)
  :save FILE        save the world (.yaml, .w or .txt by the name)
  :explain on|off   show or hide how each instruction was understood
  :quit             leave (Ctrl-D does too)"""


class Repl:
    def __init__(self, world: World, color: bool | None = None, out=None):
        self.session = Session(world, ask=True)
        self.explain = True
        self.color = color
        self.out = out or sys.stdout
        self._console = None

    # ----- output ---------------------------------------------------------------
    @property
    def console(self):
        if self._console is None:
            from rich.console import Console

            plain = self.color is False
            self._console = Console(file=self.out, no_color=plain, highlight=False,
                                    force_terminal=None if not plain else False)
        return self._console

    def say(self, text: str, style: str | None = None) -> None:
        if self.color is False:
            print(text, file=self.out)
        else:
            from rich.text import Text

            self.console.print(Text(text, style=style or ""))

    def show_world(self) -> None:
        from karel_nlu import render

        if self.color is False:
            print(render.render_text(self.session.world, color=False), file=self.out)
        else:
            render.print_world(self.session.world, color=self.color, console=self.console)

    def show_response(self, r: Response) -> None:
        if self.explain and r.outcome is not None:
            for ev in r.outcome.trace:
                self.say("  " + ev.message, "dim")
        style = {"done": "bold green", "answer": "bold cyan", "clarify": "bold yellow",
                 "error": "bold red"}.get(r.status)
        self.say(r.message, style)
        if r.world_changed:
            self.show_world()

    # ----- commands -----------------------------------------------------------------
    def command(self, line: str) -> bool:
        """Run a ':' command; False means leave."""
        name, _, arg = line[1:].strip().partition(" ")
        arg = arg.strip()
        s = self.session
        if name in ("q", "quit", "exit"):
            return False
        if name in ("h", "help", "?"):
            self.say(HELP)
        elif name == "world":
            self.show_world()
        elif name == "undo":
            self.say(s.undo())
            self.show_world()
        elif name == "redo":
            self.say(s.redo())
            self.show_world()
        elif name == "reset":
            s.reset()
            self.say("The world is as it was loaded.")
            self.show_world()
        elif name == "load":
            self._load(arg)
        elif name == "save":
            self._save(arg)
        elif name == "explain":
            if arg not in ("on", "off"):
                self.say("Say ':explain on' or ':explain off'.", "yellow")
            else:
                self.explain = arg == "on"
                self.say(f"Explanations are {arg}.")
        else:
            self.say(f"I don't know the command ':{name}'. Type :help for the list.", "yellow")
        return True

    def _load(self, arg: str) -> None:
        from karel_nlu.world.formats import load_world

        if not arg:
            self.say("Say which file: :load worlds/room.yaml", "yellow")
            return
        try:
            world = load_world(arg)
        except KarelError as exc:
            self.say(exc.message, "bold red")
            return
        self.session.reset(world)
        self.say(f"Loaded {world.name}.")
        self.show_world()

    def _save(self, arg: str) -> None:
        from karel_nlu.world.formats import save_world

        if not arg:
            self.say("Say which file: :save my_world.yaml", "yellow")
            return
        try:
            save_world(self.session.world, arg)
        except KarelError as exc:
            self.say(exc.message, "bold red")
            return
        self.say(f"Saved the world to {arg}.")

    # ----- the loop ---------------------------------------------------------------
    def run(self) -> int:
        _readline()
        self.say(f"Karel is ready in {self.session.world.name}. Type :help for help, :quit to leave.", "bold")
        self.show_world()
        while True:
            try:
                line = input(PROMPT)
            except KeyboardInterrupt:
                print(file=self.out)
                continue
            except EOFError:
                print(file=self.out)
                break
            line = line.strip()
            if not line:
                continue
            if line.startswith(":"):
                if not self.command(line):
                    break
                continue
            try:
                self.show_response(self.session.handle(line))
            except KeyboardInterrupt:
                self.say("Stopped; the world is unchanged.", "yellow")
        _save_history()
        return 0


_HISTORY: Path | None = None


def _readline() -> None:
    """Line editing and a history kept across runs, where readline exists."""
    global _HISTORY
    try:
        import readline
    except ImportError:  # pragma: no cover - Windows without pyreadline
        return
    d = user_dir()
    try:
        d.mkdir(parents=True, exist_ok=True)
        _HISTORY = d / "history"
        if _HISTORY.exists():
            readline.read_history_file(str(_HISTORY))
        readline.set_history_length(1000)
    except OSError:
        _HISTORY = None


def _save_history() -> None:
    if _HISTORY is None:
        return
    try:
        import readline

        readline.write_history_file(str(_HISTORY))
    except (ImportError, OSError):
        pass
