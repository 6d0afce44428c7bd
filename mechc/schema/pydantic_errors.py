"""Pydantic's errors rewritten as clear, located diagnostics.

"Input should be a valid number" becomes "parameter `m`: expected a number, got
the text `abc`", "Extra inputs are not permitted" becomes "unknown field `dtt` in
`simulate`" with "did you mean `dt`?", each at the line and column it is about.
"""

from __future__ import annotations

import re
from difflib import get_close_matches
from typing import Any

from pydantic import BaseModel, ValidationError

from ..errors import Diagnostic
from ..source import SourceDocument
from .locate import dotted, missing_span, split_loc, subject
from .model import CoordinateSpec, LagrangianSpec, ModelSpec, OutputSpec, ParameterSpec
from .names import did_you_mean
from .simulate_spec import SimulateSpec, StopConditionSpec

_EXPECTED = {
    "float_type": "a number",
    "int_type": "a whole number",
    "string_type": "text",
    "dict_type": "a mapping",
    "model_type": "a mapping",
    "model_attributes_type": "a mapping",
    "list_type": "a list",
    "expression_type": "an expression (text or a number)",
    "initial_value_type": "a number or an expression of the parameters",
}
_MISSING_HINTS = {
    "mechc": "add `mechc: 1` as the first line",
    "name": "add a model name, e.g. `name: pendulum`",
    "coordinates": "add e.g. `coordinates: {x: {initial: 0.0, rate: 0.0}}`",
    "lagrangian": "add `lagrangian:` with `kinetic:` and `potential:`, or with `L:`",
    "simulate": "add e.g. `simulate: {duration: 10.0, dt: 0.01}`",
    "duration": "add e.g. `duration: 10.0`",
    "dt": "add e.g. `dt: 0.01` (the interval between logged samples)",
    "value": "write `{value: 1.0}`, or only the number",
    "expression": "add the expression whose zero crossing stops the run",
    "outside": "declare what the table gives beyond its grid: `outside: clamp`, `extrapolate` or `error`",
    "input": "add where the table is read, e.g. `input: alpha` (or `[mach, alpha]` for a 2-D table)",
}
_OUTPUT_EXPRESSION = "add the logged expression, e.g. `{expression: 2*x, unit: m}`, or write only the expression"
_SECTION_OF_FIELD = {field: "lagrangian" for field in LagrangianSpec.model_fields} | {
    field: "simulate" for field in SimulateSpec.model_fields
}
_NUMBER_TEXT = re.compile(r"\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\s*")
# `1.0 kg`, `9.81 m/s^2`, `2N`: a number, then a unit starting with a letter (not `2*m`, `2 pi`)
_NUMBER_AND_UNIT = re.compile(
    r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*((?![eE][-+]?\d)(?!(?:pi|e)\s*$)(?:[^\W\d_]|[°%])[^()]*?)\s*"
)
_YAML_BOOLEANS = "YAML reads `true` and `false` as booleans: write a number (1 or 0), or quote text"


def diagnostics_from_validation_error(error: ValidationError, source: SourceDocument) -> list[Diagnostic]:
    """One diagnostic per pydantic error, placed in ``source``.

    A missing field that an unknown field of the same mapping is a misspelling
    of (``dtt`` for ``dt``) is not reported separately: the did-you-mean says it.
    """
    details = error.errors(include_url=False)
    misspelt = set()
    for detail in details:
        if detail["type"] == "extra_forbidden":
            present, _ = split_loc(source.data, tuple(detail["loc"]))
            close = get_close_matches(str(present[-1]), _fields_at(present[:-1]), n=1, cutoff=0.6)
            misspelt.update((present[:-1], field) for field in close)
    diagnostics = []
    for detail in details:
        present, missing = split_loc(source.data, tuple(detail["loc"]))
        if detail["type"] == "missing" and missing and (present, missing[-1]) in misspelt:
            continue
        diagnostics.append(_diagnostic(detail, source))
    return diagnostics


def _diagnostic(detail: dict, source: SourceDocument) -> Diagnostic:
    kind, value, context = detail["type"], detail.get("input"), detail.get("ctx") or {}
    present, missing = split_loc(source.data, tuple(detail["loc"]))
    what = subject(present)
    span = source.span(present)
    if kind == "missing" and missing:
        field = missing[-1]
        where = f" in {_container(present)}" if present else ""
        message = f"missing required field `{field}`{where}"
        hint = _OUTPUT_EXPRESSION if field == "expression" and present[:1] == ("outputs",) else _MISSING_HINTS.get(field)
        return Diagnostic(message, missing_span(source, present), hint)
    if kind == "extra_forbidden":
        return _unknown_field(present, source)
    if kind in _EXPECTED:
        message = f"{what}: expected {_EXPECTED[kind]}, got {describe(value)}"
        return Diagnostic(message, span, _type_hint(present, kind, value))
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        relation = {"greater_than": "greater than", "greater_than_equal": "at least",
                    "less_than": "less than", "less_than_equal": "at most"}[kind]  # fmt: skip
        bound = next(iter(context.values()), "")
        return Diagnostic(f"{what} must be {relation} {_number(bound)}, got {_number(value)}", span)
    if kind == "finite_number":
        return Diagnostic(f"{what} must be a finite number, got {value}", span, "use a finite value such as `1.0e300`")
    if kind == "literal_error":
        return _unknown_choice(present, value, context.get("expected", ""), span)
    if kind == "format_version":
        message = f"`mechc` is the format version and must be 1, got {describe(value)}"
        return Diagnostic(message, span, "write `mechc: 1`")
    if kind == "string_pattern_mismatch" and present == ("name",):
        suggestion = re.sub(r"[^A-Za-z0-9_-]+", "_", str(value)).strip("_") or "model"
        return Diagnostic(
            f"model name `{value}` may contain only letters, digits, `_` and `-`", span, f"try `name: {suggestion}`"
        )
    if kind == "string_too_long":
        return Diagnostic(f"{what} is longer than {context.get('max_length')} characters", span)
    return Diagnostic(f"{what}: {detail['msg']}", span)


def _unknown_field(loc: tuple, source: SourceDocument) -> Diagnostic:
    field, parent = loc[-1], loc[:-1]
    allowed = _fields_at(parent)
    hint = did_you_mean(str(field), allowed)
    if hint is None and not parent and field in _SECTION_OF_FIELD:
        hint = f"`{field}` belongs under `{_SECTION_OF_FIELD[field]}:`"
    if hint is None and allowed:
        hint = "the fields here are " + ", ".join(f"`{name}`" for name in allowed)
    where = f"in {_container(parent)}" if parent else "at the top level"
    return Diagnostic(f"unknown field `{field}` {where}", source.key_span(loc), hint)


def _unknown_choice(loc: tuple, value: Any, expected: str, span) -> Diagnostic:
    choices = re.findall(r"'([^']*)'", expected)
    listed = ", ".join(choices)
    field = loc[-1] if loc and isinstance(loc[-1], str) else "value"
    close = did_you_mean(str(value), choices) if isinstance(value, str) else None
    hint = f"{close} (choose one of: {listed})" if close else f"choose one of: {listed}"
    return Diagnostic(f"unknown {field} `{value}`", span, hint)


def _fields_at(loc: tuple) -> list[str]:
    """The field names allowed in the mapping at ``loc``."""
    model: type[BaseModel] | None = None
    if not loc:
        model = ModelSpec
    elif loc == ("lagrangian",):
        model = LagrangianSpec
    elif loc == ("simulate",):
        model = SimulateSpec
    elif len(loc) == 3 and loc[:2] == ("simulate", "stop_when"):
        model = StopConditionSpec
    elif len(loc) == 2 and loc[0] == "parameters":
        model = ParameterSpec
    elif len(loc) == 2 and loc[0] == "coordinates":
        model = CoordinateSpec
    elif len(loc) == 2 and loc[0] == "outputs":
        model = OutputSpec
    return list(model.model_fields) if model else []


def _container(loc: tuple) -> str:
    named = subject(loc)
    return named if not named.startswith("`") else f"`{dotted(loc)}`"


def _type_hint(loc: tuple, kind: str, value: Any) -> str | None:
    if isinstance(value, bool):
        return _YAML_BOOLEANS
    if value is None:
        return "give a value after the `:`"
    if kind == "float_type" and isinstance(value, str):
        if _NUMBER_TEXT.fullmatch(value):
            return "remove the quotes"
        with_unit = number_and_unit(value)
        if with_unit and loc and loc[0] == "parameters":
            number, unit = with_unit
            return f"a unit goes in the long form: `{loc[1]}: {{value: {number}, unit: {unit}}}`"
        if loc and loc[0] == "parameters":
            return "a parameter is a plain number; compute derived values in `definitions`"
        return "write a plain number"
    if kind == "int_type" and isinstance(value, float):
        return f"write a whole number, e.g. `{max(1, round(value))}`"
    if kind == "list_type" and loc[-1:] == ("stop_when",):
        return 'write a list: `stop_when: ["x - 1"]`'
    return None


def number_and_unit(text: str) -> tuple[str, str] | None:
    """(number, unit) of a value written with its unit, ``1.0 kg`` -> ("1.0", "kg"); else None."""
    match = _NUMBER_AND_UNIT.fullmatch(text)
    return (match[1], match[2]) if match else None


def describe(value: Any) -> str:
    """How a message shows a value it did not expect: "the text `abc`", "a list", ..."""
    if isinstance(value, bool):
        return f"the boolean `{str(value).lower()}`"
    if value is None:
        return "nothing"
    if isinstance(value, (int, float)):
        return f"the number {_number(value)}"
    if isinstance(value, str):
        shown = value if len(value) <= 40 else value[:37] + "..."
        return f"the text `{shown}`" if shown else "empty text"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return type(value).__name__


def _number(value: Any) -> str:
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return str(value)
