"""A minimal attitude error for each unit quaternion of a model (3 states instead of 4 components).

The quaternions are those of a vehicle (``qw..qz``, its invariant ``attitude``) and of the bodies on
``spherical`` and quaternion ``free`` joints (``<body>_qw..qz``, invariant ``<body>_attitude``, the
body's attitude relative to its parent with q̇ = ½ q ⊗ (0, ω), ω in body axes); each block is reduced
by its own error ``[<body>_]attitude_error_x..z``.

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
_INVARIANT = "attitude"  # the unit-norm row of a quaternion block is named `[<body>_]attitude`


def left_product(q: np.ndarray) -> np.ndarray:
    """L(q), 4 × 4: q ⊗ r = L(q) r for quaternions (w, x, y, z)."""
    w, x, y, z = q
    return np.array([[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x], [z, -y, x, w]])


def quaternion_blocks(module) -> tuple[str, ...]:
    """The name prefixes (``""`` for a vehicle, ``"<body>_"``) of the quaternion blocks of the unit-norm rows."""
    names = set(module.STATE_NAMES)
    prefixes = tuple(name[: -len(_INVARIANT)] for _, name, kind in module.INVARIANTS
                     if kind == "unit_norm" and name.endswith(_INVARIANT))  # fmt: skip
    return tuple(p for p in prefixes if all(p + c in names for c in QUATERNION))


def applies(compiled, module) -> bool:
    """True when every invariant of the model is the unit norm of a quaternion block (no constraint rows)."""
    return bool(module.INVARIANTS) and len(quaternion_blocks(module)) == len(module.INVARIANTS)


def is_error_state(name: str) -> bool:
    """Whether ``name`` is an attitude-error state (unit rad)."""
    return any(name.endswith(e) for e in ERROR_NAMES)


def attitude_error_basis(state_names, x: np.ndarray, rates: np.ndarray, prefixes=("",)):
    """(reduced state names, T with δx = T δx_r, P with δx_r = P δx, Ṫ) at the point ``x`` moving at ``rates``,
    for the quaternion blocks named ``<prefix>qw..qz`` (each replaced by ``<prefix>attitude_error_x..z``)."""
    names = list(state_names)
    x, rates = np.asarray(x, dtype=float), np.asarray(rates, dtype=float)
    first = {p + QUATERNION[0]: p for p in prefixes}
    dropped = {p + c for p in prefixes for c in QUATERNION}
    reduced = []
    for name in names:  # each attitude error takes the place of its quaternion
        if name in first:
            reduced.extend(first[name] + e for e in ERROR_NAMES)
        elif name not in dropped:
            reduced.append(name)
    n, m = len(names), len(reduced)
    T, P, T_dot = np.zeros((n, m)), np.zeros((m, n)), np.zeros((n, m))
    for j, name in enumerate(reduced):
        if name in names:
            T[names.index(name), j] = 1.0
            P[j, names.index(name)] = 1.0
    for prefix in prefixes:
        index = [names.index(prefix + c) for c in QUATERNION]
        columns = [reduced.index(prefix + e) for e in ERROR_NAMES]
        norm = np.linalg.norm(x[index])
        q0 = x[index] / norm
        L = left_product(q0)
        T[np.ix_(index, columns)] = 0.5 * L[:, 1:]
        P[np.ix_(columns, index)] = 2.0 * L.T[1:, :]
        q0_dot = rates[index] / norm
        q0_dot -= q0 * (q0 @ q0_dot)  # the motion of the unit q0 (the norm row holds it on the sphere)
        T_dot[np.ix_(index, columns)] = 0.5 * left_product(q0_dot)[:, 1:]
    return tuple(reduced), T, P, T_dot
