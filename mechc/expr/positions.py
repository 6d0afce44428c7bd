"""Character offsets in an expression from the positions that ``ast`` reports.

``ast`` gives 1-based line numbers and 0-based columns counted in UTF-8
bytes; ``SyntaxError`` gives 1-based columns counted in characters.  Error
messages need 0-based character offsets into the user's text, which may span
several lines (YAML block scalars) and contain non-ASCII characters.
"""

from __future__ import annotations

import ast
import re
from bisect import bisect_left
from itertools import accumulate

# CPython's tokenizer ends a line at "\r\n", "\r" or "\n" (universal newlines).
_NEWLINE = re.compile(r"\r\n|\r|\n")


def _utf8_width(character: str) -> int:
    code = ord(character)
    return 1 if code < 0x80 else 2 if code < 0x800 else 3 if code < 0x10000 else 4


class SourcePositions:
    """Maps positions in ``source`` to offsets in the user's text.

    ``source`` is what was handed to ``ast.parse``: the user's text with
    ``prefix`` characters put in front (the parser wraps the text in brackets).
    """

    def __init__(self, source: str, *, prefix: int, text_length: int):
        self._source = source
        self._prefix = prefix
        self._text_length = text_length
        self._line_starts = [0] + [match.end() for match in _NEWLINE.finditer(source)]
        self._byte_starts: dict[int, list[int] | None] = {}
        self._ascii = source.isascii()

    def _offset(self, line: int, column: int) -> int:
        line = min(max(line, 1), len(self._line_starts))
        offset = self._line_starts[line - 1] + column - self._prefix
        return min(max(offset, 0), self._text_length)

    def _column_from_bytes(self, line: int, byte_column: int) -> int:
        if self._ascii:
            return byte_column
        line = min(max(line, 1), len(self._line_starts))
        if line not in self._byte_starts:
            start = self._line_starts[line - 1]
            end = self._line_starts[line] if line < len(self._line_starts) else len(self._source)
            text = self._source[start:end]
            self._byte_starts[line] = (
                None if text.isascii() else [0, *accumulate(map(_utf8_width, text))]
            )
        starts = self._byte_starts[line]
        return byte_column if starts is None else bisect_left(starts, byte_column)

    def node_offset(self, line: int, byte_column: int) -> int:
        """The text offset of an ``ast`` position (1-based line, UTF-8 byte column)."""
        return self._offset(line, self._column_from_bytes(line, byte_column))

    def node_span(self, node: ast.AST) -> tuple[int, int]:
        """``(offset, length)`` of an ``ast`` node, in characters of the user's text."""
        start = self.node_offset(node.lineno, node.col_offset)
        end_line = getattr(node, "end_lineno", None) or node.lineno
        end_column = getattr(node, "end_col_offset", None)
        end = start + 1 if end_column is None else self.node_offset(end_line, end_column)
        return start, max(end - start, 1)

    def syntax_error_span(self, error: SyntaxError) -> tuple[int, int]:
        """``(offset, length)`` of a ``SyntaxError`` (1-based character columns)."""
        if error.lineno is None or error.offset is None:
            return 0, 1
        start = self._offset(error.lineno, max(error.offset - 1, 0))
        end = start + 1
        if error.end_lineno is not None and error.end_offset is not None:
            end = self._offset(error.end_lineno, max(error.end_offset - 1, 0))
        return start, max(end - start, 1)
