"""The pose of a ``vehicle:`` in its NED world, per stored row, from the states η (notes §2.17, eqs. 2.61–2.64).

Position (x, y, z) north, east, down (a state missing from the DOF set, z of a 4-DOF vessel, is 0).
Attitude: R_b^n of the unit quaternion (qw, qx, qy, qz) of a 6-DOF vehicle (eq. 2.68),

    R = [[1 − 2(y² + z²), 2(xy − wz), 2(xz + wy)], [2(xy + wz), 1 − 2(x² + z²), 2(yz − wx)],
         [2(xz − wy), 2(yz + wx), 1 − 2(x² + y²)]]   (q normalised first),

or of the ZYX angles R = R_z(ψ) R_y(θ) R_x(φ) (eq. 2.64), the angles a DOF set lacks being 0.
Plain numpy, after the run.
"""

from __future__ import annotations

from typing import Any

import numpy as np

VEHICLE_BODY = "vehicle"  # the name of the tracked body of a vehicle: `vehicle.latitude` …


def vehicle_section(compiled: Any):
    """The ``VehicleSection`` of a compiled model, or None when it is not a vehicle."""
    dynamics = getattr(getattr(compiled, "model", None), "dynamics", None)
    return dynamics.section if getattr(dynamics, "kind", None) == "vehicle" else None


def vehicle_poses(compiled: Any, run: Any) -> np.ndarray | None:
    """(rows, 12): the vehicle's NED position and R_b^n (row-major) per row; None without a vehicle."""
    section = vehicle_section(compiled)
    if section is None:
        return None
    rows = len(run.times)
    names = set(section.positions)

    def state(name: str) -> np.ndarray:
        return np.asarray(run.column(name), dtype=np.float64) if name in names else np.zeros(rows)

    poses = np.empty((rows, 12))
    poses[:, 0], poses[:, 1], poses[:, 2] = state("x"), state("y"), state("z")
    if "qw" in names:
        poses[:, 3:] = quaternion_matrices(*(state(k) for k in ("qw", "qx", "qy", "qz"))).reshape(rows, 9)
    else:
        poses[:, 3:] = zyx_matrices(state("phi"), state("theta"), state("psi")).reshape(rows, 9)
    return poses


def quaternion_matrices(w, x, y, z) -> np.ndarray:
    """(rows, 3, 3) R(q) of eq. 2.68 for each (normalised) quaternion."""
    n = np.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)  # fmt: skip


def zyx_matrices(phi, theta, psi) -> np.ndarray:
    """(rows, 3, 3) R_z(ψ) R_y(θ) R_x(φ) (eq. 2.64)."""
    cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    return np.stack([
        np.stack([cp * ct, -sp * cf + cp * st * sf, sp * sf + cp * cf * st], -1),
        np.stack([sp * ct, cp * cf + sf * st * sp, -cp * sf + st * sp * cf], -1),
        np.stack([-st, ct * sf, ct * cf], -1),
    ], -2)  # fmt: skip
