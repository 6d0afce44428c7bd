"""The mass of a vehicle checked at numbers: m > 0, I_C physical, M_RB and M_RB + M_A positive definite.

At the default parameters during validation and, through ``check.check_run_start``, at the
parameters of each run: m > 0, I_C physical (triangle inequality, 6-DOF), M_RB (3.79) on the
DOF and the symmetric part of M_RB + M_A positive definite. Pure Python: `mechc validate`
stays light.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from ..errors import Diagnostic
from .expressions import ExpressionReader
from .mass_properties import _evaluate, _to_centre_of_mass, inertia_problem, numeric_values, parameter_defaults
from .vehicle_states import VELOCITIES

if TYPE_CHECKING:  # pragma: no cover
    from .vehicle_section import VehicleSection


def refuse_impossible_vehicle_mass(reader: ExpressionReader, section: VehicleSection, definitions) -> None:
    """Validation: ``vehicle_mass_problems`` at the default parameters, each at its field."""
    values = numeric_values(parameter_defaults(reader.source.data), (definitions,))
    for loc, message, hint in vehicle_mass_problems(section, values):
        reader.diagnostics.append(Diagnostic(message, reader.source.span(loc), hint))


def vehicle_mass_problems(section: VehicleSection, values) -> list[tuple[tuple, str, str]]:
    """(loc, message, hint) when m ≤ 0, I_C is impossible (6-DOF), or M_RB or sym(M_RB + M_A) on the DOF is not
    positive definite with the parameter (and definition) ``values``; [] when they hold or cannot be evaluated."""
    number = lambda e: _evaluate(e, values)  # noqa: E731
    loc = ("vehicle",)
    m = number(section.mass)
    r = [number(c) for c in section.centre_of_mass]
    inertia = [[number(e) for e in row] for row in section.inertia]
    if m is None or None in r or any(None in row for row in inertia):
        return []  # depends on something without a value; reported elsewhere
    if not m > 0:
        return [((*loc, "mass"), f"the vehicle's mass must be > 0, got {m:g}", "give the mass in kg")]
    if any(abs(inertia[i][j] - inertia[j][i]) > 1e-12 * (1 + abs(inertia[i][j])) for i in range(3) for j in range(3)):
        return [((*loc, "inertia"), "the inertia matrix must be symmetric", "write I_xy in both (1, 2) and (2, 1), and so on")]
    if section.inertia_about == "reference_point":
        inertia_c, moved = _to_centre_of_mass(inertia, m, r)
        inertia_b = inertia
    else:
        inertia_c, moved = inertia, 0.0
        inertia_b = [[inertia[i][j] - m * (r[i] * r[j] - (sum(c * c for c in r) if i == j else 0.0))
                      for j in range(3)] for i in range(3)]  # fmt: skip
    if section.dof == VELOCITIES:
        problem = inertia_problem(inertia_c, moved)
        if problem is not None:
            return [((*loc, "inertia"), "the vehicle's inertia about its centre of mass " + problem[0], problem[1])]
    axes = [VELOCITIES.index(d) for d in section.dof]
    rigid = _rigid_body_mass(m, r, inertia_b)
    M = [[rigid[i][j] for j in axes] for i in axes]
    if not _positive_definite(M):
        return [((*loc, "inertia"),
                 f"M_RB (eq. 3.79) on the DOF {', '.join(section.dof)} is not positive definite",
                 "each moment about B of a DOF must exceed m times the squared offset of C from that axis: "
                 "check the inertia and `centre_of_mass`")]  # fmt: skip
    if section.added_mass is not None:
        added = [[number(e) for e in row] for row in section.added_mass]
        if any(None in row for row in added):
            return []
        total = [[M[i][j] + (added[i][j] + added[j][i]) / 2 for j in range(len(M))] for i in range(len(M))]
        if not _positive_definite(total):
            return [((*loc, "added_mass", "matrix"), "M_RB + M_A is not positive definite (its symmetric part)",
                     "M_A = -[X_udot ...] has positive diagonal entries for a body in a fluid: check the signs")]
    return []


def _rigid_body_mass(m: float, r: list[float], inertia_b: list[list[float]]) -> list[list[float]]:
    """M_RB (3.79) at numbers."""
    S = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]]
    top = [[m if i == j else 0.0 for j in range(3)] + [-m * S[i][j] for j in range(3)] for i in range(3)]
    bottom = [[m * S[i][j] for j in range(3)] + list(inertia_b[i]) for i in range(3)]
    return top + bottom


def _positive_definite(A: list[list[float]]) -> bool:
    """Cholesky of a small symmetric matrix succeeds with pivots above round-off of its size."""
    n = len(A)
    scale = max((abs(x) for row in A for x in row), default=0.0)
    L = [[0.0] * n for _ in range(n)]
    for j in range(n):
        d = A[j][j] - sum(L[j][k] ** 2 for k in range(j))
        if not d > 1e-12 * scale:
            return False
        L[j][j] = math.sqrt(d)
        for i in range(j + 1, n):
            L[i][j] = (A[i][j] - sum(L[i][k] * L[j][k] for k in range(j))) / L[j][j]
    return True
