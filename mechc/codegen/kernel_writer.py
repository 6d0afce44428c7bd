"""The writer of kernel bodies: the model's symbols as locals, expressions after CSE, as source lines.

Every kernel reads the state ``x`` and parameters ``p`` into locals, evaluates its
expressions after common-subexpression elimination, and writes its outputs.
:class:`KernelWriter` emits the loads and the statements; the kernels' modules
(``kernels``, ``rhs_kernel``, ``observe_kernel``, ``structure_kernels``,
``constraint_kernels``, ``pose_kernel``) place the results.
"""

from __future__ import annotations

import symengine as se

from ..derive import EquationsOfMotion
from .printer import PythonPrinter
from .statement_bounds import bounded_statements


class KernelWriter:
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
    expression = symbolic(expression)
    return expression.xreplace({symbol: rename[symbol] for symbol in expression.free_symbols if symbol in rename})


def symbolic(value):
    """Symbolic form of a kernel expression (plain Python zeros appear for absent terms)."""
    return value if isinstance(value, se.Basic) else se.Integer(int(value))


def quietly(body: list[str]) -> list[str]:
    """Indent ``body`` under ``np.errstate``: inf and NaN are results here, reported by the caller."""
    return ['    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):'] + ["    " + line for line in body or ["    pass"]]
