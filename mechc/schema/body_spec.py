"""The model format's rigid-body sections: ``bodies``, ``points`` and ``loads`` (pydantic).

Vectors are lists of three expressions and matrices lists of three such lists; their
lengths, the names they refer to and what their expressions may use are checked by
the cross-reference pass (``mechanism.py``), which gives located messages.
"""

from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Discriminator, Field, Tag

from .field_types import Description, Expression, _Spec

_KINEMATIC = "Expressions of parameters, coordinates and `t` (no rates)."


class JointInitialSpec(_Spec):
    """The initial attitude and body angular velocity of a joint with a quaternion attitude."""

    quaternion: list[Expression] | None = Field(
        None, description="Initial unit quaternion [w, x, y, z] of the body in the joint frame (normalised)."
    )
    zyx: list[Expression] | None = Field(None, description="Initial attitude as ZYX Euler angles [phi, theta, psi].")
    angular_velocity: list[Expression] | None = Field(
        None, description="Initial angular velocity relative to the parent, in body axes [wx, wy, wz] (default 0)."
    )


class JointSpec(_Spec):
    """How a body moves relative to its parent, at the joint frame (offset + orientation)."""

    type: Literal["revolute", "prismatic", "fixed", "free", "planar", "spherical"] = Field(
        description="`revolute` (axis, coordinate), `prismatic` (axis, coordinate), `fixed`, `free` "
        "(coordinates [x, y, z] with a quaternion attitude, or [x, y, z, phi, theta, psi], ZYX Euler angles), "
        "`planar` (coordinates [x, y, theta]) or `spherical` (a quaternion attitude about the joint point)."
    )
    attitude: Literal["quaternion", "euler_zyx"] | None = Field(
        None,
        description="How a `free` joint turns: `quaternion` (the default with coordinates [x, y, z]; states "
        "`<body>_qw..qz` and `<body>_wx..wz`) or `euler_zyx` (coordinates [x, y, z, phi, theta, psi]).",
    )
    initial: JointInitialSpec | None = Field(
        None, description="Initial attitude and body angular velocity of a quaternion attitude (default: at rest)."
    )
    axis: list[Expression] | None = Field(
        None,
        description="Joint axis in the joint frame: numbers or expressions of the parameters, e.g. "
        "`[0, sin(tilt), cos(tilt)]` (normalised).",
    )
    coordinate: Expression | None = Field(
        None, description="The joint angle or displacement: a coordinate, or an expression of coordinates and `t`."
    )
    coordinates: list[Expression] | None = Field(None, description="The coordinates of a `free` or `planar` joint.")


class OrientationSpec(_Spec):
    """The constant orientation of the joint frame in the parent frame: axis-angle or ZYX Euler angles."""

    axis: list[Expression] | None = Field(
        None, description="Rotation axis (numbers or expressions of the parameters), with `angle` (eq. 2.56)."
    )
    angle: Expression | None = Field(None, description="Rotation angle about `axis`, in radians.")
    zyx: list[Expression] | None = Field(None, description="ZYX Euler angles [phi, theta, psi] (eq. 2.64).")


class InertiaSpec(_Spec):
    """The inertia matrix in body coordinates, about the centre of mass or the body origin (eq. 3.36)."""

    about: Literal["centre_of_mass", "origin"] = Field(
        description="`centre_of_mass`, or `origin` (the joint; converted with the parallel axis theorem 3.42)."
    )
    matrix: list[list[Expression]] | None = Field(None, description="The full symmetric 3x3 matrix.")
    moments: list[Expression] | None = Field(None, description="[Ixx, Iyy, Izz].")
    products: list[Expression] | None = Field(
        None, description="[Ixy, Ixz, Iyz], the products of inertia (the matrix holds -Ixy, ...); default 0."
    )


class ShapeSpec(_Spec):
    """A solid for drawing, centred at the centre of mass; with `inertia: shape` also its uniform inertia."""

    type: Literal["box", "cylinder", "sphere", "rod", "point"] = Field(description="The kind of solid.")
    size: list[Expression] | None = Field(None, description="Box edge lengths [a, b, c] (parameters only).")
    radius: Expression | None = Field(None, description="Radius of a sphere or cylinder (parameters only).")
    length: Expression | None = Field(None, description="Length of a cylinder or rod (parameters only).")
    axis: Literal["x", "y", "z"] | None = Field(None, description="Axis of a cylinder (default z) or rod (default x).")


InertiaForm = Annotated[
    Union[Annotated[Literal["shape"], Tag("short")], Annotated[InertiaSpec, Tag("mapping")]],
    Discriminator(lambda v: "mapping" if isinstance(v, dict) else "short"),
]


class BodySpec(_Spec):
    """A rigid body: where its joint sits on the parent, how it moves, and its mass properties."""

    parent: str = Field("world", description="`world` or the name of another body.")
    joint: JointSpec = Field(description="The joint that connects the body to its parent.")
    offset: list[Expression] | None = Field(None, description="Joint position in the parent frame. " + _KINEMATIC)
    orientation: OrientationSpec | None = Field(None, description="Joint frame orientation in the parent frame.")
    mass: Expression = Field(description="Mass. " + _KINEMATIC)
    centre_of_mass: list[Expression] | None = Field(None, description="Centre of mass in the body frame (default 0).")
    inertia: InertiaForm | None = Field(None, description="Inertia (default 0: a point mass), or `shape`.")
    shape: ShapeSpec | None = Field(None, description="A solid for the 3D view (and for `inertia: shape`).")
    description: Description = None


class PointSpec(_Spec):
    """A point fixed on a body; position and velocity (and acceleration) are logged."""

    body: str = Field(description="The body the point is fixed on.")
    position: list[Expression] | None = Field(None, description="Position in the body frame (default 0).")
    frame: str = Field("world", description="Express the outputs in `world` or in another body's frame.")
    acceleration: bool = Field(False, description="Also log the acceleration `<point>_ax`, ... (eq. 2.109).")


class LoadSpec(_Spec):
    """A force at a point of a body and/or a torque on it, as expression vectors."""

    body: str = Field(description="The body the load acts on.")
    point: list[Expression] | None = Field(None, description="Point of application in the body frame (default 0).")
    force: list[Expression] | None = Field(None, description="Force [Fx, Fy, Fz]; may use rates and inputs.")
    torque: list[Expression] | None = Field(None, description="Torque [tx, ty, tz]; may use rates and inputs.")
    frame: Literal["world", "body"] = Field("world", description="Basis of `force` and `torque`.")
