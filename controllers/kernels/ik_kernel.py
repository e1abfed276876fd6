"""The Puma-type closed-form IK, compiled: the one implementation of every solution and the nearest.

:func:`ik_near` gives the solution nearest a joint vector (``ik(T, near=q)``), :func:`solve_all`
every solution (``ik(T)``); both are written here once, in nopython numba code, and their
interpreted form (``py_func``) is the tests' reference. The geometry and the branch order are
those of :mod:`controllers.robot.ik`.

:func:`ik_near` is exact and fast. With e_i the wrapped differences to ``near``, the four arm
branches have e1 from two q1 roots and e3 from two q3 roots; e1² + e3² is a lower bound of the
full squared distance of each branch's two wrist solutions. Branches are expanded (q2, then the
wrist) closest bound first, and a branch is skipped when its bound is not below the best full
distance found, so the result is the nearest of all eight. A pose on the workspace boundary or
on the shoulder axis is solved through :func:`arms` (the clamped general form); at the wrist
singularity the free angle q4 is kept from ``near``. Unreachable poses and bad input are
reported by a status, never answered.

Constants ``c`` are :attr:`controllers.robot.ik.PumaIK.constants` as a float64 array:
(t, σ, D, d1, a2, ρ, cos β, sin β, k0, 1/(2 a2 ρ)).
"""

from __future__ import annotations

import math

import numpy as np

from controllers.kernels.jit import njit
from controllers.robot.ik import REACH_TOL, WRIST_SINGULAR_EPS
from controllers.robot.ik_near import MAX_NEAR
from controllers.types import FloatArray

#: Status: solved; ``out`` holds the solution(s).
SOLVED = 0
#: Status: ``near`` or the position is not finite (or ``near`` is beyond ±MAX_NEAR).
GENERAL = 1
#: Status: the wrist centre is inside the cylinder |r| < |d2 + d3|; ``out[0]`` is the miss [m].
INSIDE_CYLINDER = 2
#: Status: the wrist centre is out of the arm's reach; ``out[0]`` is the miss [m].
OUT_OF_REACH = 3

_PI = math.pi
_TWO_PI = 2.0 * math.pi
# the solver's thresholds, by name in the compiled code (numba freezes module-level floats into
# the machine code)
_WRIST_EPS = WRIST_SINGULAR_EPS
_MAX_NEAR = MAX_NEAR
_REACH_TOL = REACH_TOL


@njit
def _wrap(x: float) -> float:
    """Wrap x to [−π, π) as Python's ``(x + π) % 2π − π`` (floor modulo)."""
    return (x + _PI) % _TWO_PI - _PI


@njit
def arms(
    c: FloatArray, R: FloatArray, px: float, py: float, pz: float, q1_hint: float, out: FloatArray
) -> tuple[int, float]:
    """The four arm solutions of the pose (R, p): right-up, right-down, left-up, left-down.

    Row k of ``out`` (4, 7) is (q1, q2, q3, c1, s1, c23, s23). A wrist centre within
    :data:`~controllers.robot.ik.REACH_TOL` of the boundary is solved with the clamped value;
    on axis 1 (D = 0) q1 is ``q1_hint``.

    Returns:
        (:data:`SOLVED`, 0), or (:data:`INSIDE_CYLINDER` or :data:`OUT_OF_REACH`, miss [m]).
    """
    t, sg, D, d1, a2, rho, cb, sb, k0 = c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]
    wx = px - t * R[0, 2]
    wy = py - t * R[1, 2]
    wz = pz - t * R[2, 2] - d1
    rr = wx * wx + wy * wy
    h2 = rr - D * D
    if h2 < 0.0:
        miss = abs(D) - math.sqrt(rr)
        if miss > _REACH_TOL:
            return INSIDE_CYLINDER, miss
        h2 = 0.0
    h = math.sqrt(h2)
    L2 = h2 + wz * wz
    K = (L2 - k0) / (2.0 * a2)
    cg = K / rho
    if cg > 1.0 or cg < -1.0:
        L = math.sqrt(L2)
        reach_max, reach_min = a2 + rho, abs(a2 - rho)
        miss = L - reach_max if reach_max < L else reach_min - L
        if miss > _REACH_TOL:
            return OUT_OF_REACH, miss
        cg = 1.0 if cg > 0 else -1.0
    sgm = math.sqrt(max(0.0, 1.0 - cg * cg))
    y1 = sg * wz
    sD = sg * D
    u = a2 + K
    row = 0
    for j in range(2):
        x1 = h if j == 0 else -h
        if rr > 0.0:
            c1 = (x1 * wx - sD * wy) / rr
            s1 = (x1 * wy + sD * wx) / rr
            q1 = math.atan2(s1, c1)
        else:  # D = 0 and the wrist centre on axis 1: q1 is free
            q1 = q1_hint
            c1, s1 = math.cos(q1), math.sin(q1)
        # up: x1·(−v) > 0 (x1 = 0 counts as right).  v = ±ρ·sin γ for q3 = −β ± γ.
        up_sign = -1.0 if x1 >= 0.0 else 1.0
        for i in range(2):
            sgn = (up_sign if i == 0 else -up_sign) * sgm  # sin(q3 + β)
            c3 = cg * cb + sgn * sb
            s3 = sgn * cb - cg * sb
            v = rho * sgn
            c2 = (x1 * u + y1 * v) / L2 if L2 > 0.0 else 1.0
            s2 = (y1 * u - x1 * v) / L2 if L2 > 0.0 else 0.0
            out[row, 0] = q1
            out[row, 1] = math.atan2(s2, c2)
            out[row, 2] = math.atan2(s3, c3)
            out[row, 3] = c1
            out[row, 4] = s1
            out[row, 5] = c2 * c3 - s2 * s3
            out[row, 6] = s2 * c3 + c2 * s3
            row += 1
    return SOLVED, 0.0


@njit
def zyz(
    sg: float, R: FloatArray, c1: float, s1: float, c23: float, s23: float, q4_hint: float
) -> tuple[float, float, float, bool]:
    """The wrist's ZYZ angles of one arm branch: R36 = R03ᵀ R = Rz(a) Ry(b) Rz(c), b ∈ [0, π].

    a = atan2(m12, m02), b = atan2(√(m02² + m12²), m22), and c from the well-conditioned 2×2
    block, m00 + m11 = (1 + cos b) cos(a + c), m10 − m01 = (1 + cos b) sin(a + c) (for
    cos b < 0 the analogous a − c identity), so the pose stays exact as sin b → 0 even though a
    itself is then ill-conditioned; at the singularity (sin b < WRIST_SINGULAR_EPS) a is
    ``q4_hint``. The noflip wrist is (a, −σ b, c), the flip (a + π, σ b, c + π).

    Returns:
        (a, b, c, singular).
    """
    # R03's columns: x3 = (c1 c23, s1 c23, σ s23), y3 = (−s1, c1, 0),
    # z3 = (−σ c1 s23, −σ s1 s23, c23)
    ssg = sg * s23
    k2 = c1 * R[0, 2] + s1 * R[1, 2]
    m02 = c23 * k2 + ssg * R[2, 2]
    m12 = c1 * R[1, 2] - s1 * R[0, 2]
    m22 = c23 * R[2, 2] - ssg * k2
    sbeta = math.sqrt(m02 * m02 + m12 * m12)
    singular = sbeta < _WRIST_EPS
    a = q4_hint if singular else math.atan2(m12, m02)
    b = math.atan2(sbeta, m22)
    m00 = c23 * (c1 * R[0, 0] + s1 * R[1, 0]) + ssg * R[2, 0]
    m01 = c23 * (c1 * R[0, 1] + s1 * R[1, 1]) + ssg * R[2, 1]
    m10 = c1 * R[1, 0] - s1 * R[0, 0]
    m11 = c1 * R[1, 1] - s1 * R[0, 1]
    if m22 >= 0.0:
        cc = math.atan2(m10 - m01, m00 + m11) - a
    else:
        cc = a - math.atan2(-(m10 + m01), m11 - m00)
    return a, b, cc, singular


@njit
def _nearer_wrist(
    sg: float, a: float, b: float, cc: float, n3: float, n4: float, n5: float
) -> tuple[float, float, float, float]:
    """The nearer of the noflip and flip wrists to (n3, n4, n5).

    Returns:
        (squared distance, Δq4, Δq5, Δq6).
    """
    f3, f4, f5 = _wrap(a - n3), _wrap(-sg * b - n4), _wrap(cc - n5)
    g3, g4, g5 = _wrap(a + _PI - n3), _wrap(sg * b - n4), _wrap(cc + _PI - n5)
    dw = f3 * f3 + f4 * f4 + f5 * f5
    df = g3 * g3 + g4 * g4 + g5 * g5
    if df < dw:
        return df, g3, g4, g5
    return dw, f3, f4, f5


@njit
def _near_general(
    c: FloatArray, R: FloatArray, px: float, py: float, pz: float, near: FloatArray, out: FloatArray
) -> int:
    """:func:`ik_near` through :func:`arms` (boundary poses and poses on the shoulder axis)."""
    buf = _arm_buffer()
    status, miss = arms(c, R, px, py, pz, near[0], buf)
    if status != SOLVED:
        out[0] = miss
        return status
    sg = c[1]
    d = _arm_buffer()  # row k: (d123, Δq1, Δq2, Δq3) of arm k
    order = [0, 1, 2, 3]
    for k in range(4):
        f0 = _wrap(buf[k, 0] - near[0])
        f1 = _wrap(buf[k, 1] - near[1])
        f2 = _wrap(buf[k, 2] - near[2])
        d[k, 0], d[k, 1], d[k, 2], d[k, 3] = f0 * f0 + f1 * f1 + f2 * f2, f0, f1, f2
    for i in range(1, 4):  # a stable sort of the arms by d123
        j = i
        while j > 0 and d[order[j], 0] < d[order[j - 1], 0]:
            order[j], order[j - 1] = order[j - 1], order[j]
            j -= 1
    best = math.inf
    for k in order:
        d123 = d[k, 0]
        if d123 >= best:
            break
        a, b, cc, _ = zyz(sg, R, buf[k, 3], buf[k, 4], buf[k, 5], buf[k, 6], near[3])
        for flip in range(2):
            if flip == 0:
                f3, f4, f5 = _wrap(a - near[3]), _wrap(-sg * b - near[4]), _wrap(cc - near[5])
            else:
                f3 = _wrap(a + _PI - near[3])
                f4 = _wrap(sg * b - near[4])
                f5 = _wrap(cc + _PI - near[5])
            dist = d123 + f3 * f3 + f4 * f4 + f5 * f5
            if dist < best:
                best = dist
                out[0] = near[0] + d[k, 1]
                out[1] = near[1] + d[k, 2]
                out[2] = near[2] + d[k, 3]
                out[3] = near[3] + f3
                out[4] = near[4] + f4
                out[5] = near[5] + f5
    return SOLVED


@njit
def _arm_buffer() -> FloatArray:
    """A (4, 7) work array."""
    out: FloatArray = np.empty((4, 7))
    return out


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
        R: Rotation of the pose, (3, 3) (any float64 layout), a rotation (not checked).
        px: Position x of the pose [m].
        py: Position y [m].
        pz: Position z [m].
        near: Joint vector the solution is nearest to, shape (6,) [rad]; a non-finite
            element or one beyond ±MAX_NEAR, like a non-finite position, gives GENERAL.
        out: Where the solution is written, shape (6,) [rad].

    Returns:
        :data:`SOLVED`; :data:`GENERAL` for a bad ``near`` or position; :data:`INSIDE_CYLINDER`
        or :data:`OUT_OF_REACH` (the miss [m] in ``out[0]``) for an unreachable pose.
    """
    r02, r12, r22 = R[0, 2], R[1, 2], R[2, 2]
    n0, n1, n2, n3, n4, n5 = near[0], near[1], near[2], near[3], near[4], near[5]
    t, sg, D, d1, a2, rho = c[0], c[1], c[2], c[3], c[4], c[5]
    cb, sb, k0, inv = c[6], c[7], c[8], c[9]
    for i in range(6):
        if not -_MAX_NEAR <= near[i] <= _MAX_NEAR:
            return GENERAL  # not finite or corrupt
        out[i] = near[i]  # (no branch better than inf: best_q = near)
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
        return _near_general(c, R, px, py, pz, near, out)
    h = math.sqrt(h2)
    sgm = math.sqrt(1.0 - cg * cg)
    sD = sg * D
    hx, hy, dx, dy = h * wx, h * wy, sD * wx, sD * wy
    # shoulder roots: right (x1 = +h) and left (x1 = −h)
    eR = _wrap(math.atan2(hy + dx, hx - dy) - n0)
    eL = _wrap(math.atan2(dx - hy, -hx - dy) - n0)
    # elbow roots: q3 = −β ∓ γ  (m: sin(q3 + β) = −sin γ, p: +sin γ)
    a, b, cc, d = cg * cb, sgm * sb, sgm * cb, cg * sb
    c3m, s3m, c3p, s3p = a - b, -cc - d, a + b, cc - d
    em = _wrap(math.atan2(s3m, c3m) - n2)
    ep = _wrap(math.atan2(s3p, c3p) - n2)
    bR, bL, bm, bp = eR * eR, eL * eL, em * em, ep * ep
    # branches 0..3 = right-up (root m), right-down (p), left-up (p), left-down (m)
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
        # the closest branch first, then the others in index order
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
        q4, bw, q6, singular = zyz(sg, R, c1, s1, c2 * c3 - s2 * s3, s2 * c3 + c2 * s3, n3)
        if singular:  # q4 kept from near: the nearer of the two wrists, each wrapped
            dw, f3, f4, f5 = _nearer_wrist(sg, q4, bw, q6, n3, n4, n5)
        else:
            f3 = _wrap(q4 - n3)
            f5 = _wrap(q6 - n5)
            f4 = _wrap(-(sg * bw) - n4)  # noflip: q5 = −σ·b, b ∈ [0, π]
            g4 = _wrap(sg * bw - n4)  # flip: (q4 + π, −q5, q6 + π)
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
def ik_near_pose(c: FloatArray, T: FloatArray, near: FloatArray, out: FloatArray) -> int:
    """:func:`ik_near` of a pose given as a 4×4 array (its last row not read)."""
    return ik_near(c, T[:3, :3], T[0, 3], T[1, 3], T[2, 3], near, out)


@njit
def ik_near_flat(c: FloatArray, pose: FloatArray, near: FloatArray, out: FloatArray) -> int:
    """:func:`ik_near` of a pose given as 16 floats (row-major 4×4), shape (16,)."""
    return ik_near(c, pose[:12].reshape(3, 4)[:, :3], pose[3], pose[7], pose[11], near, out)


@njit
def solve_all(c: FloatArray, pose: FloatArray, hint: FloatArray, out: FloatArray) -> int:
    """All eight solutions of a pose (16 floats, row-major 4×4) into ``out`` (8, 6) [rad].

    In the order of :data:`~controllers.robot.branch.BRANCHES`: per arm (right-up, right-down,
    left-up, left-down) the noflip then the flip wrist. ``hint`` (6,) [rad] gives q1 on the
    shoulder axis and q4 at the wrist singularity.

    Returns:
        :data:`SOLVED`, or :data:`INSIDE_CYLINDER` / :data:`OUT_OF_REACH` with the miss [m] in
        ``out[0, 0]``.
    """
    R = pose[:12].reshape(3, 4)[:, :3]
    buf = _arm_buffer()
    status, miss = arms(c, R, pose[3], pose[7], pose[11], hint[0], buf)
    if status != SOLVED:
        out[0, 0] = miss
        return status
    sg = c[1]
    for k in range(4):
        a, b, cc, _ = zyz(sg, R, buf[k, 3], buf[k, 4], buf[k, 5], buf[k, 6], hint[3])
        for flip in range(2):
            row = 2 * k + flip
            out[row, 0], out[row, 1], out[row, 2] = buf[k, 0], buf[k, 1], buf[k, 2]
            if flip == 0:
                out[row, 3], out[row, 4], out[row, 5] = a, -sg * b, cc
            else:
                out[row, 3], out[row, 4], out[row, 5] = a + _PI, sg * b, cc + _PI
    return SOLVED


__all__ = [
    "GENERAL",
    "INSIDE_CYLINDER",
    "OUT_OF_REACH",
    "SOLVED",
    "arms",
    "ik_near",
    "ik_near_flat",
    "ik_near_pose",
    "ik_near_rp",
    "solve_all",
    "zyz",
]
