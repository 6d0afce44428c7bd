"""The `shape` and `inertia` of a body read and checked (before any number).

A shape has the dimensions of its type, constant expressions of the parameters. The inertia is
`shape` (computed from the shape), or about the centre of mass or the origin as a symmetric
`matrix` (eq. 3.36) or as `moments` (and `products`). Whether the mass properties are physically
possible is checked at numbers by ``mass_properties.py``.
"""

from __future__ import annotations

import math

from ..expr import Expression, evaluate
from .kinematic_expressions import KinematicReader
from .mechanism import ShapeDecl

_SHAPE_FIELDS = {"box": ("size",), "cylinder": ("radius", "length"), "sphere": ("radius",), "rod": ("length",),
                 "point": ()}  # fmt: skip


def read_shape(r: KinematicReader, loc: tuple, spec):
    """The body's shape, None without one, False when refused (problem appended)."""
    if spec is None:
        return None
    if not isinstance(spec, dict) or spec.get("type") not in _SHAPE_FIELDS:
        return False
    kind = spec["type"]
    dimensions: dict = {"axis": spec.get("axis") or ("z" if kind == "cylinder" else "x")}
    for key in _SHAPE_FIELDS[kind]:
        if spec.get(key) is None:
            r.problem(loc, f"a {kind} shape needs `{key}`", f"e.g. `shape: {{type: {kind}, {key}: ...}}`")
            return False
        value = r.vector(loc + (key,), spec[key], constant=True) if key == "size" else \
            r.expression(loc + (key,), spec[key], constant=True)  # fmt: skip
        if value is None:
            return False
        dimensions[key] = value
    return ShapeDecl(kind, dimensions)


def read_inertia(r: KinematicReader, loc: tuple, spec, shape):
    """The inertia: "shape", (about, 3x3 matrix, None) or (about, moments, products); None without one (a point
    mass), False when refused (problem appended)."""
    if spec is None:
        return None
    if spec == "shape":
        if not isinstance(shape, dict):
            r.problem(loc + ("inertia",), "`inertia: shape` needs a `shape` to compute the inertia from",
                      "add e.g. `shape: {type: rod, length: l}`, or give `inertia: {about: ..., moments: [...]}`")
            return False
        return "shape"
    if not isinstance(spec, dict) or spec.get("about") not in ("centre_of_mass", "origin"):
        return False
    iloc = loc + ("inertia",)
    if (spec.get("matrix") is None) == (spec.get("moments") is None):
        r.problem(iloc, "give the inertia as `matrix` or as `moments` (and `products`), not both or neither",
                  "e.g. `inertia: {about: centre_of_mass, moments: [Ixx, Iyy, Izz]}`")
        return False
    if spec.get("matrix") is not None:
        rows = spec["matrix"]
        if not isinstance(rows, list) or len(rows) != 3:
            r.problem(iloc + ("matrix",), "the inertia `matrix` needs 3 rows of 3", "write `[[Ixx, -Ixy, -Ixz], ...]`")
            return False
        matrix = tuple(r.vector(iloc + ("matrix", k), row) for k, row in enumerate(rows))
        if any(row is None for row in matrix):
            return False
        for i in range(3):
            for j in range(i):
                if not _same_entry(matrix[i][j], matrix[j][i]):
                    r.problem(iloc + ("matrix", i, j), f"the inertia matrix is not symmetric: entry ({i + 1}, {j + 1}) "
                              f"is `{matrix[i][j].text}` but ({j + 1}, {i + 1}) is `{matrix[j][i].text}`",
                              "an inertia matrix is symmetric (eq. 3.36): write the same expression in both")
                    return False
        return (spec["about"], matrix, None)
    moments = r.vector(iloc + ("moments",), spec["moments"])
    products = r.vector(iloc + ("products",), spec.get("products"))
    if moments is None or (spec.get("products") is not None and products is None):
        return False
    return (spec["about"], moments, products)


def _same_entry(a: Expression, b: Expression) -> bool:
    """Symmetric entries: the same expression, or constants of the same value (`0.5` and `1/2`)."""
    if a.root == b.root or a.text.strip() == b.text.strip():
        return True
    if a.names or b.names:
        return False
    try:
        x, y = float(evaluate(a, {})), float(evaluate(b, {}))
    except (ArithmeticError, ValueError):
        return False
    return math.isclose(x, y, rel_tol=1e-12, abs_tol=0.0)
