"""Stop conditions: expressions whose zero crossing ends a run (``simulate.stop_when``)."""

from __future__ import annotations

import re
from typing import Any

from ..errors import Diagnostic
from ..expr import Compare, Expression
from .expressions import ExpressionReader
from .names import NAME_PATTERN
from .valid_model import DIRECTIONS, StopCondition

_SIMPLE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*|[0-9.]+([eE][-+]?[0-9]+)?")
_CROSSING = {">": "rising", ">=": "rising", "<": "falling", "<=": "falling"}


def read_stop_conditions(reader: ExpressionReader, items: Any, visible: set[str]) -> list[StopCondition]:
    """The parsed stop conditions; names default to ``stop_1``, ``stop_2``, ..."""
    if not isinstance(items, list):
        return []
    conditions: list[StopCondition] = []
    seen: dict[str, int] = {}
    for index, item in enumerate(items):
        loc = ("simulate", "stop_when", index)
        name = f"stop_{index + 1}"
        direction = "any"
        value = item
        name_loc = loc
        if isinstance(item, dict):
            value = item.get("expression")
            if isinstance(item.get("name"), str):
                name = item["name"]
                name_loc = loc + ("name",)
                if not NAME_PATTERN.fullmatch(name):
                    reader.diagnostics.append(
                        Diagnostic(
                            f"`{name}` is not a valid stop condition name",
                            reader.source.span(name_loc),
                            "start with a letter, then letters, digits or `_`",
                        )
                    )
            direction = item.get("direction", "any")
            loc = loc + ("expression",)
        if name in seen:
            reader.diagnostics.append(
                Diagnostic(
                    f"two stop conditions are named `{name}` (the first is number {seen[name] + 1})",
                    reader.source.span(name_loc),
                    "give each stop condition its own `name`",
                )
            )
        seen.setdefault(name, index)
        expression = _read(reader, loc, value, visible)
        if expression is not None:
            conditions.append(StopCondition(name, expression, DIRECTIONS.get(str(direction), 0)))
    return conditions


def _read(reader: ExpressionReader, loc: tuple, value: Any, visible: set[str]) -> Expression | None:
    """The expression; a comparison is refused with the crossing that says the same."""
    expression = reader.read(loc, value, visible, allow_comparisons=True)
    if expression is None or not expression.is_condition:
        return expression
    root = expression.root
    hint = "a run stops where the expression crosses zero: write e.g. `x - 1` for `x > 1`"
    if isinstance(root, Compare) and root.op in _CROSSING:
        left = _text(expression, root.left)
        right = _text(expression, root.right)
        simple = _SIMPLE.fullmatch(right) is not None
        difference = left if right == "0" else f"{left} - {right}" if simple else f"{left} - ({right})"
        hint = f"write `{{expression: \"{difference}\", direction: {_CROSSING[root.op]}}}`"
    span = reader.source.text_span(loc, root.offset, root.length)
    reader.diagnostics.append(
        Diagnostic("a stop condition is an expression that crosses zero, not a comparison", span, hint)
    )
    return None


def _text(expression: Expression, node) -> str:
    return expression.text[node.offset : node.offset + node.length].strip()
