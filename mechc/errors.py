"""Errors that mechc reports to its users.

Every error mechc raises on purpose derives from :class:`MechcError`.  Errors that
point into a model file carry :class:`Diagnostic` objects, each with a
:class:`SourceSpan`, and format as ``file:line:col: message`` followed by the
offending line, a caret under the offending text and, where there is an obvious
fix, a hint.
"""

from __future__ import annotations

import unicodedata
from dataclasses import dataclass
from typing import Literal

Severity = Literal["error", "warning"]

EXCERPT_WIDTH = 200
"""Most characters of a source line a message shows, around the column it is about."""
MESSAGE_LENGTH = 2000
"""Most characters of a message or hint (they quote names and values from the file)."""
_ESCAPED = {"\t": "\\t", "\n": "\\n", "\r": "\\r"}
_UNPRINTABLE = frozenset({"Cc", "Cf", "Cs", "Co", "Cn", "Zl", "Zp"})


def printable(character: str) -> str:
    """``character`` as a terminal shows it safely: control, format (bidi) and unassigned characters escaped."""
    if character in _ESCAPED:
        return _ESCAPED[character]
    if character.isprintable() and unicodedata.category(character) not in _UNPRINTABLE:
        return character
    code = ord(character)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def escaped(text: str, limit: int = MESSAGE_LENGTH) -> str:
    """``text`` with every unprintable character escaped, cut to ``limit`` characters (then ``…``)."""
    shown = "".join(printable(c) for c in text[: limit + 1])
    return shown if len(shown) <= limit else shown[: limit - 1] + "…"


def excerpt(line: str, column: int, length: int = 1, width: int = EXCERPT_WIDTH) -> tuple[str, int, int]:
    """The part of ``line`` a message shows, escaped: (text, caret start, caret width), 0-based.

    At most ``width`` escaped characters around ``column`` (1-based; a quarter of them
    before it) are shown, with ``…`` where the line is cut, so that a line of a huge or
    hostile file (a minified blob, a link to ``/proc/self/environ``) is never echoed whole
    and never drives the terminal.
    """
    start = min(max(0, column - 1), len(line))
    offset = max(0, start - width)
    pieces = [printable(c) for c in line[offset : start + width]]  # bounds the work on a huge line
    caret_at = start - offset
    first = last = caret_at
    shown = 0
    while first > 0 and shown + len(pieces[first - 1]) <= width // 4:
        first -= 1
        shown += len(pieces[first])
    while last < len(pieces) and shown + len(pieces[last]) <= width:
        shown += len(pieces[last])
        last += 1
    while first > 0 and shown + len(pieces[first - 1]) <= width:
        first -= 1
        shown += len(pieces[first])
    caret_start = sum(len(p) for p in pieces[first:caret_at])
    caret = sum(len(p) for p in pieces[caret_at : min(last, caret_at + max(1, length))])
    text = "".join(pieces[first:last])
    if offset + first > 0:
        text, caret_start = "…" + text, caret_start + 1
    if offset + last < len(line):
        text += "…"
    return text, caret_start, max(1, caret)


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
        """``file:line:col: error: message``, the line with a caret, the hint; escaped and bounded.

        The source line is cut to :data:`EXCERPT_WIDTH` characters around the column and
        every control character is escaped, in the line, the message, the hint and the
        file name, whatever the file holds.
        """
        where = f"{escaped(self.span.file)}:{self.span.line}:{self.span.column}: " if self.span else ""
        lines = [f"{where}{self.severity}: {escaped(self.message)}"]
        if self.span and self.span.line_text:
            text, start, width = excerpt(self.span.line_text.rstrip("\n"), self.span.column, self.span.length)
            lines.append(f"    {text}")
            lines.append("    " + " " * start + "^" * width)
        if self.hint:
            lines.append(f"  hint: {escaped(self.hint)}")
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
