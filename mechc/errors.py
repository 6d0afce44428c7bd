"""Errors that mechc reports to its users.

Every error mechc raises on purpose derives from :class:`MechcError`.  Errors that
point into a model file carry :class:`Diagnostic` objects, each with a
:class:`SourceSpan`, and format as ``file:line:col: message`` followed by the
offending line, a caret under the offending text and, where there is an obvious
fix, a hint.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Severity = Literal["error", "warning"]


class MechcError(Exception):
    """Root of every error mechc raises on purpose (never shown with a traceback)."""


@dataclass(frozen=True)
class SourceSpan:
    """A place in a model file: 1-based line and column, and how many characters."""

    file: str
    line: int
    column: int
    length: int = 1
    line_text: str = ""

    def shifted(self, offset: int, length: int | None = None) -> "SourceSpan":
        """The span ``offset`` characters further along the same line."""
        return SourceSpan(
            self.file,
            self.line,
            self.column + offset,
            self.length if length is None else max(1, length),
            self.line_text,
        )


@dataclass(frozen=True)
class Diagnostic:
    """One message about a model: what is wrong, where, and the fix if obvious."""

    message: str
    span: SourceSpan | None = None
    hint: str | None = None
    severity: Severity = "error"

    def format(self) -> str:
        where = f"{self.span.file}:{self.span.line}:{self.span.column}: " if self.span else ""
        lines = [f"{where}{self.severity}: {self.message}"]
        if self.span and self.span.line_text:
            text = self.span.line_text.rstrip("\n")
            lines.append(f"    {text}")
            start = max(0, self.span.column - 1)
            width = max(1, min(self.span.length, max(1, len(text) - start)))
            lines.append("    " + " " * start + "^" * width)
        if self.hint:
            lines.append(f"  hint: {self.hint}")
        return "\n".join(lines)


class ModelError(MechcError, ValueError):
    """A model file is invalid; holds every diagnostic found, not only the first."""

    def __init__(self, diagnostics: list[Diagnostic] | Diagnostic | str):
        if isinstance(diagnostics, str):
            diagnostics = [Diagnostic(diagnostics)]
        elif isinstance(diagnostics, Diagnostic):
            diagnostics = [diagnostics]
        self.diagnostics: list[Diagnostic] = list(diagnostics)
        super().__init__(self.format())

    def format(self) -> str:
        return "\n".join(d.format() for d in self.diagnostics)

    def with_stage(self, stage: str) -> "ModelError":
        """The same error with each message prefixed by the stage that found it."""
        return ModelError(
            [
                Diagnostic(f"while {stage}: {d.message}", d.span, d.hint, d.severity)
                for d in self.diagnostics
            ]
        )


class SimulationError(MechcError, RuntimeError):
    """A simulation could not be started (bad override, bad settings)."""


class OutputError(MechcError, OSError):
    """An output file could not be written."""
