"""``mechc inspect FILE``: the bodies of a model at its initial state (poses, mass, inertia)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import MechcError
from ._report import fail


def inspect(file: Annotated[Path, typer.Argument(help="The model file.", show_default=False)]) -> None:
    """Print each body's world pose at the initial state, the total mass and centre of mass,
    and the principal moments and axes of each inertia about its centre of mass (notes eq. 3.43)."""
    from ..pipeline import load_model
    from ..schema.dynamics import mechanism_of

    try:
        model = load_model(file)
    except MechcError as error:
        raise fail(error) from None
    if mechanism_of(model.dynamics) is None:
        typer.echo(f"{model.name}: no `bodies` to inspect")
        return
    typer.echo(format_bodies(model))


def format_bodies(model) -> str:
    """The table of ``mechc inspect`` for a validated model with bodies."""
    import numpy as np
    import symengine as se

    from ..kinematics._linear import basic
    from ..schema.dynamics import mechanism_of
    from ..kinematics.inertia import principal_axes
    from ..kinematics.tree import body_frames
    from ..system import build_system
    from ..system.rigid_bodies import mechanism_bodies

    system = build_system(model)
    symbols = {"t": system.time, **dict(zip(system.coordinate_names, system.coordinates)),
               **dict(zip(system.parameter_names, system.parameters))}  # fmt: skip
    bodies, _ = mechanism_bodies(mechanism_of(model.dynamics), symbols)
    frames = body_frames(bodies, system.positions, system.position_rates, system.time)
    at = {s: model.parameters[n].value for s, n in zip(system.parameters, system.parameter_names)}
    if system.attitudes:  # quaternion attitudes: their initial q and ω
        from ..codegen.initial_state import attitude_initial_values

        quaternions, omegas = attitude_initial_values(model, np.array([p.value for p in model.parameters.values()]))
        at.update(zip(system.positions[len(system.coordinates):], quaternions))
        at.update(zip(system.velocities[len(system.rates):], omegas))
    at.update({q: model.coordinates[n].initial for q, n in zip(system.coordinates, system.coordinate_names)})
    at.update({r: model.coordinates[n].rate for r, n in zip(system.rates, system.coordinate_names)})
    at[system.time] = 0.0
    number = lambda e: float(basic(e).xreplace({k: se.Float(v) for k, v in at.items()}))  # noqa: E731
    array = lambda m: np.array([[number(e) for e in row] for row in m]) if isinstance(m[0], tuple) else np.array([number(e) for e in m])  # noqa: E731,E501
    lines = [f"{model.name}: {len(bodies)} bodies at the initial state (t = 0)", ""]
    total_mass, moment = 0.0, np.zeros(3)
    for body in bodies:
        frame = frames[body.name]
        R, r, m = array(frame.rotation), array(frame.origin), number(body.mass)
        centre = r + R @ array(body.centre_of_mass)
        total_mass += m
        moment += m * centre
        moments, axes = principal_axes(array(body.inertia))
        lines += [
            f"{body.name}  (parent {body.parent or 'world'}, {body.joint.kind} joint)",
            f"  origin r      = {np.array2string(r, precision=4)}",
            "  rotation R    = " + np.array2string(R, precision=4, prefix="  rotation R    = "),
            f"  mass          = {m:.6g},  centre of mass (world) = {np.array2string(centre, precision=4)}",
            f"  principal moments about the centre of mass = {np.array2string(moments, precision=6)}",
            "  principal axes (columns, body frame) = " + np.array2string(axes, precision=4, prefix=" " * 40),
            "",
        ]
    centre = moment / total_mass if total_mass else np.zeros(3)
    lines.append(f"total mass = {total_mass:.6g},  centre of mass = {np.array2string(centre, precision=4)}")
    return "\n".join(lines)
