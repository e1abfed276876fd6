"""The nearest-branch closed-form IK, compiled: the common path of ``solve_near``.

The same arithmetic as :meth:`controllers.robot.ik_near.NearestIK.solve_near`, on floats in
nopython mode (≈ 0.2 µs instead of ≈ 3 µs), for the poses that take its fast path: a regular
shoulder and elbow (the wrist centre strictly inside the reach, off the shoulder axis) and a
regular wrist. Anything else returns :data:`GENERAL` and the caller takes the Python solver's
general path, which handles the boundary and singular cases (and raises for unreachable
poses); so the compiled code never has to be right about the rare cases, only to recognise
them exactly as the Python solver does.

Constants ``c`` are :attr:`controllers.robot.ik.PumaIK._consts` as a float64 array:
(t, σ, D, d1, a2, ρ, cos β, sin β, k0, 1/(2 a2 ρ)).
"""

from __future__ import annotations

import math

from controllers.kernels.jit import njit
from controllers.robot.ik import WRIST_SINGULAR_EPS
from controllers.robot.ik_near import MAX_NEAR
from controllers.types import FloatArray

#: Status: solved; ``out`` holds the nearest solution.
SOLVED = 0
#: Status: the pose needs the general (Python) path; ``out`` is untouched.
GENERAL = 1

_PI = math.pi
_TWO_PI = 2.0 * math.pi
# the Python solver's own thresholds, by name in the compiled code (numba freezes module-level
# floats into the machine code)
_WRIST_EPS = WRIST_SINGULAR_EPS
_MAX_NEAR = MAX_NEAR


@njit
def _wrap(x: float) -> float:
    """Wrap x to [−π, π) as Python's ``(x + π) % 2π − π`` (floor modulo)."""
    return (x + _PI) % _TWO_PI - _PI


@njit
def ik_near(
    c: FloatArray,
    R: FloatArray,
    px: float,
    py: float,
    pz: float,
    near: FloatArray,
    out: FloatArray,
) -> int:
    """Nearest IK solution of the pose (R, p), expressed as near + Δ (Δ wrapped to [−π, π)).

    Args:
        c: The solver constants, shape (10,) (see the module docstring).
        R: Rotation of the pose, (3, 3) (any float64 layout).
        px: Position x of the pose [m].
        py: Position y [m].
        pz: Position z [m].
        near: Joint vector the solution is nearest to, shape (6,) [rad]; a non-finite
            element or one beyond ±MAX_NEAR, like a non-finite position, gives GENERAL.
        out: Where the solution is written, shape (6,) [rad].

    Returns:
        :data:`SOLVED`, or :data:`GENERAL` when the Python solver's general path is needed.
    """
    r00, r01, r02 = R[0, 0], R[0, 1], R[0, 2]
    r10, r11, r12 = R[1, 0], R[1, 1], R[1, 2]
    r20, r21, r22 = R[2, 0], R[2, 1], R[2, 2]
    n0, n1, n2, n3, n4, n5 = near[0], near[1], near[2], near[3], near[4], near[5]
    t, sg, D, d1, a2, rho = c[0], c[1], c[2], c[3], c[4], c[5]
    cb, sb, k0, inv = c[6], c[7], c[8], c[9]
    for i in range(6):
        if not -_MAX_NEAR <= near[i] <= _MAX_NEAR:
            return GENERAL  # not finite or corrupt: the Python path raises InputError
        out[i] = near[i]  # as the Python solver's best_q = near (no branch better than inf)
    if not (px - px == 0.0 and py - py == 0.0 and pz - pz == 0.0):
        return GENERAL
    wx = px - t * r02
    wy = py - t * r12
    wz = pz - t * r22 - d1
    rr = wx * wx + wy * wy
    h2 = rr - D * D
    L2 = h2 + wz * wz
    cg = (L2 - k0) * inv
    if h2 <= 0.0 or not -1.0 < cg < 1.0 or L2 <= 0.0:
        return GENERAL
    h = math.sqrt(h2)
    sgm = math.sqrt(1.0 - cg * cg)
    sD = sg * D
    hx, hy, dx, dy = h * wx, h * wy, sD * wx, sD * wy
    eR = _wrap(math.atan2(hy + dx, hx - dy) - n0)
    eL = _wrap(math.atan2(dx - hy, -hx - dy) - n0)
    a, b, cc, d = cg * cb, sgm * sb, sgm * cb, cg * sb
    c3m, s3m, c3p, s3p = a - b, -cc - d, a + b, cc - d
    em = _wrap(math.atan2(s3m, c3m) - n2)
    ep = _wrap(math.atan2(s3p, c3p) - n2)
    bR, bL, bm, bp = eR * eR, eL * eL, em * em, ep * ep
    bounds = (bR + bm, bR + bp, bL + bp, bL + bm)
    first, b0 = 0, bounds[0]
    if bounds[1] < b0:
        first, b0 = 1, bounds[1]
    if bounds[2] < b0:
        first, b0 = 2, bounds[2]
    if bounds[3] < b0:
        first = 3
    y1 = sg * wz
    u = a2 + cg * rho
    v0 = rho * sgm
    yu, hu = y1 * u, h * u
    best = math.inf
    for j in range(4):
        # the closest branch first, then the others in index order (as _ORDERS in ik_near)
        if j == 0:  # noqa: SIM108 (plain branches compile to plain jumps)
            k = first
        else:
            k = j - 1 if j - 1 < first else j
        bound = bounds[k]
        if bound >= best:
            continue
        if k == 0 or k == 3:
            v, c3, s3, f2 = -v0, c3m, s3m, em
        else:
            v, c3, s3, f2 = v0, c3p, s3p, ep
        if k < 2:
            side, f0 = 1.0, eR
        else:
            side, f0 = -1.0, eL
        c2 = (side * hu + y1 * v) / L2
        s2 = (yu - side * h * v) / L2
        f1 = _wrap(math.atan2(s2, c2) - n1)
        d123 = bound + f1 * f1
        if d123 >= best:
            continue
        c1 = (side * hx - dy) / rr
        s1 = (side * hy + dx) / rr
        c23 = c2 * c3 - s2 * s3
        s23 = s2 * c3 + c2 * s3
        ssg = sg * s23
        k2 = c1 * r02 + s1 * r12
        m02 = c23 * k2 + ssg * r22
        m12 = c1 * r12 - s1 * r02
        sbeta = math.sqrt(m02 * m02 + m12 * m12)
        if sbeta < _WRIST_EPS:
            return GENERAL  # the wrist singularity: the Python solver's _wrist_near
        m22 = c23 * r22 - ssg * k2
        bw = sg * math.atan2(sbeta, m22)
        q4 = math.atan2(m12, m02)
        m00 = c23 * (c1 * r00 + s1 * r10) + ssg * r20
        m01 = c23 * (c1 * r01 + s1 * r11) + ssg * r21
        m10 = c1 * r10 - s1 * r00
        m11 = c1 * r11 - s1 * r01
        if m22 >= 0.0:
            q6 = math.atan2(m10 - m01, m00 + m11) - q4
        else:
            q6 = q4 - math.atan2(-(m10 + m01), m11 - m00)
        f3 = _wrap(q4 - n3)
        f5 = _wrap(q6 - n5)
        f4 = _wrap(-bw - n4)
        g4 = _wrap(bw - n4)
        g3 = f3 - _PI if f3 >= 0.0 else f3 + _PI
        g5 = f5 - _PI if f5 >= 0.0 else f5 + _PI
        dw = f3 * f3 + f4 * f4 + f5 * f5
        df = g3 * g3 + g4 * g4 + g5 * g5
        if df < dw:
            dw, f3, f4, f5 = df, g3, g4, g5
        dist = d123 + dw
        if dist < best:
            best = dist
            out[0] = n0 + f0
            out[1] = n1 + f1
            out[2] = n2 + f2
            out[3] = n3 + f3
            out[4] = n4 + f4
            out[5] = n5 + f5
    return SOLVED


@njit
def ik_near_rp(
    c: FloatArray, R: FloatArray, p: FloatArray, near: FloatArray, out: FloatArray
) -> int:
    """:func:`ik_near` of the pose (R, p) with the position as an array, shape (3,)."""
    return ik_near(c, R, p[0], p[1], p[2], near, out)


@njit
def ik_near_flat(c: FloatArray, pose: FloatArray, near: FloatArray, out: FloatArray) -> int:
    """:func:`ik_near` of a pose given as 16 floats (row-major 4×4), shape (16,)."""
    return ik_near(c, pose[:12].reshape(3, 4)[:, :3], pose[3], pose[7], pose[11], near, out)


__all__ = ["GENERAL", "SOLVED", "ik_near", "ik_near_flat", "ik_near_rp"]
