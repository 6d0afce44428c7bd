"""Lagrange's equations with constraints and multipliers (notes eqs. 4.87–4.88, Method 2 of ch. 1).

With m constraints written in Pfaffian form (eq. 4.4),

    g_k = Σ_i G_ki(q, t) q̇_i + G_kt(q, t) = 0,

where a holonomic constraint f_k(q, t) = 0 (eq. 4.2) gives G_ki = ∂f_k/∂q_i and
G_kt = ∂f_k/∂t (eqs. 4.6, 4.88), the equations of motion are (4.87)

    M q̈ = f + Gᵀ λ,

with M and f those of the unconstrained Lagrangian (``derive_lagrange``, eq. 4.79).
**Sign convention**: λ_k is the multiplier of eq. (4.87), so the generalised force of
constraint k is Q^c = G_kᵀ λ_k (eq. 4.85). For the Cartesian pendulum with
f = √(x² + y²) − l this gives eq. (1.18), λ = −(m/l)(ẋ² + ẏ² + g y) (y downwards):
negative when the rod pulls the bob towards the pivot.

The constraints differentiated to acceleration level close the system,

    G q̈ = −(Ġ q̇ + Ġ_t) − 2α ḟ − β² f    (holonomic: f̈ + 2α ḟ + β² f = 0),
    G q̈ = −(Ġ q̇ + Ġ_t) − α g            (nonholonomic: ġ + α g = 0),

with Baumgarte's stabilisation terms (Baumgarte 1972): on the constraint manifold they
vanish, off it they pull the motion back with rates α, β (1/s). The term Ġ q̇ + Ġ_t is
the directional derivative d/dε g(q + ε q̇, q̇, t + ε) at ε = 0, one derivative per row.
The kernel solves the augmented (KKT) system

    [ M  −Gᵀ ] [ q̈ ]   [ f                 ]
    [ G   0  ] [ λ  ] = [ −Ġ q̇ − Ġ_t − ... ]

by LU with partial pivoting at run time; nothing is inverted symbolically.

Ideal constraints do no virtual work (sec. 4.3); the actual power of the constraint forces
is q̇ᵀGᵀλ = Σ λ_k (g_k − G_kt), which on the manifold is −Σ λ_k G_kt: zero for scleronomic
constraints, the work of moving constraints otherwise. It is added to the supplied power,
so the logged power residual is Σ λ_k g_k: zero on the manifold, of the size of the drift off it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import symengine as se

from ..errors import Diagnostic, ModelError
from ..system import MechanicalSystem
from .equations_of_motion import EquationsOfMotion, LinearSolve
from .integrability import integrability_warning
from .state_layout import Invariant
from .lagrange import derive_lagrange
from ..system.internal_symbols import internal_symbol

STAGE = "deriving (constrained lagrange)"


@dataclass(frozen=True)
class ConstraintRows:
    """The constraints as the kernels need them, row k for constraint ``names[k]``.

    ``jacobian[k]`` is G_k (∂f_k/∂q, or ∂g_k/∂q̇), ``velocity_residuals[k]`` is g_k = G_k q̇ + G_kt,
    ``position_residuals[k]`` is f_k for a holonomic row and None for a nonholonomic one.
    """

    names: tuple[str, ...]
    kinds: tuple[str, ...]
    jacobian: tuple[tuple[Any, ...], ...]
    velocity_residuals: tuple[Any, ...]
    position_residuals: tuple[Any, ...]
    multipliers: tuple[Any, ...]

    @property
    def holonomic_rows(self) -> tuple[int, ...]:
        return tuple(k for k, kind in enumerate(self.kinds) if kind == "holonomic")


def derive_constrained_lagrange(system: MechanicalSystem, *, location=None) -> EquationsOfMotion:
    """Equations (4.87) with (4.88) for holonomic rows, as an augmented linear solve for (q̈, λ)."""
    free = derive_lagrange(system, location=location)
    q, qd, t = system.coordinates, system.rates, system.time
    n = len(q)
    epsilon = internal_symbol("constrained_epsilon")
    along_motion = {**{q[j]: q[j] + epsilon * qd[j] for j in range(n)}, t: t + epsilon}

    def rate_of(expression):
        """d/dt of ``expression`` at q̈ = 0: the directional derivative along (q̇, 1)."""
        return expression.xreplace(along_motion).diff(epsilon).xreplace({epsilon: se.Integer(0)})

    jacobian, velocity, position, stabilised, warnings = [], [], [], [], []
    for constraint in system.constraints:
        if constraint.kind == "holonomic":
            f = constraint.expression
            row = [f.diff(qj) for qj in q]
            g = rate_of(f)  # G q̇ + G_t
            baumgarte = 2 * constraint.alpha * g + constraint.beta**2 * f
        else:
            g = constraint.expression
            row = [g.diff(rate) for rate in qd]
            _require_affine(system, constraint, row, location)
            f = None
            baumgarte = constraint.alpha * g
            warning = integrability_warning(system, constraint, row, g, location)
            if warning is not None:
                warnings.append(warning)
        jacobian.append(row)
        velocity.append(g)
        position.append(f)
        stabilised.append(-rate_of(g) - baumgarte)

    m = len(jacobian)
    multipliers = tuple(internal_symbol("multiplier", c.name) for c in system.constraints)
    mass = free.solve.matrix
    matrix = [list(mass[i]) + [-jacobian[k][i] for k in range(m)] for i in range(n)]
    matrix += [list(jacobian[k]) + [se.Integer(0)] * m for k in range(m)]
    solve = LinearSolve(
        unknowns=free.solve.unknowns + multipliers,
        unknown_names=free.solve.unknown_names + tuple(c.name for c in system.constraints),
        matrix=tuple(tuple(row) for row in matrix),
        rhs=tuple(free.solve.rhs) + tuple(stabilised),
        positive_definite=False,
        saddle_point=m,
    )
    # Σ λ_k G_kt: the power of rheonomic constraints on the manifold (zero when scleronomic).
    explicit_rate = [velocity[k] - sum((jacobian[k][i] * qd[i] for i in range(n)), se.Integer(0)) for k in range(m)]
    constraint_power = -sum((multipliers[k] * se.expand(explicit_rate[k]) for k in range(m)), se.Integer(0))
    balance = replace(free.energy_balance, supplied=free.energy_balance.supplied + constraint_power)
    observed = {}
    for k, constraint in enumerate(system.constraints):
        observed[constraint.name] = multipliers[k]
        if position[k] is not None:
            observed[f"{constraint.name}_position_residual"] = position[k]
        observed[f"{constraint.name}_velocity_residual"] = velocity[k]
    rows = ConstraintRows(
        names=tuple(c.name for c in system.constraints),
        kinds=tuple(c.kind for c in system.constraints),
        jacobian=tuple(tuple(row) for row in jacobian),
        velocity_residuals=tuple(velocity),
        position_residuals=tuple(position),
        multipliers=multipliers,
    )
    return replace(
        free,
        formulation="constrained_lagrange",
        solve=solve,
        energy_balance=balance,
        observed_extra={**free.observed_extra, **observed},
        warnings=free.warnings + tuple(warnings),
        constraints=rows,
        layout=replace(free.layout, invariants=_invariants(rows)),
        recursive_solve=None,  # the recursion knows no constraints: the saddle-point system is solved
    )


def _invariants(rows: ConstraintRows) -> tuple[Invariant, ...]:
    """The position rows f = 0 (Jacobian ∂f/∂q) of the holonomic constraints, then the velocity rows
    g = G q̇ + G_t = 0 (Jacobian G) of every constraint, in constraint order (v = q̇, N = I)."""
    position = tuple(Invariant(rows.names[k], "holonomic", "position", rows.position_residuals[k], rows.jacobian[k])
                     for k in rows.holonomic_rows)  # fmt: skip
    velocity = tuple(Invariant(name, kind, "velocity", g, G)
                     for name, kind, g, G in zip(rows.names, rows.kinds, rows.velocity_residuals, rows.jacobian))  # fmt: skip
    return position + velocity


def _require_affine(system: MechanicalSystem, constraint, row, location) -> None:
    """A Pfaffian constraint is affine in the rates (eq. 4.4): G = ∂g/∂q̇ must be free of q̇."""
    rates = set(system.rates)
    for i, entry in enumerate(row):
        used = sorted(str(r) for r in rates & set(se.expand(entry).free_symbols))
        if used:
            raise ModelError(
                Diagnostic(
                    f"the nonholonomic constraint `{constraint.name}` is not affine in the rates: "
                    f"∂g/∂{system.rate_names[i]} depends on `{used[0]}`",
                    location(("constraints", constraint.index, "nonholonomic")) if location else None,
                    "a Pfaffian constraint is G(q, t) q_dot + G_t(q, t) = 0: each rate may appear only "
                    "to the first power, multiplied by a function of the coordinates and t",
                )
            ).with_stage(STAGE)
