"""The layout of the state vector of the equations of motion: x = (q, v, z).

* positions q (nq of them), velocities v (nv), other states z (momenta of a canonical
  Hamiltonian model, the states of a port-Hamiltonian one);
* kinematics q̇ = N(q) v, N an nq × nv matrix: the identity for generalised coordinates
  (v = q̇), ½ Ξ(q) for a unit quaternion with the body angular velocity (q̇ = ½ q ⊗ (0, ω); the
  notes stop at the Poisson equation 2.88 and leave quaternions to Stevens and Lewis 2003), J(η)
  for a vehicle's η̇ = J(η) ν; with nv = 0 the positions move by their own rates (q̇ = ∂H/∂p);
* invariants: functions of the state that the exact motion keeps at zero, each with its
  residual and its Jacobian. Position rows φ(t, q) = 0 — holonomic constraints f(t, q)
  (eq. 4.2) and unit norms |q_b|² − 1 of quaternion blocks — have the Jacobian ∂φ/∂q
  (nq columns); velocity rows g(t, q, v) = 0 — G q̇ + G_t of every constraint (eq. 4.4; ḟ
  for a holonomic one) — have the Jacobian ∂g/∂v (nv columns), G N for a holonomic row.

Projection and the constraint kernels work from this layout (``mechc.codegen.constraint_kernels``):
Gauss–Newton on the position rows moves q, the minimum-norm step on the velocity rows moves v.
A unit norm needs no velocity row: d/dt |q|² = 2 qᵀ N(q) v vanishes identically for N = ½ Ξ(q).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import symengine as se

InvariantKind = Literal["holonomic", "nonholonomic", "unit_norm"]


@dataclass(frozen=True)
class Invariant:
    """One row ``residual`` = 0 at ``level`` "position" (a function of t, q) or "velocity" (of t, q, v).

    ``jacobian`` is ∂residual/∂q (nq entries) for a position row and ∂residual/∂v (nv entries) for a
    velocity row; ``name`` is the constraint's (both rows of a holonomic constraint share it) or the
    quaternion block's.
    """

    name: str
    kind: InvariantKind
    level: Literal["position", "velocity"]
    residual: Any
    jacobian: tuple[Any, ...]


@dataclass(frozen=True)
class StateLayout:
    """x = (positions, velocities, others) with q̇ = N(q) v and the invariants of the motion."""

    positions: tuple[Any, ...]
    velocities: tuple[Any, ...] = ()
    others: tuple[Any, ...] = ()
    kinematics: tuple[tuple[Any, ...], ...] | None = None  # N (nq × nv); None: the identity, v = q̇
    invariants: tuple[Invariant, ...] = ()

    def __post_init__(self) -> None:
        nq, nv = len(self.positions), len(self.velocities)
        if self.kinematics is None and nv and nv != nq:
            raise ValueError(f"q̇ = v needs as many velocities as positions; got nq = {nq}, nv = {nv}: give N(q)")
        if self.kinematics is not None and (len(self.kinematics) != nq or any(len(r) != nv for r in self.kinematics)):
            raise ValueError(f"N(q) must be nq × nv = {nq} × {nv}")
        for row in self.invariants:
            width = nq if row.level == "position" else nv
            if len(row.jacobian) != width:
                raise ValueError(f"the {row.level} invariant `{row.name}` needs a Jacobian of {width} entries")

    @property
    def state(self) -> tuple[Any, ...]:
        return self.positions + self.velocities + self.others

    @property
    def nq(self) -> int:
        return len(self.positions)

    @property
    def nv(self) -> int:
        return len(self.velocities)

    @property
    def position_rows(self) -> tuple[Invariant, ...]:
        return tuple(row for row in self.invariants if row.level == "position")

    @property
    def velocity_rows(self) -> tuple[Invariant, ...]:
        return tuple(row for row in self.invariants if row.level == "velocity")

    def position_rates(self) -> tuple[Any, ...]:
        """q̇ = N(q) v."""
        if self.kinematics is None:
            return self.velocities
        return tuple(sum((n * v for n, v in zip(row, self.velocities)), se.Integer(0)) for row in self.kinematics)

    def velocity_jacobian(self, position_jacobian) -> tuple[Any, ...]:
        """∂/∂v of d/dt φ = ∂φ/∂q N(q) v + ∂φ/∂t: the row ∂φ/∂q N."""
        if self.kinematics is None:
            return tuple(position_jacobian)
        return tuple(sum((position_jacobian[i] * self.kinematics[i][j] for i in range(self.nq)), se.Integer(0))
                     for j in range(self.nv))  # fmt: skip


def unit_norm(name: str, block: tuple[Any, ...], positions: tuple[Any, ...]) -> Invariant:
    """The position row |q_b|² − 1 = 0 of the quaternion ``block`` (a slice of ``positions``), Jacobian 2 q_b."""
    residual = sum((c * c for c in block), se.Integer(0)) - 1
    inside = set(block)
    return Invariant(name, "unit_norm", "position", residual,
                     tuple(2 * q if q in inside else se.Integer(0) for q in positions))  # fmt: skip
