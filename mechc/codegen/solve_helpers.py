"""The numba helpers of generated code: sign and the two linear solves, as source text.

Pasted into every generated model module (``mechc.codegen.kernels``) and, for the
Newton iterations of the implicit integrators, into the driver module
(``mechc.simulate.driver_module``). Plain text and constants only: importing this costs nothing.
"""

from __future__ import annotations

SINGULAR_MASS_MATRIX = 5
SINGULAR_CONSTRAINTS = 6
# Straight-line solves up to this size avoid two heap allocations per call (n=10 chain: 4.25 -> 3.87 us/step).
LARGEST_UNROLLED_SOLVE = 12
# A pivot below this fraction of its diagonal entry means M is singular to working precision.
PIVOT_TOLERANCE = 1e-13

KERNEL_DECORATOR = '@njit(cache=True, nogil=True, error_model="numpy")'

# sign(x) of the generated code; the LLVM translator recognises this very text (``llvm_kernel``)
SIGN_FUNCTION = '''
def _sign(value):
    if value > 0.0:
        return 1.0
    if value < 0.0:
        return -1.0
    return 0.0
'''

SIGN = f'''
{KERNEL_DECORATOR}{SIGN_FUNCTION}'''

SOLVE_POSITIVE_DEFINITE = f'''{KERNEL_DECORATOR}
def _solve_positive_definite(M, f):
    """Solve M a = f in place (a overwrites f) by LDLᵀ; 0, or {SINGULAR_MASS_MATRIX} if M is not positive definite."""
    n = f.shape[0]
    for j in range(n):
        d = M[j, j]
        for k in range(j):
            d -= M[j, k] * M[j, k] * M[k, k]
        if not d > {PIVOT_TOLERANCE!r} * abs(M[j, j]):
            return {SINGULAR_MASS_MATRIX}
        M[j, j] = d
        for i in range(j + 1, n):
            s = M[i, j]
            for k in range(j):
                s -= M[i, k] * M[j, k] * M[k, k]
            M[i, j] = s / d
    for i in range(n):
        for k in range(i):
            f[i] -= M[i, k] * f[k]
    for i in range(n):
        f[i] /= M[i, i]
    for i in range(n - 1, -1, -1):
        for k in range(i + 1, n):
            f[i] -= M[k, i] * f[k]
    return 0
'''

SOLVE_GENERAL = f'''{KERNEL_DECORATOR}
def _solve_general(A, b):
    """Solve A v = b in place (v overwrites b) by LU with partial pivoting; 0, or {SINGULAR_CONSTRAINTS} if singular."""
    n = b.shape[0]
    scale = 0.0
    for i in range(n):
        for j in range(n):
            scale = max(scale, abs(A[i, j]))
    for j in range(n):
        pivot = j
        for i in range(j + 1, n):
            if abs(A[i, j]) > abs(A[pivot, j]):
                pivot = i
        if not abs(A[pivot, j]) > {PIVOT_TOLERANCE!r} * scale:
            return {SINGULAR_CONSTRAINTS}
        if pivot != j:
            for k in range(n):
                A[j, k], A[pivot, k] = A[pivot, k], A[j, k]
            b[j], b[pivot] = b[pivot], b[j]
        for i in range(j + 1, n):
            factor = A[i, j] / A[j, j]
            for k in range(j, n):
                A[i, k] -= factor * A[j, k]
            b[i] -= factor * b[j]
    for i in range(n - 1, -1, -1):
        for k in range(i + 1, n):
            b[i] -= A[i, k] * b[k]
        b[i] /= A[i, i]
    return 0
'''

HELPERS = "\n\n\n".join(text.strip("\n") for text in (SIGN, SOLVE_POSITIVE_DEFINITE, SOLVE_GENERAL))
