"""Small SO(3) helpers on plain floats (they run every control step, so no numpy dispatch).

The customary schemes' orientation error is the rotation vector (axis × angle) of
R_ref R^T, in the base frame: r = log(R_ref R^T)^∨, |r| ∈ [0, π]. It is the angular part of
X_ref ⊖ X that J⁻¹ maps to joints (J's rows are [v; ω] in the base frame), and it equals the
angular velocity that rotates R into R_ref in unit time.
"""

from __future__ import annotations

import math

import numpy as np

from controllers.types import FloatArray

#: Below this angle [rad] the rotation vector is taken from the skew part alone.
SMALL_ANGLE = 1e-7


def rotation_error(R_ref: FloatArray, R: FloatArray) -> tuple[float, float, float]:
    """Rotation vector of R_ref R^T in the base frame [rad].

    Args:
        R_ref: Desired orientation, shape (3, 3).
        R: Actual orientation, shape (3, 3).

    Returns:
        (r_x, r_y, r_z): axis × angle with angle ∈ [0, π].
    """
    a = R_ref.tolist()
    b = R.tolist()
    # E = A Bᵀ, element (i, j) = Σ_k a[i][k] b[j][k]
    e = [
        [a[i][0] * b[j][0] + a[i][1] * b[j][1] + a[i][2] * b[j][2] for j in range(3)]
        for i in range(3)
    ]
    return so3_log(e)


def pose_rotation_error(a: list[float], b: list[float]) -> tuple[float, float, float]:
    """Rotation vector of R_a R_bᵀ [rad] for two poses given as 16 floats (row-major 4×4).

    The same as :func:`rotation_error` on the poses' rotation blocks, without any array.
    """
    a0, a1, a2, _, a4, a5, a6, _, a8, a9, a10 = a[:11]
    b0, b1, b2, _, b4, b5, b6, _, b8, b9, b10 = b[:11]
    # E = A Bᵀ, element (i, j) = Σ_k A[i][k] B[j][k]
    e = [
        [a0 * b0 + a1 * b1 + a2 * b2, a0 * b4 + a1 * b5 + a2 * b6, a0 * b8 + a1 * b9 + a2 * b10],
        [a4 * b0 + a5 * b1 + a6 * b2, a4 * b4 + a5 * b5 + a6 * b6, a4 * b8 + a5 * b9 + a6 * b10],
        [a8 * b0 + a9 * b1 + a10 * b2, a8 * b4 + a9 * b5 + a10 * b6, a8 * b8 + a9 * b9 + a10 * b10],
    ]
    return so3_log(e)


def so3_log(e: list[list[float]]) -> tuple[float, float, float]:
    """Rotation vector of a rotation matrix given as nested lists [rad].

    Args:
        e: Rotation matrix as a 3×3 nested list.

    Returns:
        (r_x, r_y, r_z) with |r| ∈ [0, π].
    """
    cos_t = 0.5 * (e[0][0] + e[1][1] + e[2][2] - 1.0)
    cos_t = 1.0 if cos_t > 1.0 else (-1.0 if cos_t < -1.0 else cos_t)
    wx = e[2][1] - e[1][2]
    wy = e[0][2] - e[2][0]
    wz = e[1][0] - e[0][1]
    theta = math.acos(cos_t)
    if theta < SMALL_ANGLE:
        return 0.5 * wx, 0.5 * wy, 0.5 * wz
    if math.pi - theta > 1e-4:
        k = theta / (2.0 * math.sin(theta))
        return k * wx, k * wy, k * wz
    # Near π: the axis comes from the symmetric part, R + I ≈ 2 n nᵀ; sign from the skew part.
    xx = max(0.0, 0.5 * (e[0][0] + 1.0))
    yy = max(0.0, 0.5 * (e[1][1] + 1.0))
    zz = max(0.0, 0.5 * (e[2][2] + 1.0))
    nx, ny, nz = math.sqrt(xx), math.sqrt(yy), math.sqrt(zz)
    if nx >= ny and nx >= nz:
        ny = math.copysign(ny, e[0][1] + e[1][0])
        nz = math.copysign(nz, e[0][2] + e[2][0])
        if wx < 0:
            nx, ny, nz = -nx, -ny, -nz
    elif ny >= nz:
        nx = math.copysign(nx, e[0][1] + e[1][0])
        nz = math.copysign(nz, e[1][2] + e[2][1])
        if wy < 0:
            nx, ny, nz = -nx, -ny, -nz
    else:
        nx = math.copysign(nx, e[0][2] + e[2][0])
        ny = math.copysign(ny, e[1][2] + e[2][1])
        if wz < 0:
            nx, ny, nz = -nx, -ny, -nz
    norm = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
    return theta * nx / norm, theta * ny / norm, theta * nz / norm


def so3_exp(r: FloatArray) -> FloatArray:
    """Rotation matrix of a rotation vector (Rodrigues), shape (3, 3).

    Args:
        r: Rotation vector, shape (3,) [rad].

    Returns:
        exp([r]×), shape (3, 3).
    """
    theta = float(np.linalg.norm(r))
    if theta < SMALL_ANGLE:
        K = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
        small: FloatArray = np.eye(3) + K
        return small
    n = r / theta
    K = np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])
    R: FloatArray = np.eye(3) + math.sin(theta) * K + (1.0 - math.cos(theta)) * (K @ K)
    return R


__all__ = ["SMALL_ANGLE", "pose_rotation_error", "rotation_error", "so3_exp", "so3_log"]
