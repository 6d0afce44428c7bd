"""The error raised for an expression that mechc refuses to read."""

from __future__ import annotations

from ..errors import MechcError


class ExpressionError(MechcError, ValueError):
    """An expression is invalid or not allowed; points at characters of its text.

    ``offset`` and ``length`` count characters (not bytes) from the start of
    the expression text, so that the schema stage can place a caret under the
    offending text in the model file (``SourceDocument.text_span``).
    """

    def __init__(self, message: str, offset: int = 0, length: int = 1, hint: str | None = None, *,
                 name: str | None = None):  # fmt: skip
        self.message = message
        self.name = name  # the unknown name, when that is what is wrong
        self.offset = max(0, offset)
        self.length = max(0, length)
        self.hint = hint
        super().__init__(message if hint is None else f"{message} (hint: {hint})")

    def __repr__(self) -> str:
        return (
            f"ExpressionError({self.message!r}, offset={self.offset}, "
            f"length={self.length}, hint={self.hint!r})"
        )
