"""Generate the source of the kernels of one model (the module ABI in docs/architecture.md).

Every kernel reads the state ``x`` and parameters ``p`` into locals, evaluates its
expressions after common-subexpression elimination, and writes its outputs. The
right-hand side solves ``M a = f`` with an LDLᵀ factorisation (unrolled for small
systems) and reports a mass matrix that is not positive definite with code 5; for a
tree of bodies it evaluates the articulated-body recursion's named steps in order
instead (``derive/articulated_body.py``), code 5 when a pivot D_i is not positive.

The kernels the integrator drivers call (``rhs``, ``events``, ``observe``, and the
structure and constraint kernels) are plain functions of scalars and pointers in the
calling convention of :mod:`mechc.codegen.kernel_abi`; :mod:`mechc.codegen.native`
compiles each with ``numba.cfunc`` when a run first needs it. ``observe`` evaluates the
observed quantities (T, V, E, H, the power balance, inputs, outputs, extras) at one
stored row from the rates there. ``mass_matrix`` and ``body_poses`` (checks at the
initial state, the 3D view) stay plain numpy: they cost no JIT time.
"""
from __future__ import annotations

import symengine as se

from ..derive import EquationsOfMotion
from ..system.internal_symbols import internal_symbol
from .directional_derivative import forward_derivative
from .partial_sums import running_sums
from .pose_kernel import body_poses_source
from .printer import PythonPrinter
from .solve_helpers import (
    HELPERS,
    KERNEL_DECORATOR,
    LARGEST_UNROLLED_SOLVE,
    PIVOT_TOLERANCE,
    SINGULAR_CONSTRAINTS,
    SINGULAR_MASS_MATRIX,
)
from .statement_bounds import bounded_statements

OBSERVED_ENERGY_NAMES = ("T", "V", "E", "H", "power", "power_residual")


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
        renamed = [_renamed(e, self.rename) for e in expressions]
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

    def sequence(self, steps, results, *, prefix: str, loaded: set, known=None) -> tuple[list[str], list[str]]:
        """Lines assigning each (symbol, expression) of ``steps`` in order to ``<prefix>k``; and the
        source of each of ``results`` (expressions of the steps' symbols); ``known`` as for ``body``.

        No CSE: each step is a few operations on earlier ones, and LLVM merges repeats."""
        steps, results = bounded_statements(list(steps), list(results))  # source that compiles
        names = {**self.names, **(known or {})}
        printer = PythonPrinter(names, arrays=self.arrays)
        lines = []
        order = {symbol: k for k, symbol in enumerate(self.loads)}  # loads are emitted in declaration order

        def load(expression):
            renamed = _renamed(expression, self.rename)
            new = sorted((s for s in renamed.free_symbols if s in order and s not in loaded), key=order.__getitem__)
            lines.extend(self.loads[s] for s in new)
            loaded.update(new)
            return renamed

        for k, (symbol, expression) in enumerate(steps):
            lines.append(f"    {prefix}{k} = {printer(load(expression))}")
            names[symbol] = f"{prefix}{k}"
        return lines, [printer(load(e)) for e in results]


def _renamed(expression, rename: dict):
    """``expression`` with the state, parameters and t as the kernel's locals. ``xreplace`` converts its
    whole mapping on every call, so it gets only the symbols the expression holds (the same result:
    a 50-link chain's recursion steps are 6,600 calls, each with 250 entries to convert, 1 s CPU)."""
    expression = _basic(expression)
    return expression.xreplace({symbol: rename[symbol] for symbol in expression.free_symbols if symbol in rename})


def _basic(value):
    """Symbolic form of a kernel expression (plain Python zeros appear for absent terms)."""
    return value if isinstance(value, se.Basic) else se.Integer(int(value))


def kernel_sources(eom: EquationsOfMotion) -> str:
    """Source of ``rhs``, ``events``, ``observe``, ``mass_matrix`` and ``body_poses`` for ``eom``."""
    writer = _KernelWriter(eom)
    numpy_writer = _KernelWriter(eom, arrays=True)
    from .table_helpers import table_helper_sources

    helpers = "\n\n\n".join(filter(None, [HELPERS.strip("\n"), table_helper_sources(getattr(eom, "tables", ()))]))
    parts = [helpers, _rhs(eom, writer), _events(eom, writer), _mass_matrix(eom, numpy_writer)]
    parts.append(_observe(eom, _KernelWriter(eom)))
    parts.append(body_poses_source(eom, _KernelWriter(eom, arrays=True, rows=True)))
    return "\n\n\n".join(parts) + "\n"


def rate_count(eom: EquationsOfMotion) -> int:
    """N_RATES: ẋ, then the unknowns of the solve when logged quantities use them (kernel_abi)."""
    return len(eom.state) + (len(eom.solve.unknowns) if eom.uses_unknowns_after_solve else 0)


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
        # angle sums of a chain as running sums: O(n) additions instead of O(n²) (``partial_sums``)
        steps = running_sums(recursive.steps)
        body, results = writer.sequence(steps, recursive.pivots + recursive.values, prefix="_a", loaded=loaded)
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
        elif solve.positive_real and k <= LARGEST_UNROLLED_SOLVE:
            lines += [f"    m_{i}_{j} = {matrix[i, j]}" for i, j in pairs]
            lines += [f"    f_{i} = {value}" for i, value in enumerate(rhs)]
            lines += _unrolled_lu_solve(k)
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
    """``rhs(t, x, p, out)``: the rates ẋ into out[:N_STATE] and, when logged, the unknowns v after them."""
    lines, unknowns = _rhs_body(eom, writer)
    stores = []
    if eom.uses_unknowns_after_solve:
        n = len(eom.state)
        stores = [f"    dx[{n + i}] = {name}" for i, name in enumerate(unknowns.values())]
    return "\n".join(["def rhs(t, x, p, dx):", *lines, *stores, "    return 0"])


def _unrolled_solve(n: int) -> list[str]:
    """LDLᵀ of the symmetric ``m_i_j`` (i ≥ j) and the solve of ``M u = f``, as straight-line code."""
    return _ldl("m", "l", "d", n, SINGULAR_MASS_MATRIX) + _ldl_solve("l", "d", n, lambda i: f"f_{i}", lambda i: f"u_{i}", "y")


def _unrolled_lu_solve(n: int) -> list[str]:
    """Doolittle LU without pivoting of the full ``m_i_j`` and the solve of ``A u = f``, as straight-line code.

    For an A whose symmetric part is positive definite (``LinearSolve.positive_real``) every pivot
    is non-zero in exact arithmetic; one below round-off returns SINGULAR_MASS_MATRIX."""
    lines = []
    for j in range(n):
        for c in range(j, n):
            terms = "".join(f" - ll_{j}_{k}*lu_{k}_{c}" for k in range(j))
            lines.append(f"    lu_{j}_{c} = m_{j}_{c}{terms}")
        lines.append(f"    if not abs(lu_{j}_{j}) > {PIVOT_TOLERANCE!r} * abs(m_{j}_{j}):")
        lines.append(f"        return {SINGULAR_MASS_MATRIX}")
        for i in range(j + 1, n):
            terms = "".join(f" - ll_{i}_{k}*lu_{k}_{j}" for k in range(j))
            lines.append(f"    ll_{i}_{j} = (m_{i}_{j}{terms}) / lu_{j}_{j}")
    for i in range(n):
        terms = "".join(f" - ll_{i}_{k}*ly_{k}" for k in range(i))
        lines.append(f"    ly_{i} = f_{i}{terms}")
    for i in reversed(range(n)):
        terms = "".join(f" - lu_{i}_{k}*u_{k}" for k in range(i + 1, n))
        lines.append(f"    u_{i} = (ly_{i}{terms}) / lu_{i}_{i}")
    return lines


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
    n = eom.mass_size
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


def _observe(eom: EquationsOfMotion, writer: _KernelWriter) -> str:
    """``observe(t, x, p, rates, out)``: the observed quantities at one row, given the rates there.

    ``rates`` is what ``rhs`` wrote at (t, x): ẋ, then the logged unknowns v.
    """
    balance = eom.energy_balance
    n = len(eom.state)
    named = list(eom.inputs.values()) + list(eom.outputs.values()) + list(eom.observed_extra.values())
    known = {}
    if eom.uses_unknowns_after_solve:
        known = {symbol: f"rates[{n + i}]" for i, symbol in enumerate(eom.solve.unknowns)}
    lines, loaded = [], set()
    tree = eom.tree_energy if balance.gradient is None else None
    if tree is None:  # (a tree's expanded T and H are the statement, not read here: system/deferred.py)
        kinetic, energy, hamiltonian = eom.kinetic, eom.energy, eom.hamiltonian
    if balance.gradient is None:  # ∂H/∂x·ẋ = d/dε H(t, x + ε ẋ) at ε = 0, with ẋ = rates[:n]
        directions = tuple(internal_symbol("observe_xdot", str(i)) for i in range(n))
        known = {**known, **{d: f"rates[{i}]" for i, d in enumerate(directions)}}
        if tree is not None:  # a tree of bodies: T_bodies and its rate by the recursion's named steps
            lines, kinetic, energy, hamiltonian, rate = _tree_energy_lines(eom, writer, tree, directions, known, loaded)
            rest = tree.hamiltonian_rest
        else:
            rest = eom.hamiltonian
        epsilon = internal_symbol("observe_epsilon")
        shifted = _basic(rest).xreplace({x: x + epsilon * d for x, d in zip(eom.state, directions)})
        along = [shifted.diff(epsilon).xreplace({epsilon: se.Integer(0)})]
        if tree is not None:
            along = [along[0] + rate]
    else:
        along = list(balance.gradient)
    expressions = [
        kinetic,
        eom.potential,
        energy,
        hamiltonian,
        balance.supplied,
        balance.explicit_time,
        balance.time_derivative,
        *along,
        *named,
    ]
    body, results = writer.body(expressions, known=known, loaded=loaded)
    lines += body
    T, V, E, H, supplied, explicit_time, dH_dt = results[:7]
    gradient = results[7 : 7 + len(along)]
    values = results[7 + len(along) :]
    if balance.gradient is None:
        rate = gradient[0]
    else:
        rate = " + ".join(f"{g}*rates[{i}]" for i, g in enumerate(gradient)) or "0.0"
    body = [
        *lines,
        f"    out[0] = {T}",
        f"    out[1] = {V}",
        f"    out[2] = {E}",
        f"    out[3] = {H}",
        f"    out[4] = {supplied}",
        "    # dH/dt along the motion minus the power it should equal (notes eq. 4.161)",
        f"    out[5] = ({rate} + {dH_dt}) - ({supplied} + {explicit_time})",
    ]
    body += [f"    out[{6 + k}] = {value}" for k, value in enumerate(values)]
    return "\n".join(["def observe(t, x, p, rates, out):", *body, "    return 0"])


def _tree_energy_lines(eom: EquationsOfMotion, writer: _KernelWriter, tree, directions, known: dict, loaded: set):
    """Lines computing T_bodies (``_kT``) and its rate along ẋ (``_kdT``) from the recursion's
    steps, the rate in forward mode (``directional_derivative``); and T, E, H and dT_bodies/dt
    as expressions of them (``known`` gets their names)."""
    direction = dict(zip(eom.state, directions))
    steps = running_sums(tree.steps)
    rate_steps, rate = forward_derivative(steps, tree.kinetic, direction)
    lines, (value, value_rate) = writer.sequence(steps + rate_steps, [tree.kinetic, rate], prefix="_k",
                                                 loaded=loaded, known=known)  # fmt: skip
    lines += [f"    _kT = {value}", f"    _kdT = {value_rate}"]
    bodies, bodies_rate = internal_symbol("observe_T_bodies"), internal_symbol("observe_T_bodies_dot")
    known.update({bodies: "_kT", bodies_rate: "_kdT"})
    kinetic = bodies + _basic(tree.kinetic_rest)
    return lines, kinetic, kinetic + _basic(eom.potential), bodies + _basic(tree.hamiltonian_rest), bodies_rate


def _events(eom: EquationsOfMotion, writer: _KernelWriter) -> str:
    """``events(t, x, p, out)``: the stop-condition values (a crossing of zero ends the run)."""
    lines, results = writer.body([stop.expression for stop in eom.stop_conditions])
    out = ["def events(t, x, p, out):", *lines]
    out += [f"    out[{k}] = {value}" for k, value in enumerate(results)]
    out.append("    return 0")
    return "\n".join(out)
