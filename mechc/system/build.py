"""Build the symbolic :class:`MechanicalSystem` from a validated model."""

from __future__ import annotations

import symengine as se

from ..expr.symbolic import to_symengine
from .mechanical_system import MechanicalSystem, StopExpression
from .port_hamiltonian_system import build_ida_pbc_target, build_port_hamiltonian_system
from .mechanical_system import ConstraintExpression, MechanicalSystem, StopExpression


def build_system(model) -> MechanicalSystem:
    """Symbols for t, q, q_dot and parameters; definitions and inputs substituted in place."""
    sections = getattr(model, "hamiltonian_sections", None)
    if sections is not None and (sections.hamiltonian is not None or sections.port_hamiltonian is not None):
        return build_port_hamiltonian_system(model, _resolve_named)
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
    inputs = _resolve_named({**model.definitions, **model.inputs}, symbols)
    named_inputs = {name: inputs[name] for name in model.inputs}

    def build(expression):
        return to_symengine(expression, symbols)

    if model.lagrangian is not None:
        lagrangian = build(model.lagrangian)
        at_rest = {rate: se.Integer(0) for rate in rates}
        potential = -lagrangian.xreplace(at_rest)
        kinetic = lagrangian + potential
    else:
        kinetic = build(model.kinetic) if model.kinetic is not None else se.Integer(0)
        potential = build(model.potential) if model.potential is not None else se.Integer(0)
        lagrangian = kinetic - potential

    forces = tuple(
        build(model.forces[name]) if name in model.forces else se.Integer(0) for name in coordinate_names
    )
    outputs = {name: build(expression) for name, expression in model.outputs.items()}
    stops = tuple(
        StopExpression(stop.name, build(stop.expression), stop.direction) for stop in model.stop_conditions
    )
    system = MechanicalSystem(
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
        energy_key="L" if model.lagrangian is not None else "kinetic",
        formulation=sections.formulation if sections is not None else "lagrange",
        controller=build_ida_pbc_target(sections.ida_pbc, build, symbols, model) if sections and sections.ida_pbc else None,
        constraints=tuple(
            ConstraintExpression(c.name, c.kind, build(c.expression), c.alpha, c.beta, c.index)
            for c in getattr(model, "constraints", ())
        ),
    )
    if getattr(model, "mechanism", None) is not None:
        from .rigid_bodies import with_mechanism

        system = with_mechanism(system, model.mechanism, symbols)
    return system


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
                resolved[name] = symbols[name] = to_symengine(pending.pop(name), symbols)
                progressed = True
        if not progressed:  # pragma: no cover - validation refuses cycles
            raise AssertionError(f"unresolvable definitions: {sorted(pending)}")
    return resolved
