"""A minimal attitude error for a vehicle's unit quaternion (3 states instead of 4 components).

About the operating attitude q0, a nearby attitude is q = q0 ⊗ (1, δθ/2) (R = R0 (I + S(δθ))
to first order: δθ is a small rotation in body axes), so

    δq = ½ L(q0) [0; δθ] = T_q δθ,     δθ = 2 [L(q0)ᵀ δq]_{xyz} = P_q δq   (P_q T_q = I₃),

with L(q) the matrix of q ⊗ ·, orthogonal for a unit q. Every other state maps to itself.
The unit-norm row keeps the motion on |q| = 1, so A maps δq's tangent space into itself. The
error is taken relative to the reference attitude q0(t), which moves at q̇0 = f_q(x0) where the
point is not an equilibrium (a spinning body), so δx = T(x0) δx_r gives δẋ = Ṫ δx_r + T δẋ_r:

    A_r = P (A T − Ṫ),  Ṫ = ½ L(q̇0) [0; I₃] in the quaternion rows;  B_r = P B,  C_r = C T.

With q̇ = ½ q ⊗ (0, ω) the error then obeys δθ̇ = δω − ω0 × δθ at any q0.
"""

from __future__ import annotations

import numpy as np

QUATERNION = ("qw", "qx", "qy", "qz")
ERROR_NAMES = ("attitude_error_x", "attitude_error_y", "attitude_error_z")


def left_product(q: np.ndarray) -> np.ndarray:
    """L(q), 4 × 4: q ⊗ r = L(q) r for quaternions (w, x, y, z)."""
    w, x, y, z = q
    return np.array([[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x], [z, -y, x, w]])


def applies(compiled, module) -> bool:
    """True for a vehicle whose only invariant is its quaternion's unit norm."""
    spec = getattr(compiled.model.spec, "vehicle", None)
    names = tuple(module.STATE_NAMES)
    return (spec is not None and all(q in names for q in QUATERNION)
            and all(row[-1] == "unit_norm" for row in module.INVARIANTS) and len(module.INVARIANTS) == 1)  # fmt: skip


def attitude_error_basis(state_names, x: np.ndarray, rates: np.ndarray):
    """(reduced state names, T with δx = T δx_r, P with δx_r = P δx, Ṫ) at the point ``x`` moving at ``rates``."""
    names = list(state_names)
    index = [names.index(q) for q in QUATERNION]
    norm = np.linalg.norm(np.asarray(x, dtype=float)[index])
    q0 = np.asarray(x, dtype=float)[index] / norm
    L = left_product(q0)
    reduced = []
    for name in names:  # the attitude error takes the place of the quaternion
        if name == QUATERNION[0]:
            reduced.extend(ERROR_NAMES)
        elif name not in QUATERNION:
            reduced.append(name)
    n, m = len(names), len(reduced)
    T, P = np.zeros((n, m)), np.zeros((m, n))
    for j, name in enumerate(reduced):
        if name in ERROR_NAMES:
            continue
        T[names.index(name), j] = 1.0
        P[j, names.index(name)] = 1.0
    columns = [reduced.index(e) for e in ERROR_NAMES]
    T[np.ix_(index, columns)] = 0.5 * L[:, 1:]
    P[np.ix_(columns, index)] = 2.0 * L.T[1:, :]
    T_dot = np.zeros_like(T)
    q0_dot = np.asarray(rates, dtype=float)[index] / norm
    q0_dot -= q0 * (q0 @ q0_dot)  # the motion of the unit q0 (the norm row holds it on the sphere)
    T_dot[np.ix_(index, columns)] = 0.5 * left_product(q0_dot)[:, 1:]
    return tuple(reduced), T, P, T_dot
