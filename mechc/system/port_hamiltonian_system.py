"""The symbolic port-Hamiltonian system ẋ = (J − R) ∂H/∂x + g u + f (notes eqs. 4.165–4.176).

Both Hamiltonian and port-Hamiltonian models become this one object:

* a ``hamiltonian`` model in x = (q, p) has the canonical J = [[0, I], [−I, 0]]
  (eq. 4.166, in the state order q then p), R = [[0, 0], [0, D]] for the damping of
  eq. (4.177), and its generalised forces Q as f = (0, Q) (eq. 4.148);
* a ``port_hamiltonian`` model gives x, H, J, R, g and the inputs u directly.

``controller`` holds the IDA-PBC section built into symengine objects (or ``None``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import symengine as se

from ..expr.symbolic import to_symengine
from .mechanical_system import StopExpression


@dataclass(frozen=True)
class IdaPbcTarget:
    """G (n x m), control names, H_d or V_d, D_d (or None) and q* (coordinate symbol -> expression)."""

    G: tuple[tuple[Any, ...], ...]
    controls: tuple[str, ...]
    V_d: Any
    H_d: Any
    D_d: tuple[tuple[Any, ...], ...] | None
    equilibrium: dict[Any, Any]
    parameter_values: dict[Any, float] | None = None


@dataclass(frozen=True)
class PortHamiltonianSystem:
    """ẋ = (J − R) ∂H/∂x + g u + f; ``n_coordinates`` > 0 when x = (q, p) is canonical."""

    kind: str
    name: str
    time: Any
    state: tuple[Any, ...]
    state_names: tuple[str, ...]
    coordinate_names: tuple[str, ...]
    parameters: tuple[Any, ...]
    parameter_names: tuple[str, ...]
    hamiltonian: Any
    J: tuple[tuple[Any, ...], ...]
    R: tuple[tuple[Any, ...], ...]
    g: tuple[tuple[Any, ...], ...]
    port_inputs: tuple[Any, ...]
    port_input_names: tuple[str, ...]
    force: tuple[Any, ...]
    n_coordinates: int
    inputs: dict[str, Any]
    outputs: dict[str, Any]
    stop_conditions: tuple[StopExpression, ...]
    controller: IdaPbcTarget | None = None
    damping: tuple[tuple[Any, ...], ...] | None = None
    parameter_values: tuple[float, ...] = ()
    initial_state: tuple[float, ...] = ()


def build_port_hamiltonian_system(model, resolve_named) -> PortHamiltonianSystem:
    """Symbols for t, the state and the parameters; definitions and inputs inlined."""
    sections = model.hamiltonian_sections
    time = se.Symbol("t")
    parameter_names = tuple(model.parameters)
    parameters = tuple(se.Symbol(name) for name in parameter_names)
    if sections.hamiltonian is not None:
        coordinate_names = tuple(model.coordinates)
        state_names = coordinate_names + tuple(f"p_{q}" for q in coordinate_names)
    else:
        coordinate_names = ()
        state_names = tuple(sections.port_hamiltonian.states)
    state = tuple(se.Symbol(name) for name in state_names)
    symbols: dict[str, Any] = {"t": time, **dict(zip(state_names, state)), **dict(zip(parameter_names, parameters))}
    inputs = resolve_named({**model.definitions, **model.inputs}, symbols)
    named_inputs = {name: inputs[name] for name in model.inputs}

    def build(expression):
        return to_symengine(expression, symbols)

    def matrix(rows):
        return tuple(tuple(build(e) for e in row) for row in rows)

    N = len(state)
    zero = se.Integer(0)
    damping = None
    if sections.hamiltonian is not None:
        n = len(coordinate_names)
        H = build(sections.hamiltonian.H)
        damping = matrix(sections.hamiltonian.damping) if sections.hamiltonian.damping else None
        J = tuple(
            tuple(se.Integer(1) if j == i + n else se.Integer(-1) if i == j + n else zero for j in range(N))
            for i in range(N)
        )
        R = tuple(
            tuple(damping[i - n][j - n] if damping and i >= n and j >= n else zero for j in range(N))
            for i in range(N)
        )
        g: tuple = tuple(() for _ in range(N))
        port_inputs: tuple = ()
        port_names: tuple = ()
        forces = tuple(build(model.forces[q]) if q in model.forces else zero for q in coordinate_names)
        force = (zero,) * n + forces
        kind = "hamiltonian"
    else:
        n = 0
        phs = sections.port_hamiltonian
        H = build(phs.H)
        J = matrix(phs.J)
        R = matrix(phs.R) if phs.R is not None else tuple((zero,) * N for _ in range(N))
        g = matrix(phs.g) if phs.g is not None else tuple(() for _ in range(N))
        port_names = tuple(phs.inputs)
        port_inputs = tuple(named_inputs[u] for u in port_names)
        force = (zero,) * N
        kind = "port_hamiltonian"
    controller = None
    if sections.ida_pbc is not None:
        controller = build_ida_pbc_target(sections.ida_pbc, build, symbols, model)
    return PortHamiltonianSystem(
        kind=kind,
        name=model.name,
        time=time,
        state=state,
        state_names=state_names,
        coordinate_names=coordinate_names,
        parameters=parameters,
        parameter_names=parameter_names,
        hamiltonian=H,
        J=J,
        R=R,
        g=g,
        port_inputs=port_inputs,
        port_input_names=port_names,
        force=force,
        n_coordinates=n,
        inputs=named_inputs,
        outputs={name: build(e) for name, e in model.outputs.items()},
        stop_conditions=tuple(StopExpression(s.name, build(s.expression), s.direction) for s in model.stop_conditions),
        controller=controller,
        damping=damping,
        parameter_values=tuple(model.parameters[name].value for name in parameter_names),
        initial_state=_initial_state(model),
    )


def _initial_state(model) -> tuple[float, ...]:
    """x(0): (q(0), p(0)) for a Hamiltonian model, the states' values for a port-Hamiltonian one."""
    sections = model.hamiltonian_sections
    if sections.hamiltonian is not None:
        momenta = sections.hamiltonian.momenta
        return tuple(c.initial for c in model.coordinates.values()) + tuple(
            momenta.get(q, 0.0) for q in model.coordinates
        )
    return tuple(sections.port_hamiltonian.states.values())


def build_ida_pbc_target(section, build, symbols, model) -> IdaPbcTarget:
    """The IDA-PBC section as symengine objects (shared by Lagrangian and Hamiltonian plants)."""
    return IdaPbcTarget(
        G=tuple(tuple(build(e) for e in row) for row in section.G),
        controls=tuple(section.controls),
        V_d=build(section.V_d) if section.V_d is not None else None,
        H_d=build(section.H_d) if section.H_d is not None else None,
        D_d=tuple(tuple(build(e) for e in row) for row in section.D_d) if section.D_d is not None else None,
        equilibrium={symbols[q]: build(e) for q, e in section.equilibrium.items()},
        parameter_values={symbols[name]: p.value for name, p in model.parameters.items()},
    )
