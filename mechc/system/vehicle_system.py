"""The symbolic system of a `vehicle:` model: its state η, ν, mass properties and force blocks.

The state symbols are the section's names (``schema/vehicle_section.py``); with a quaternion
attitude the names `phi`, `theta`, `psi` stand for the ZYX angles of q (eq. 2.64) in every
expression. Each force block of the section becomes a body-axes vector over the vehicle's DOF
here (``force_blocks.py``); ``derive/newton_euler.py`` assembles the equations of motion.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import symengine as se

from ..expr.symbolic import to_symengine
from ..kinematics import quaternion
from ..kinematics.rotation import zyx
from ..kinematics.vehicle_matrices import zyx_of_quaternion
from ..schema.vehicle_states import EULER, QUATERNION, VELOCITIES
from .mechanical_system import StopExpression


@dataclass(frozen=True)
class VehicleSystem:
    """η (``positions``), ν (``velocities``, the DOF), the constants and the blocks, as symengine objects."""

    name: str
    time: Any
    positions: tuple[Any, ...]
    position_names: tuple[str, ...]
    velocities: tuple[Any, ...]
    velocity_names: tuple[str, ...]
    attitude: str
    parameters: tuple[Any, ...]
    parameter_names: tuple[str, ...]
    mass: Any
    centre_of_mass: tuple[Any, ...]
    inertia_b: tuple[tuple[Any, ...], ...]  # about B (moved by 3.42 when given about C)
    angles: tuple[Any, Any, Any]  # (φ, θ, ψ): states, zeros for absent DOF, or of the quaternion
    rotation: tuple[tuple[Any, ...], ...]  # R_b^n of the attitude (2.64, or R(q))
    relative_velocities: tuple[Any, ...]  # ν_r = ν − ν_c over the DOF (ν without a `flow`)
    actuators: tuple[Any, ...]  # the actuator states δ
    actuator_rates: tuple[Any, ...]  # δ̇ of each
    section: Any
    build: Any  # Expression -> symengine, with the model's symbols
    inputs: dict[str, Any]
    outputs: dict[str, Any]
    stop_conditions: tuple[StopExpression, ...]
    dynamics: Any = None
    symbols: Mapping[str, Any] = field(default_factory=dict)

    @property
    def nu6(self) -> tuple[Any, ...]:
        """ν with zeros for the velocities the vehicle does not have."""
        given = dict(zip(self.velocity_names, self.velocities))
        return tuple(given.get(n, se.Integer(0)) for n in VELOCITIES)


def build_vehicle_system(model, dynamics) -> VehicleSystem:
    """Symbols for t, η, ν and the parameters; definitions and inputs inlined; mass properties built."""
    from .build import _resolve_named, table_stops

    section = dynamics.section
    time = se.Symbol("t")
    positions = tuple(se.Symbol(n) for n in section.positions)
    velocities = tuple(se.Symbol(n) for n in section.dof)
    parameter_names = tuple(model.parameters)
    parameters = tuple(se.Symbol(n) for n in parameter_names)
    symbols: dict[str, Any] = {"t": time, **dict(zip(section.positions, positions)),
                               **dict(zip(section.dof, velocities)), **dict(zip(parameter_names, parameters))}  # fmt: skip
    zero = se.Integer(0)
    if section.attitude == "quaternion" and QUATERNION[0] in section.positions:
        angles = zyx_of_quaternion(tuple(symbols[n] for n in QUATERNION))
        symbols.update(zip(EULER, angles))
    else:
        angles = tuple(symbols.get(n, zero) for n in EULER)
    rotation = quaternion.rotation(tuple(symbols[n] for n in QUATERNION)) if QUATERNION[0] in section.positions \
        else zyx(*angles)  # fmt: skip
    actuators = tuple(se.Symbol(a.name) for a in section.actuators)
    symbols.update((a.name, x) for a, x in zip(section.actuators, actuators))
    given = dict(zip(section.dof, velocities))
    nu6 = tuple(given.get(n, zero) for n in VELOCITIES)
    relative6 = nu6
    if section.flow_velocity is not None:
        flow_n = tuple(to_symengine(c, symbols) for c in section.flow_velocity)
        flow_b = tuple(sum((rotation[i][k] * flow_n[i] for i in range(3)), zero) for k in range(3))  # Rᵀ v_c^n
        relative6 = tuple(nu6[k] - flow_b[k] for k in range(3)) + nu6[3:]
        u_r, v_r, w_r = relative6[:3]
        density = to_symengine(section.flow_density, symbols)
        speed_squared = u_r**2 + v_r**2 + w_r**2
        symbols.update(u_r=u_r, v_r=v_r, w_r=w_r, V_T=se.sqrt(speed_squared), alpha=se.atan2(w_r, u_r),
                       beta=se.atan2(v_r, se.sqrt(u_r**2 + w_r**2)), qbar=density * speed_squared / 2)  # fmt: skip
    # Tables are names like definitions (an aircraft's coefficients over alpha): resolved with them.
    inputs = _resolve_named({**getattr(model, "tables", {}), **model.definitions, **model.inputs}, symbols)

    def build(expression):
        return to_symengine(expression, symbols)

    m = build(section.mass)
    r = tuple(build(c) for c in section.centre_of_mass)
    inertia = tuple(tuple(build(e) for e in row) for row in section.inertia)
    if section.inertia_about == "centre_of_mass":  # I_B = I_C − m S²(r_C/B) (3.42)
        rr = sum((c * c for c in r), zero)
        inertia = tuple(tuple(inertia[i][j] - m * (r[i] * r[j] - (rr if i == j else zero)) for j in range(3))
                        for i in range(3))  # fmt: skip
    return VehicleSystem(
        rotation=rotation, relative_velocities=tuple(relative6[VELOCITIES.index(n)] for n in section.dof),
        actuators=actuators,
        actuator_rates=tuple(_actuator_rate(a, x, build) for a, x in zip(section.actuators, actuators)),
        name=model.name, time=time, positions=positions, position_names=section.positions, velocities=velocities,
        velocity_names=section.dof, attitude=section.attitude, parameters=parameters,
        parameter_names=parameter_names, mass=m, centre_of_mass=r, inertia_b=inertia, angles=tuple(angles),
        section=section, build=build, inputs={n: inputs[n] for n in model.inputs},
        outputs={n: build(e) for n, e in model.outputs.items()},
        stop_conditions=tuple(StopExpression(s.name, build(s.expression), s.direction) for s in model.stop_conditions)
        + table_stops(model, symbols),
        dynamics=dynamics, symbols=symbols,
    )  # fmt: skip


def _actuator_rate(actuator, state, build):
    """δ̇ = clip((clip(command, limits) − δ) / T, −rate_limit, rate_limit)."""
    command = build(actuator.command)
    if actuator.limits is not None:
        low, high = (build(b) for b in actuator.limits)
        command = se.Min(se.Max(command, low), high)
    rate = (command - state) / build(actuator.time_constant)
    if actuator.rate_limit is not None:
        limit = build(actuator.rate_limit)
        rate = se.Min(se.Max(rate, -limit), limit)
    return rate
