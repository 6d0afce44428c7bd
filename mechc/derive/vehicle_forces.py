"""The force blocks of a vehicle, each a body-axes vector over (X, Y, Z, K, M, N) (notes §3.8).

* ``applied``: the section's ``forces`` by axis plus every point force, τ = Σ [F; r × F];
* ``damping``: −D(ν_r) ν_r = −(D_L ν_r + D_Q (|ν_r| ∘ ν_r) + D(η, ν) ν_r) (3.86–3.87), ν_r = ν − ν_c the
  velocity relative to a `flow` (ν without one);
* ``restoring``: g(η) of weight W = m g at C and buoyancy B at r_B, with f_g = Rᵀ (0, 0, W) and
  f_b = −Rᵀ (0, 0, B) in body axes (NED, z down):

      g(η) = −[f_g + f_b; r_C × f_g + r_B × f_b],   V(η) = −W z_C^n + B z_B^n,

  z^n the down coordinate of the point (z + (R r)_3), so that dV/dt = νᵀ g along η̇ = J(η) ν.
  With fewer DOF (z and θ fixed) this holds for a floating vehicle, W = B.
  Or, with metacentric heights, the small-angle moments of a floating vessel (W = B = m g):
  g(η) = (0, 0, 0, W GM_T φ, W GM_L θ, 0), V = W (GM_T φ² + GM_L θ²) / 2 (dV/dt = νᵀ g exactly
  where φ̇ = p, θ̇ = q: with fewer DOF; to second order in the angles in 6-DOF).

Rows of axes the vehicle does not have are zero (they are dropped by the derivation).
"""

from __future__ import annotations

from typing import Any, Sequence

import symengine as se

from ..kinematics._linear import cross
from ..schema.vehicle_states import AXES, VELOCITIES

ZERO = se.Integer(0)


def _embed(rows: Sequence, dof: Sequence[str]) -> list:
    """A vector over the DOF as a 6-vector (zeros elsewhere)."""
    full = [ZERO] * 6
    for value, name in zip(rows, dof):
        full[VELOCITIES.index(name)] = value
    return full


def applied(system) -> list:
    """τ of `forces:` (by axis) and of the point forces [F; r × F]."""
    section, build = system.section, system.build
    tau = [build(section.forces[a]) if a in section.forces else ZERO for a in AXES]
    for point in section.point_forces:
        r = tuple(build(c) for c in point.position)
        F = tuple(build(c) for c in point.force)
        moment = cross(r, F)
        tau = [tau[i] + (F[i] if i < 3 else moment[i - 3]) for i in range(6)]
    return tau


def damping(system) -> list:
    """−D(ν) ν over the DOF (3.86–3.87), embedded in six axes."""
    section, build = system.section, system.build
    nu = system.relative_velocities  # ν_r = ν − ν_c in a `flow` (3.86–3.87 act on the relative velocity)
    n = len(nu)
    force = [ZERO] * n
    for matrix, of in ((section.damping_linear, lambda v: v), (section.damping_quadratic, lambda v: se.Abs(v) * v),
                       (section.damping_matrix, lambda v: v)):  # fmt: skip
        if matrix is None:
            continue
        for i in range(n):
            force[i] -= sum((build(matrix[i][j]) * of(nu[j]) for j in range(n)), ZERO)
    return _embed(force, system.velocity_names)


def restoring(system, rotation, down) -> tuple[list, Any]:
    """g(η) as a 6-vector and its potential V(η) (module docstring); zeros without `restoring:`.

    ``rotation`` is R_b^n, ``down`` the down position z (0 for a vehicle without heave)."""
    section, build = system.section, system.build
    if section.gravity is None and section.buoyancy is None:
        return [ZERO] * 6, ZERO
    W = system.mass * build(section.gravity) if section.gravity is not None else ZERO
    if section.metacentric_heights is not None:
        phi, theta, _ = system.angles
        gm_t, gm_l = (build(h) if h is not None else ZERO for h in section.metacentric_heights)
        return [ZERO, ZERO, ZERO, W * gm_t * phi, W * gm_l * theta, ZERO], W * (gm_t * phi**2 + gm_l * theta**2) / 2
    B = build(section.buoyancy) if section.buoyancy is not None else ZERO
    r_c = system.centre_of_mass
    r_b = tuple(build(c) for c in section.centre_of_buoyancy) if section.centre_of_buoyancy else (ZERO,) * 3
    third = tuple(rotation[2][j] for j in range(3))  # Rᵀ e₃: NED down in body axes
    f_g = tuple(W * c for c in third)
    f_b = tuple(-B * c for c in third)
    m_g, m_b = cross(r_c, f_g), cross(r_b, f_b)
    g = [-(f_g[i] + f_b[i]) for i in range(3)] + [-(m_g[i] + m_b[i]) for i in range(3)]

    def down_of(r):
        return down + sum((third[j] * r[j] for j in range(3)), ZERO)

    return g, -W * down_of(r_c) + B * down_of(r_b)
