"""Read summaries from a model file, with a located error for everything unknown.

A summary in YAML (``checks:`` items and ``sweep.summaries`` items share this form)::

    - name: energy_drift          # letters, digits, `_`
      quantity: E                 # a column, or an expression of columns, t and parameters
      reduction: drift            # a name, {at: <time>}, {time_of: <stop condition>}, or none

Names are checked against the run's columns, the parameters and the stop conditions
given in :class:`SummaryContext`, with *did you mean* hints.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Collection

from ..errors import Diagnostic
from ..expr.refusals import did_you_mean
from ..schema.expressions import ExpressionReader
from ..schema.names import NAME_PATTERN
from .columns import columns_hint
from .reductions import REDUCTIONS, reduction_forms
from .summary import Quantity, Summary

SUMMARY_KEYS = ("name", "quantity", "reduction")


@dataclass(frozen=True)
class SummaryContext:
    """What a summary may name: the run's columns, the model's parameters and stop conditions."""

    columns: Collection[str]
    parameters: Collection[str]
    stop_names: Collection[str] = ()

    @property
    def expression_names(self) -> set[str]:
        """What an expression may name besides ``t``: every column (body columns ``link1.x`` too) and parameter."""
        return {c for c in self.columns if c != "t"} | set(self.parameters)

    def unknown_hint(self, name: str) -> str:
        """What to add to the hint of an unknown name: the columns there are."""
        return columns_hint(self.columns)


def read_summary(reader: ExpressionReader, loc: tuple, item: Any, context: SummaryContext, *,
                 what: str = "summary") -> Summary | None:  # fmt: skip
    """The summary at ``loc`` (a mapping with ``name``, ``quantity``, ``reduction``), or None and diagnostics."""
    source, diagnostics = reader.source, reader.diagnostics
    if not isinstance(item, dict):
        diagnostics.append(Diagnostic(f"a {what} is a mapping with `name`, `quantity` and `reduction`",
                                      source.span(loc), f"write e.g. `{{name: energy, quantity: E, reduction: drift}}`"))  # fmt: skip
        return None
    name = item.get("name")
    if not isinstance(name, str) or not NAME_PATTERN.fullmatch(name):
        span = source.span(loc + ("name",)) if "name" in item else source.span(loc)
        got = "no `name`" if name is None else f"`{name}` is not a valid name"
        diagnostics.append(Diagnostic(f"this {what} has {got}" if name is None else f"{got} for a {what}", span,
                                      "give it a `name`: a letter, then letters, digits or `_`"))  # fmt: skip
        name = None
    reduction, argument, ok = _reduction(reader, loc, item, context, what)
    quantity = None
    reads_no_quantity = isinstance(item.get("reduction"), dict) and any(
        getattr(REDUCTIONS.get(str(key)), "argument", None) == "stop" for key in item["reduction"])
    if reads_no_quantity:
        if "quantity" in item:
            diagnostics.append(Diagnostic(f"`time_of` measures a time and reads no `quantity`",
                                          source.key_span(loc + ("quantity",)), "remove `quantity`"))  # fmt: skip
            ok = False
    elif "quantity" not in item:
        diagnostics.append(Diagnostic(f"{what} `{name}` has no `quantity`", source.span(loc),
                                      "add `quantity: <column or expression>`, e.g. `quantity: E`"))  # fmt: skip
        ok = False
    else:
        quantity = read_quantity(reader, loc + ("quantity",), item["quantity"], context)
        ok = ok and quantity is not None
    if not ok or name is None:
        return None
    return Summary(name, quantity, reduction, argument, loc)


def read_quantity(reader: ExpressionReader, loc: tuple, value: Any, context: SummaryContext) -> Quantity | None:
    """A column name as it is, otherwise an expression of columns (body columns ``link1.x`` too), ``t`` and parameters.

    An unknown name gets a hint listing the columns there are.
    """
    text = value.strip() if isinstance(value, str) else value
    if isinstance(text, str) and text in context.columns:
        return Quantity(text)
    expression = reader.read(loc, value, context.expression_names, unknown_hint=context.unknown_hint)
    if expression is None:
        if not isinstance(value, (str, int, float)) or isinstance(value, bool):
            reader.diagnostics.append(Diagnostic("a quantity is a column name or an expression",
                                                 reader.source.span(loc), "write e.g. `quantity: E`"))  # fmt: skip
        return None
    return Quantity(str(value), expression)


def _reduction(reader: ExpressionReader, loc: tuple, item: dict, context: SummaryContext, what: str):
    """(reduction or None, argument, whether it read cleanly)."""
    source, diagnostics = reader.source, reader.diagnostics
    if "reduction" not in item or item["reduction"] is None:
        return None, None, True
    value, rloc = item["reduction"], loc + ("reduction",)
    forms = f"the reductions are {reduction_forms()}, or none (every row)"
    if isinstance(value, str):
        reduction = REDUCTIONS.get(value)
        if reduction is None or reduction.argument != "none":
            if reduction is not None:
                example = "2.5" if reduction.argument == "time" else "<stop condition>"
                hint = f"`{value}` takes an argument: write `reduction: {{{value}: {example}}}`"
            else:
                hint = " ".join(filter(None, [did_you_mean(value, REDUCTIONS), forms]))
            diagnostics.append(Diagnostic(f"unknown reduction `{value}`" if reduction is None
                                          else f"reduction `{value}` needs an argument", source.span(rloc), hint))  # fmt: skip
            return None, None, False
        return reduction, None, True
    if not isinstance(value, dict) or len(value) != 1:
        diagnostics.append(Diagnostic("a reduction is a name or a mapping with one key", source.span(rloc), forms))
        return None, None, False
    (key, argument), = value.items()
    reduction = REDUCTIONS.get(str(key))
    if reduction is None or reduction.argument == "none":
        if reduction is not None:
            message, hint = f"reduction `{key}` takes no argument", f"write `reduction: {key}`"
        else:
            message = f"unknown reduction `{key}`"
            hint = " ".join(filter(None, [did_you_mean(str(key), REDUCTIONS), forms]))
        diagnostics.append(Diagnostic(message, source.key_span(rloc + (key,)), hint))
        return None, None, False
    aloc = rloc + (key,)
    if reduction.argument == "time":
        expression = reader.read(aloc, argument, set(context.parameters))
        if expression is None and not isinstance(argument, (str, int, float)):
            diagnostics.append(Diagnostic("the time of `at` is a number or an expression of the parameters",
                                          source.span(aloc), "write e.g. `{at: 2.5}`"))  # fmt: skip
        return reduction, expression, expression is not None
    if not isinstance(argument, str) or argument not in context.stop_names:
        known = ", ".join(f"`{s}`" for s in context.stop_names) or "none (add one under `simulate.stop_when`)"
        hint = " ".join(filter(None, [did_you_mean(str(argument), context.stop_names),
                                      f"the stop conditions are: {known}"]))  # fmt: skip
        diagnostics.append(Diagnostic(f"unknown stop condition `{argument}`", source.span(aloc), hint))
        return None, None, False
    return reduction, argument, True
