"""Parse expression text into an :class:`Expression`, refusing everything unsafe.

The text is scanned for brackets and strings (``scan.py``), parsed by
``ast.parse(..., mode="eval")`` (which only parses, never runs anything) and
walked against a whitelist (``builder.py``).  No user text ever reaches
``eval``, ``exec``, ``compile`` or ``sympify``.  This module imports neither
sympy nor symengine, so that ``mechc validate`` stays fast.
"""

from __future__ import annotations

import ast
import math
import warnings
from typing import Collection

from .builder import TreeBuilder
from .errors import ExpressionError
from .limits import MAX_TEXT_LENGTH
from .positions import SourcePositions
from .scan import scan_text
from .tree import Expression

# The text goes between brackets so that it may span several lines (YAML
# block scalars) and start with spaces; the scan has checked that the text's
# own brackets balance, so the wrapping cannot pair with them.
_OPEN, _CLOSE = "(", "\n)"


def parse_expression(
    text: str | int | float,
    *,
    names: Collection[str],
    allow_comparisons: bool = False,
) -> Expression:
    """Parse ``text`` using the declared ``names`` (plus ``t``, ``pi``, ``e``).

    A YAML number (``int`` or ``float``) is read from its ``repr``, exactly.
    With ``allow_comparisons`` the whole expression may be a condition
    (``x > 0 and v < 0``); otherwise conditions appear only as the first
    argument of ``where(condition, a, b)``.  Raises :class:`ExpressionError`
    with the character offset and length of the offending text.
    """
    text = _as_text(text)
    if len(text) > MAX_TEXT_LENGTH:
        raise ExpressionError(
            f"the expression is {len(text)} characters long; the limit is {MAX_TEXT_LENGTH}",
            0,
            len(text),
            "split it into named definitions",
        )
    if not text.strip():
        raise ExpressionError("the expression is empty", 0, len(text))
    scan_text(text)
    source = _OPEN + text + _CLOSE
    positions = SourcePositions(source, prefix=len(_OPEN), text_length=len(text))
    body = _parse(source, positions, len(text))
    declared = names if isinstance(names, (set, frozenset, dict)) else frozenset(names)  # not copied per call
    builder = TreeBuilder(text, positions, declared=declared, allow_comparisons=allow_comparisons)
    root = builder.build(body)
    return Expression(text, root, frozenset(builder.used))


def _as_text(text: object) -> str:
    if isinstance(text, str):
        return text
    if isinstance(text, bool) or not isinstance(text, (int, float)):
        got = "nothing" if text is None else type(text).__name__
        raise ExpressionError(f"expected an expression (text or a number), got {got}", 0, 0)
    if isinstance(text, float) and not math.isfinite(text):
        raise ExpressionError(f"the number `{text!r}` is not finite", 0, 0)
    try:
        return repr(text)
    except ValueError:  # an int beyond sys.get_int_max_str_digits()
        raise ExpressionError("the number is too large", 0, 0) from None


def _parse(source: str, positions: SourcePositions, text_length: int) -> ast.expr:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # SyntaxWarnings are about Python code, not ours
            return ast.parse(source, mode="eval").body
    except SyntaxError as error:
        offset, length = positions.syntax_error_span(error)
        raise _syntax_error(error.msg, offset, length, text_length) from None
    except (RecursionError, MemoryError):
        raise ExpressionError(
            "the expression is too deeply nested or too long to parse",
            0,
            text_length,
            "split it into named definitions",
        ) from None
    except (ValueError, OverflowError) as error:
        raise ExpressionError(f"the expression cannot be read: {error}", 0, text_length) from None


def _syntax_error(message: str, offset: int, length: int, text_length: int) -> ExpressionError:
    if offset >= text_length:
        return ExpressionError(
            "the expression ends too early", text_length, 1, "complete the last operation"
        )
    for python_says, ours, hint in _SYNTAX_ERRORS:
        if python_says in message:
            return ExpressionError(ours, offset, length, hint)
    message = message[:1].lower() + message[1:]
    return ExpressionError(f"syntax error: {message}", offset, length)


# CPython messages that talk about Python (commas, walrus), in our words.
_SYNTAX_ERRORS = (
    ("forgot a comma", "two values side by side without an operator", "write `*` to multiply, e.g. `2*x`"),
    ("invalid decimal literal", "a number runs into a name", "write `*` to multiply, e.g. `2*x`"),
    (
        "Maybe you meant '=='",
        "`=` (assignment) is not allowed in an expression",
        "to compare, write `==` inside `where(...)`",
    ),
)
