"""The initial state x(0) of a compiled model at a run's parameters (no symbolic imports: used on warm starts).

Initial values written as expressions of the parameters (``initial: pi/2``,
``rate: sqrt(g/l)``) are evaluated again at the run's parameters; the Legendre
momenta p0 = M(q0) q̇0 come from the generated ``initial_momenta`` kernel at them.
"""

from __future__ import annotations

import numpy as np

from ..schema.dynamics import Hamiltonian, LegendreTransform, PortHamiltonian, Vehicle, simulated_plant
from ..schema.initial_values import initial_values_at
from ..schema.names import rate_name


def initial_values(model, p: np.ndarray) -> dict[str, float]:
    """Every initial value of ``model`` by name (``q``, ``q_dot``, ``p_q``, states) at the parameter vector ``p``."""
    values: dict[str, float] = {}
    for q, coordinate in model.coordinates.items():
        values[q], values[rate_name(q)] = coordinate.initial, coordinate.rate
    plant = simulated_plant(model.dynamics)
    if isinstance(plant, Hamiltonian):
        values.update({"p_" + q: plant.section.momenta.get(q, 0.0) for q in model.coordinates})
    if isinstance(plant, PortHamiltonian):
        values.update(plant.section.states)
    if isinstance(plant, Vehicle):
        values.update(plant.section.initial)
    if model.initial_expressions:
        values.update(initial_values_at(model, dict(zip(model.parameters, (float(v) for v in p)))))
    return values


def has_attitude_expressions(model) -> bool:
    """Whether a quaternion joint's initial value is an expression of the parameters (evaluated per run)."""
    from ..schema.dynamics import mechanism_of

    mechanism = mechanism_of(model.dynamics)
    return mechanism is not None and any(not isinstance(c, float) for body in mechanism.bodies
                                         for _, values in body.joint.initial for c in values)  # fmt: skip


def attitude_initial_values(model, p: np.ndarray) -> tuple[list[float], list[float]]:
    """The initial quaternions (normalised; from `zyx` by eq. 2.64; default the joint frame's attitude) and
    body angular velocities of the quaternion joints, body by body, at the parameter vector ``p``."""
    from ..schema.dynamics import mechanism_of

    mechanism = mechanism_of(model.dynamics)
    if mechanism is None or not any(body.joint.attitude == "quaternion" for body in mechanism.bodies):
        return [], []  # (without importing kinematics, symengine with it: a warm start needs neither)
    from ..expr import evaluate
    from ..kinematics.quaternion import from_zyx, normalised

    at = dict(zip(model.parameters, (float(v) for v in p)))
    number = lambda c: c if isinstance(c, float) else float(evaluate(c, at))  # noqa: E731
    quaternions: list[float] = []
    omegas: list[float] = []
    for body in mechanism.bodies:
        if body.joint.attitude != "quaternion":
            continue
        given = {key: [number(c) for c in values] for key, values in body.joint.initial}
        q = given.get("quaternion") or (from_zyx(*given["zyx"]) if "zyx" in given else (1.0, 0.0, 0.0, 0.0))
        quaternions += list(normalised(q))
        omegas += given.get("angular_velocity", [0.0, 0.0, 0.0])
    return quaternions, omegas


def initial_state(model, module, p: np.ndarray) -> np.ndarray:
    """x(0) at the parameter vector ``p``, in the layout of the generated module."""
    values = initial_values(model, p)
    plant = simulated_plant(model.dynamics)
    if isinstance(plant, PortHamiltonian):
        return np.array([values[x] for x in plant.section.states], dtype=np.float64)
    if isinstance(plant, Vehicle):
        return _vehicle_state(plant.section, values)
    q0 = [values[q] for q in model.coordinates]
    if isinstance(plant, Hamiltonian):
        return np.array(q0 + [values["p_" + q] for q in model.coordinates], dtype=np.float64)
    rates = [values[rate_name(q)] for q in model.coordinates]
    quaternions, omegas = attitude_initial_values(model, p)
    if quaternions:
        return np.array(q0 + quaternions + rates + omegas, dtype=np.float64)
    if isinstance(plant, LegendreTransform):
        momenta = np.zeros(len(q0))
        module.initial_momenta(0.0, np.array(q0 + rates, dtype=np.float64), np.asarray(p, dtype=np.float64), momenta)
        return np.array(q0 + list(momenta), dtype=np.float64)
    return np.array(q0 + rates, dtype=np.float64)


def _vehicle_state(section, values: dict[str, float]) -> np.ndarray:
    """(η, ν) of a vehicle: a quaternion attitude from the initial ZYX angles (eq. 2.64), others as given (0)."""
    from ..kinematics.quaternion import from_zyx

    state = []
    for name in section.positions:
        if name == "qw":
            state.extend(from_zyx(*(values.get(a, 0.0) for a in ("phi", "theta", "psi"))))
        elif name not in ("qx", "qy", "qz"):
            state.append(values.get(name, 0.0))
    state.extend(values.get(v, 0.0) for v in section.dof)
    state.extend(values.get(a.name, 0.0) for a in section.actuators)
    return np.array(state, dtype=np.float64)
