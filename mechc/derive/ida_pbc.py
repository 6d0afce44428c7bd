"""Interconnection and damping assignment passivity-based control (IDA-PBC, notes sec. 4.14).

For the mechanical form (4.190) with H = ½ pᵀM⁻¹p + V (4.191), input matrix G (n x m),
plant damping D and a desired closed loop (4.192) with J_d = J, damping D_d and
desired energy H_d (4.193, or given in full), the matching problem (4.188) splits into

    q̇ rows:  ∂H_d/∂p − ∂H/∂p = 0                                    (kinetic energy kept)
    ṗ rows:  G β = r,  r = ∂H/∂q − ∂H_d/∂q + D ∂H/∂p − D_d ∂H_d/∂p   (4.194)

Fully actuated (G square, det G ≢ 0): β = G⁻¹ r, eq. (4.195)/(4.196). Otherwise β =
(GᵀG)⁻¹Gᵀ r (4.209) and the matching condition (4.208), G⊥ r = 0, must hold: it is
checked as r − G β ≡ 0 row by row, and the first row that fails is named.

The desired equilibrium x* = (q*, p = 0) must be a strict minimum of H_d (4.185):
the gradient vanishes there identically in the parameters (symbolic), and the Hessian
is positive definite at the default parameter values (numeric, eigenvalues).

For a Lagrangian plant the same law is written with ∂H/∂p = q̇ and H − H_d = V − V_d
(only V_d may be given: T is kept), with D = 0 since the model's own forces stay in Q′.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import symengine as se

from ..errors import Diagnostic, ModelError
from .structure_checks import is_zero, simplified_text

STAGE = "deriving (IDA-PBC)"
# A Hessian eigenvalue at or below this fraction of the largest is not "positive definite".
MINIMUM_RELATIVE_EIGENVALUE = 1e-12


@dataclass(frozen=True)
class IdaPbcLaw:
    """The synthesised generalised forces G β (one per coordinate), the controls β by name, and H_d."""

    forces: tuple[Any, ...]
    controls: dict[str, Any]
    desired_energy: Any


def synthesise(
    target,
    *,
    coordinate_names: tuple[str, ...],
    desired_energy,
    r_q: list,
    r_p: list,
    minimum_variables: list,
    point: dict,
    minimum_of=None,
    location=None,
) -> IdaPbcLaw:
    """β solving the matching equations, after checking the matching and the equilibrium."""
    energy_key = "V_d" if target.V_d is not None else "H_d"

    def where(key):
        return location(("controller", "ida_pbc", key)) if location else None

    for i, residual in enumerate(r_q):
        if not is_zero(residual):
            raise ModelError(Diagnostic(
                f"H_d changes the kinetic energy: the q̇ row of `{coordinate_names[i]}` of the matching equation (4.188) "
                f"needs ∂H_d/∂p = ∂H/∂p, but ∂H_d/∂p_{coordinate_names[i]} − ∂H/∂p_{coordinate_names[i]} = "
                f"{simplified_text(residual)}", where(energy_key),
                "with J_d = J only the potential can be shaped: write H_d = (the kinetic energy of H) + V_d(q)",
            )).with_stage(STAGE)  # fmt: skip
    minimum_of = desired_energy if minimum_of is None else minimum_of
    _require_strict_minimum(target, minimum_of, minimum_variables, point, where)

    n, m = len(target.G), len(target.controls)
    G = se.DenseMatrix(n, m, [e for row in target.G for e in row])
    r = se.DenseMatrix(n, 1, list(r_p))
    fully_actuated = n == m and not is_zero(G.det())
    if fully_actuated:
        beta = G.inv() * r  # eq. (4.195)
    else:
        gram = G.T * G
        if is_zero(gram.det()):
            raise ModelError(Diagnostic(
                "the input matrix G has dependent columns (GᵀG is singular)", where("G"),
                "each control must act in its own direction: remove or combine dependent columns of G",
            )).with_stage(STAGE)  # fmt: skip
        beta = gram.inv() * G.T * r  # eq. (4.209)
    beta = [se.expand(beta[k, 0]) for k in range(m)]
    forces = [sum((G[i, k] * beta[k] for k in range(m)), se.Integer(0)) for i in range(n)]
    if not fully_actuated:
        for i in range(n):
            residual = r_p[i] - forces[i]
            if not is_zero(residual):
                raise ModelError(Diagnostic(
                    f"the matching equation (4.208) is not satisfied in the ṗ row of `{coordinate_names[i]}`: "
                    f"the controls cannot produce {simplified_text(residual)} there (G⊥ r ≠ 0)", where(energy_key),
                    f"choose {energy_key} so that ∂(H − H_d)/∂{coordinate_names[i]} is in the span of G's columns, "
                    "e.g. keep the plant's own potential in the unactuated directions",
                )).with_stage(STAGE)  # fmt: skip
    return IdaPbcLaw(tuple(forces), dict(zip(target.controls, beta)), desired_energy)


def _require_strict_minimum(target, energy, variables, point, where) -> None:
    """∂H_d/∂x = 0 at x* (symbolically) and ∂²H_d/∂x² > 0 there at the default parameters (4.185)."""
    for v in variables:
        slope = energy.diff(v).subs(point)
        if not is_zero(slope):
            raise ModelError(Diagnostic(
                f"the desired equilibrium is not a stationary point of H_d: ∂H_d/∂{v} = {simplified_text(slope)} at x* "
                "(eq. 4.185 needs ∂H_d/∂x(x*) = 0)", where("equilibrium"),
                "put the minimum of V_d at q* (e.g. V_d = ½ K (q − q*)²), or change `equilibrium:`",
            )).with_stage(STAGE)  # fmt: skip
    hessian = [[energy.diff(a).diff(b).subs(point) for b in variables] for a in variables]
    values = dict(target.parameter_values or {})
    matrix = np.array([[float(se.expand(e.subs(values))) for e in row] for row in hessian], dtype=float)
    eigen, vectors = np.linalg.eigh(0.5 * (matrix + matrix.T))
    if eigen[0] <= MINIMUM_RELATIVE_EIGENVALUE * max(1.0, float(np.max(np.abs(eigen)))):
        direction = ", ".join(f"{v}" for v, c in zip(variables, vectors[:, 0]) if abs(c) > 1e-6)
        raise ModelError(Diagnostic(
            f"the desired equilibrium is not a strict minimum of H_d: its Hessian at x* has the eigenvalue {eigen[0]:.6g} "
            f"(along {direction}) at the default parameters; eq. 4.185 needs it positive definite", where("equilibrium"),
            "every direction must be held by a spring of V_d: e.g. add ½ K_i (q_i − q_i*)² with K_i > 0",
        )).with_stage(STAGE)  # fmt: skip


def hamiltonian_plant_law(target, *, H, coordinates, momenta, damping, coordinate_names, location=None) -> IdaPbcLaw:
    """IDA-PBC for a plant given by H(q, p) with damping D on the momenta (4.190)."""
    n = len(coordinates)
    zero = se.Integer(0)
    at_rest = {p: zero for p in momenta}
    H_d = target.H_d if target.H_d is not None else (H - H.subs(at_rest)) + target.V_d
    D = damping or tuple((zero,) * n for _ in range(n))
    D_d = target.D_d if target.D_d is not None else D
    dH_dp = [H.diff(p) for p in momenta]
    dHd_dp = [H_d.diff(p) for p in momenta]
    r_p = [
        H.diff(q) - H_d.diff(q) + sum((D[i][j] * dH_dp[j] - D_d[i][j] * dHd_dp[j] for j in range(n)), zero)
        for i, q in enumerate(coordinates)
    ]
    r_q = [dHd_dp[i] - dH_dp[i] for i in range(n)]
    point = {**dict(target.equilibrium), **at_rest}
    return synthesise(target, coordinate_names=coordinate_names, desired_energy=H_d, r_q=r_q, r_p=r_p,
                      minimum_variables=[*coordinates, *momenta], point=point, location=location)  # fmt: skip


def lagrangian_plant_law(target, *, kinetic, potential, coordinates, rates, coordinate_names, location=None) -> IdaPbcLaw:
    """IDA-PBC (4.196) for a Lagrangian plant: β from ∇V − ∇V_d − D_d q̇; H_d = T + V_d."""
    n = len(coordinates)
    zero = se.Integer(0)
    D_d = target.D_d if target.D_d is not None else tuple((zero,) * n for _ in range(n))
    r_p = [
        potential.diff(q) - target.V_d.diff(q) - sum((D_d[i][j] * rates[j] for j in range(n)), zero)
        for i, q in enumerate(coordinates)
    ]
    return synthesise(target, coordinate_names=coordinate_names, desired_energy=kinetic + target.V_d,
                      r_q=[zero] * n, r_p=r_p, minimum_variables=list(coordinates),
                      point=dict(target.equilibrium), minimum_of=target.V_d, location=location)  # fmt: skip


def derive_ida_pbc(system, *, location=None):
    """The plant's equations with the synthesised forces G β in its forces and H_d, β logged.

    The law is that of the plant's form: ``hamiltonian_plant_law`` for a `hamiltonian`
    plant in (q, p), ``lagrangian_plant_law`` for a Lagrangian one (also when it is
    simulated in (q, p) by a Legendre transform: the law is written in q̇ and the
    transform evaluates it at the solved q̇). Then the plant is derived as without a
    controller.
    """
    from dataclasses import replace

    from .derive import derive

    target, plant = system.controller, system.dynamics.plant
    if plant.kind == "hamiltonian":
        n = system.n_coordinates
        law = hamiltonian_plant_law(target, H=system.hamiltonian, coordinates=system.state[:n],
                                    momenta=system.state[n:], damping=system.damping,
                                    coordinate_names=system.coordinate_names, location=location)  # fmt: skip
        extra = (se.Integer(0),) * n + law.forces
        changes = {"force": tuple(f + e for f, e in zip(system.force, extra))}
    else:
        law = lagrangian_plant_law(target, kinetic=system.kinetic, potential=system.potential,
                                   coordinates=system.coordinates, rates=system.rates,
                                   coordinate_names=system.coordinate_names, location=location)  # fmt: skip
        changes = {"forces": tuple(f + e for f, e in zip(system.forces, law.forces))}
    observed = {**system.observed_extra, "H_d": law.desired_energy, **law.controls}
    return derive(replace(system, dynamics=plant, controller=None, observed_extra=observed, **changes),
                  location=location)  # fmt: skip
