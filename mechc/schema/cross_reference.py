"""The cross-reference pass: names, expressions and the relations between fields.

It reads the raw data of the file (not pydantic's result), so it runs and
reports even when pydantic found type errors elsewhere; values of the wrong
type are skipped here because pydantic has reported them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..errors import Diagnostic
from ..expr import Expression
from ..source import SourceDocument
from .declared_names import declared_names, named_expressions, section_of
from .derived_quantities import refuse_derived_quantity_names
from .field_relations import check_lagrangian_form, check_simulation_intervals
from .expression_checks import ExpressionChecks, parameter_defaults
from .expressions import ExpressionReader
from .dynamics import Constraint, Dynamics, assemble_dynamics
from .hamiltonian_sections import read_hamiltonian_sections, visible_names
from .bodies_section import read_mechanism
from .initial_values import InitialValues, read_initial_values
from .mass_properties import refuse_impossible_mass_properties
from .mechanism import Mechanism
from .navigation import read_navigation
from .names import NAMED_SECTIONS, RATE_SUFFIX, did_you_mean, rate_name
from .constraints import read_constraints
from .section_combinations import refuse_combinations
from .stop_conditions import read_stop_conditions
from .sweep_section import check_sweep_section
from .tables import read_tables
from .vehicle_section import read_vehicle
from .vehicle_states import refuse_vehicle_name_collisions, vehicle_names
from .valid_model import StopCondition


@dataclass
class References:
    """The parsed expressions of a model (those that parsed), definitions and inputs in order."""

    definitions: dict[str, Expression] = field(default_factory=dict)
    inputs: dict[str, Expression] = field(default_factory=dict)
    energies: dict[str, Expression] = field(default_factory=dict)
    forces: dict[str, Expression] = field(default_factory=dict)
    outputs: dict[str, Expression] = field(default_factory=dict)
    stop_conditions: list[StopCondition] = field(default_factory=list)
    constraints: list[Constraint] = field(default_factory=list)
    mechanism: Mechanism | None = None
    tables: dict = field(default_factory=dict)
    navigation: Any = None
    initial_values: InitialValues = field(default_factory=InitialValues)
    dynamics: Dynamics | None = None


def cross_reference(source: SourceDocument, diagnostics: list[Diagnostic]) -> References:
    """Check every name and expression of ``source``; problems are appended to ``diagnostics``."""
    reader = ExpressionReader(source, diagnostics)
    names = declared_names(source, diagnostics)
    if any(source.data.get(section) is not None and not isinstance(source.data.get(section), dict)
           for section in NAMED_SECTIONS):  # fmt: skip
        return References()  # the names are unknown: every expression would report them
    rates = {rate_name(q) for q in names["coordinates"]}
    signals = names["parameters"] | names["coordinates"] | rates | names["definitions"] | names["inputs"]
    signals |= names["tables"]
    signals = visible_names(source.data, signals, rates)
    if isinstance(source.data.get("vehicle"), dict):
        refuse_vehicle_name_collisions(reader, names)
        signals = signals | set(vehicle_names(source.data))

    references = References()
    references.initial_values = read_initial_values(reader, names, signals)
    references.definitions = _read_definitions(reader, names, signals)
    references.inputs = named_expressions(reader, "inputs", names["inputs"], signals)
    checks = ExpressionChecks(reader, parameter_defaults(source.data))  # size, nesting, constants
    checks.named("definitions", references.definitions)
    checks.named("inputs", references.inputs)
    reader.after_read = checks.check
    references.tables = read_tables(reader, names, signals, _names_used(references, names["tables"]))
    references.energies = _read_energies(reader, signals)
    if "potential" in references.energies:
        _refuse_rates_in_potential(reader, references, rates)
    references.forces = _read_forces(reader, names["coordinates"], signals)
    references.outputs = _read_outputs(reader, names["outputs"], signals)
    simulate = section_of(source.data, "simulate")
    references.stop_conditions = read_stop_conditions(reader, simulate.get("stop_when"), signals)
    check_simulation_intervals(source, simulate, diagnostics)
    check_sweep_section(source, diagnostics)
    sections = read_hamiltonian_sections(reader, names, signals, references.initial_values.values)
    references.constraints = read_constraints(reader, names, signals, rate_use=_names_used(references, rates))
    carriers = rates | {name for name, used in _names_used(references, rates).items() if used}
    references.mechanism = read_mechanism(reader, names, signals, carriers)
    references.navigation = read_navigation(reader, references.mechanism)
    if references.mechanism is not None and not diagnostics:
        # Physics checks read numbers from fields that pydantic may have refused (a rod `axis: 1.0`).
        refuse_impossible_mass_properties(reader, references.mechanism, (references.definitions, references.inputs))
    refuse_derived_quantity_names(source, diagnostics)
    vehicle = None
    if isinstance(source.data.get("vehicle"), dict):
        vehicle = read_vehicle(reader, names, signals, references.initial_values.values, references.definitions)
    if refuse_combinations(reader):
        references.dynamics = assemble_dynamics(
            source.data, energies=references.energies,
            forces={q: references.forces[q] for q in section_of(source.data, "coordinates") if q in references.forces},
            constraints=tuple(references.constraints), mechanism=references.mechanism, sections=sections,
            vehicle=vehicle,
        )  # fmt: skip
    return references


def _read_definitions(reader: ExpressionReader, names: dict[str, set[str]], visible: set[str]) -> dict:
    definitions = named_expressions(reader, "definitions", names["definitions"], visible)
    for name, expression in definitions.items():
        reader.refuse_names(
            ("definitions", name), expression, names["inputs"],
            f"definition `{name}` uses the input `{{name}}`; definitions cannot use inputs",
            f"make `{name}` an input, or move `{{name}}` to `definitions`",
        )  # fmt: skip
    return definitions


def _read_energies(reader: ExpressionReader, visible: set[str]) -> dict[str, Expression]:
    energies = section_of(reader.source.data, "lagrangian")
    check_lagrangian_form(reader.source, energies, reader.diagnostics)
    keys = ("kinetic", "potential", "L")
    parsed = {key: reader.read(("lagrangian", key), energies.get(key), visible) for key in keys}
    return {key: expression for key, expression in parsed.items() if expression is not None}


def _read_forces(reader: ExpressionReader, coordinates: set[str], visible: set[str]) -> dict[str, Expression]:
    forces: dict[str, Expression] = {}
    for name, value in section_of(reader.source.data, "forces").items():
        if name not in section_of(reader.source.data, "coordinates"):
            stem = name.removesuffix(RATE_SUFFIX)
            hint = did_you_mean(name, coordinates)
            if name.endswith(RATE_SUFFIX) and stem in coordinates:
                hint = f"forces are given per coordinate: did you mean `{stem}`?"
            if hint is None and coordinates:
                hint = "forces are given per coordinate: " + ", ".join(f"`{q}`" for q in sorted(coordinates))
            if isinstance(reader.source.data.get("vehicle"), dict):
                hint = "a vehicle's forces are given in body axes under `vehicle: forces:` (X, Y, Z, K, M, N)"
            span = reader.source.key_span(("forces", name))
            reader.diagnostics.append(Diagnostic(f"force on unknown coordinate `{name}`", span, hint))
        expression = reader.read(("forces", name), value, visible)
        if expression is not None and name in coordinates:
            forces[name] = expression
    return forces


def _read_outputs(reader: ExpressionReader, outputs: set[str], visible: set[str]) -> dict[str, Expression]:
    parsed: dict[str, Expression] = {}
    for name, value in section_of(reader.source.data, "outputs").items():
        loc = ("outputs", name, "expression") if isinstance(value, dict) else ("outputs", name)  # the long form
        value = value.get("expression") if isinstance(value, dict) else value
        expression = reader.read(loc, value, visible | outputs) if name in outputs else None
        if expression is not None and not reader.refuse_names(
            loc, expression, outputs,
            f"output `{name}` uses the output `{{name}}`; outputs cannot use other outputs",
            "move the shared expression to `definitions` and use it in both",
        ):  # fmt: skip
            parsed[name] = expression
    return parsed


def _names_used(references: References, names: set[str]) -> dict[str, set[str]]:
    """For each definition and input, which of ``names`` (rates, tables) it uses, directly or through others."""
    depends: dict[str, set[str]] = {}
    for named in (references.definitions, references.inputs):
        for name, expression in named.items():  # dependency order: what it uses is done
            depends[name] = set(expression.names & names)
            for used in expression.names - {name}:
                depends[name] |= depends.get(used, set())
    return depends


def _refuse_rates_in_potential(reader: ExpressionReader, references: References, rates: set[str]) -> None:
    """V(t, q): a rate used directly, or through a definition or input, is refused."""
    rate_use = _names_used(references, rates)
    potential = references.energies["potential"]
    loc = ("lagrangian", "potential")
    hint = "V may depend only on `t` and the coordinates; put terms with rates in `kinetic`, or write `L`"
    reader.refuse_names(loc, potential, rates, "the potential depends on the rate `{name}`", hint)
    for name in sorted(potential.names & rate_use.keys()):
        if rate_use[name]:
            kind = "definition" if name in references.definitions else "input"
            rate = sorted(rate_use[name])[0]
            span = reader.name_span(loc, potential, name)
            reader.diagnostics.append(
                Diagnostic(f"the potential depends on the rate `{rate}` through the {kind} `{name}`", span, hint)
            )
