"""The progress of a sweep's runs on stderr: a bar, runs done of the total, runs per second, time left.

Silent with ``--quiet``; rich draws nothing when stderr is not a terminal, and the bar is
transient (it leaves no line behind when the sweep ends).
"""

from __future__ import annotations


class RunProgress:
    """A rich progress bar on stderr with runs/s and the time left (silent with --quiet or off a terminal)."""

    def __init__(self, out_console, total: int, quiet: bool):
        self.total = total
        self.bar = None
        if not quiet:
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

            from ._report import error_console

            self.bar = Progress(TextColumn("runs"), BarColumn(), MofNCompleteColumn(),
                                TextColumn("{task.fields[rate]} runs/s"),
                                TimeRemainingColumn(), console=error_console(), transient=True)  # fmt: skip
            self.task = self.bar.add_task("runs", total=total, rate="-")

    def __enter__(self):
        if self.bar is not None:
            self.bar.start()
        return self

    def __exit__(self, *exc) -> None:
        if self.bar is not None:
            self.bar.stop()

    def update(self, done: int, total: int) -> None:
        if self.bar is not None:
            speed = self.bar.tasks[0].speed
            self.bar.update(self.task, completed=done, rate=f"{speed:,.0f}" if speed else "-")
