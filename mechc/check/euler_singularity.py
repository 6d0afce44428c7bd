"""Refuse a free joint that starts at the ZYX Euler-angle singularity θ = ±π/2 (notes eqs. 2.84–2.87).

The body angular velocity of a free joint is ω^b = E_d(Θ) Θ̇ (2.85) with det E_d = cos θ, so
its inverse (2.87) and the mass matrix M = … + E_dᵀ I_C E_d lose rank at θ = ±π/2: φ̇ and ψ̇
turn the body about the same axis (gimbal lock). The run stops where |cos θ| falls to
``EULER_SINGULARITY_COS`` (``kinematics/gimbal_lock.py``); an initial state already below it
would run straight into the singularity, so it is reported in the model file instead of as
a singular mass matrix of "coordinates without inertia".
"""

from __future__ import annotations

import numpy as np

from ..errors import Diagnostic, ModelError
from ..schema.dynamics import mechanism_of

STAGE = "checking the equations (free joints)"


def check_euler_angles(compiled, model, *, parameters=None, state=None) -> None:
    """Raise a located ``ModelError`` when a free joint's |cos θ| ≤ EULER_SINGULARITY_COS at the initial state
    (the model's, or ``state`` with ``parameters``).

    The joint's two stop conditions (``rigid_bodies.euler_singularity_stops``) hold cos θ − ε and cos θ + ε;
    cos θ is read back from the first. A start inside the band would cross neither.
    """
    joints = [b for b in mechanism_of(model.dynamics).bodies if b.joint.kind == "free"]
    if not joints:
        return
    from ..kinematics.gimbal_lock import EULER_SINGULARITY_COS, SINGULARITY_SUFFIX  # numbers: no symengine

    names = tuple(getattr(compiled.module, "EVENT_NAMES", ()))
    free = [b for b in joints if b.name + SINGULARITY_SUFFIX in names]
    if not free:
        return
    values = np.zeros(len(names))
    state = compiled.initial_state if state is None else np.asarray(state, dtype=np.float64)
    parameters = compiled.parameter_defaults if parameters is None else np.asarray(parameters, dtype=np.float64)
    compiled.kernels.events(0.0, state, parameters, values)
    limit = float(EULER_SINGULARITY_COS)
    for body in free:
        cos_theta = values[names.index(body.name + SINGULARITY_SUFFIX)] + limit
        if abs(cos_theta) > limit:
            continue
        pitch = body.joint.coordinates[4].text
        raise ModelError(
            Diagnostic(
                f"the free joint of `{body.name}` starts at the Euler-angle singularity: the pitch `{pitch}` "
                f"has cos = {cos_theta:.3g} (θ = ±π/2, where ω = E_d(Θ) Θ̇ of eq. 2.85 loses rank)",
                model.location(("bodies", body.name, "joint", "coordinates", 4)),
                f"start `{pitch}` away from ±π/2 (|cos| > {limit:g}); for that attitude, turn the joint frame "
                "with `orientation` so that the pitch starts small",
            )
        ).with_stage(STAGE)
