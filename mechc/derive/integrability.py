"""Integrability of one Pfaffian constraint (notes eq. 4.7 and the remark after it).

A single row ω = Σ_i G_i dq_i + G_t dt (eq. 4.5) is integrable, i.e. a holonomic
constraint f(q, t) = 0 in disguise, exactly when some integrating factor μ(q, t) makes
μ ω exact. Eq. (4.7) with μ = 1 says ω is closed:

    ∂G_i/∂q_j = ∂G_j/∂q_i,   ∂G_i/∂t = ∂G_t/∂q_i;

with an integrating factor the condition is Frobenius's ω ∧ dω = 0, whose components in
the extended coordinates y = (q, t) are, for every a < b < c,

    ω_a (∂_b ω_c − ∂_c ω_b) + ω_b (∂_c ω_a − ∂_a ω_c) + ω_c (∂_a ω_b − ∂_b ω_a) = 0.

Both are tested here, each row on its own (several rows can be integrable only together;
that is not tested). A component counts as zero when it expands to 0, or when it is
below ``NUMERIC_ZERO`` at ``SAMPLES`` random points (so trigonometric identities that
symengine does not simplify do not hide an integrable constraint).
"""

from __future__ import annotations

import itertools
import random

import symengine as se

from ..errors import Diagnostic

SAMPLES = 4
# Components of ω ∧ dω of order one evaluate to ~1e-16 when they vanish identically.
NUMERIC_ZERO = 1e-11


def integrability_warning(system, constraint, row, g, location) -> Diagnostic | None:
    """A warning when the Pfaffian constraint ``g`` = row·q̇ + G_t passes the integrability test."""
    q, qd, t = system.coordinates, system.rates, system.time
    explicit = se.expand(g - sum((row[i] * qd[i] for i in range(len(q))), se.Integer(0)))
    omega = list(row) + [explicit]
    variables = list(q) + [t]
    exact = all(
        _vanishes(omega[a].diff(variables[b]) - omega[b].diff(variables[a]))
        for a, b in itertools.combinations(range(len(variables)), 2)
    )
    if not exact and not all(_vanishes(component) for component in _frobenius(omega, variables)):
        return None
    how = "it is exact (eq. 4.7)" if exact else "ω ∧ dω = 0: it is exact after an integrating factor"
    return Diagnostic(
        f"the nonholonomic constraint `{constraint.name}` is integrable ({how}): it is holonomic, "
        "and a coordinate could be eliminated (notes Example 11)",
        location(("constraints", constraint.index, "nonholonomic")) if location else None,
        "integrate it to f(t, q) = 0 and write it as `holonomic:`, or eliminate one coordinate",
        severity="warning",
    )


def _frobenius(omega, variables):
    """The components of ω ∧ dω over the triples a < b < c of ``variables``."""
    d = lambda i, j: omega[j].diff(variables[i]) - omega[i].diff(variables[j])  # noqa: E731 - (dω)_ij
    for a, b, c in itertools.combinations(range(len(variables)), 3):
        yield omega[a] * d(b, c) + omega[b] * d(c, a) + omega[c] * d(a, b)


def _vanishes(expression) -> bool:
    expression = se.expand(expression)
    if expression == 0:
        return True
    symbols = sorted(expression.free_symbols, key=str)
    generator = random.Random(4_7)  # eq. 4.7: fixed, so a model gives the same warning every time
    for _ in range(SAMPLES):
        point = {s: se.Float(generator.uniform(0.3, 1.7)) for s in symbols}
        value = complex(expression.xreplace(point).evalf())
        if not abs(value) <= NUMERIC_ZERO:
            return False
    return True
