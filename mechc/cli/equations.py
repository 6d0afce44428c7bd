"""``mechc equations FILE``: print the derived equations of motion."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import MechcError
from ._report import fail, print_warnings


def equations(
    file: Annotated[Path, typer.Argument(help="The model file.", show_default=False)],
    latex: Annotated[bool, typer.Option("--latex", help="Print LaTeX instead of plain text.")] = False,
) -> None:
    """Print the equations of motion M(q) q̈ = f (notes eq. 4.79), with T, V and H."""
    from ..pipeline import derive_model, load_model

    try:
        eom = derive_model(load_model(file))
    except MechcError as error:
        raise fail(error) from None
    print_warnings(w.format() for w in eom.warnings)
    typer.echo(format_equations(eom, latex=latex))


def format_equations(eom, *, latex: bool = False) -> str:
    """The equations of ``eom`` as plain text (sympy's string form) or LaTeX.

    The linear solve A v = b is printed as ``M[...]`` and ``f[...]`` (for Lagrange:
    M q̈ = f); rates that are not simply a state variable or an unknown follow.
    """
    import sympy

    def show(expr) -> str:
        value = expr._sympy_()  # symengine -> sympy object conversion; nothing is parsed
        return sympy.latex(value) if latex else sympy.sstr(value)

    solve = eom.solve
    unknowns = solve.unknown_names if solve is not None else ()
    rows = [(n, r) for n, r in zip(eom.state_names, eom.rates) if not _trivial(r, eom, solve)]
    if latex:
        lines = [rf"% {eom.name}: {eom.formulation} equations of motion, A(x)\,v = b(x), then \dot x"]
        if solve is not None:
            k = len(unknowns)
            matrix = sympy.Matrix(k, k, lambda i, j: solve.matrix[i][j]._sympy_())
            rhs = sympy.Matrix([f._sympy_() for f in solve.rhs])
            vector = sympy.Matrix([sympy.Symbol(_latex_name(name)) for name in unknowns])
            lines.append(sympy.latex(sympy.Eq(sympy.MatMul(matrix, vector, evaluate=False), rhs, evaluate=False)))
        lines += [rf"\dot{{{name}}} = {show(rate)}" for name, rate in rows]
        lines += [rf"T = {show(eom.kinetic)}", rf"V = {show(eom.potential)}", rf"H = {show(eom.hamiltonian)}"]
        return "\n".join(lines)
    lines = [f"{eom.name}: {eom.formulation} equations of motion (notes eq. 4.79 for Lagrange): M v = f, v = "
             + ", ".join(unknowns)]
    if eom.coordinate_names or not eom.layout.nv:
        lines.append(f"coordinates: {', '.join(eom.coordinate_names)}")
    else:  # a vehicle: η̇ = J(η) ν (2.117), M ν̇ = τ − C ν − D ν − g (3.84)
        layout = eom.layout
        lines.append(f"positions (eta): {', '.join(map(str, layout.positions))}; "
                     f"velocities (nu): {', '.join(map(str, layout.velocities))}")  # fmt: skip
    if solve is not None:
        for i, row in enumerate(solve.matrix):
            for j, entry in enumerate(row):
                if (j <= i or not solve.positive_definite) and entry != 0:
                    lines.append(f"M[{_label(unknowns[i])}, {_label(unknowns[j])}] = {show(entry)}")
        lines += [f"f[{_label(unknowns[i])}] = {show(value)}" for i, value in enumerate(solve.rhs)]
    lines += [f"d/dt {name} = {show(rate)}" for name, rate in rows]
    lines += [f"T = {show(eom.kinetic)}", f"V = {show(eom.potential)}", f"H = {show(eom.hamiltonian)}"]
    return "\n".join(lines)


def _trivial(rate, eom, solve) -> bool:
    known = set(eom.state) | (set(solve.unknowns) if solve is not None else set())
    return rate in known


def _label(unknown: str) -> str:
    """``theta_ddot`` -> ``theta`` (the coordinate a row of M q̈ = f belongs to)."""
    return unknown[: -len("_ddot")] if unknown.endswith("_ddot") else unknown


def _latex_name(name: str) -> str:
    return rf"\ddot{{{_label(name)}}}" if name.endswith("_ddot") else name
