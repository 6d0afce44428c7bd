"""The cross-reference pass: names, expressions and the relations between fields.

It reads the raw data of the file (not pydantic's result), so it runs and
reports even when pydantic found type errors elsewhere; values of the wrong
type are skipped here because pydantic has reported them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ..errors import Diagnostic
from ..expr import Expression
from ..source import SourceDocument
from .dependencies import find_cycles, topological_order
from .derived_quantities import refuse_derived_quantity_names
from .expression_checks import ExpressionChecks, parameter_defaults
from .expressions import ExpressionReader
from .dynamics import Constraint, Dynamics, assemble_dynamics
from .hamiltonian_sections import read_hamiltonian_sections, visible_names
from .bodies_section import read_mechanism
from .initial_values import InitialValues, read_initial_values
from .mass_properties import refuse_impossible_mass_properties
from .mechanism import Mechanism, has_spherical_joint
from .navigation import read_navigation
from .names import KIND, NAMED_SECTIONS, RATE_SUFFIX, article, did_you_mean, name_problem, rate_name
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
    names = _declared_names(source, diagnostics)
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
    references.inputs = _named_expressions(reader, "inputs", names["inputs"], signals)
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
    simulate = _section(source.data, "simulate")
    references.stop_conditions = read_stop_conditions(reader, simulate.get("stop_when"), signals)
    _check_simulation(source, simulate, diagnostics)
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
            forces={q: references.forces[q] for q in _section(source.data, "coordinates") if q in references.forces},
            constraints=tuple(references.constraints), mechanism=references.mechanism, sections=sections,
            vehicle=vehicle,
        )  # fmt: skip
    return references


def _read_definitions(reader: ExpressionReader, names: dict[str, set[str]], visible: set[str]) -> dict:
    definitions = _named_expressions(reader, "definitions", names["definitions"], visible)
    for name, expression in definitions.items():
        reader.refuse_names(
            ("definitions", name), expression, names["inputs"],
            f"definition `{name}` uses the input `{{name}}`; definitions cannot use inputs",
            f"make `{name}` an input, or move `{{name}}` to `definitions`",
        )  # fmt: skip
    return definitions


def _read_energies(reader: ExpressionReader, visible: set[str]) -> dict[str, Expression]:
    energies = _section(reader.source.data, "lagrangian")
    _check_lagrangian_form(reader.source, energies, reader.diagnostics)
    keys = ("kinetic", "potential", "L")
    parsed = {key: reader.read(("lagrangian", key), energies.get(key), visible) for key in keys}
    return {key: expression for key, expression in parsed.items() if expression is not None}


def _read_forces(reader: ExpressionReader, coordinates: set[str], visible: set[str]) -> dict[str, Expression]:
    forces: dict[str, Expression] = {}
    for name, value in _section(reader.source.data, "forces").items():
        if name not in _section(reader.source.data, "coordinates"):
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
    for name, value in _section(reader.source.data, "outputs").items():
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


def _declared_names(source: SourceDocument, diagnostics: list[Diagnostic]) -> dict[str, set[str]]:
    """The valid names of each section; bad and duplicate names are reported."""
    first: dict[str, tuple[str, str]] = {}
    names: dict[str, set[str]] = {}
    for section in NAMED_SECTIONS:
        names[section] = set()
        for name in _section(source.data, section):
            span = source.key_span((section, name))
            problem = name_problem(name)
            if problem is not None:
                diagnostics.append(Diagnostic(problem[0], span, problem[1]))
            elif name in first:
                earlier, where = first[name]
                diagnostics.append(
                    Diagnostic(
                        f"`{name}` is declared twice: as {article(KIND[section])} "
                        f"and as {article(KIND[earlier])} on line {where}",
                        span,
                        "each name may be declared once, in one section: rename one of them",
                    )
                )
                names[section].add(name)  # still known, so its uses are not reported too
            else:
                first[name] = (section, str(source.key_span((section, name)).line))
                names[section].add(name)
    coordinates = source.data.get("coordinates", ...)
    if (coordinates is None or coordinates == {}) and not has_spherical_joint(source.data):
        diagnostics.append(
            Diagnostic(
                "a model needs at least one coordinate",
                source.key_span(("coordinates",)),
                "add e.g. `x: {initial: 0.0, rate: 0.0}` under `coordinates:`",
            )
        )
    return names


def _named_expressions(
    reader: ExpressionReader, section: str, declared: set[str], visible: set[str]
) -> dict[str, Expression]:
    """Definitions or inputs: parsed, self-references and cycles reported, in dependency order."""
    kind = KIND[section]
    parsed: dict[str, Expression] = {}
    for name, value in _section(reader.source.data, section).items():
        if name in declared:
            expression = reader.read((section, name), value, visible)
            if expression is not None:
                parsed[name] = expression
    uses = {name: expression.names & parsed.keys() for name, expression in parsed.items()}
    for name, expression in parsed.items():
        reader.refuse_names(
            (section, name), expression, {name}, f"{kind} `{name}` refers to itself",
            f"{article(kind)} cannot use itself; write its expression in full",
        )  # fmt: skip
    for cycle in find_cycles(uses):
        span = reader.name_span((section, cycle[0]), parsed[cycle[0]], cycle[1])
        reader.diagnostics.append(
            Diagnostic(
                f"{section} form a cycle: " + " -> ".join(cycle),
                span,
                f"{article(kind)} cannot depend on itself, directly or through other {section}",
            )
        )
    return {name: parsed[name] for name in topological_order(uses)}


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


def _check_lagrangian_form(source: SourceDocument, energies: dict, diagnostics: list[Diagnostic]) -> None:
    if not isinstance(source.data.get("lagrangian"), dict):
        return  # pydantic reports a missing or malformed section
    given = {key for key in ("kinetic", "potential", "L") if energies.get(key) is not None}
    if "L" in given and given & {"kinetic", "potential"}:
        diagnostics.append(
            Diagnostic(
                "give either `L` or `kinetic` and `potential`, not both",
                source.key_span(("lagrangian", "L")),
                "remove `L`, or remove `kinetic` and `potential`",
            )
        )
    elif "L" not in given and "kinetic" not in given and not source.data.get("bodies"):
        what = "has a `potential` but no `kinetic`" if "potential" in given else "needs `kinetic` or `L`"
        diagnostics.append(
            Diagnostic(
                f"`lagrangian` {what}",
                source.key_span(("lagrangian",)),
                "write the kinetic energy as `kinetic:` (and `potential:`), or the Lagrangian as `L:`",
            )
        )


def _check_simulation(source: SourceDocument, settings: dict, diagnostics: list[Diagnostic]) -> None:
    duration, dt, step = (_positive(settings.get(key)) for key in ("duration", "dt", "step"))
    if duration is not None and dt is not None and dt > duration:
        diagnostics.append(
            Diagnostic(
                f"`dt` ({dt:g}) must not exceed `duration` ({duration:g})",
                source.span(("simulate", "dt")),
                "`dt` is the interval between logged samples: lower `dt` or raise `duration`",
            )
        )
    if duration is not None and dt is not None and not duration / dt < 2.0**62:
        diagnostics.append(
            Diagnostic(
                f"`duration`/`dt` = {duration:g}/{dt:g} = {duration / dt:.3g} output intervals, too many to store",
                source.span(("simulate", "dt")),
                "`dt` is the interval between logged samples: use a larger `dt` or a shorter `duration`",
            )
        )
    if step is not None and dt is not None and step > dt:
        diagnostics.append(
            Diagnostic(
                f"`step` ({step:g}) must not exceed `dt` ({dt:g})",
                source.span(("simulate", "step")),
                "rk4 takes at least one step per logged sample: use a `step` <= `dt`",
            )
        )


def _positive(value: Any) -> float | None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value) if math.isfinite(value) and value > 0 else None


def _section(data: dict, key: str) -> dict:
    value = data.get(key)
    return value if isinstance(value, dict) else {}
