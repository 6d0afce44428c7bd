"""Energies, mass matrix and momenta of a tree of rigid bodies (notes §4.3, §4.6).

For each body the centre-of-mass velocity and the body angular velocity are linear
in the rates, v_C = J_v q̇ + ∂r_C/∂t and ω^b = J_ω q̇ + ω₀ (J_v = ∂r_C/∂q, J_ω = ∂ω^b/∂q̇:
cheap, the expressions are linear in q̇). Then

    T = Σ ½ m v_Cᵀ v_C + ½ ω^bᵀ I_C ω^b                                   (4.48–4.49)
    V = −Σ m gᵀ r_C                                                         (4.55)
    M = Σ m J_vᵀ J_v + J_ωᵀ I_C J_ω,   p = ∂T/∂q̇ = Σ m J_vᵀ v_C + J_ωᵀ I_C ω^b

so the Lagrange derivation gets M and p without differentiating one large T twice.

With velocities u that are not the rates of the positions (a quaternion attitude with its
body angular velocity ω, q̇ = N(q) u, ``derive/state_layout.py``) the same formulas hold with
the partial velocities J_v = ∂v_C/∂u, J_ω = ∂ω^b/∂u (Kane's method) and p = ∂T/∂u: the
functions take ``position_rates`` q̇ = N(q) u, and ``rates`` are then the velocities u.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import symengine as se

from ._linear import ZERO, add, dot, mat_vec
from .tree import Body, Frame, time_derivative


@dataclass(frozen=True)
class BodyMotion:
    """Velocity Jacobians of one body: ``linear[i]`` = ∂v_C/∂q̇_i, ``angular[i]`` = ∂ω^b/∂q̇_i (None if zero)."""

    centre: tuple
    velocity: tuple
    angular_velocity: tuple
    linear: tuple
    angular: tuple


@dataclass(frozen=True)
class RigidBodyEnergy:
    kinetic: Any
    potential: Any
    mass_matrix: tuple
    momenta: tuple
    motions: dict
    hamiltonian: Any  # pᵀq̇ − L in compact form, see rigid_body_energy


def body_motion(body: Body, frame: Frame, coordinates, rates, time, position_rates=None) -> BodyMotion:
    """r_C = r + R c, its velocity and the Jacobians J_v, J_ω of one body (per velocity in ``rates``)."""
    centre = centre_of_mass(body, frame)
    used = set().union(*(c.free_symbols for c in centre))
    if position_rates is None:
        linear = tuple(
            tuple(c.diff(q) for c in centre) if q in used else None for q in coordinates
        )
        velocity = tuple(
            sum((j[k] * qd for j, qd in zip(linear, rates) if j is not None), centre[k].diff(time) if time in used else ZERO)
            for k in range(3)
        )
    else:
        velocity = tuple(time_derivative(c, coordinates, position_rates, time) for c in centre)
        velocity_used = set().union(*(c.free_symbols for c in velocity))
        linear = tuple(tuple(c.diff(u) for c in velocity) if u in velocity_used else None for u in rates)
    omega = frame.angular_velocity
    omega_used = set().union(*(w.free_symbols for w in omega))
    angular = tuple(tuple(w.diff(qd) for w in omega) if qd in omega_used else None for qd in rates)
    return BodyMotion(centre, velocity, omega, linear, angular)


def centre_of_mass(body: Body, frame: Frame) -> tuple:
    """r_C = r + R c: the body's centre of mass in the world."""
    return add(frame.origin, mat_vec(frame.rotation, body.centre_of_mass))


def gravity_potential(bodies: Sequence[Body], frames: dict[str, Frame], gravity):
    """V = −Σ m gᵀ r_C (4.55), the same expression as ``rigid_body_energy``'s, without the velocities."""
    potential = ZERO
    for body in bodies:
        potential -= body.mass * dot(gravity, centre_of_mass(body, frames[body.name]))
    return potential


def _is_zero(v) -> bool:
    return v is None or all(c == ZERO for c in v)


def _rotational(inertia, u, v):
    """uᵀ I v, skipping zero entries of I."""
    total = ZERO
    for i in range(3):
        if u[i] == ZERO:
            continue
        for j in range(3):
            if inertia[i][j] != ZERO and v[j] != ZERO:
                total += u[i] * inertia[i][j] * v[j]
    return total


def rigid_body_energy(bodies: Sequence[Body], frames: dict[str, Frame], coordinates, rates, time, gravity,
                      position_rates=None) -> RigidBodyEnergy:  # fmt: skip
    """T (4.48), V (4.55), M = Σ Jᵀ M_body J and p = ∂T/∂q̇ (∂T/∂u) of the whole tree."""
    n = len(rates)
    kinetic, potential, hamiltonian = ZERO, ZERO, ZERO
    mass = [[ZERO] * n for _ in range(n)]
    momenta = [ZERO] * n
    motions = {}
    for body in bodies:
        motion = body_motion(body, frames[body.name], coordinates, rates, time, position_rates)
        motions[body.name] = motion
        m, inertia = body.mass, body.inertia
        kinetic += m * dot(motion.velocity, motion.velocity) / 2 + _rotational(inertia, motion.angular_velocity,
                                                                               motion.angular_velocity) / 2
        potential -= m * dot(gravity, motion.centre)
        hamiltonian += _hamiltonian_part(body, motion, rates)
        for i in range(n):
            Ji, Wi = motion.linear[i], motion.angular[i]
            if _is_zero(Ji) and _is_zero(Wi):
                continue
            if not _is_zero(Ji):
                momenta[i] += m * dot(Ji, motion.velocity)
            if not _is_zero(Wi):
                momenta[i] += _rotational(inertia, Wi, motion.angular_velocity)
            for j in range(i + 1):
                Jj, Wj = motion.linear[j], motion.angular[j]
                if not (_is_zero(Ji) or _is_zero(Jj)):
                    mass[i][j] += m * dot(Ji, Jj)
                if not (_is_zero(Wi) or _is_zero(Wj)):
                    mass[i][j] += _rotational(inertia, Wi, Wj)
    for i in range(n):
        for j in range(i + 1, n):
            mass[i][j] = mass[j][i]
    return RigidBodyEnergy(kinetic, potential, tuple(map(tuple, mass)), tuple(momenta), motions, hamiltonian + potential)


def _hamiltonian_part(body: Body, motion: BodyMotion, rates):
    """pᵀq̇ − T of one body: with v = J q̇ + b, it is ½|J q̇|²_M − ½|b|²_M (the energy function, 4.141).

    Written per body it stays as small as T; Σ p_i q̇_i − L would repeat every momentum.
    """
    at_rest = {r: ZERO for r in rates}
    b = tuple(c.xreplace(at_rest) for c in motion.velocity)
    w0 = tuple(c.xreplace(at_rest) for c in motion.angular_velocity)
    v = tuple(c - c0 for c, c0 in zip(motion.velocity, b))
    w = tuple(c - c0 for c, c0 in zip(motion.angular_velocity, w0))
    m, inertia = body.mass, body.inertia
    return (m * (dot(v, v) - dot(b, b)) + _rotational(inertia, w, w) - _rotational(inertia, w0, w0)) / 2


def point_kinematics(frame: Frame, position: Sequence, coordinates, rates, time, accelerations=None):
    """World position, velocity and (with symbols q̈) acceleration of a point fixed on a body (2.102, 2.106, 2.109)."""
    r = add(frame.origin, mat_vec(frame.rotation, position))
    return motion_of(r, coordinates, rates, time, accelerations)


def motion_of(r, coordinates, rates, time, accelerations=None, position_rates=None):
    """(r, ṙ, r̈) for expressions r(t, q): ṙ by the chain rule, r̈ also along q̇ → q̈ (u → u̇).

    ``position_rates`` q̇ = N(q) u when the velocities ``rates`` u are not the rates of the positions."""
    qdot = rates if position_rates is None else position_rates
    v = tuple(time_derivative(c, coordinates, qdot, time) for c in r)
    if accelerations is None:
        return tuple(r), v, None
    a = tuple(time_derivative(c, coordinates, qdot, time)
              + sum((c.diff(qd) * qdd for qd, qdd in zip(rates, accelerations) if qd in c.free_symbols), ZERO)
              for c in v)  # fmt: skip
    return tuple(r), v, a


def generalised_force(frame: Frame, position, force_world, torque_body, coordinates, rates, time,
                      position_rates=None) -> tuple:  # fmt: skip
    """Q_i = F · ∂r_P/∂q_i + τ^b · ∂ω^b/∂q̇_i: the virtual work of a force at P and a torque (4.13).

    With velocities u (``position_rates`` q̇ = N(q) u): Q_i = F · ∂v_P/∂u_i + τ^b · ∂ω^b/∂u_i (Kane)."""
    r = add(frame.origin, mat_vec(frame.rotation, position))
    if position_rates is not None:
        v = tuple(time_derivative(c, coordinates, position_rates, time) for c in r)
        used = set().union(*(c.free_symbols for c in v + tuple(frame.angular_velocity)))
        return tuple((dot(force_world, tuple(c.diff(u) for c in v)) if any(f != ZERO for f in force_world) else ZERO)
                     + (dot(torque_body, tuple(w.diff(u) for w in frame.angular_velocity))
                        if any(tq != ZERO for tq in torque_body) else ZERO)
                     if u in used else ZERO for u in rates)  # fmt: skip
    used = set().union(*(c.free_symbols for c in r))
    omega_used = set().union(*(w.free_symbols for w in frame.angular_velocity))
    forces = []
    for q, qd in zip(coordinates, rates):
        Q = ZERO
        if q in used and any(f != ZERO for f in force_world):
            Q += dot(force_world, tuple(c.diff(q) for c in r))
        if qd in omega_used and any(tq != ZERO for tq in torque_body):
            Q += dot(torque_body, tuple(w.diff(qd) for w in frame.angular_velocity))
        forces.append(Q)
    return tuple(forces)



