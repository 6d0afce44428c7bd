"""The `constraints:` entries and their Baumgarte gains (notes eqs. 4.2, 4.4, 4.87).

A holonomic constraint f(t, q) = 0 or a Pfaffian G(q, t) q_dot + G_t = 0, each stabilised by
g_ddot + 2 alpha g_dot + beta^2 g = 0 (beta for holonomic constraints only).
"""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from .field_types import NAMES_IN_EXPRESSIONS, Description, Expression, _Spec


class BaumgarteSpec(_Spec):
    """Baumgarte stabilisation gains of the acceleration-level constraint equation, in 1/s."""

    alpha: Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)] = Field(
        10.0, description="Damping gain alpha >= 0 (1/s): g_ddot + 2 alpha g_dot + beta^2 g = 0; default 10."
    )
    beta: Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0)] = Field(
        10.0, description="Stiffness gain beta >= 0 (1/s), holonomic constraints only; default 10."
    )


class ConstraintSpec(_Spec):
    """A named constraint: `holonomic: f(t, q)` (= 0) or `nonholonomic: G(q, t) q_dot + G_t` (= 0)."""

    name: str = Field(description="Name of the constraint; its force (multiplier) is logged under this name.")
    holonomic: Expression | None = Field(
        None, description="f(t, q) = 0 (notes eq. 4.2); no rates. " + NAMES_IN_EXPRESSIONS
    )
    nonholonomic: Expression | None = Field(
        None,
        description="Pfaffian constraint G(q, t) q_dot + G_t(q, t) = 0 (notes eq. 4.4), affine in the rates. "
        + NAMES_IN_EXPRESSIONS,
    )
    baumgarte: BaumgarteSpec | None = Field(None, description="Stabilisation gains (default `simulate.baumgarte`).")
    description: Description = None
