"""Where character ``k`` of a scalar's value sits in the file.

A scalar's value differs from its source text: quotes and escapes are removed,
a block scalar (``|``, ``>``) starts on the line after its indicator with the
indentation stripped, and plain and folded scalars join lines with spaces.  The
source lines of the scalar are cut into fragments (one per line, unescaped) and
each fragment is found in the value in order; an offset then maps to the
fragment that holds it.
"""

from __future__ import annotations

from bisect import bisect_right
from typing import TYPE_CHECKING

from yaml.scanner import Scanner

if TYPE_CHECKING:
    from .document import NodeLocation

_HEX_ESCAPE_WIDTH = {"x": 4, "u": 6, "U": 10}


def scalar_position(lines: tuple[str, ...], where: "NodeLocation", value: str, offset: int) -> tuple[int, int]:
    """0-based (line, column) in the file of character ``offset`` of the scalar ``value``."""
    anchors = []  # (index in value, line, column of fragment, raw positions of its characters)
    cursor = 0
    for line, column, raw in _fragments(lines, where):
        text, positions = _unescape(raw, where.style)
        if not text:
            continue
        found = value.find(text, cursor)
        if found < 0:
            found = cursor
        anchors.append((found, line, column, positions))
        cursor = found + len(text)
    if not anchors:
        return where.start
    index = max(0, bisect_right([anchor[0] for anchor in anchors], offset) - 1)
    found, line, column, positions = anchors[index]
    inside = offset - found
    if inside < len(positions):
        return line, column + positions[inside]
    return line, column + positions[-1] + 1 + (inside - len(positions))


def _fragments(lines: tuple[str, ...], where: "NodeLocation") -> list[tuple[int, int, str]]:
    """(line, column, raw text) of each source line's part of the scalar."""
    (first, start), (last, end) = where.start, where.end
    last = min(last, len(lines) - 1)
    if where.style in ("|", ">"):
        return _block_fragments(lines, first, last)
    quote = 1 if where.style in ("'", '"') else 0
    fragments = []
    for number in range(first, last + 1):
        line = lines[number]
        begin = start + quote if number == first else len(line) - len(line.lstrip(" \t"))
        stop = end - quote if number == last else len(line.rstrip(" \t"))
        fragments.append((number, begin, line[begin:stop]))
    return fragments


def _block_fragments(lines: tuple[str, ...], header: int, last: int) -> list[tuple[int, int, str]]:
    """Content lines of a block scalar: after the indicator line, at the first line's indent."""
    fragments = []
    indent = None
    for number in range(header + 1, last + 1):
        line = lines[number]
        if not line.strip():
            continue
        current = len(line) - len(line.lstrip(" "))
        if indent is None:
            indent = current
        if current < indent:
            break
        fragments.append((number, indent, line[indent:]))
    return fragments


def _unescape(raw: str, style: str | None) -> tuple[str, list[int]]:
    """The value text of one quoted fragment and, per character, its index in ``raw``."""
    if style not in ("'", '"'):
        return raw, list(range(len(raw)))
    text: list[str] = []
    positions: list[int] = []
    index = 0
    while index < len(raw):
        character = raw[index]
        width = 1
        if style == "'" and raw.startswith("''", index):
            width = 2
        elif style == '"' and character == "\\" and index + 1 < len(raw):
            code = raw[index + 1]
            width = _HEX_ESCAPE_WIDTH.get(code, 2)
            digits = raw[index + 2 : index + width]
            try:
                character = chr(int(digits, 16)) if code in _HEX_ESCAPE_WIDTH else Scanner.ESCAPE_REPLACEMENTS[code]
            except (KeyError, ValueError):
                character = code
        text.append(character)
        positions.append(index)
        index += width
    return "".join(text), positions
