"""Shared CLI plumbing: the console, user errors printed once, stage timings."""

from __future__ import annotations

import sys
import time
from contextlib import contextmanager

import typer

from ..errors import MechcError

EXIT_INVALID_MODEL = 2
EXIT_RUN_FAILED = 1


def error_console():
    from rich.console import Console

    return Console(stderr=True, highlight=False, soft_wrap=True)


def console():
    from rich.console import Console

    return Console(highlight=False, soft_wrap=True)


def fail(error: MechcError) -> "typer.Exit":
    """Print a user error (no traceback) and return the exit to raise (code 2)."""
    formatted = error.format() if hasattr(error, "format") else str(error)
    print(formatted, file=sys.stderr)
    return typer.Exit(EXIT_INVALID_MODEL)


def print_warnings(warnings) -> None:
    """Warnings found while deriving, on stderr (they never change the exit code)."""
    for text in warnings:
        print(text, file=sys.stderr)


class _Stage:
    """What a running stage shows: ``update(text)`` changes its status line, ``summary`` its final line."""

    def __init__(self, description: str):
        self.summary = description
        self._progress = None
        self._task = None

    def update(self, text: str) -> None:
        if self._progress is not None:
            self._progress.update(self._task, description=text + "…")


class StageTimer:
    """Prints one line per pipeline stage with its wall time: ``✓ derive   0.12 s``.

    While a stage runs, a status line with a spinner and the elapsed time goes to stderr
    (only on a terminal), so that a long compilation never looks like a hang.
    """

    def __init__(self, out, *, quiet: bool = False):
        self.out = out
        self.quiet = quiet
        self.timings: dict[str, float] = {}

    @contextmanager
    def stage(self, name: str, description: str):
        started = time.perf_counter()
        handle = _Stage(description)
        status = None if self.quiet else error_console()
        if status is None or not status.is_terminal:
            yield handle
        else:
            with _status_line(status) as progress:
                handle._progress, handle._task = progress, progress.add_task(f"{description}…")
                yield handle
        elapsed = time.perf_counter() - started
        self.timings[name] = elapsed
        if not self.quiet:
            self.out.print(f"[green]✓[/green] {name:<9} {elapsed:8.3f} s  {handle.summary}")


def _status_line(console):
    from rich.progress import Progress, ProgressColumn, SpinnerColumn, TextColumn
    from rich.text import Text

    class Seconds(ProgressColumn):
        def render(self, task) -> Text:
            return Text(f"{task.elapsed or 0.0:5.1f} s")

    return Progress(SpinnerColumn(), Seconds(), TextColumn("{task.description}"), console=console, transient=True)
