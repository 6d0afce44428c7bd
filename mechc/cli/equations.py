"""``mechc equations FILE``: print the derived equations of motion."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import MechcError
from ._report import fail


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
    typer.echo(format_equations(eom, latex=latex))


def format_equations(eom, *, latex: bool = False) -> str:
    """The equations of ``eom`` as plain text (sympy's string form) or LaTeX."""
    import sympy

    def show(expr) -> str:
        value = expr._sympy_()  # symengine -> sympy object conversion; nothing is parsed
        return sympy.latex(value) if latex else sympy.sstr(value)

    names = eom.coordinate_names
    n = len(names)
    if latex:
        matrix = sympy.Matrix(n, n, lambda i, j: eom.mass_matrix[i][j]._sympy_())
        forcing = sympy.Matrix([f._sympy_() for f in eom.forcing])
        accelerations = sympy.Matrix([sympy.Symbol(rf"\ddot{{{name}}}") for name in names])
        lines = [
            rf"% {eom.name}: Euler--Lagrange equations (notes eq. 4.79), M(q)\,\ddot q = f",
            sympy.latex(sympy.Eq(sympy.MatMul(matrix, accelerations, evaluate=False), forcing, evaluate=False)),
            rf"T = {show(eom.kinetic)}",
            rf"V = {show(eom.potential)}",
            rf"H = {show(eom.hamiltonian)}",
        ]
        return "\n".join(lines)
    lines = [f"{eom.name}: Euler–Lagrange equations (notes eq. 4.79) in mass-matrix form M(q) q_ddot = f"]
    lines.append(f"coordinates: {', '.join(names)}")
    for i in range(n):
        for j in range(i + 1):
            entry = eom.mass_matrix[i][j]
            if entry != 0:
                lines.append(f"M[{names[i]}, {names[j]}] = {show(entry)}")
    for i in range(n):
        lines.append(f"f[{names[i]}] = {show(eom.forcing[i])}")
    lines += [f"T = {show(eom.kinetic)}", f"V = {show(eom.potential)}", f"H = {show(eom.hamiltonian)}"]
    return "\n".join(lines)
