"""The velocity and gravity terms of M q̈ + h = Q for a tree of rigid bodies, by d'Alembert.

d'Alembert's principle (notes §4.4) with the Newton–Euler equations about the centre of
mass (3.54)–(3.55): the virtual work of the inertia forces −m a_C and torques
−(I_C ω̇ + ω × I_C ω) (body coordinates, 3.53) along δr_C = J_v δq, δθ = J_ω δq gives, per
coordinate,

    M q̈ + h = Q,   h_i = Σ_bodies m J_v,iᵀ (a₀ − g) + J_ω,iᵀ (I_C α₀ + ω × I_C ω),

where a₀ and α₀ are the accelerations at q̈ = 0: with v = J_v q̇ + ∂r_C/∂t linear in q̇,
a₀ = d/dε v(q + ε q̇) |₀ + ∂v/∂t (one directional derivative, as in lagrange.py), and the
same for ω^b. It equals d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q − M q̈ of eq. 4.79 (Kane's equations
with u = q̇), but needs only 3-vectors per body and dot products with the Jacobians
that M = Σ m J_vᵀ J_v + J_ωᵀ I_C J_ω is made of: the generated code computes J and the
bias accelerations once and CSE shares them, instead of differentiating T, a sum over
all bodies, by every coordinate.

With velocities u that are not the rates (a quaternion attitude, q̇ = N(q) u) this is Kane's
method: ``rates`` passed to ``bias_acceleration`` are then the position rates q̇ = N(q) u, the
Jacobians the partial velocities ∂v/∂u, and h has one entry per velocity.
"""

from __future__ import annotations

from typing import Sequence

import symengine as se

from ._linear import ZERO, cross, dot, mat_vec
from .rigid_body_energy import BodyMotion
from .tree import Body
from ..system.internal_symbols import internal_symbol


def bias_acceleration(vector, coordinates, rates, time):
    """d/dt of ``vector`` (t, q, q̇), linear in q̇, at q̈ = 0: d/dε vector(q + ε q̇) |₀ + ∂/∂t."""
    epsilon = internal_symbol("dalembert_epsilon")
    used = set().union(*(c.free_symbols for c in vector))
    shift = {q: q + epsilon * qd for q, qd in zip(coordinates, rates) if q in used}
    out = []
    for c in vector:
        total = c.xreplace(shift).diff(epsilon).xreplace({epsilon: ZERO}) if shift else ZERO
        if time in used:
            total += c.diff(time)
        out.append(total)
    return tuple(out)


def bias_forces(bodies: Sequence[Body], motions: dict[str, BodyMotion], coordinates, rates, time, gravity) -> tuple:
    """h_i of M q̈ + h = Q (see the module docstring), one entry per coordinate."""
    n = len(next(iter(motions.values())).angular) if motions else len(coordinates)  # one entry per velocity
    h = [ZERO] * n
    for body in bodies:
        motion = motions[body.name]
        m, inertia = body.mass, body.inertia
        if m != ZERO and any(j is not None for j in motion.linear):
            a0 = bias_acceleration(motion.velocity, coordinates, rates, time)
            inertial = tuple(m * (a - g) for a, g in zip(a0, gravity))
            for i, J in enumerate(motion.linear):
                if J is not None:
                    h[i] += dot(J, inertial)
        if any(e != ZERO for row in inertia for e in row) and any(w is not None for w in motion.angular):
            omega = motion.angular_velocity
            alpha0 = bias_acceleration(omega, coordinates, rates, time)
            torque = tuple(a + b for a, b in zip(mat_vec(inertia, alpha0), cross(omega, mat_vec(inertia, omega))))
            for i, W in enumerate(motion.angular):
                if W is not None:
                    h[i] += dot(W, torque)
    return tuple(h)
