"""Constraints: the ``constraints:`` list of holonomic (eq. 4.2) and Pfaffian (eq. 4.4) constraints.

Each item is ``{name, holonomic: f}`` or ``{name, nonholonomic: g}``, with optional
``baumgarte: {alpha, beta}`` (default: ``simulate.baumgarte``, else 10 and 10 per second).
Checked here, without any symbolic work: the name (an identifier unique across every
section), exactly one of the two kinds, the expression's names, no rates in a holonomic
constraint (directly or through definitions and inputs) and at least one rate in a
nonholonomic one. Which formulations take constraints is checked by ``schema.dynamics``.
Whether a Pfaffian expression is affine in the rates needs symbolic
differentiation and is checked while deriving (``mechc.derive.constrained_lagrange``).
"""

from __future__ import annotations

from typing import Any

from ..errors import Diagnostic
from ..expr import Expression
from .expressions import ExpressionReader
from .names import KIND, NAMED_SECTIONS, article, name_problem
from .dynamics import Constraint

KINDS = ("holonomic", "nonholonomic")
DEFAULT_ALPHA = 10.0  # 1/s: critically damped return to the constraint in ~0.1 s (Baumgarte 1972)
DEFAULT_BETA = 10.0


def read_constraints(
    reader: ExpressionReader, names: dict[str, set[str]], visible: set[str], *, rate_use: dict[str, set[str]]
) -> list[Constraint]:
    """The parsed constraints of the file; problems are appended to ``reader.diagnostics``."""
    source = reader.source
    items = source.data.get("constraints")
    if not isinstance(items, list):
        return []  # absent, or pydantic reports the wrong type
    rates = {name for name in visible if name.endswith("_dot") and name[: -len("_dot")] in names["coordinates"]}
    default_alpha, default_beta = _gains(_mapping(_mapping(source.data.get("simulate")).get("baumgarte")),
                                         DEFAULT_ALPHA, DEFAULT_BETA)  # fmt: skip
    seen: dict[str, int] = {}
    constraints: list[Constraint] = []
    for index, item in enumerate(items):
        if not isinstance(item, dict) or not isinstance(item.get("name"), str):
            continue  # pydantic reports a missing name or a non-mapping item
        name = item["name"]
        loc = ("constraints", index)
        if not _name_is_new(reader, loc, name, names, seen):
            seen.setdefault(name, index)
            continue
        seen[name] = index
        given = [kind for kind in KINDS if item.get(kind) is not None]
        if len(given) != 1:
            _report_kinds(reader, loc, name, given)
            continue
        kind = given[0]
        expression = reader.read(loc + (kind,), item[kind], visible)
        if expression is None or not _rates_fit(reader, loc + (kind,), name, kind, expression, rates, rate_use):
            continue
        alpha, beta = _gains(_mapping(item.get("baumgarte")), default_alpha, default_beta)
        constraints.append(Constraint(name, kind, expression, index, alpha, beta))
    return constraints


def _name_is_new(reader: ExpressionReader, loc: tuple, name: str, names: dict[str, set[str]], seen: dict) -> bool:
    span = reader.source.span(loc + ("name",))
    problem = name_problem(name)
    if problem is not None:
        reader.diagnostics.append(Diagnostic(problem[0], span, problem[1]))
        return False
    for section in NAMED_SECTIONS:
        if name in names[section]:
            line = reader.source.key_span((section, name)).line
            reader.diagnostics.append(
                Diagnostic(
                    f"`{name}` is declared twice: as a constraint and as {article(KIND[section])} on line {line}",
                    span,
                    "each name may be declared once: rename the constraint (its force is logged under its name)",
                )
            )
            return False
    force = f"lambda_{name}"  # the constraint force's column in tables and recordings
    for section in ("coordinates", "inputs", "outputs"):
        if force in names[section]:
            line = reader.source.key_span((section, force)).line
            reader.diagnostics.append(
                Diagnostic(
                    f"constraint `{name}` logs its force as `{force}`, which is declared as "
                    f"{article(KIND[section])} on line {line}",
                    span,
                    f"rename the constraint or the {KIND[section]} `{force}`",
                )
            )
            return False
    if name in seen:
        reader.diagnostics.append(
            Diagnostic(
                f"two constraints are named `{name}` (the first is number {seen[name] + 1})",
                span,
                "give each constraint its own `name`",
            )
        )
        return False
    return True


def _report_kinds(reader: ExpressionReader, loc: tuple, name: str, given: list[str]) -> None:
    if given:
        message = f"constraint `{name}` gives both `holonomic` and `nonholonomic`"
        span = reader.source.key_span(loc + ("nonholonomic",))
        hint = "a constraint is one or the other: split it into two named constraints"
    else:
        message = f"constraint `{name}` needs `holonomic` or `nonholonomic`"
        span = reader.source.span(loc + ("name",))
        hint = "write e.g. `holonomic: sqrt(x**2 + y**2) - l` (= 0), or `nonholonomic: x_dot - r*theta_dot` (= 0)"
    reader.diagnostics.append(Diagnostic(message, span, hint))


def _rates_fit(
    reader: ExpressionReader, loc: tuple, name: str, kind: str, expression: Expression, rates: set[str],
    rate_use: dict[str, set[str]],
) -> bool:
    """A holonomic constraint uses no rates; a nonholonomic one uses at least one."""
    through = {used: rate_use[used] for used in expression.names & rate_use.keys() if rate_use[used]}
    if kind == "holonomic":
        hint = "f(t, q) = 0 may not use rates; a constraint on velocities is written `nonholonomic:`"
        if reader.refuse_names(loc, expression, rates, f"the holonomic constraint `{name}` uses the rate `{{name}}`",
                               hint):  # fmt: skip
            return False
        for used in sorted(through):
            rate = sorted(through[used])[0]
            reader.diagnostics.append(
                Diagnostic(
                    f"the holonomic constraint `{name}` uses the rate `{rate}` through `{used}`",
                    reader.name_span(loc, expression, used),
                    hint,
                )
            )
        return not through
    if not (expression.names & rates) and not through:
        reader.diagnostics.append(
            Diagnostic(
                f"the nonholonomic constraint `{name}` uses no rates",
                reader.source.span(loc),
                "a constraint f(t, q) = 0 on the coordinates alone is written `holonomic:`",
            )
        )
        return False
    return True


def _gains(given: dict, alpha: float, beta: float) -> tuple[float, float]:
    """``alpha`` and ``beta`` from ``given`` where they are numbers (pydantic reports the rest)."""
    return _number(given.get("alpha"), alpha), _number(given.get("beta"), beta)


def _number(value: Any, default: float) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return default
    return float(value)


def _mapping(value: Any) -> dict:
    return value if isinstance(value, dict) else {}
