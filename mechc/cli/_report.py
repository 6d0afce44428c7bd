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


class StageTimer:
    """Prints one line per pipeline stage with its wall time: ``✓ derive   0.12 s``."""

    def __init__(self, out, *, quiet: bool = False):
        self.out = out
        self.quiet = quiet
        self.timings: dict[str, float] = {}

    @contextmanager
    def stage(self, name: str, description: str):
        started = time.perf_counter()
        if self.quiet:
            yield
        else:
            with self.out.status(f"{description}…", spinner="dots"):
                yield
        elapsed = time.perf_counter() - started
        self.timings[name] = elapsed
        if not self.quiet:
            self.out.print(f"[green]✓[/green] {name:<9} {elapsed:8.3f} s  {description}")
