"""Initial values as constant expressions of the parameters: read, checked, evaluated per run.

A coordinate's ``initial`` and ``rate``, a Hamiltonian model's initial ``momenta`` and
a port-Hamiltonian model's ``states`` are numbers or expressions of the parameters and
the constants ``pi`` and ``e`` (``initial: pi/2``, ``rate: sqrt(2*g/l)``). They are
parsed by mechc's expression parser and evaluated over its tree in floats (never
``eval``). At validation they are evaluated at the parameters' default values, and a
value that is not a finite real (``log(0)``, ``sqrt(-1)``, ``1e300*1e300``) is a
located error; the model keeps those numbers for every later check. Parameters are
runtime inputs (``--set g=1.6``), so a run evaluates the expressions again at its own
parameter values (:func:`initial_values_at`), cached module or not.

Each value is known by the name that ``--set`` and ``initial_state=`` use for it:
``q`` and ``q_dot`` for a coordinate, ``p_q`` for a momentum, the state's name.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Iterator

from ..errors import Diagnostic, SimulationError
from ..expr import Expression, evaluate
from .expressions import ExpressionReader, is_expression_value
from .locate import subject
from .pydantic_errors import number_and_unit
from .names import KIND, rate_name

_FAILURES = (
    (OverflowError, "it is too large for a float"),
    (ZeroDivisionError, "it divides by zero"),
    (ValueError, "it is not a real number (a function is used outside its domain)"),
)
_ONLY = "only parameters and the constants `pi` and `e`"


@dataclass(frozen=True)
class InitialValues:
    """The initial values of a model by name: numbers at the default parameters, and the expressions."""

    values: dict[str, float] = field(default_factory=dict)
    expressions: dict[str, Expression] = field(default_factory=dict)
    """Only the values written as expressions (a plain number has none)."""


def initial_value_locs(data: dict) -> Iterator[tuple[str, tuple]]:
    """(name, loc) of every initial value written in the file."""
    coordinates = data.get("coordinates") if isinstance(data.get("coordinates"), dict) else {}
    for q, spec in coordinates.items():
        if isinstance(spec, dict):
            for key, name in (("initial", q), ("rate", rate_name(q))):
                if key in spec:
                    yield name, ("coordinates", q, key)
        else:
            yield q, ("coordinates", q)
    hamiltonian = data.get("hamiltonian") if isinstance(data.get("hamiltonian"), dict) else {}
    momenta = hamiltonian.get("momenta") if isinstance(hamiltonian.get("momenta"), dict) else {}
    for q in momenta:
        if q in coordinates:
            yield "p_" + q, ("hamiltonian", "momenta", q)
    port = data.get("port_hamiltonian") if isinstance(data.get("port_hamiltonian"), dict) else {}
    states = port.get("states") if isinstance(port.get("states"), dict) else {}
    for x in states:
        yield str(x), ("port_hamiltonian", "states", x)
    vehicle = data.get("vehicle") if isinstance(data.get("vehicle"), dict) else {}
    initial = vehicle.get("initial") if isinstance(vehicle.get("initial"), dict) else {}
    for x in initial:
        yield str(x), ("vehicle", "initial", x)
    actuators = vehicle.get("actuators") if isinstance(vehicle.get("actuators"), dict) else {}
    for name, spec in actuators.items():
        if isinstance(spec, dict) and "initial" in spec:
            yield str(name), ("vehicle", "actuators", name, "initial")


def read_initial_values(reader: ExpressionReader, names: dict[str, set[str]], visible: set[str]) -> InitialValues:
    """Parse and evaluate every initial value at the default parameters; problems go to the reader."""
    data = reader.source.data
    defaults = default_parameter_values(data)
    result = InitialValues()
    parameters = names["parameters"]
    for name, loc in initial_value_locs(data):
        value = _value_at(data, loc)
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            if math.isfinite(value):
                result.values[name] = float(value)
            continue  # pydantic reports a non-finite number
        if not is_expression_value(value):
            continue  # pydantic reports the type
        with_unit = number_and_unit(value)
        if with_unit is not None:
            reader.diagnostics.append(Diagnostic(
                f"{_what(loc)}: expected a number or an expression of the parameters, got the text `{value}`",
                reader.source.span(loc), _unit_hint(loc, *with_unit),
            ))  # fmt: skip
            continue
        expression = reader.read(loc, value, visible | parameters)
        if expression is None or _refuse_variables(reader, loc, expression, names, parameters):
            continue
        if not set(expression.names) <= defaults.keys():
            continue  # a parameter without a valid default: pydantic reports it
        try:
            result.values[name] = evaluated(expression, defaults)
        except ValueError as error:
            used = ", ".join(f"{p} = {defaults[p]:g}" for p in sorted(expression.names))
            reader.diagnostics.append(Diagnostic(
                f"{_what(loc)} = `{_shown(expression.text)}` is not a finite number: {error}", reader.source.span(loc),
                (f"it is evaluated at the parameters' values ({used}); " if used else "")
                + "write an expression that is finite and real there",
            ))  # fmt: skip
            continue
        result.expressions[name] = expression
    return result


def evaluated(expression: Expression, parameters: Mapping[str, float]) -> float:
    """The float value of a constant expression of the parameters; ``ValueError`` (with the reason) if not finite."""
    try:
        value = evaluate(expression, parameters)
    except (OverflowError, ZeroDivisionError, ValueError) as error:
        raise ValueError(next(reason for kind, reason in _FAILURES if isinstance(error, kind))) from None
    if isinstance(value, bool) or not math.isfinite(value):
        raise ValueError(f"it evaluates to {value}")
    return float(value)


def initial_values_at(model: Any, parameters: Mapping[str, float]) -> dict[str, float]:
    """Every initial value written as an expression, evaluated at the run's ``parameters``.

    ``SimulationError`` when one is not finite there (``initial: log(a)`` run with
    ``--set a=0``).
    """
    expressions = getattr(model, "initial_expressions", None) or {}
    values = {}
    for name, expression in expressions.items():
        try:
            values[name] = evaluated(expression, parameters)
        except ValueError as error:
            used = ", ".join(f"{p}={parameters[p]:g}" for p in sorted(expression.names))
            raise SimulationError(
                f"the initial value of `{name}` = {_shown(expression.text)} is not a finite number at {used}: "
                f"{error}. Choose parameter values where it is finite, or set `{name}` itself (--set {name}=...)."
            ) from None
    return values


def default_parameter_values(data: dict) -> dict[str, float]:
    """name -> default value of each parameter whose value is a finite number."""
    values = {}
    parameters = data.get("parameters") if isinstance(data.get("parameters"), dict) else {}
    for name, spec in parameters.items():
        value = spec.get("value") if isinstance(spec, dict) else spec
        if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
            values[name] = float(value)
    return values


def _refuse_variables(reader: ExpressionReader, loc: tuple, expression: Expression, names, parameters) -> bool:
    """Report each name that is not a parameter; whether any was."""
    refused = False
    for section in ("coordinates", "definitions", "inputs", "outputs"):
        refused |= reader.refuse_names(
            loc, expression, names[section] - parameters,
            f"{_what(loc)} may use {_ONLY}, not the {KIND[section]} `{{name}}`",
            "initial values are computed from the parameters before the run starts",
        )  # fmt: skip
    others = set(expression.names) - parameters - set().union(*(names[s] for s in names))
    refused |= reader.refuse_names(
        loc, expression, others, f"{_what(loc)} may use {_ONLY}, not `{{name}}`",
        "initial values are computed from the parameters before the run starts",
    )  # fmt: skip
    return refused


def _what(loc: tuple) -> str:
    """How a message names the value at ``loc``: "`initial` of coordinate `theta`", ..."""
    if loc[0] == "coordinates" and len(loc) == 2:
        return f"the initial value of coordinate `{loc[1]}`"
    if loc[:2] == ("hamiltonian", "momenta"):
        return f"the initial momentum of coordinate `{loc[2]}`"
    if loc[:2] == ("port_hamiltonian", "states"):
        return f"the initial value of state `{loc[2]}`"
    return subject(loc)


def _unit_hint(loc: tuple, number: str, unit: str) -> str:
    if loc[0] == "coordinates":
        field = loc[2] if len(loc) == 3 else "initial"
        return f"a unit goes in the long form: `{loc[1]}: {{{field}: {number}, unit: {unit}}}`"
    return f"write the number alone (`{number}`); units are not part of values"


def _value_at(data: dict, loc: tuple) -> Any:
    value: Any = data
    for key in loc:
        value = value[key]
    return value


def _shown(text: str, limit: int = 60) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 3] + "..."
