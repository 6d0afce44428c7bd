"""The symbolic port-Hamiltonian system ẋ = (J − R) ∂H/∂x + g u + f (notes eqs. 4.165–4.176).

Both Hamiltonian and port-Hamiltonian models become this one object:

* a ``hamiltonian`` model in x = (q, p) has the canonical J = [[0, I], [−I, 0]]
  (eq. 4.166, in the state order q then p), R = [[0, 0], [0, D]] for the damping of
  eq. (4.177), and its generalised forces Q as f = (0, Q) (eq. 4.148);
* a ``port_hamiltonian`` model gives x, H, J, R, g and the inputs u directly.

``controller`` holds the IDA-PBC section built into symengine objects (or ``None``); the
forces it synthesises join ``force`` before deriving (``derive.ida_pbc.derive_ida_pbc``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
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
    dynamics: Any = None  # the model's spec (``schema.dynamics``): its ``kind`` picks the derivation
    symbols: Mapping[str, Any] = field(default_factory=dict)  # every name of the model's expressions
    controller: IdaPbcTarget | None = None
    damping: tuple[tuple[Any, ...], ...] | None = None
    parameter_values: tuple[float, ...] = ()
    initial_state: tuple[float, ...] = ()
    observed_extra: dict[str, Any] = field(default_factory=dict)  # further logged quantities (IDA-PBC: H_d, β)


def build_canonical_hamiltonian_system(model, dynamics, resolve_named) -> PortHamiltonianSystem:
    """A `hamiltonian` model in x = (q, p): J canonical (4.166), R = diag(0, D) (4.177), f = (0, Q) (4.148)."""
    coordinate_names = tuple(model.coordinates)
    state_names = coordinate_names + tuple(f"p_{q}" for q in coordinate_names)
    build, matrix, symbols, common = _common(model, dynamics, state_names, resolve_named)
    section = dynamics.section
    N, n = len(state_names), len(coordinate_names)
    zero = se.Integer(0)
    H = build(section.H)
    damping = matrix(section.damping) if section.damping else None
    J = tuple(
        tuple(se.Integer(1) if j == i + n else se.Integer(-1) if i == j + n else zero for j in range(N))
        for i in range(N)
    )
    R = tuple(
        tuple(damping[i - n][j - n] if damping and i >= n and j >= n else zero for j in range(N))
        for i in range(N)
    )
    forces = tuple(build(dynamics.forces[q]) if q in dynamics.forces else zero for q in coordinate_names)
    momenta = section.momenta
    initial = tuple(c.initial for c in model.coordinates.values()) + tuple(momenta.get(q, 0.0) for q in model.coordinates)
    return PortHamiltonianSystem(
        kind="hamiltonian", coordinate_names=coordinate_names, hamiltonian=H, J=J, R=R,
        g=tuple(() for _ in range(N)), port_inputs=(), port_input_names=(), force=(zero,) * n + forces,
        n_coordinates=n, damping=damping, initial_state=initial, **common,
    )  # fmt: skip


def build_general_port_hamiltonian_system(model, dynamics, resolve_named) -> PortHamiltonianSystem:
    """A `port_hamiltonian` model: its states, H, J, R (default 0), g and port inputs as given (4.172)."""
    section = dynamics.section
    state_names = tuple(section.states)
    build, matrix, symbols, common = _common(model, dynamics, state_names, resolve_named)
    N = len(state_names)
    zero = se.Integer(0)
    port_names = tuple(section.inputs)
    return PortHamiltonianSystem(
        kind="port_hamiltonian", coordinate_names=(), hamiltonian=build(section.H), J=matrix(section.J),
        R=matrix(section.R) if section.R is not None else tuple((zero,) * N for _ in range(N)),
        g=matrix(section.g) if section.g is not None else tuple(() for _ in range(N)),
        port_inputs=tuple(common["inputs"][u] for u in port_names), port_input_names=port_names,
        force=(zero,) * N, n_coordinates=0, initial_state=tuple(section.states.values()), **common,
    )  # fmt: skip


def table_stops(model, symbols) -> tuple:
    from .build import table_stops as stops

    return stops(model, symbols)


def _common(model, dynamics, state_names, resolve_named):
    """Symbols for t, the state and the parameters (definitions and inputs inlined), and the fields they give."""
    time = se.Symbol("t")
    parameter_names = tuple(model.parameters)
    parameters = tuple(se.Symbol(name) for name in parameter_names)
    state = tuple(se.Symbol(name) for name in state_names)
    symbols: dict[str, Any] = {"t": time, **dict(zip(state_names, state)), **dict(zip(parameter_names, parameters))}
    inputs = resolve_named({**getattr(model, "tables", {}), **model.definitions, **model.inputs}, symbols)
    named_inputs = {name: inputs[name] for name in model.inputs}

    def build(expression):
        return to_symengine(expression, symbols)

    def matrix(rows):
        return tuple(tuple(build(e) for e in row) for row in rows)

    common = dict(
        name=model.name,
        time=time,
        state=state,
        state_names=state_names,
        parameters=parameters,
        parameter_names=parameter_names,
        inputs=named_inputs,
        outputs={name: build(e) for name, e in model.outputs.items()},
        stop_conditions=tuple(StopExpression(s.name, build(s.expression), s.direction) for s in model.stop_conditions)
        + table_stops(model, symbols),
        parameter_values=tuple(model.parameters[name].value for name in parameter_names),
        dynamics=dynamics,
        symbols=symbols,
    )
    return build, matrix, symbols, common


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
