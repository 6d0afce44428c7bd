"""Generate the source of the kernels of one model (the module ABI in docs/architecture.md).

Every kernel reads the state ``x`` and parameters ``p`` into locals, evaluates its
expressions after common-subexpression elimination, and writes its outputs. The
right-hand side solves ``M a = f`` with an LDLᵀ factorisation (unrolled for small
systems) and reports a mass matrix that is not positive definite with code 5; for a
tree of bodies it evaluates the articulated-body recursion's named steps in order
instead (``derive/articulated_body.py``), code 5 when a pivot D_i is not positive.

The kernels used inside the time loop (``rhs``, ``events``) are numba-compiled.
The observed quantities are evaluated once per stored row, after the loop, so
``observe_all`` is plain numpy over all rows at once, and ``mass_matrix`` (used
for checks at the initial state) is plain numpy too: neither costs JIT time,
which for large models is longer than the run (measured: 12 s at n=12).
"""

from __future__ import annotations

import symengine as se

from ..derive import EquationsOfMotion
from .pose_kernel import body_poses_source
from .printer import PythonPrinter, bounded_statements

SINGULAR_MASS_MATRIX = 5
SINGULAR_CONSTRAINTS = 6
# Straight-line solves up to this size avoid two heap allocations per call (n=10 chain: 4.25 -> 3.87 us/step).
LARGEST_UNROLLED_SOLVE = 12
# A pivot below this fraction of its diagonal entry means M is singular to working precision.
PIVOT_TOLERANCE = 1e-13
OBSERVED_ENERGY_NAMES = ("T", "V", "E", "H", "power", "power_residual")

KERNEL_DECORATOR = '@njit(cache=True, error_model="numpy")'

HELPERS = f'''
{KERNEL_DECORATOR}
def _sign(value):
    if value > 0.0:
        return 1.0
    if value < 0.0:
        return -1.0
    return 0.0


{KERNEL_DECORATOR}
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


{KERNEL_DECORATOR}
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


class _KernelWriter:
    """Renames user symbols to internal ones and writes kernel bodies with CSE."""

    def __init__(self, eom: EquationsOfMotion, *, arrays: bool = False, rows: bool = False):
        self.eom = eom
        self.arrays = arrays
        self.rename = {}
        self.names = {}
        self.loads = {}
        for i, symbol in enumerate(eom.state):
            self._declare(symbol, f"_x{i}", f"xs[:, {i}]" if rows else f"x[{i}]")
        for j, symbol in enumerate(eom.parameters):
            self._declare(symbol, f"_p{j}", f"p[{j}]")
        self._declare(eom.time, "_t", "ts" if rows else "t")

    def _declare(self, symbol, local: str, load: str) -> None:
        internal = se.Symbol(local)
        self.rename[symbol] = internal
        self.names[internal] = local
        self.loads[internal] = f"    {local} = {load}"

    def body(self, expressions, *, known=None, prefix="_c", loaded=None) -> tuple[list[str], list[str]]:
        """Lines computing ``expressions`` (loads + CSE) and the source of each result.

        ``known`` maps further symbols (the unknowns of a linear solve) to local names
        already computed; ``loaded`` collects the loads already emitted in this kernel.
        """
        renamed = [_basic(e).xreplace(self.rename) for e in expressions]
        replacements, reduced = se.cse(renamed) if renamed else ([], [])
        replacements, reduced = bounded_statements(replacements, reduced)  # source that compiles
        names = {**self.names, **(known or {})}
        used = set()
        for expression in renamed:
            used |= expression.free_symbols
        loaded = set() if loaded is None else loaded
        lines = [self.loads[s] for s in self.loads if s in used and s not in loaded]
        loaded |= used & set(self.loads)
        printer = PythonPrinter(names, arrays=self.arrays)
        for k, (symbol, expression) in enumerate(replacements):
            names[symbol] = f"{prefix}{k}"
            lines.append(f"    {prefix}{k} = {printer(expression)}")
        return lines, [printer(e) for e in reduced]

    def sequence(self, steps, results, *, prefix: str, loaded: set) -> tuple[list[str], list[str]]:
        """Lines assigning each (symbol, expression) of ``steps`` in order to ``<prefix>k``; and the
        source of each of ``results`` (expressions of the steps' symbols).

        No CSE: each step is a few operations on earlier ones, and LLVM merges repeats."""
        steps, results = bounded_statements(list(steps), list(results))  # source that compiles
        names = dict(self.names)
        printer = PythonPrinter(names, arrays=self.arrays)
        lines = []

        def load(expression):
            renamed = _basic(expression).xreplace(self.rename)
            used = renamed.free_symbols
            new = [s for s in self.loads if s in used and s not in loaded]
            lines.extend(self.loads[s] for s in new)
            loaded.update(new)
            return renamed

        for k, (symbol, expression) in enumerate(steps):
            lines.append(f"    {prefix}{k} = {printer(load(expression))}")
            names[symbol] = f"{prefix}{k}"
        return lines, [printer(load(e)) for e in results]


def _basic(value):
    """Symbolic form of a kernel expression (plain Python zeros appear for absent terms)."""
    return value if isinstance(value, se.Basic) else se.Integer(int(value))


def kernel_sources(eom: EquationsOfMotion) -> str:
    """Source of ``rhs``, ``observe``, ``events`` and ``mass_matrix`` for ``eom``."""
    writer = _KernelWriter(eom)
    numpy_writer = _KernelWriter(eom, arrays=True)
    parts = [HELPERS.strip("\n"), _rhs(eom, writer), _events(eom, writer), _mass_matrix(eom, numpy_writer)]
    parts += [_state_rates_all(eom), _observe_all(eom, _KernelWriter(eom, arrays=True, rows=True))]
    parts.append(OBSERVE.strip("\n"))
    parts.append(body_poses_source(eom, _KernelWriter(eom, arrays=True, rows=True)))
    return "\n\n\n".join(parts) + "\n"


def _matrix_entries(solve) -> list[tuple[int, int]]:
    """The entries the kernel evaluates: the lower triangle of a symmetric A, else all of A."""
    k = len(solve.unknowns)
    if solve.positive_definite:
        return [(i, j) for i in range(k) for j in range(i + 1)]
    return [(i, j) for i in range(k) for j in range(k)]


def _rhs_body(eom: EquationsOfMotion, writer: _KernelWriter) -> tuple[list[str], dict]:
    """Lines that compute ``u_i`` (the solve's unknowns) and ``dx``; and the unknowns' local names."""
    lines: list[str] = []
    loaded: set = set()
    unknowns: dict = {}
    solve = eom.solve
    recursive = eom.recursive_solve
    if recursive is not None and (solve is None or not solve.positive_definite or len(recursive.values) != len(solve.unknowns)):
        raise AssertionError("a recursive solve stands only for M q̈ = f")  # pragma: no cover - derive never builds one
    if recursive is not None:
        body, results = writer.sequence(recursive.steps, recursive.pivots + recursive.values, prefix="_a", loaded=loaded)
        lines += body
        for pivot in results[: len(recursive.pivots)]:  # D_i ≥ 0; 0 where a subtree has no inertia about its axis
            lines += [f"    if not {pivot} > 0.0:", f"        return {SINGULAR_MASS_MATRIX}"]
        lines += [f"    u_{i} = {value}" for i, value in enumerate(results[len(recursive.pivots) :])]
        unknowns = {symbol: f"u_{i}" for i, symbol in enumerate(solve.unknowns)}
    elif solve is not None:
        k = len(solve.unknowns)
        pairs = _matrix_entries(solve)
        body, results = writer.body([solve.matrix[i][j] for i, j in pairs] + list(solve.rhs), loaded=loaded)
        lines += body
        matrix, rhs = dict(zip(pairs, results[: len(pairs)])), results[len(pairs) :]
        n_free = k - solve.saddle_point
        if solve.saddle_point and n_free <= LARGEST_UNROLLED_SOLVE and solve.saddle_point <= LARGEST_UNROLLED_SOLVE:
            m = solve.saddle_point
            lines += [f"    m_{i}_{j} = {matrix[i, j]}" for i, j in pairs if i < n_free and j <= i]
            lines += [f"    g_{r}_{i} = {matrix[n_free + r, i]}" for r in range(m) for i in range(n_free)]
            lines += [f"    f_{i} = {value}" for i, value in enumerate(rhs[:n_free])]
            lines += [f"    c_{r} = {value}" for r, value in enumerate(rhs[n_free:])]
            lines += _unrolled_saddle_solve(n_free, m)
        elif solve.positive_definite and k <= LARGEST_UNROLLED_SOLVE:
            lines += [f"    m_{i}_{j} = {matrix[i, j]}" for i, j in pairs]
            lines += [f"    f_{i} = {value}" for i, value in enumerate(rhs)]
            lines += _unrolled_solve(k)
        else:
            solver = "_solve_positive_definite" if solve.positive_definite else "_solve_general"
            lines += [f"    A = np.empty(({k}, {k}))", f"    b = np.empty({k})"]
            lines += [f"    A[{i}, {j}] = {matrix[i, j]}" for i, j in pairs]
            lines += [f"    b[{i}] = {value}" for i, value in enumerate(rhs)]
            lines += [f"    status = {solver}(A, b)", "    if status != 0:", "        return status"]
            lines += [f"    u_{i} = b[{i}]" for i in range(k)]
        unknowns = {symbol: f"u_{i}" for i, symbol in enumerate(solve.unknowns)}
    body, rates = writer.body(list(eom.rates), known=unknowns, prefix="_r", loaded=loaded)
    lines += body
    lines += [f"    dx[{i}] = {value}" for i, value in enumerate(rates)]
    return lines, unknowns


def _rhs(eom: EquationsOfMotion, writer: _KernelWriter) -> str:
    lines, unknowns = _rhs_body(eom, writer)
    kernels = [KERNEL_DECORATOR, "def rhs(t, x, p, dx):", *lines, "    return 0"]
    if eom.uses_unknowns_after_solve:
        stores = [f"    v[{i}] = {name}" for i, name in enumerate(unknowns.values())]
        kernels += ["", "", KERNEL_DECORATOR, "def rhs_unknowns(t, x, p, dx, v):", *lines, *stores, "    return 0"]
    return "\n".join(kernels)


def _unrolled_solve(n: int) -> list[str]:
    """LDLᵀ of the symmetric ``m_i_j`` (i ≥ j) and the solve of ``M u = f``, as straight-line code."""
    return _ldl("m", "l", "d", n, SINGULAR_MASS_MATRIX) + _ldl_solve("l", "d", n, lambda i: f"f_{i}", lambda i: f"u_{i}", "y")


def _ldl(prefix_matrix: str, prefix_l: str, prefix_d: str, n: int, code: int) -> list[str]:
    """Straight-line LDLᵀ of the symmetric n×n ``<prefix_matrix>_i_j`` (i ≥ j); ``code`` on a bad pivot."""
    lines = []
    for j in range(n):
        terms = "".join(f" - {prefix_l}_{j}_{k}*{prefix_l}_{j}_{k}*{prefix_d}_{k}" for k in range(j))
        lines.append(f"    {prefix_d}_{j} = {prefix_matrix}_{j}_{j}{terms}")
        lines.append(f"    if not {prefix_d}_{j} > {PIVOT_TOLERANCE!r} * abs({prefix_matrix}_{j}_{j}):")
        lines.append(f"        return {code}")
        for i in range(j + 1, n):
            terms = "".join(f" - {prefix_l}_{i}_{k}*{prefix_l}_{j}_{k}*{prefix_d}_{k}" for k in range(j))
            lines.append(f"    {prefix_l}_{i}_{j} = ({prefix_matrix}_{i}_{j}{terms}) / {prefix_d}_{j}")
    return lines


def _ldl_solve(prefix_l: str, prefix_d: str, n: int, rhs, result, temporary: str) -> list[str]:
    """Straight-line solve with an LDLᵀ factor: ``result(i)`` = (L D Lᵀ)⁻¹ ``rhs(i)``."""
    lines = []
    for i in range(n):
        terms = "".join(f" - {prefix_l}_{i}_{k}*{temporary}_{k}" for k in range(i))
        lines.append(f"    {temporary}_{i} = {rhs(i)}{terms}")
    for i in reversed(range(n)):
        terms = "".join(f" - {prefix_l}_{k}_{i}*{result(k)}" for k in range(i + 1, n))
        lines.append(f"    {result(i)} = {temporary}_{i} / {prefix_d}_{i}{terms}")
    return lines


def _unrolled_saddle_solve(n: int, m: int) -> list[str]:
    """[[M, −Gᵀ], [G, 0]] [q̈; λ] = [f; c] by the Schur complement, as straight-line code.

    M q̈ = f + Gᵀλ and G q̈ = c give S λ = c − G M⁻¹f with S = G M⁻¹ Gᵀ, then
    q̈ = M⁻¹f + (M⁻¹Gᵀ) λ. Unknowns: ``u_0..u_{n-1}`` = q̈, ``u_n..`` = λ.
    """
    lines = _ldl("m", "l", "d", n, SINGULAR_MASS_MATRIX)
    lines += _ldl_solve("l", "d", n, lambda i: f"f_{i}", lambda i: f"xf_{i}", "yf")
    for r in range(m):
        lines += _ldl_solve("l", "d", n, lambda i, r=r: f"g_{r}_{i}", lambda i, r=r: f"xg{r}_{i}", f"yg{r}")
    for r in range(m):
        for s in range(r + 1):
            lines.append(f"    s_{r}_{s} = " + " + ".join(f"g_{r}_{i}*xg{s}_{i}" for i in range(n)))
        lines.append(f"    e_{r} = c_{r} - (" + " + ".join(f"g_{r}_{i}*xf_{i}" for i in range(n)) + ")")
    lines += _ldl("s", "ls", "ds", m, SINGULAR_CONSTRAINTS)
    lines += _ldl_solve("ls", "ds", m, lambda r: f"e_{r}", lambda r: f"u_{n + r}", "ye")
    for i in range(n):
        lines.append(f"    u_{i} = xf_{i} + " + " + ".join(f"xg{r}_{i}*u_{n + r}" for r in range(m)))
    return lines


def _mass_matrix(eom: EquationsOfMotion, writer: _KernelWriter) -> str:
    """``mass_matrix(t, x, p, out)``: M = ∂²T/∂q̇² (symmetric; not the KKT matrix of a constrained solve)."""
    n = len(eom.mass_matrix) if eom.mass_matrix is not None else 0
    pairs = [(i, j) for i in range(n) for j in range(i + 1)]
    recursive = eom.recursive_solve
    if recursive is not None and recursive.mass_entries:  # M by the composite-rigid-body recursion
        lines, results = writer.sequence(recursive.mass_steps, recursive.mass_entries, prefix="_m", loaded=set())
    else:
        lines, results = writer.body([eom.mass_matrix[i][j] for i, j in pairs])
    # Plain numpy, not jitted: it is called once per run, for the checks at the initial state.
    body = list(lines)
    for (i, j), value in zip(pairs, results):
        body.append(f"    out[{i}, {j}] = {value}")
        if i != j:
            body.append(f"    out[{j}, {i}] = out[{i}, {j}]")
    return "\n".join(["def mass_matrix(t, x, p, out):", *_quietly(body), "    return None"])


def _quietly(body: list[str]) -> list[str]:
    """Indent ``body`` under ``np.errstate``: inf and NaN are results here, reported by the caller."""
    return ['    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):'] + ["    " + line for line in body or ["    pass"]]


def observed_names(eom: EquationsOfMotion) -> tuple[str, ...]:
    return OBSERVED_ENERGY_NAMES + tuple(eom.inputs) + tuple(eom.outputs) + tuple(eom.observed_extra)


STATE_RATES_ALL = f'''
{KERNEL_DECORATOR}
def state_rates_all(ts, xs, p, out, vs):
    """ẋ (and the solve's unknowns v, when logged) at every stored row; NaN where singular."""
    status = 0
    for k in range(ts.shape[0]):
        code = RATES_CALL
        if code != 0:
            out[k, :] = np.nan
            vs[k, :] = np.nan
            status = code
    return status
'''


def _state_rates_all(eom: EquationsOfMotion) -> str:
    call = "rhs_unknowns(ts[k], xs[k], p, out[k], vs[k])" if eom.uses_unknowns_after_solve else "rhs(ts[k], xs[k], p, out[k])"
    return STATE_RATES_ALL.strip("\n").replace("RATES_CALL", call)

OBSERVE = '''
def observe(t, x, p, out):
    """The observed quantities at one state (see observe_all)."""
    rows = np.empty((1, N_OBSERVED))
    status = observe_all(np.array([t], dtype=np.float64), np.asarray(x, dtype=np.float64)[None, :], p, rows)
    out[:] = rows[0]
    return status
'''


def _observe_all(eom: EquationsOfMotion, writer: _KernelWriter) -> str:
    balance = eom.energy_balance
    named = list(eom.inputs.values()) + list(eom.outputs.values()) + list(eom.observed_extra.values())
    unknowns = {}
    loads = []
    if eom.uses_unknowns_after_solve:
        for i, symbol in enumerate(eom.solve.unknowns):
            unknowns[symbol] = f"_v{i}"
            loads.append(f"    _v{i} = vs[:, {i}]")
    if balance.gradient is None:  # ∂H/∂x·ẋ = d/dε H(t, x + ε ẋ) at ε = 0, with ẋ the columns of dxs
        directions = tuple(se.Dummy(f"xdot{i}") for i in range(len(eom.state)))
        epsilon = se.Dummy("epsilon")
        shifted = _basic(eom.hamiltonian).xreplace({x: x + epsilon * d for x, d in zip(eom.state, directions)})
        along = [shifted.diff(epsilon).xreplace({epsilon: se.Integer(0)})]
        unknowns = {**unknowns, **{d: f"dxs[:, {i}]" for i, d in enumerate(directions)}}
    else:
        along = list(balance.gradient)
    expressions = [
        eom.kinetic,
        eom.potential,
        eom.energy,
        eom.hamiltonian,
        balance.supplied,
        balance.explicit_time,
        balance.time_derivative,
        *along,
        *named,
    ]
    lines, results = writer.body(expressions, known=unknowns)
    T, V, E, H, supplied, explicit_time, dH_dt = results[:7]
    gradient = results[7 : 7 + len(along)]
    values = results[7 + len(along) :]
    if balance.gradient is None:
        rate = gradient[0]
    else:
        rate = " + ".join(f"{g}*dxs[:, {i}]" for i, g in enumerate(gradient)) or "0.0"
    n_unknowns = len(eom.solve.unknowns) if eom.uses_unknowns_after_solve else 0
    body = [
        "    dxs = np.empty_like(xs)",
        f"    vs = np.empty((xs.shape[0], {n_unknowns}))",
        "    status = state_rates_all(ts, xs, p, dxs, vs)",
        *loads,
        *lines,
        f"    out[:, 0] = {T}",
        f"    out[:, 1] = {V}",
        f"    out[:, 2] = {E}",
        f"    out[:, 3] = {H}",
        f"    out[:, 4] = {supplied}",
        "    # dH/dt along the motion minus the power it should equal (notes eq. 4.161)",
        f"    out[:, 5] = ({rate} + {dH_dt}) - ({supplied} + {explicit_time})",
    ]
    body += [f"    out[:, {6 + k}] = {value}" for k, value in enumerate(values)]
    header = ["def observe_all(ts, xs, p, out):", '    """Observed quantities at every stored row, vectorised over rows with numpy."""']
    return "\n".join(header + _quietly(body) + ["    return status"])


def _events(eom: EquationsOfMotion, writer: _KernelWriter) -> str:
    lines, results = writer.body([stop.expression for stop in eom.stop_conditions])
    out = [KERNEL_DECORATOR, "def events(t, x, p, out):", *lines]
    out += [f"    out[{k}] = {value}" for k, value in enumerate(results)]
    out.append("    return None")
    return "\n".join(out)
