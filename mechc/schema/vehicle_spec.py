"""The `vehicle:` section as pydantic models: a Newton–Euler vehicle in body-fixed velocities (notes §3.7–3.8).

Structure and types only; names, the DOF set, shapes and the physics checks are in
``schema/vehicle_section.py``.
"""

from __future__ import annotations

from typing import Literal, Union

from pydantic import Field

from .field_types import Description, Expression, InitialValue, Matrix, _Spec

VELOCITY = Literal["u", "v", "w", "p", "q", "r"]
AXIS = Literal["X", "Y", "Z", "K", "M", "N"]
Vector3 = list[Expression]


class AddedMassSpec(_Spec):
    """Added mass M_A (3.85): the fluid's kinetic energy ½ νᵀ M_A ν, and its Coriolis matrix C_A(ν)."""

    matrix: Matrix = Field(
        description="M_A, n x n over the vehicle's DOF in the order of `dof` (positive entries: M_A = -[X_udot ...])."
    )
    coriolis: bool = Field(
        True,
        description="Add C_A(nu) nu derived from the symmetric part of M_A (default true); false when the "
        "hydrodynamic coefficients already hold these terms (e.g. X_vr of a manoeuvring model).",
    )


class DampingSpec(_Spec):
    """D(ν) ν (3.86–3.87): linear D_L ν, quadratic D_Q (|ν| ∘ ν), and a general matrix D(η, ν)."""

    linear: Matrix | None = Field(None, description="D_L, n x n: the force -D_L nu.")
    quadratic: Matrix | None = Field(None, description="D_Q, n x n: the force -sum_j D_Q[i][j] |nu_j| nu_j.")
    matrix: Matrix | None = Field(None, description="A general D(eta, nu), n x n: the force -D(nu) nu.")


class RestoringSpec(_Spec):
    """g(η): weight m g at the centre of mass and buoyancy B at the centre of buoyancy, both along NED down."""

    gravity: Expression | None = Field(None, description="Gravitational acceleration g (m/s^2): weight W = m g.")
    buoyancy: Expression | None = Field(None, description="Buoyancy force B (N), acting upwards.")
    centre_of_buoyancy: Vector3 | None = Field(None, description="r_B/B in body axes [x, y, z] (default [0, 0, 0]).")
    metacentric_height: Expression | None = Field(
        None,
        description="Transverse metacentric height GM_T (m): instead of buoyancy, the small-angle restoring moments "
        "K = -m g GM_T phi, M = -m g GM_L theta of a floating vessel (W = B), V = m g (GM_T phi^2 + GM_L theta^2)/2.",
    )
    longitudinal_metacentric_height: Expression | None = Field(
        None, description="Longitudinal metacentric height GM_L (m), with `metacentric_height` (default 0)."
    )


class PointForceSpec(_Spec):
    """A force in body axes applied at a body-fixed point: τ gets [F; r × F]."""

    position: Vector3 = Field(description="Point of application in body axes relative to B, [x, y, z].")
    force: Vector3 = Field(description="The force in body axes [Fx, Fy, Fz]; expressions of the state and `t`.")
    description: Description = None


class ActuatorSpec(_Spec):
    """An actuator with its own state δ (rudder, thruster, control surface): first-order lag, saturation, rate limit.

    δ̇ = clip((clip(command, limits) − δ) / time_constant, −rate_limit, rate_limit).
    """

    command: Expression = Field(description="The commanded value; an expression of the state, inputs and `t`.")
    time_constant: Expression = Field(description="Time constant T > 0 (s) of the first-order lag.")
    limits: list[Expression] | None = Field(
        None, description="[lowest, highest] value the command is clipped to (two entries; default: none)."
    )
    rate_limit: Expression | None = Field(None, description="Largest |rate| of the actuator, > 0 (default: none).")
    initial: InitialValue = Field(0.0, description="Initial value of the actuator state (default 0).")
    description: Description = None


class FlowSpec(_Spec):
    """The fluid the vehicle moves in (air or water), moving at a constant NED velocity (wind, current)."""

    density: Expression = Field(description="Fluid density rho (kg/m^3), for the dynamic pressure `qbar`.")
    velocity: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="Fluid velocity in NED [north, east, down] (m/s); constant in space and time.",
    )


class VehicleSpec(_Spec):
    """A vehicle: η̇ = J(η) ν (2.117), (M_RB + M_A) ν̇ = τ − C(ν) ν − D(ν) ν − g(η) (3.78, 3.84).

    States: NED position `x, y, z` and attitude (quaternion `qw, qx, qy, qz`, or `phi, theta, psi`),
    and the body-fixed velocities `u, v, w, p, q, r`.
    """

    dof: list[VELOCITY] = Field(
        default_factory=lambda: ["u", "v", "w", "p", "q", "r"],
        description="Degrees of freedom by velocity: all six (default), [u, v, p, r] (surge-sway-roll-yaw, "
        "Example 8) or [u, v, r] (horizontal).",
    )
    attitude: Literal["quaternion", "euler"] = Field(
        "quaternion",
        description="6-DOF attitude state: a unit quaternion (default; no singularity) or ZYX Euler angles "
        "(the run stops near theta = +-90 deg). Fewer DOF always use their angles.",
    )
    mass: Expression = Field(description="Mass m (kg), > 0.")
    centre_of_mass: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0], description="r_C/B in body axes [x_C, y_C, z_C] (default 0)."
    )
    inertia: Union[Vector3, Matrix] = Field(
        description="Inertia: principal moments [Ixx, Iyy, Izz] or a symmetric 3 x 3 matrix, about `inertia_about`."
    )
    inertia_about: Literal["reference_point", "centre_of_mass"] = Field(
        "reference_point", description="The point the inertia is given about: B (default) or C (moved by eq. 3.42)."
    )
    initial: dict[str, InitialValue] = Field(
        default_factory=dict,
        description="Initial values by state name: x, y, z (NED, m), phi, theta, psi (ZYX Euler angles, rad, "
        "also for a quaternion attitude) and u, v, w, p, q, r (body axes). Default 0.",
    )
    added_mass: AddedMassSpec | None = Field(None, description="Added mass M_A and C_A (3.84-3.85).")
    damping: DampingSpec | None = Field(None, description="Hydrodynamic damping D(nu) nu (3.86-3.87).")
    restoring: RestoringSpec | None = Field(None, description="Gravity and buoyancy g(eta), with potential energy V.")
    forces: dict[AXIS, Expression] = Field(
        default_factory=dict,
        description="tau in body axes by axis: X, Y, Z (forces, N) and K, M, N (moments about B, N m).",
    )
    point_forces: dict[str, PointForceSpec] = Field(
        default_factory=dict, description="Named body-frame forces at points (thrusters), summed into tau."
    )
    actuators: dict[str, ActuatorSpec] = Field(
        default_factory=dict,
        description="Actuators as states of their own: name -> {command, time_constant, limits, rate_limit, "
        "initial}; the name is the actuator's value in expressions.",
    )
    flow: FlowSpec | None = Field(
        None,
        description="Air or water moving at a constant NED velocity: gives the names u_r, v_r, w_r (nu_r = nu - "
        "nu_c), V_T, alpha, beta, qbar; the damping blocks act on nu_r.",
    )
