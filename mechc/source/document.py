"""A parsed model file: plain data plus the position of every value and key."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Mapping

from yaml.nodes import Node, ScalarNode

from ..errors import SourceSpan
from .scalar_text import scalar_position

_LINE_BREAK = re.compile("\r\n|[\n\r\x85\u2028\u2029]")


def split_lines(text: str) -> tuple[str, ...]:
    """The lines of ``text`` as YAML counts them (so marks index into them)."""
    return tuple(_LINE_BREAK.split(text))


@dataclass(frozen=True)
class NodeLocation:
    """Where one value sits: 0-based (line, column) marks of the value and of its key."""

    start: tuple[int, int]
    end: tuple[int, int]
    style: str | None = None
    """Scalar style: ``None`` plain, ``'`` or ``"`` quoted, ``|`` literal, ``>`` folded."""
    is_scalar: bool = False
    key_start: tuple[int, int] | None = None
    key_end: tuple[int, int] | None = None

    @classmethod
    def of(cls, node: Node, key: ScalarNode | None) -> "NodeLocation":
        mark = lambda m: (m.line, m.column)  # noqa: E731
        return cls(
            start=mark(node.start_mark),
            end=mark(node.end_mark),
            style=node.style if isinstance(node, ScalarNode) else None,
            is_scalar=isinstance(node, ScalarNode),
            key_start=mark(key.start_mark) if key is not None else None,
            key_end=mark(key.end_mark) if key is not None else None,
        )


@dataclass(frozen=True)
class SourceDocument:
    """A model file as read: ``data`` is plain dicts, lists, str, int, float, bool and None."""

    file: str
    text: str
    data: dict[str, Any]
    locations: Mapping[tuple, NodeLocation] = field(repr=False, compare=False)
    lines: tuple[str, ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "locations", MappingProxyType(dict(self.locations)))
        object.__setattr__(self, "lines", split_lines(self.text))

    def has(self, loc: tuple) -> bool:
        """Whether a value exists at ``loc``."""
        return tuple(loc) in self.locations

    def deepest(self, loc: tuple) -> tuple:
        """The longest prefix of ``loc`` that exists in the file (at worst ``()``)."""
        loc = tuple(loc)
        for end in range(len(loc), 0, -1):
            if loc[:end] in self.locations:
                return loc[:end]
        return ()

    def span(self, loc: tuple) -> SourceSpan:
        """The value at ``loc``, or the deepest existing parent when ``loc`` is missing."""
        where = self.locations[self.deepest(loc)]
        return self._span(where.start, where.end)

    def key_span(self, loc: tuple) -> SourceSpan:
        """The mapping key at ``loc`` (the value's span for list items and the top level)."""
        where = self.locations[self.deepest(loc)]
        if where.key_start is None or where.key_end is None:
            return self._span(where.start, where.end)
        return self._span(where.key_start, where.key_end)

    def text_span(self, loc: tuple, offset: int, length: int = 1) -> SourceSpan:
        """``length`` characters starting ``offset`` characters into the scalar at ``loc``.

        Offsets count characters of the scalar's *value*; quotes, escapes, block
        scalar indicators (``|``, ``>``) and line folding are accounted for, so a
        caret lands under the right character even in a multi-line expression.
        """
        loc = tuple(loc)
        where = self.locations.get(loc)
        if where is None or not where.is_scalar:
            return self.span(loc)
        value = self._value_text(loc)
        line, column = scalar_position(self.lines, where, value, max(0, offset))
        return self._span((line, column), (line, column + max(1, length)))

    def line_text(self, line: int) -> str:
        """Source line ``line`` (1-based), without its line break."""
        return self.lines[line - 1] if 1 <= line <= len(self.lines) else ""

    def _value_text(self, loc: tuple) -> str:
        value: Any = self.data
        for key in loc:
            value = value[key]
        return value if isinstance(value, str) else self._raw(self.locations[loc])

    def _raw(self, where: NodeLocation) -> str:
        (line, start), (end_line, end) = where.start, where.end
        text = self.lines[line]
        return text[start:end] if end_line == line else text[start:]

    def _span(self, start: tuple[int, int], end: tuple[int, int]) -> SourceSpan:
        line, column = start
        if line >= len(self.lines):
            line, column = max(0, len(self.lines) - 1), 0
        text = self.lines[line]
        length = end[1] - column if end[0] == line else len(text.rstrip()) - column
        return SourceSpan(self.file, line + 1, column + 1, max(1, length), text)
