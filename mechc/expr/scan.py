"""A scan of the raw text that runs before ``ast.parse`` and bounds what it sees.

CPython's parser recurses once per bracket; a text of ten thousand ``(`` must
be refused before it reaches the parser, not by the C stack.  The scan also
checks that brackets match (so that the parser may wrap the text in a further
pair of brackets without changing its meaning) and refuses strings outright,
because a string can only be the start of an attack or of a mistake.
"""

from __future__ import annotations

import re

from .errors import ExpressionError
from .limits import MAX_DEPTH

_OPENING = {"(": ")", "[": "]", "{": "}"}
_CLOSING = {")": "(", "]": "[", "}": "{"}
_INTERESTING = re.compile(r"[()\[\]{}#'\"\x00\ud800-\udfff]")
_LINE_END = re.compile(r"[\r\n]")
_STRING_PREFIX = re.compile(r"(?<![A-Za-z0-9_])(?:[rRuUbBfF]|[rR][bBfF]|[bBfF][rR])$")


def scan_text(text: str) -> None:
    """Refuse unbalanced or too deeply nested brackets, strings and invalid characters."""
    open_brackets: list[tuple[str, int]] = []
    position = 0
    while (match := _INTERESTING.search(text, position)) is not None:
        character, offset = match.group(), match.start()
        position = offset + 1
        if character == "#":
            line_end = _LINE_END.search(text, position)
            position = len(text) if line_end is None else line_end.start()
        elif character in "'\"":
            _refuse_string(text, offset)
        elif character == "\x00":
            raise ExpressionError("the expression contains a NUL character", offset)
        elif character in _OPENING:
            open_brackets.append((character, offset))
            if len(open_brackets) > MAX_DEPTH:
                raise ExpressionError(
                    f"brackets are nested more than {MAX_DEPTH} deep",
                    offset,
                    hint="split the expression into named definitions",
                )
        elif character in _CLOSING:
            if not open_brackets:
                raise ExpressionError(f"unmatched `{character}`", offset, hint="remove it")
            opening, opened_at = open_brackets.pop()
            if _OPENING[opening] != character:
                raise ExpressionError(
                    f"`{character}` does not match the `{opening}` at offset {opened_at}",
                    offset,
                    hint=f"close it with `{_OPENING[opening]}`",
                )
        else:
            raise ExpressionError("the expression contains an unpaired surrogate character", offset)
    if open_brackets:
        opening, opened_at = open_brackets[-1]
        raise ExpressionError(
            f"`{opening}` is never closed", opened_at, hint=f"add `{_OPENING[opening]}`"
        )


def _refuse_string(text: str, quote_at: int) -> None:
    prefix = _STRING_PREFIX.search(text, 0, quote_at)
    start = quote_at if prefix is None else prefix.start()
    closing = text.find(text[quote_at], quote_at + 1)
    end = len(text) if closing < 0 else closing + 1
    kind = "f-strings" if prefix is not None and "f" in prefix.group().lower() else "strings"
    raise ExpressionError(
        f"{kind} are not allowed in expressions",
        start,
        end - start,
        hint="an expression is arithmetic on numbers and declared names",
    )
