"""Checks of every expression with its definitions written out: size, nesting, constants.

Run by the cross-reference pass: definitions and inputs are measured in
dependency order as soon as they are parsed, every later expression as it is
read. Three rules, each a located error that names the definitions involved:

* nesting: at most ``MAX_NESTING`` levels written out;
* size: at most the expression-size budget (``MECHC_MAX_EXPRESSION_SIZE``,
  default ``MAX_EXPRESSION_SIZE``) operations written out, and as many in the
  estimate of its first derivative (``mechc.expr.size``);
* constants: every part without state must be a finite real number; a part
  that uses parameters must be one at their default values
  (``mechc.expr.finiteness``).

A definition that is too large or too deep is reported once, where it is
defined, and the expressions that use it are not checked again; one with a
non-finite constant is reported where the constant is, and counts as varying.
"""

from __future__ import annotations

import math
from typing import Any

from ..errors import Diagnostic
from ..expr import Expression
from ..expr.constant_value import DEFAULTS, Problem, Value
from ..expr.finiteness import check_finite
from ..expr.limits import EXPRESSION_SIZE_VARIABLE, MAX_NESTING, expression_size_budget
from ..expr.size import LEAF, PRODUCT, VARYING_LEAF, Measure, measure, names_by_weight
from .expressions import ExpressionReader

_SHOWN_CHAIN = 4  # links of a chain of definitions quoted in a message


class ExpressionChecks:
    """The three rules for the expressions of one model; diagnostics go to ``reader``."""

    def __init__(self, reader: ExpressionReader, parameters: dict[str, float | None]):
        self.reader = reader
        self.budget = expression_size_budget()
        self.parameters = set(parameters)
        self.expressions: dict[str, Expression] = {}
        self.measures: dict[str, Measure] = {}
        self.refused: set[str] = set()  # too large or too deep: not measured, its users not checked
        self.values: dict[str, Value | None] = {
            name: Value(DEFAULTS, value, 0.0, frozenset({name})) if value is not None else None
            for name, value in parameters.items()
        }

    def named(self, section: str, expressions: dict[str, Expression]) -> None:
        """Definitions or inputs, in dependency order: each is measured once, for all its uses."""
        for name, expression in expressions.items():
            self.expressions[name] = expression
            self.check((section, name), expression, name=name)

    def check(self, loc: tuple, expression: Expression, *, name: str | None = None) -> None:
        """Apply the three rules to the expression at ``loc`` (the definition ``name``, if one)."""
        if expression.names & self.refused:  # reported where the refused definition is
            if name is not None:
                self.refused.add(name)
            return
        measured = measure(expression, self._measure_of)
        refusal = self._size_refusal(expression, measured)
        if refusal is not None:
            message, hint = refusal
            span = self.reader.source.text_span(loc, 0, len(expression.text))
            self.reader.diagnostics.append(Diagnostic(message, span, hint))
            if name is not None:
                self.refused.add(name)
            return
        value, problem = check_finite(expression, self._value_of)
        if problem is not None:
            self.reader.diagnostics.append(self._finiteness_diagnostic(loc, expression, problem))
        if name is not None:
            self.measures[name] = measured
            self.values[name] = value

    def _measure_of(self, name: str) -> Measure:
        if name in self.measures:  # a definition or input
            return self.measures[name]
        return LEAF if name in self.parameters else VARYING_LEAF

    def _value_of(self, name: str) -> Value | None:
        return self.values.get(name)

    # -- size and nesting ----------------------------------------------------------------------

    def _size_refusal(self, expression: Expression, measured: Measure) -> tuple[str, str] | None:
        raise_it = (
            f"or raise the budget with the environment variable {EXPRESSION_SIZE_VARIABLE} "
            f"(now {self.budget:,})"
        )
        if measured.depth > MAX_NESTING:
            chain = self._chain(expression, lambda n: self.measures[n].depth, counts=False)
            return (
                f"with its definitions written out, this expression is nested {measured.depth:,} deep; "
                f"the limit is {MAX_NESTING}{chain}",
                "each definition that wraps the one before adds a level: shorten the chain of definitions",
            )
        if measured.size > self.budget:
            chain = self._chain(expression, lambda n: self.measures[n].size, counts=True)
            return (
                f"with its definitions written out, this expression has {_shown(measured.size)} operations; "
                f"the budget is {self.budget:,}{chain}",
                "every use of a definition is written out in full before differentiation, so reusing one "
                f"does not make it cheaper: simplify the definitions, {raise_it}",
            )
        if measured.derivative > self.budget:
            chain = self._chain(expression, lambda n: self.measures[n].derivative, counts=True)
            product = self._largest_product(expression, measured)
            return (
                f"the derivative of this expression would have about {_shown(measured.derivative)} "
                f"operations; the budget is {self.budget:,}{product}{chain}",
                "the derivative of a product of k varying factors has k terms of k factors each: "
                f"write repeated factors as powers, split the expression, {raise_it}",
            )
        return None

    def _chain(self, expression: Expression, weight, *, counts: bool) -> str:
        """``: `d30` uses `d29` 2 times, `d29` uses ...``: the definitions that make it large."""
        links: list[str] = []
        current, seen = expression, set()

        def definition_weight(name: str) -> int:
            return weight(name) if name in self.expressions and name in self.measures else 0

        while True:
            ranked = names_by_weight(current, definition_weight)
            heaviest = next(((n, uses) for n, uses in ranked if n in self.expressions), None)
            if heaviest is None or heaviest[0] in seen:
                break
            name, uses = heaviest
            seen.add(name)
            links.append(f"`{name}`" + (f" ({uses} uses)" if counts and uses > 1 else ""))
            current = self.expressions[name]
        if not links:
            return ""
        if len(links) > _SHOWN_CHAIN:
            links = links[: _SHOWN_CHAIN - 1] + [f"... ({len(links)} definitions)", links[-1]]
        return "; through " + " -> ".join(links)

    def _largest_product(self, expression: Expression, measured: Measure) -> str:
        """``: `d1` is a product of 2,000 varying factors`` when a flat product dominates."""
        candidates = [(measured.varying if measured.family == PRODUCT else 0, "it")]
        for name in expression.names & self.expressions.keys():
            m = self.measures[name]
            if m.family == PRODUCT:
                candidates.append((m.varying, f"`{name}`"))
        factors, what = max(candidates)
        return f"; {what} is a product of {factors:,} varying factors" if factors > 100 else ""

    # -- constants -----------------------------------------------------------------------------

    def _finiteness_diagnostic(self, loc: tuple, expression: Expression, problem: Problem) -> Diagnostic:
        node = problem.node
        text = expression.text[node.offset : node.offset + node.length]
        shown = text if len(text) <= 60 else text[:57] + "..."
        span = self.reader.source.text_span(loc, node.offset, node.length)
        if not problem.at_defaults:
            return Diagnostic(
                f"`{shown}` {problem.reason}",
                span,
                "constant parts are evaluated exactly when the equations are derived, and the "
                "equations cannot hold infinite or complex values: rewrite this part",
            )
        values = {p: self.values[p] for p in sorted(problem.parameters) if self.values.get(p) is not None}
        defaults = ", ".join(f"{p} = {value.as_float:g}" for p, value in values.items())
        return Diagnostic(
            f"`{shown}` {problem.reason} at the default parameter values ({defaults})",
            span,
            "change the default values under `parameters`, or guard the expression with `where(...)`",
        )


def _shown(count: int) -> str:
    return f"more than {10**18:,}" if count >= 10**18 else f"{count:,}"


def parameter_defaults(data: Any) -> dict[str, float | None]:
    """The default value of each parameter in the raw model data (None where it is not a number)."""
    section = data.get("parameters") if isinstance(data, dict) else None
    defaults: dict[str, float | None] = {}
    for name, spec in (section.items() if isinstance(section, dict) else ()):
        value = spec.get("value") if isinstance(spec, dict) else spec
        number = float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None
        defaults[str(name)] = number if number is not None and math.isfinite(number) else None
    return defaults
