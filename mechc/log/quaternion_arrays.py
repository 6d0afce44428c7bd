"""Unit quaternions of rotation matrices, numerically (numpy only, so that writing a log imports no symengine).

``mechc.kinematics.rotation`` re-exports ``quaternion_from_matrix`` beside the symbolic rotations.
"""

from __future__ import annotations

import numpy as np


def quaternion_from_matrix(R: np.ndarray) -> np.ndarray:
    """Unit quaternions (x, y, z, w) of rotation matrices ``R[..., 3, 3]`` (Shepperd's method).

    The largest of w², x², y², z² (≥ 1/4) is computed first, as s = 4·max(|w|, |x|, |y|, |z|) ≥ 2,
    and the other three components are divided by it. Each branch is evaluated only on the rows
    that chose it: on the others its s may be 0 (a half turn zeroes three of the four).
    """
    R = np.asarray(R, dtype=np.float64)
    flat = R.reshape(-1, 3, 3)
    m00, m11, m22 = flat[:, 0, 0], flat[:, 1, 1], flat[:, 2, 2]
    choice = np.argmax(np.stack([m00 + m11 + m22, m00, m11, m22], axis=-1), axis=-1)
    q = np.empty((flat.shape[0], 4))
    for k in range(4):
        rows = np.flatnonzero(choice == k)
        if rows.size:
            q[rows] = _shepperd_branch(k, flat[rows])
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    return q.reshape(R.shape[:-2] + (4,))


def _shepperd_branch(k: int, R: np.ndarray) -> np.ndarray:
    """(x, y, z, w) of rows whose largest candidate is k (0: trace → w, 1..3: m_kk → x, y, z)."""
    r = lambda i, j: R[:, i, j]  # noqa: E731
    m00, m11, m22 = r(0, 0), r(1, 1), r(2, 2)
    if k == 0:
        s = np.sqrt(1.0 + m00 + m11 + m22) * 2
        w, x, y, z = 0.25 * s, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s
    elif k == 1:
        s = np.sqrt(np.maximum(1.0 + m00 - m11 - m22, 0)) * 2
        w, x, y, z = (r(2, 1) - r(1, 2)) / s, 0.25 * s, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s
    elif k == 2:
        s = np.sqrt(np.maximum(1.0 + m11 - m00 - m22, 0)) * 2
        w, x, y, z = (r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, 0.25 * s, (r(1, 2) + r(2, 1)) / s
    else:
        s = np.sqrt(np.maximum(1.0 + m22 - m00 - m11, 0)) * 2
        w, x, y, z = (r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, 0.25 * s
    return np.stack([x, y, z, w], axis=-1)
