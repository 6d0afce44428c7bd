"""Stage 3: the symbolic system of a validated model, built by the builder of its dynamics kind.

``build_system`` looks the kind of ``model.dynamics`` up in ``mechc.formulations.FORMULATIONS``;
the builders here are those of the Lagrangian kinds and of the wrappers (a Legendre
transform and IDA-PBC build their plant, then mark the system with themselves).
"""

from __future__ import annotations

from dataclasses import replace

import symengine as se

from ..expr.symbolic import to_symengine
from .mechanical_system import ConstraintExpression, MechanicalSystem, StopExpression
from .port_hamiltonian_system import build_ida_pbc_target


def build_system(model):
    """The ``MechanicalSystem`` or ``PortHamiltonianSystem`` of ``model``, by the kind of its dynamics."""
    return build_dynamics(model, model.dynamics)


def build_dynamics(model, dynamics):
    """The system of ``dynamics`` (the model's, or a plant inside it)."""
    from ..formulations import FORMULATIONS

    return FORMULATIONS[dynamics.kind].build(model, dynamics)


def build_lagrangian_system(model, dynamics) -> MechanicalSystem:
    """Symbols for t, q, q_dot and parameters; definitions and inputs substituted in place."""
    time = se.Symbol("t")
    coordinate_names = tuple(model.coordinates)
    coordinates = tuple(se.Symbol(name) for name in coordinate_names)
    rates = tuple(se.Symbol(f"{name}_dot") for name in coordinate_names)
    parameter_names = tuple(model.parameters)
    parameters = tuple(se.Symbol(name) for name in parameter_names)

    symbols: dict[str, se.Basic] = {"t": time}
    symbols.update(zip(coordinate_names, coordinates))
    symbols.update((f"{n}_dot", r) for n, r in zip(coordinate_names, rates))
    symbols.update(zip(parameter_names, parameters))
    inputs = _resolve_named({**getattr(model, "tables", {}), **model.definitions, **model.inputs}, symbols)
    named_inputs = {name: inputs[name] for name in model.inputs}

    def build(expression):
        return to_symengine(expression, symbols)

    energy = dynamics.energy
    if energy.lagrangian is not None:
        lagrangian = build(energy.lagrangian)
        at_rest = {rate: se.Integer(0) for rate in rates}
        potential = -lagrangian.xreplace(at_rest)
        kinetic = lagrangian + potential
    else:
        kinetic = build(energy.kinetic) if energy.kinetic is not None else se.Integer(0)
        potential = build(energy.potential) if energy.potential is not None else se.Integer(0)
        lagrangian = kinetic - potential

    forces = tuple(
        build(dynamics.forces[name]) if name in dynamics.forces else se.Integer(0) for name in coordinate_names
    )
    outputs = {name: build(expression) for name, expression in model.outputs.items()}
    stops = tuple(
        StopExpression(stop.name, build(stop.expression), stop.direction) for stop in model.stop_conditions
    ) + table_stops(model, symbols)
    return MechanicalSystem(
        name=model.name,
        time=time,
        coordinates=coordinates,
        rates=rates,
        coordinate_names=coordinate_names,
        parameters=parameters,
        parameter_names=parameter_names,
        lagrangian=lagrangian,
        kinetic=kinetic,
        potential=potential,
        forces=forces,
        inputs=named_inputs,
        outputs=outputs,
        stop_conditions=stops,
        dynamics=dynamics,
        symbols=symbols,
        energy_key=energy.key,
        constraints=tuple(
            ConstraintExpression(c.name, c.kind, build(c.expression), c.alpha, c.beta, c.index)
            for c in dynamics.constraints
        ),
    )


def build_bodies_system(model, dynamics) -> MechanicalSystem:
    """The Lagrangian system of the hand-written terms, with the bodies' energies, M, p and loads added."""
    from .rigid_bodies import with_mechanism

    system = build_lagrangian_system(model, dynamics)
    return with_mechanism(system, dynamics.mechanism, system.symbols)


def build_hamiltonian_system(model, dynamics):
    """x = (q, p) with the canonical J, R = diag(0, D) and f = (0, Q) (eqs. 4.166, 4.177, 4.148)."""
    from .port_hamiltonian_system import build_canonical_hamiltonian_system

    return build_canonical_hamiltonian_system(model, dynamics, _resolve_named)


def build_port_hamiltonian_system(model, dynamics):
    """The states, H, J, R, g and port inputs as given (eq. 4.172)."""
    from .port_hamiltonian_system import build_general_port_hamiltonian_system

    return build_general_port_hamiltonian_system(model, dynamics, _resolve_named)


def build_legendre_system(model, dynamics):
    """The system of the Lagrangian plant, to be derived in (q, p)."""
    return replace(build_dynamics(model, dynamics.plant), dynamics=dynamics)


def build_ida_pbc_system(model, dynamics):
    """The system of the plant with the IDA-PBC target (H_d or V_d, G, D_d, q*) in its symbols."""
    plant = build_dynamics(model, dynamics.plant)
    symbols = plant.symbols

    def build(expression):
        return to_symengine(expression, symbols)

    return replace(plant, dynamics=dynamics, controller=build_ida_pbc_target(dynamics.controller, build, symbols, model))


def _build_named(item, symbols):
    """A definition or input (an Expression), or a table (its interpolation at its inputs)."""
    from ..schema.tables import Table

    if isinstance(item, Table):
        from .table_lookup import table_expression

        return table_expression(item, symbols)
    return to_symengine(item, symbols)


def table_stops(model, symbols) -> tuple:
    """The stop conditions `<table>_outside` of the tables with `outside: error`."""
    from .table_lookup import outside_stops

    return tuple(s for table in getattr(model, "tables", {}).values() for s in outside_stops(table, symbols))


def _resolve_named(expressions: dict, symbols: dict) -> dict:
    """Build definitions and inputs in dependency order, each inlined into ``symbols``.

    Validation orders them so that each comes after those it uses, so one pass in
    that order resolves every name (thousands of definitions cost linear time); a
    later pass picks up any that came too early. Validation has refused cycles.
    """
    pending = dict(expressions)
    resolved: dict[str, se.Basic] = {}
    while pending:
        progressed = False
        for name, expression in list(pending.items()):
            if all(n in symbols for n in expression.names):
                resolved[name] = symbols[name] = _build_named(pending.pop(name), symbols)
                progressed = True
        if not progressed:  # pragma: no cover - validation refuses cycles
            raise AssertionError(f"unresolvable definitions: {sorted(pending)}")
    return resolved
