"""A and B as formulas (sympy), for small unconstrained models: ``mechc linearize --latex``.

ẋ = rates(x, v) with v = M⁻¹ f solved symbolically (only for solves of at most
``LARGEST_SYMBOLIC_SOLVE`` unknown: one coordinate, where the formulas stay readable and sympy fast), then A = ∂ẋ/∂x and
B = ∂ẋ/∂δu at δu = 0, as functions of the state and the parameters.
"""

from __future__ import annotations

LARGEST_SYMBOLIC_SOLVE = 1  # a 2 × 2 M⁻¹f already takes sympy minutes to tidy (double pendulum: > 5 min)
LARGEST_SYMBOLIC_STATE = 6
SIMPLIFY_UP_TO = 40  # operations of an entry


def symbolic_matrices(model):
    """(A, B, state symbols, input names) as sympy matrices, or None when the model is too large or constrained."""
    import sympy

    from ..pipeline import derive_model
    from .inputs import input_parameter, with_input_perturbations

    eom = derive_model(with_input_perturbations(model))
    solve = eom.solve
    if eom.layout.invariants or len(eom.state) > LARGEST_SYMBOLIC_STATE:
        return None
    if solve is not None and (len(solve.unknowns) > LARGEST_SYMBOLIC_SOLVE or eom.constraints is not None):
        return None
    rates = sympy.Matrix([r._sympy_() if hasattr(r, "_sympy_") else sympy.Integer(int(r)) for r in eom.rates])
    if solve is not None:
        k = len(solve.unknowns)
        matrix = sympy.Matrix(k, k, lambda i, j: solve.matrix[i][j]._sympy_() if hasattr(solve.matrix[i][j], "_sympy_") else solve.matrix[i][j])
        rhs = sympy.Matrix([f._sympy_() if hasattr(f, "_sympy_") else f for f in solve.rhs])
        solution = matrix.LUsolve(rhs)
        rates = rates.subs({u._sympy_(): value for u, value in zip(solve.unknowns, solution)})
    state = [s._sympy_() for s in eom.state]
    names = list(model.inputs)
    perturbations = [sympy.Symbol(input_parameter(u)) for u in names]
    at_zero = {d: 0 for d in perturbations}
    A = rates.jacobian(state).subs(at_zero).applyfunc(_tidy)
    B = rates.jacobian(perturbations).subs(at_zero).applyfunc(_tidy) if perturbations else sympy.zeros(len(state), 0)
    return A, B, state, names


def _tidy(entry):
    """``sympy.simplify`` for small entries only."""
    import sympy

    return sympy.simplify(entry) if sympy.count_ops(entry) <= SIMPLIFY_UP_TO else entry


def latex_of(model) -> str | None:
    """LaTeX of the symbolic A and B, or None (see :func:`symbolic_matrices`)."""
    import sympy

    found = symbolic_matrices(model)
    if found is None:
        return None
    A, B, state, names = found
    lines = [f"% x = ({', '.join(map(str, state))}), u = ({', '.join(names)})", "A = " + sympy.latex(A)]
    if B.shape[1]:
        lines.append("B = " + sympy.latex(B))
    return "\n".join(lines)
