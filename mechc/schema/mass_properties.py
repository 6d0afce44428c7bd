"""Physical checks of the bodies' mass properties at numbers (notes §3.5, eqs. 3.35–3.44).

About the centre of mass C, I_C = ∫ (rᵀr 𝟙 − r rᵀ) dm (3.35) = tr(J) 𝟙 − J with the second
moment J = ∫ r rᵀ dm, which is symmetric positive semi-definite. In the principal axes (3.43)
J = diag(j₁, j₂, j₃) and the principal moments are I₁ = j₂ + j₃, I₂ = j₁ + j₃, I₃ = j₁ + j₂, so

    I₁ ≥ 0, I₂ ≥ 0, I₃ ≥ 0  and  I₁ + I₂ − I₃ = 2 j₃ ≥ 0 (and the other two orderings):

the moments of a rigid body obey the triangle inequality (which implies that they are ≥ 0).
Conversely every symmetric matrix whose eigenvalues obey it is the inertia of some body (point
masses on the principal axes with j_k = (I_i + I_j − I_k)/2). Equality is legitimate: a flat
body (lamina, j₃ = 0) has I₁ + I₂ = I₃, a thin rod along x (j₂ = j₃ = 0) has I₁ = 0, I₂ = I₃, a
point mass has I = 0; so the rule is semi-definite, with a relative tolerance for rounding.
An inertia given about the body origin B is first moved to C with eq. 3.42 solved for I_C:
I_C = I_B + m S²(r_{C/B}) (``kinematics/inertia.py``). A mass is ≥ 0 (0: a massless frame).

The checks run on numbers: at validation with the default parameters, for the bodies whose
mass properties depend on parameters only, and before each run with the run's parameters and
initial state (``check/run_start.py``). Pure Python, so that ``mechc validate`` stays light.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

from ..expr import Expression, evaluate

# Rounding allowance of the inequalities, relative to the size of the numbers involved.
RELATIVE_TOLERANCE = 1e-9
_JACOBI_SWEEPS = 60


@dataclass(frozen=True)
class MassPropertyProblem:
    """A body whose mass or inertia is impossible: where (a loc path), what and the fix."""

    body: str
    loc: tuple
    message: str
    hint: str
    names: frozenset[str]  # the parameters, coordinates and definitions the values came from


def symmetric_eigenvalues(matrix: Sequence[Sequence[float]]) -> tuple[float, float, float]:
    """The eigenvalues (ascending) of a symmetric 3x3 matrix, by cyclic Jacobi rotations.

    Each rotation in the (p, q) plane zeroes the entry (p, q); the off-diagonal sum of squares
    falls quadratically, and the eigenvalues come out to rounding of the matrix's norm.
    """
    a = [[float(matrix[i][j]) for j in range(3)] for i in range(3)]
    for _ in range(_JACOBI_SWEEPS):
        off = a[0][1] ** 2 + a[0][2] ** 2 + a[1][2] ** 2
        if off == 0.0 or off <= 1e-36 * sum(a[i][i] ** 2 for i in range(3)):
            break
        for p, q in ((0, 1), (0, 2), (1, 2)):
            if a[p][q] == 0.0:
                continue
            theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q])
            t = math.copysign(1.0, theta) / (abs(theta) + math.hypot(theta, 1.0))
            c = 1.0 / math.hypot(t, 1.0)
            s = t * c
            for k in range(3):  # A ← A P (columns p, q)
                akp, akq = a[k][p], a[k][q]
                a[k][p], a[k][q] = c * akp - s * akq, s * akp + c * akq
            for k in range(3):  # A ← Pᵀ A (rows p, q)
                apk, aqk = a[p][k], a[q][k]
                a[p][k], a[q][k] = c * apk - s * aqk, s * apk + c * aqk
            a[p][q] = a[q][p] = 0.0
    values = sorted(a[i][i] for i in range(3))
    return values[0], values[1], values[2]


def inertia_problem(inertia_c: Sequence[Sequence[float]], scale: float = 0.0) -> tuple[str, str] | None:
    """Why the numeric inertia about the centre of mass is impossible, as (what, hint), or None.

    ``scale`` is the size of the terms it was computed from (m |r|² when it was moved from the
    origin), so that rounding of their difference is not taken for a violation.
    """
    moments = symmetric_eigenvalues(inertia_c)
    tolerance = RELATIVE_TOLERANCE * max(max(abs(m) for m in moments), scale)
    shown = ", ".join(_number(m) for m in moments)
    if moments[0] < -tolerance:
        hint = "a moment of inertia ∫ (y² + z²) dm is never negative (I = ∫ (rᵀr 𝟙 − r rᵀ) dm, eq. 3.35): check the signs"
        if any(inertia_c[i][j] != 0.0 for i in range(3) for j in range(3) if i != j):
            hint += ("; `products` are [Ixy, Ixz, Iyz] = [∫ xy dm, ...], enter the matrix negated, and are bounded "
                     "by the moments (Ixy² <= Ixx Iyy, ...)")  # fmt: skip
        return f"is not positive semi-definite: its principal moments are {shown}", hint
    low, middle, high = moments
    if low + middle < high - tolerance:
        return (f"breaks the triangle inequality I1 + I2 >= I3 of principal moments: {shown} "
                f"({_number(low)} + {_number(middle)} < {_number(high)})",
                "a rigid body's principal moments obey I1 + I2 >= I3 (I1 + I2 − I3 = 2 ∫ z² dm in the principal "
                "axes; equality for a flat body): no distribution of mass has these moments")  # fmt: skip
    return None


def numeric_values(known: Mapping[str, float], named: Sequence[Mapping[str, Expression]]) -> dict[str, float]:
    """``known`` (parameters, coordinates, ``t``) and every definition or input of ``named`` (in dependency
    order) that evaluates to a finite number from them."""
    values = dict(known)
    for expressions in named:
        for name, expression in expressions.items():
            number = _evaluate(expression, values)
            if number is not None:
                values[name] = number
    return values


def parameter_defaults(data: Mapping) -> dict[str, float]:
    """The numeric default of each parameter of the raw file data (`name: number` or `{value: number}`)."""
    section = data.get("parameters")
    found = {}
    for name, spec in (section.items() if isinstance(section, dict) else ()):
        number = spec.get("value") if isinstance(spec, dict) else spec
        if isinstance(number, (int, float)) and not isinstance(number, bool) and math.isfinite(number):
            found[name] = float(number)
    return found


def refuse_impossible_mass_properties(reader, mechanism, named: Sequence[Mapping[str, Expression]]) -> None:
    """Validation: a located diagnostic for each body impossible at the default parameters."""
    from ..errors import Diagnostic

    values = numeric_values(parameter_defaults(reader.source.data), named)
    for problem in mass_property_problems(mechanism, values):
        span = reader.source.span(reader.source.deepest(problem.loc))
        reader.diagnostics.append(Diagnostic(problem.message, span, problem.hint))


def mass_property_problems(mechanism, values: Mapping[str, float]) -> list[MassPropertyProblem]:
    """The problems of every body whose mass, centre of mass and inertia all evaluate with ``values``."""
    problems = []
    for body in mechanism.bodies:
        problem = _body_problem(body, values)
        if problem is not None:
            problems.append(problem)
    return problems


def _body_problem(body, values: Mapping[str, float]) -> MassPropertyProblem | None:
    loc = ("bodies", body.name)
    expressions = _expressions(body)
    numbers = [_evaluate(e, values) for e in expressions]
    if any(n is None for n in numbers):
        return None  # depends on what is not known here (coordinates, t at validation) or not finite
    names = frozenset().union(*(e.names for e in expressions))
    value: Callable[[Expression], float] = lambda e: _evaluate(e, values)  # type: ignore[assignment,return-value]  # noqa: E731
    mass = value(body.mass)
    if mass < 0:
        return MassPropertyProblem(body.name, loc + ("mass",), f"the mass of `{body.name}` is negative ({_number(mass)})",
                                   "a mass is >= 0 (0 for a massless frame)", names)  # fmt: skip
    if body.inertia is None:
        return None
    centre = [value(c) for c in body.centre_of_mass] if body.centre_of_mass is not None else [0.0, 0.0, 0.0]
    given, field = _given_inertia(body, value)
    about_origin = body.inertia != "shape" and body.inertia[0] == "origin"
    inertia, scale = given, 0.0
    if about_origin:
        inertia, scale = _to_centre_of_mass(given, mass, centre)
    found = inertia_problem(inertia, scale)
    if found is None:
        return None
    what, hint = found
    about = "about its centre of mass"
    if about_origin:
        about += (f" (moved from the body origin by eq. 3.42, I_C = I_origin + m S²(r_C) with m = {_number(mass)} "
                  f"and centre_of_mass [{', '.join(_number(c) for c in centre)}])")  # fmt: skip
        hint = ("about the origin, each moment must exceed its parallel-axis part m (|r_C|² − r_k²) enough to leave "
                "a valid inertia about the centre of mass: check `mass`, `centre_of_mass` and the moments, "
                "or give the inertia `about: centre_of_mass`")  # fmt: skip
    else:
        field = _offending_field(body, given, field)
    return MassPropertyProblem(body.name, loc + field, f"the inertia of `{body.name}` {about} {what}", hint, names)


def _expressions(body) -> list[Expression]:
    found = [body.mass] + list(body.centre_of_mass or ())
    if body.inertia == "shape":
        for key, dimension in body.shape.dimensions.items():
            if key != "axis":
                found += list(dimension) if isinstance(dimension, tuple) else [dimension]
    elif body.inertia is not None:
        _, values, products = body.inertia
        found += [c for row in values for c in row] if isinstance(values[0], tuple) else list(values)
        found += list(products or ())
    return found


def _given_inertia(body, value) -> tuple[list[list[float]], tuple]:
    """The inertia as written (about its `about` point) and the loc of its field below the body."""
    if body.inertia == "shape":
        return _shape_inertia(body.shape, value(body.mass), value), ("inertia",)
    _, values, products = body.inertia
    if isinstance(values[0], tuple):
        rows = [[value(c) for c in row] for row in values]
        upper = [[rows[min(i, j)][max(i, j)] for j in range(3)] for i in range(3)]
        return upper, ("inertia", "matrix")
    (xx, yy, zz) = (value(c) for c in values)
    (xy, xz, yz) = (value(c) for c in products) if products else (0.0, 0.0, 0.0)
    return [[xx, -xy, -xz], [-xy, yy, -yz], [-xz, -yz, zz]], ("inertia", "moments")


def _shape_inertia(shape, mass: float, value) -> list[list[float]]:
    """The diagonal of ``kinematics.inertia.shape_inertia`` at numbers."""
    d = shape.dimensions
    if shape.kind == "box":
        a, b, c = (value(s) for s in d["size"])
        moments = [mass * (b * b + c * c) / 12, mass * (a * a + c * c) / 12, mass * (a * a + b * b) / 12]
    elif shape.kind == "sphere":
        moments = [0.4 * mass * value(d["radius"]) ** 2] * 3
    elif shape.kind in ("cylinder", "rod"):
        r = value(d["radius"]) if shape.kind == "cylinder" else 0.0
        h = value(d["length"])
        moments = [mass * (3 * r * r + h * h) / 12] * 3
        moments["xyz".index(d.get("axis") or ("z" if shape.kind == "cylinder" else "x"))] = mass * r * r / 2
    else:
        moments = [0.0, 0.0, 0.0]
    return [[moments[i] if i == j else 0.0 for j in range(3)] for i in range(3)]


def _to_centre_of_mass(inertia_b, mass: float, r: Sequence[float]) -> tuple[list[list[float]], float]:
    """I_C = I_B + m S²(r) = I_B + m (r rᵀ − rᵀr 𝟙) (eq. 3.42), and the size m rᵀr of the moved part."""
    rr = sum(c * c for c in r)
    moved = [[inertia_b[i][j] + mass * (r[i] * r[j] - (rr if i == j else 0.0)) for j in range(3)] for i in range(3)]
    return moved, abs(mass) * rr


def _offending_field(body, given, field) -> tuple:
    """For `moments` (and `products`): the one negative moment of a diagonal inertia, or `products` when the
    moments alone are a valid inertia; else ``field``."""
    if field != ("inertia", "moments"):
        return field
    diagonal = [[given[i][j] if i == j else 0.0 for j in range(3)] for i in range(3)]
    if any(given[i][j] != 0.0 for i in range(3) for j in range(3) if i != j):
        return ("inertia", "products") if inertia_problem(diagonal) is None else field
    negative = [k for k in range(3) if given[k][k] < 0]
    return field + (negative[0],) if len(negative) == 1 else field


def _evaluate(expression: Expression, values: Mapping[str, float]) -> float | None:
    if not expression.names <= values.keys():
        return None
    try:
        number = float(evaluate(expression, values))
    except (ArithmeticError, ValueError, TypeError, RecursionError):
        return None
    return number if math.isfinite(number) else None


def _number(x: float) -> str:
    return f"{x + 0.0:.6g}"  # + 0.0: no "-0"
