"""Errors that reach a person: each one carries a message meant to be read.

Anything a user can cause (a bad file, an unknown word, an impossible action)
is raised as a subclass of `KarelError`; the command line prints its message
and never a traceback.
"""

from __future__ import annotations


class KarelError(Exception):
    """An error with a message written for the person at the terminal."""

    kind = "error"

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


class FileError(KarelError):
    """A problem in a world or knowledge file, located as FILE:LINE."""

    kind = "file"

    def __init__(self, path: str, line: int | None, problem: str):
        self.path = str(path)
        self.line = line
        self.problem = problem
        where = f"{self.path}:{line}" if line else self.path
        super().__init__(f"{where}: {problem}")
