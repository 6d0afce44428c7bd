"""Euler-angle rates and angular velocity (notes eqs. 2.84–2.87), ZYX angles Θ = (φ, θ, ψ).

ω^a = E_a(Θ) Θ̇ (2.84) in the reference basis, ω^b = E_d(Θ) Θ̇ (2.85) in the body basis;
det E_a = det E_d = cos θ, so the inverses (2.86)–(2.87) do not exist at θ = ±π/2.
(The first row of (2.86) in the notes reads sφ/cθ; the inverse of (2.84) has sψ/cθ.)
"""

from __future__ import annotations

import symengine as se

from ._linear import Matrix


def reference_rate_matrix(phi, theta, psi) -> Matrix:
    """E_a(Θ): ω^a = E_a Θ̇ (eq. 2.84)."""
    cps, sps, cth, sth = se.cos(psi), se.sin(psi), se.cos(theta), se.sin(theta)
    zero, one = se.Integer(0), se.Integer(1)
    return ((cps * cth, -sps, zero), (sps * cth, cps, zero), (-sth, zero, one))


def body_rate_matrix(phi, theta, psi) -> Matrix:
    """E_d(Θ): ω^b = E_d Θ̇ (eq. 2.85)."""
    cph, sph, cth, sth = se.cos(phi), se.sin(phi), se.cos(theta), se.sin(theta)
    zero, one = se.Integer(0), se.Integer(1)
    return ((one, zero, -sth), (zero, cph, sph * cth), (zero, -sph, cph * cth))


def reference_rate_inverse(phi, theta, psi) -> Matrix:
    """E_a⁻¹(Θ): Θ̇ = E_a⁻¹ ω^a (eq. 2.86), singular at θ = ±π/2."""
    cps, sps, cth, tth = se.cos(psi), se.sin(psi), se.cos(theta), se.tan(theta)
    zero, one = se.Integer(0), se.Integer(1)
    return ((cps / cth, sps / cth, zero), (-sps, cps, zero), (cps * tth, sps * tth, one))


def body_rate_inverse(phi, theta, psi) -> Matrix:
    """E_d⁻¹(Θ): Θ̇ = E_d⁻¹ ω^b (eq. 2.87), singular at θ = ±π/2."""
    cph, sph, cth, tth = se.cos(phi), se.sin(phi), se.cos(theta), se.tan(theta)
    zero, one = se.Integer(0), se.Integer(1)
    return ((one, sph * tth, cph * tth), (zero, cph, -sph), (zero, sph / cth, cph / cth))
