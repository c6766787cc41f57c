"""The exceptions of featherfold: the command line's errors, with its messages.

Each carries the message `featherfold` prints on stderr (without its ``featherfold:`` prefix); an
:class:`InputError` also lists its problems as :class:`Issue` tuples (file, line, key path, expected, found).
"""

from __future__ import annotations

from typing import List, NamedTuple, Sequence

__all__ = ["Error", "InputError", "Issue", "ModelError", "OptionError", "OutputError", "SolverError", "InternalError"]


class Issue(NamedTuple):
    """One problem of an input: where it is and what was expected there."""

    file: str
    line: int  #: 1-based; 0 when unknown
    key_path: str
    expected: str
    found: str

    def __str__(self) -> str:
        where = self.file or "<input>"
        if self.line > 0:
            where += f":{self.line}"
        return f"{where}: {self.key_path or '(top level)'}: expected {self.expected}, found {self.found}"


class Error(Exception):
    """Base of every featherfold error."""


class InputError(Error, ValueError):
    """A case, aircraft, study or override has problems (CLI exit code 2); ``issues`` lists every one."""

    def __init__(self, message: str, issues: Sequence[Sequence[object]] = ()) -> None:
        super().__init__(message)
        self.issues: List[Issue] = [Issue(str(i[0]), int(i[1]), str(i[2]), str(i[3]), str(i[4])) for i in issues]  # type: ignore[call-overload]


class ModelError(Error, ValueError):
    """The model built from valid input is not valid (CLI: "the model is not valid", exit code 2)."""


class OptionError(Error, ValueError):
    """An unknown command or a command option the command line would refuse (CLI exit code 2)."""


class SolverError(Error, RuntimeError):
    """A numerical solution failed (CLI exit code 3)."""


class OutputError(Error, OSError):
    """The results could not be written (CLI exit code 6); the message names the file."""


class InternalError(Error, RuntimeError):
    """An internal invariant failed: a bug in featherfold, not in the input."""
