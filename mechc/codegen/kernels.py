"""Generate the source of the kernels of one model (the module ABI in docs/architecture.md).

Every kernel reads the state ``x`` and parameters ``p`` into locals, evaluates its
expressions after common-subexpression elimination, and writes its outputs. The
right-hand side solves ``M a = f`` with an LDLᵀ factorisation (unrolled for small
systems) and reports a mass matrix that is not positive definite with code 5.

The kernels used inside the time loop (``rhs``, ``events``) are numba-compiled.
The observed quantities are evaluated once per stored row, after the loop, so
``observe_all`` is plain numpy over all rows at once, and ``mass_matrix`` (used
for checks at the initial state) is plain numpy too: neither costs JIT time,
which for large models is longer than the run (measured: 12 s at n=12).
"""

from __future__ import annotations

import symengine as se

from ..derive import EquationsOfMotion
from .printer import PythonPrinter

SINGULAR_MASS_MATRIX = 5
LARGEST_UNROLLED_SOLVE = 8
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

    def body(self, expressions) -> tuple[list[str], list[str]]:
        """Lines computing ``expressions`` (loads + CSE) and the source of each result."""
        renamed = [_basic(e).xreplace(self.rename) for e in expressions]
        replacements, reduced = se.cse(renamed) if renamed else ([], [])
        names = dict(self.names)
        used = set()
        for expression in renamed:
            used |= expression.free_symbols
        lines = [self.loads[s] for s in self.loads if s in used]
        printer = PythonPrinter(names, arrays=self.arrays)
        for k, (symbol, expression) in enumerate(replacements):
            names[symbol] = f"_c{k}"
            lines.append(f"    _c{k} = {printer(expression)}")
        return lines, [printer(e) for e in reduced]


def _basic(value):
    """Symbolic form of a kernel expression (plain Python zeros appear for absent terms)."""
    return value if isinstance(value, se.Basic) else se.Integer(int(value))


def kernel_sources(eom: EquationsOfMotion) -> str:
    """Source of ``rhs``, ``observe``, ``events`` and ``mass_matrix`` for ``eom``."""
    writer = _KernelWriter(eom)
    numpy_writer = _KernelWriter(eom, arrays=True)
    parts = [HELPERS.strip("\n"), _rhs(eom, writer), _events(eom, writer), _mass_matrix(eom, numpy_writer)]
    parts += [STATE_RATES_ALL.strip("\n"), _observe_all(eom, _KernelWriter(eom, arrays=True, rows=True))]
    parts.append(OBSERVE.strip("\n"))
    return "\n\n\n".join(parts) + "\n"


def _lower_triangle(eom: EquationsOfMotion):
    n = len(eom.dynamic_rows)
    return [(i, j) for i in range(n) for j in range(i + 1)]


def _rhs(eom: EquationsOfMotion, writer: _KernelWriter) -> str:
    n = len(eom.dynamic_rows)
    pairs = _lower_triangle(eom)
    expressions = list(eom.kinematic_rates) + [eom.mass_matrix[i][j] for i, j in pairs] + list(eom.forcing)
    lines, results = writer.body(expressions)
    kinematic = results[: len(eom.kinematic_rates)]
    mass = dict(zip(pairs, results[len(kinematic) : len(kinematic) + len(pairs)]))
    forcing = results[len(kinematic) + len(pairs) :]
    out = [KERNEL_DECORATOR, "def rhs(t, x, p, dx):", *lines]
    out += [f"    dx[{row}] = {value}" for row, value in zip(eom.kinematic_rows, kinematic)]
    if n <= LARGEST_UNROLLED_SOLVE:
        out += [f"    m_{i}_{j} = {mass[i, j]}" for i, j in pairs]
        out += [f"    f_{i} = {value}" for i, value in enumerate(forcing)]
        out += _unrolled_solve(n)
        out += [f"    dx[{row}] = a_{i}" for i, row in enumerate(eom.dynamic_rows)]
    else:
        out += [f"    M = np.empty(({n}, {n}))", f"    f = np.empty({n})"]
        out += [f"    M[{i}, {j}] = {mass[i, j]}" for i, j in pairs]
        out += [f"    f[{i}] = {value}" for i, value in enumerate(forcing)]
        out += ["    status = _solve_positive_definite(M, f)", "    if status != 0:", "        return status"]
        out += [f"    dx[{row}] = f[{i}]" for i, row in enumerate(eom.dynamic_rows)]
    out.append("    return 0")
    return "\n".join(out)


def _unrolled_solve(n: int) -> list[str]:
    """LDLᵀ of the symmetric ``m_i_j`` (i ≥ j) and the solve for ``a``, as straight-line code."""
    lines = []
    for j in range(n):
        terms = "".join(f" - l_{j}_{k}*l_{j}_{k}*d_{k}" for k in range(j))
        lines.append(f"    d_{j} = m_{j}_{j}{terms}")
        lines.append(f"    if not d_{j} > {PIVOT_TOLERANCE!r} * abs(m_{j}_{j}):")
        lines.append(f"        return {SINGULAR_MASS_MATRIX}")
        for i in range(j + 1, n):
            terms = "".join(f" - l_{i}_{k}*l_{j}_{k}*d_{k}" for k in range(j))
            lines.append(f"    l_{i}_{j} = (m_{i}_{j}{terms}) / d_{j}")
    for i in range(n):
        terms = "".join(f" - l_{i}_{k}*y_{k}" for k in range(i))
        lines.append(f"    y_{i} = f_{i}{terms}")
    for i in reversed(range(n)):
        terms = "".join(f" - l_{k}_{i}*a_{k}" for k in range(i + 1, n))
        lines.append(f"    a_{i} = y_{i} / d_{i}{terms}")
    return lines


def _mass_matrix(eom: EquationsOfMotion, writer: _KernelWriter) -> str:
    pairs = _lower_triangle(eom)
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
    return ['    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):'] + ["    " + line for line in body]


def observed_names(eom: EquationsOfMotion) -> tuple[str, ...]:
    return OBSERVED_ENERGY_NAMES + tuple(eom.inputs) + tuple(eom.outputs)


STATE_RATES_ALL = f'''
{KERNEL_DECORATOR}
def state_rates_all(ts, xs, p, out):
    """ẋ at every stored row (NaN where the mass matrix is singular); the last failing status."""
    status = 0
    for k in range(ts.shape[0]):
        code = rhs(ts[k], xs[k], p, out[k])
        if code != 0:
            out[k, :] = np.nan
            status = code
    return status
'''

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
    named = list(eom.inputs.values()) + list(eom.outputs.values())
    expressions = [
        eom.kinetic,
        eom.potential,
        eom.energy,
        eom.hamiltonian,
        balance.supplied,
        balance.explicit_time,
        balance.time_derivative,
        *balance.gradient,
        *named,
    ]
    lines, results = writer.body(expressions)
    T, V, E, H, supplied, explicit_time, dH_dt = results[:7]
    gradient = results[7 : 7 + len(balance.gradient)]
    values = results[7 + len(balance.gradient) :]
    rate = " + ".join(f"{g}*dxs[:, {i}]" for i, g in enumerate(gradient)) or "0.0"
    body = [
        "    dxs = np.empty_like(xs)",
        "    status = state_rates_all(ts, xs, p, dxs)",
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
