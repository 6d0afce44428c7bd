"""Parse a model's expressions, turning every refusal into a located diagnostic."""

from __future__ import annotations

import math
from typing import Any, Callable, Collection, Iterable

from ..errors import Diagnostic, SourceSpan
from ..expr import Expression, ExpressionError, Name, parse_expression, walk
from ..source import SourceDocument


def is_expression_value(value: Any) -> bool:
    """Whether ``value`` has the type of an expression (anything else is pydantic's to report)."""
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        return False
    return not (isinstance(value, float) and not math.isfinite(value))


class ExpressionReader:
    """Parses expressions at loc paths of ``source``; diagnostics go to ``diagnostics``."""

    def __init__(self, source: SourceDocument, diagnostics: list[Diagnostic]):
        self.source = source
        self.diagnostics = diagnostics
        # Called with (loc, expression) for each expression read (see expression_checks.py).
        self.after_read: Callable[[tuple, Expression], None] | None = None

    def read(
        self, loc: tuple, value: Any, names: Collection[str], *, allow_comparisons: bool = False,
        unknown_hint: Callable[[str], str] | None = None,
    ) -> Expression | None:
        """The parsed expression at ``loc``, or ``None`` (and a diagnostic) if it is refused.

        ``unknown_hint(name)`` adds to the hint of an unknown name (e.g. the columns there are).
        """
        if not is_expression_value(value):
            return None
        try:
            expression = parse_expression(value, names=names, allow_comparisons=allow_comparisons)
        except ExpressionError as error:
            span = self.source.text_span(loc, error.offset, error.length)
            hint = error.hint
            if error.name is not None and unknown_hint is not None:
                hint = " ".join(filter(None, [hint, unknown_hint(error.name)]))
            self.diagnostics.append(Diagnostic(error.message, span, hint))
            return None
        if self.after_read is not None:
            self.after_read(loc, expression)
        return expression

    def name_span(self, loc: tuple, expression: Expression, name: str) -> SourceSpan:
        """Where ``name`` is first used in the expression at ``loc``."""
        for node in walk(expression.root):
            if isinstance(node, Name) and node.id == name:
                return self.source.text_span(loc, node.offset, node.length)
        return self.source.span(loc)

    def refuse_names(
        self, loc: tuple, expression: Expression, names: Iterable[str], message: str, hint: str | None = None
    ) -> bool:
        """Report each of ``names`` used in ``expression``; ``message`` has a ``{name}`` field.

        Returns whether any was reported.
        """
        wanted = set(names) & expression.names
        nodes = walk(expression.root)
        used = list(dict.fromkeys(node.id for node in nodes if isinstance(node, Name) and node.id in wanted))
        for name in used:
            self.diagnostics.append(
                Diagnostic(
                    message.format(name=name),
                    self.name_span(loc, expression, name),
                    hint.format(name=name) if hint else None,
                )
            )
        return bool(used)
