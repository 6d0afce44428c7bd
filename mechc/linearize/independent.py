"""Linearisation of a constrained model in independent coordinates (the notes' dependent coordinates).

With invariants Φ(x) = 0 (holonomic rows φ(q), velocity rows g(q, v), unit norms), the motion
stays on the manifold Φ = 0, so ẋ = A δx maps its tangent space, Φ_x δx = 0, into itself.
Partition the state into dependent components x_D (as many as independent rows, chosen by
column-pivoted QR of Φ_x, the best-conditioned block Φ_D) and independent ones x_I; then
δx_D = −Φ_D⁻¹ Φ_I δx_I, δx = T δx_I, and the reduced model is A_I = (A T)_I, B_I = B_I,
C_I = C T, D_I = D, in named states of the model. A unit quaternion's norm row is removed
the same way (one of its components becomes dependent): the hook for a minimal attitude error.
"""

from __future__ import annotations

import numpy as np


def pivoted_columns(matrix: np.ndarray, tolerance: float = 1e-10) -> list[int]:
    """The columns of ``matrix`` chosen, largest remaining norm first, by Gram–Schmidt; its numerical rank many."""
    work = np.array(matrix, dtype=float)
    scale = max(np.abs(work).max(initial=0.0), 1.0)
    chosen: list[int] = []
    for _ in range(min(work.shape)):
        norms = np.linalg.norm(work, axis=0)
        norms[chosen] = -1.0
        best = int(np.argmax(norms))
        if norms[best] <= tolerance * scale:
            break
        chosen.append(best)
        direction = work[:, best] / norms[best]
        work -= np.outer(direction, direction @ work)
    return chosen


def tangent_basis(invariant_jacobian: np.ndarray) -> tuple[list[int], np.ndarray]:
    """(independent indices I, T with δx = T δx_I) for the rows Φ_x δx = 0."""
    n = invariant_jacobian.shape[1]
    dependent = sorted(pivoted_columns(invariant_jacobian))
    independent = [i for i in range(n) if i not in dependent]
    T = np.zeros((n, len(independent)))
    T[independent, np.arange(len(independent))] = 1.0
    if dependent:
        rows = pivoted_columns(invariant_jacobian.T)  # independent rows of Φ_x
        phi = invariant_jacobian[rows]
        T[dependent, :] = -np.linalg.solve(phi[:, dependent], phi[:, independent])
    return independent, T
