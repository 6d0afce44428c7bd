"""Structure of a port-Hamiltonian system: J = −Jᵀ, R = Rᵀ ≥ 0, H not a maximum (notes eqs. 4.172–4.176).

These are what make dH/dt = −∂Hᵀ R ∂H + yᵀu ≤ yᵀu (eq. 4.174): a J that is not
skew-symmetric creates energy, an R that is not positive semi-definite too.

* J skew and R symmetric are checked symbolically (expand, then sympy ``simplify``
  for what expansion leaves).
* R ≥ 0: exactly (sympy, rational arithmetic) when R does not depend on the state,
  with the parameters at their default values; otherwise numerically at the initial
  state and at ``STATE_SAMPLES`` states around it, and the first failing state is named.
* A Hessian of H that is negative definite at the initial state is a warning: H bounded
  below is the user's claim, and an energy maximum there contradicts it.
"""

from __future__ import annotations

import numpy as np
import symengine as se

from ..errors import Diagnostic, ModelError

STATE_SAMPLES = 32
SAMPLE_SPREAD = 1.0  # samples are x0 + N(0, SAMPLE_SPREAD² (1 + |x0|)²) componentwise
PSD_TOLERANCE = 1e-12  # an eigenvalue below −1e-12·max(1, |λ|max) is negative, not round-off
STAGE = "deriving (port-Hamiltonian structure)"


def is_zero(expression) -> bool:
    """Whether ``expression`` is identically zero (expand, then sympy simplify)."""
    expanded = se.expand(expression)
    if expanded == 0:
        return True
    import sympy

    return sympy.simplify(expanded._sympy_()) == 0


def simplified_text(expression) -> str:
    import sympy

    return str(sympy.simplify(se.expand(expression)._sympy_()))


def check_skew_symmetric(J, names, span) -> None:
    """J + Jᵀ = 0 entry by entry; the first failing pair is reported."""
    for i in range(len(J)):
        for j in range(i, len(J)):
            if not is_zero(J[i][j] + J[j][i]):
                raise ModelError(Diagnostic(
                    f"J must be skew-symmetric (J = −Jᵀ): J[{i}][{j}] + J[{j}][{i}] = {simplified_text(J[i][j] + J[j][i])}"
                    f" (rows `{names[i]}`, `{names[j]}`)", span,
                    "the interconnection only exchanges energy: write J[j][i] = -J[i][j] (and 0 on the diagonal)",
                )).with_stage(STAGE)  # fmt: skip


def check_positive_semidefinite(R, what, names, state, parameters, values, x0, span) -> None:
    """R = Rᵀ symbolically, then R ≥ 0 exactly (constant R) or at x0 and sampled states."""
    n = len(R)
    for i in range(n):
        for j in range(i + 1, n):
            if not is_zero(R[i][j] - R[j][i]):
                raise ModelError(Diagnostic(
                    f"{what} must be symmetric: {what}[{i}][{j}] − {what}[{j}][{i}] = {simplified_text(R[i][j] - R[j][i])}",
                    span, f"write {what}[{j}][{i}] = {what}[{i}][{j}]",
                )).with_stage(STAGE)  # fmt: skip
    if n == 0:
        return
    at_defaults = {s: se.Rational(*float(v).as_integer_ratio()) for s, v in zip(parameters, values)}
    state_set = set(state)
    constant = not any(state_set & set(_basic(e).free_symbols) for row in R for e in row)
    if constant:
        import sympy

        exact = sympy.Matrix([[_basic(e).subs(at_defaults)._sympy_() for e in row] for row in R])
        if exact.free_symbols or exact.is_positive_semidefinite is not False:
            return  # a time-dependent R is sampled below only if it has state; time is left to the user
        eigen = np.linalg.eigvalsh(np.array(exact.evalf(), dtype=float))
        raise ModelError(Diagnostic(
            f"{what} must be positive semi-definite; at the default parameters its smallest eigenvalue is {eigen[0]:.6g}",
            span, "dissipation removes energy: every eigenvalue of R must be >= 0 (e.g. damping coefficients >= 0)",
        )).with_stage(STAGE)  # fmt: skip
    evaluate = se.Lambdify([*state, *parameters, se.Symbol("t")], [_basic(e) for row in R for e in row])
    rng = np.random.default_rng(0)
    x0 = np.asarray(x0, dtype=float)
    samples = [x0] + [x0 + SAMPLE_SPREAD * (1.0 + np.abs(x0)) * rng.standard_normal(x0.shape) for _ in range(STATE_SAMPLES)]
    for k, x in enumerate(samples):
        matrix = np.asarray(evaluate([*x, *values, 0.0]), dtype=float).reshape(n, n)
        eigen = np.linalg.eigvalsh(0.5 * (matrix + matrix.T))
        if eigen[0] < -PSD_TOLERANCE * max(1.0, float(np.max(np.abs(eigen)))):
            where = "the initial state" if k == 0 else "the sampled state"
            state_text = ", ".join(f"{name} = {value:.6g}" for name, value in zip(names, x))
            raise ModelError(Diagnostic(
                f"{what} must be positive semi-definite; at {where} ({state_text}) its smallest eigenvalue is {eigen[0]:.6g}",
                span, "dissipation removes energy at every state: check the signs of the damping terms",
            )).with_stage(STAGE)  # fmt: skip


def energy_maximum_warning(H, state, names, parameters, values, x0, span) -> list[Diagnostic]:
    """A warning when the Hessian of H is negative definite at x0 (H has a maximum there)."""
    hessian = [[H.diff(a).diff(b) for b in state] for a in state]
    evaluate = se.Lambdify([*state, *parameters, se.Symbol("t")], [e for row in hessian for e in row])
    n = len(state)
    matrix = np.asarray(evaluate([*x0, *values, 0.0]), dtype=float).reshape(n, n)
    if not np.all(np.isfinite(matrix)):
        return []
    eigen = np.linalg.eigvalsh(0.5 * (matrix + matrix.T))
    if eigen[-1] < 0:
        return [Diagnostic(
            f"the Hessian of H is negative definite at the initial state (largest eigenvalue {eigen[-1]:.6g}): "
            "H has a maximum there, so it is unlikely to be bounded below", span,
            "H should be the stored energy (bounded below); check its sign", severity="warning",
        )]  # fmt: skip
    return []


def _basic(value):
    return value if isinstance(value, se.Basic) else se.Integer(int(value))
