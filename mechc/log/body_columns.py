"""Body poses and angular velocities as table columns, per body ``b`` and stored row.

    b.x b.y b.z            origin of the body frame (its joint) in the world        (``body_poses`` kernel)
    b.qw b.qx b.qy b.qz    unit quaternion of its world rotation R (Shepperd), the sign kept continuous in time
    b.phi b.theta b.psi    ZYX Euler angles of R = R_z(ψ) R_y(θ) R_x(φ) (notes eqs. 2.61–2.64): φ = atan2(R₂₁, R₂₂),
                           θ = −asin R₂₀, ψ = atan2(R₁₀, R₀₀)
    b.wx b.wy b.wz         angular velocity in world coordinates, by the recursion down the tree (notes §2.14):
                           ω_b = ω_parent + R_b ω_joint, with ω_joint = n θ̇ (revolute, axis n), e_z θ̇ (planar),
                           E_d(Θ) Θ̇ (free, eq. 2.85), the states ω of a quaternion attitude (spherical,
                           quaternion free), 0 (prismatic, fixed)
    b.body_wx b.body_wy b.body_wz   the same angular velocity in the body's own axes, R_bᵀ ω_b (what a gyro reads)

The joint rates θ̇ are the rates ``q_dot`` of the run (a prescribed joint coordinate e(t, q) gets
ė = ∂e/∂t + Σ ∂e/∂q_i q̇_i, differentiated with symengine). A run without the rates among its columns
(a Hamiltonian formulation, where the state holds momenta) gets no angular-velocity columns.

The dot cannot occur in a declared name, so these columns never clash with the run's own (a point
``tool`` logs ``tool_x``; a coordinate may be called ``cart_x``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from ..expr.tree import Name
from .quaternion_arrays import quaternion_from_matrix
from ..schema.dynamics import mechanism_of
from .rerun_bodies import body_poses

POSE_SUFFIXES = ("x", "y", "z", "qw", "qx", "qy", "qz", "phi", "theta", "psi")
RATE_SUFFIXES = ("wx", "wy", "wz", "body_wx", "body_wy", "body_wz")
DEFAULT_BODY_LIMIT = 6  # up to this many bodies the tables get their columns unless asked not to


def body_column_names(body: str, *, rates: bool = True) -> tuple[str, ...]:
    """The columns of one body, in table order."""
    return tuple(f"{body}.{s}" for s in POSE_SUFFIXES + (RATE_SUFFIXES if rates else ()))


def body_columns(compiled: Any, run: Any) -> dict[str, np.ndarray]:
    """Column name -> values for every body of ``compiled`` (empty for a model without bodies)."""
    names = tuple(getattr(compiled.module, "BODY_NAMES", ()))
    mechanism = mechanism_of(compiled.model.dynamics)
    if not names or mechanism is None or len(run.times) == 0:
        return {}
    poses = body_poses(compiled, run)
    rotations = poses[:, :, 3:].reshape(len(run.times), len(names), 3, 3)
    omegas = angular_velocities(compiled, run, rotations)
    columns: dict[str, np.ndarray] = {}
    for b, name in enumerate(names):
        R = rotations[:, b]
        q = continuous_quaternions(quaternion_from_matrix(R))  # (x, y, z, w)
        euler = zyx_angles(R)
        values = [poses[:, b, 0], poses[:, b, 1], poses[:, b, 2], q[:, 3], q[:, 0], q[:, 1], q[:, 2], *euler]
        if omegas is not None:
            body_axes = np.einsum("kji,kj->ki", R, omegas[:, b])  # Rᵀ ω
            values += [omegas[:, b, 0], omegas[:, b, 1], omegas[:, b, 2], *body_axes.T]
        columns.update(zip(body_column_names(name, rates=omegas is not None), values))
    return columns


def zyx_angles(R: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(φ, θ, ψ) with R = R_z(ψ) R_y(θ) R_x(φ), θ in [−π/2, π/2] (eq. 2.64 read backwards)."""
    phi = np.arctan2(R[:, 2, 1], R[:, 2, 2])
    theta = -np.arcsin(np.clip(R[:, 2, 0], -1.0, 1.0))
    psi = np.arctan2(R[:, 1, 0], R[:, 0, 0])
    return phi, theta, psi


def continuous_quaternions(q: np.ndarray) -> np.ndarray:
    """q and −q are one rotation: start with w ≥ 0, then flip every row that points away from the one before."""
    if len(q) == 0:
        return q
    flips = np.sign(np.einsum("ij,ij->i", q[1:], q[:-1]))
    flips[flips == 0] = 1.0
    signs = np.concatenate([[1.0 if q[0, 3] >= 0 else -1.0], flips])
    return q * np.cumprod(signs)[:, None]


def angular_velocities(compiled: Any, run: Any, rotations: np.ndarray) -> np.ndarray | None:
    """(rows, bodies, 3) world angular velocities by the recursion of the module docstring, or None without rates."""
    mechanism = mechanism_of(compiled.model.dynamics)
    names = tuple(compiled.module.BODY_NAMES)
    signals = _JointSignals(compiled, run)
    if not signals.has_rates:
        return None
    omega = np.zeros((len(run.times), len(names), 3))
    index = {name: b for b, name in enumerate(names)}
    for body in mechanism.bodies:  # parents before children
        b = index[body.name]
        if body.parent is not None:
            omega[:, b] = omega[:, index[body.parent]]
        joint = body.joint
        if joint.attitude == "quaternion":
            local = np.column_stack([run.column(n) for n in joint.state_names(body.name)[4:]])
        elif joint.kind == "revolute":
            (rate,) = (signals.rate(e) for e in joint.coordinates)
            local = np.outer(rate, np.asarray(joint.axis, dtype=np.float64) / np.linalg.norm(joint.axis))
        elif joint.kind == "planar":
            rate = signals.rate(joint.coordinates[2])
            local = np.stack([np.zeros_like(rate), np.zeros_like(rate), rate], axis=1)
        elif joint.kind == "free":
            phi, theta, _ = (signals.value(e) for e in joint.coordinates[3:])
            dphi, dtheta, dpsi = (signals.rate(e) for e in joint.coordinates[3:])
            local = np.stack([dphi - dpsi * np.sin(theta),
                              dtheta * np.cos(phi) + dpsi * np.sin(phi) * np.cos(theta),
                              -dtheta * np.sin(phi) + dpsi * np.cos(phi) * np.cos(theta)], axis=1)  # fmt: skip
        else:
            continue
        omega[:, b] += np.einsum("kij,kj->ki", rotations[:, b], local)
    return omega


class _JointSignals:
    """Values and time derivatives of joint coordinate expressions along the run."""

    def __init__(self, compiled: Any, run: Any):
        self.compiled, self.run = compiled, run
        self.coordinates = tuple(compiled.coordinate_names)
        self.rate_columns = {q: f"{q}_dot" for q in self.coordinates if f"{q}_dot" in run.names}
        self.has_rates = len(self.rate_columns) == len(self.coordinates)

    def value(self, expression) -> np.ndarray:
        if isinstance(expression.root, Name) and expression.root.id in self.coordinates:
            return self.run.column(expression.root.id)
        return self._prescribed(expression)[0]

    def rate(self, expression) -> np.ndarray:
        if isinstance(expression.root, Name) and expression.root.id in self.coordinates:
            return self.run.column(self.rate_columns[expression.root.id])
        return self._prescribed(expression)[1]

    def _prescribed(self, expression) -> tuple[np.ndarray, np.ndarray]:
        """e(t, q, p) and ė = ∂e/∂t + Σ ∂e/∂q_i q̇_i at every row (symengine, only for prescribed joints)."""
        import symengine as se

        from ..expr.symbolic import to_symengine

        model = self.compiled.model
        t = se.Symbol("t")
        q = [se.Symbol(f"q{k}") for k in range(len(self.coordinates))]
        qd = [se.Symbol(f"qd{k}") for k in range(len(self.coordinates))]
        p = [se.Symbol(f"p{k}") for k in range(len(self.compiled.parameter_names))]
        symbols: dict[str, Any] = {"t": t, **dict(zip(self.coordinates, q)), **dict(zip(self.compiled.parameter_names, p))}
        for name, definition in getattr(model, "definitions", {}).items():
            if definition.names <= set(symbols):
                symbols[name] = to_symengine(definition, symbols)
        e = to_symengine(expression, symbols)
        rate = e.diff(t) + sum((e.diff(qk) * qdk for qk, qdk in zip(q, qd)), se.Integer(0))
        function = se.Lambdify([t, *q, *qd, *p], [e, rate], backend="lambda")
        values = _parameters(self.compiled, self.run.parameters)
        rows = np.column_stack([self.run.times] + [self.run.column(c) for c in self.coordinates]
                               + [self.run.column(self.rate_columns[c]) for c in self.coordinates]
                               + [np.full(len(self.run.times), v) for v in values])  # fmt: skip
        out = np.asarray(function(rows), dtype=np.float64).reshape(len(rows), 2)
        return out[:, 0], out[:, 1]


def _parameters(compiled: Any, values: Mapping[str, float]) -> list[float]:
    return [float(values[name]) for name in compiled.parameter_names]
