r"""Closed-form IK of UR-type arms: shoulder offset, three parallel axes, non-spherical wrist.

Kinematics (Hawkins 2013, "Analytic inverse kinematics for the Universal Robots UR-5/UR-10
arms"; equations re-derived here): standard DH with α = (90°, 0, 0, 90°, −90°, 0),
a = (0, a2, a3, 0, 0, 0), d = (d1, 0, 0, d4, d5, d6); the DH angle of joint i is
θ_i = s_i·q_i + o_i (sign s_i = ±1, offset o_i). The tool pose T is mapped to the DH pose
T06 = B⁻¹·T·E⁻¹ with B the base frame's DH frame 0 and E the tool in DH frame 6.

With x, y, z the columns of T06's rotation and p its position:

* **Shoulder.** Frame 5's origin p5 = p − d6·z lies at d4 from the arm plane:
  with z1 = (sin θ1, −cos θ1, 0), p5·z1 = d4, so θ1 = ψ + π/2 ± acos(d4/r),
  ψ = atan2(p5y, p5x), r = |p5xy|. ``right`` takes +acos, ``left`` −acos.
* **Wrist 5.** cos θ5 = z·z1; ``noflip`` takes sin θ5 ≥ 0, ``flip`` sin θ5 < 0.
* **Wrist 6.** z1 seen in frame 6 is (s5 c6, −s5 s6, c5): θ6 = atan2(−y·z1/s5, x·z1/s5), and
  |s5| = |(x·z1, y·z1)| (accurate near θ5 = 0, where √(1 − c5²) is not). At the wrist
  singularity (|s5| < WRIST_SINGULAR_EPS) θ6 is free: it is taken from the hint, moved to the
  nearest end of the arc of θ6 for which the planar arm reaches frame 4's origin (θ6 moves that
  origin on a circle of radius d5; a hint off that arc would make a reachable pose look
  unreachable, e.g. a stretched arm).
* **Planar arm.** Frame 4's origin p4 = p5 + d5·(s6 x + c6 y), in the arm plane
  (X, Y) = (p4·(c1, s1, 0), p4z − d1); cos θ3 = (X² + Y² − a2² − a3²)/(2 a2 a3); ``up`` is
  the root with a2·a3·sin θ3 ≤ 0 (sin θ3 ≤ 0 on UR arms, whose a2, a3 < 0), ``down`` the
  other; θ2 = atan2(Y, X) − atan2(a3 s3, a2 + a3 c3); θ2 + θ3 + θ4 = atan2(x4z, x4·(c1, s1, 0))
  with x4 = c5 (c6 x − s6 y) − s5 z.

A branch whose planar arm cannot reach (|cos θ3| > 1 beyond :data:`REACH_TOL`) is left out;
the pose is unreachable when the shoulder equation fails (r < |d4|) or no branch remains.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from controllers.errors import ConfigError
from controllers.ik.base import (
    POSE_IN_FRAMES,
    REACH_TOL,
    WRIST_SINGULAR_EPS,
    check_offsets_signs,
    identity4,
    near_kernel,
    ones6,
    reference_kernel,
    zeros6,
)
from controllers.ik.compiled import Kernel, kernel
from controllers.types import FloatArray

_PI = math.pi
_HALF_PI = 0.5 * math.pi
_TWO_PI = 2.0 * math.pi
_EPS = WRIST_SINGULAR_EPS
_TOL = REACH_TOL
#: Below this |sin θ5| [-], θ6 (known to ~1e-16/|sin θ5|) is checked against the planar
#: arm's reach (see the module docstring).
_NEAR_WRIST = 1e-4


@dataclass(frozen=True, eq=False)
class URParameters:
    """The UR family's parameters (see the module docstring).

    Attributes:
        d1: Shoulder height [m].
        a2: Upper-arm DH length [m] (negative on UR arms).
        a3: Forearm DH length [m] (negative on UR arms).
        d4: Shoulder offset: the arm plane's distance from axis 1 [m].
        d5: Wrist-1 to wrist-2 offset [m].
        d6: Wrist-2 to flange offset [m].
        offsets: DH angle at q = 0 of each joint, o_i [rad].
        signs: s_i = ±1: θ_i = s_i·q_i + o_i.
        base: DH frame 0 in the base frame, 4×4.
        tool: The tool frame in DH frame 6, 4×4.
    """

    d1: float
    a2: float
    a3: float
    d4: float
    d5: float
    d6: float
    offsets: tuple[float, ...] = field(default_factory=zeros6)
    signs: tuple[float, ...] = field(default_factory=ones6)
    base: FloatArray = field(default_factory=identity4)
    tool: FloatArray = field(default_factory=identity4)

    def __post_init__(self) -> None:
        for name in ("d1", "a2", "a3", "d4", "d5", "d6"):
            if not math.isfinite(getattr(self, name)):
                raise ConfigError(name, getattr(self, name), "must be finite")
        if self.a2 == 0.0 or self.a3 == 0.0:
            raise ConfigError("a2, a3", (self.a2, self.a3), "the UR family needs a2 ≠ 0, a3 ≠ 0")
        check_offsets_signs(self.offsets, self.signs)

    def geometry(self) -> dict[str, float]:
        """The six lengths by name [m]."""
        return {k: float(getattr(self, k)) for k in ("d1", "a2", "a3", "d4", "d5", "d6")}

    def constants(self) -> FloatArray:
        """The kernel's constants: lengths, offsets, signs, B⁻¹ and E⁻¹ (rows 0–2), (42,)."""
        Bi, Ei = np.linalg.inv(self.base), np.linalg.inv(self.tool)
        return np.concatenate(
            [
                [self.d1, self.a2, self.a3, self.d4, self.d5, self.d6],
                self.offsets,
                self.signs,
                Bi[:3].ravel(),
                Ei[:3].ravel(),
            ]
        )


def _reachable_wrist6(
    h6: float,
    X5: float,
    Y5: float,
    ux: float,
    uy: float,
    vx: float,
    vy: float,
    d5: float,
    reach_max: float,
    reach_min: float,
    s5: float,
) -> float:
    """θ6 at the wrist singularity: the hint ``h6``, or the nearest angle the planar arm reaches.

    With sin θ5 = 0, θ6 is free, but it places frame 4's origin on a circle of radius d5 about
    frame 5's: in the arm plane P4 = P5 + d5·(sin θ6·u + cos θ6·v), u and v the plane's
    coordinates of the tool's x and y axes. |P4|² = A + B·cos(θ6 − β) − e with
    0 ≤ e ≤ d5²·s5² (u and v are orthonormal but for the tool axes' components along z1, of
    size |s5|) must lie in [reach_min², reach_max²] (the planar arm's annulus); θ6 = ``h6``
    when A + B·cos(θ6 − β) lies in [reach_min² + d5²·s5², reach_max²], else the end of that
    arc nearest ``h6`` (``h6`` unchanged when there is none: the branch is then left out).
    """
    a = X5 * X5 + Y5 * Y5 + d5 * d5
    bs = 2.0 * d5 * (X5 * ux + Y5 * uy)
    bc = 2.0 * d5 * (X5 * vx + Y5 * vy)
    b = math.sqrt(bs * bs + bc * bc)
    if b == 0.0:
        return h6
    beta = math.atan2(bs, bc)
    hi = (reach_max * reach_max - a) / b
    lo = (reach_min * reach_min + d5 * d5 * s5 * s5 - a) / b
    if hi < -1.0 or lo > 1.0:
        return h6
    dmin = math.acos(min(1.0, hi))
    dmax = math.acos(max(-1.0, lo))
    delta = (h6 - beta + _PI) % _TWO_PI - _PI
    mag = abs(delta)
    if dmin <= mag <= dmax:
        return h6
    mag = dmin if mag < dmin else dmax
    return beta + (mag if delta >= 0.0 else -mag)


#: The free wrist angle at the singularity (``WRIST6.py_func`` the reference).
WRIST6 = kernel(_reachable_wrist6)


def _build(
    pose_in_frames: Callable[..., tuple[float, ...]], reachable_wrist6: Callable[..., float]
) -> Callable[..., float]:
    def solve(c: FloatArray, pose: FloatArray, hint: FloatArray, buf: FloatArray) -> float:
        """All eight UR solutions of ``pose`` (4×4); see :mod:`controllers.ik.base`."""
        d1, a2, a3, d4, d5, d6 = c[0], c[1], c[2], c[3], c[4], c[5]
        (xx, xy, xz, yx, yy, yz, zx, zy, zz, px, py, pz) = pose_in_frames(c, 18, pose)
        p5x = px - d6 * zx
        p5y = py - d6 * zy
        p5z = pz - d6 * zz
        for k in range(8):
            buf[k, 6] = 0.0
        h0 = c[12] * hint[0] + c[6]
        h1 = c[13] * hint[1] + c[7]
        h5 = c[17] * hint[5] + c[11]
        reach_max = abs(a2) + abs(a3)
        reach_min = abs(abs(a2) - abs(a3))
        r = math.sqrt(p5x * p5x + p5y * p5y)
        ad4 = abs(d4)
        if r < ad4:
            if ad4 - r > _TOL:
                return float(ad4 - r)
            r = ad4
        if r > 0.0:
            psi = math.atan2(p5y, p5x)
            phi = math.acos(min(1.0, max(-1.0, d4 / r)))
        else:  # d4 = 0 and frame 5's origin on axis 1: θ1 is free
            psi = h0 - _HALF_PI
            phi = 0.0
        miss = math.inf
        for ks in range(2):
            th1 = psi + _HALF_PI + (phi if ks == 0 else -phi)
            c1, s1 = math.cos(th1), math.sin(th1)
            c5 = min(1.0, max(-1.0, zx * s1 - zy * c1))
            xz1 = xx * s1 - xy * c1
            yz1 = yx * s1 - yy * c1
            # |sin θ5| from z1's components along x and y: no cancellation near θ5 = 0, π
            s5a = math.sqrt(xz1 * xz1 + yz1 * yz1)
            th5a = math.atan2(s5a, c5)
            # the planar arm's coordinates of frame 5's origin and of the tool's x and y axes
            X5 = p5x * c1 + p5y * s1
            Y5 = p5z - d1
            uX, vX = xx * c1 + xy * s1, yx * c1 + yy * s1
            if s5a >= _EPS:
                th6a = math.atan2(-yz1, xz1)
            else:  # θ6 free: the hint's, moved onto the arc the planar arm reaches
                th6a = reachable_wrist6(h5, X5, Y5, uX, xz, vX, yz, d5, reach_max, reach_min, s5a)
            for kw in range(2):
                # flip: (θ5, θ6) → (−θ5, θ6 + π)
                s5 = s5a if kw == 0 else -s5a
                th5 = th5a if kw == 0 else -th5a
                th6 = th6a if kw == 0 or s5a < _EPS else th6a + _PI
                if _EPS <= s5a < _NEAR_WRIST:
                    # θ6 is known to ~1e-16/s5 only: where that rounding alone puts frame 4
                    # out of the planar arm's reach (arm stretched), move θ6 onto the arc;
                    # the orientation then changes by s5·|Δθ6| ≤ REACH_TOL at most
                    th6r = reachable_wrist6(
                        th6, X5, Y5, uX, xz, vX, yz, d5, reach_max, reach_min, s5a
                    )
                    if s5a * abs((th6r - th6 + _PI) % _TWO_PI - _PI) <= _TOL:
                        th6 = th6r
                c6, s6 = math.cos(th6), math.sin(th6)
                p4x = p5x + d5 * (s6 * xx + c6 * yx)
                p4y = p5y + d5 * (s6 * xy + c6 * yy)
                p4z = p5z + d5 * (s6 * xz + c6 * yz)
                x4x = c5 * (c6 * xx - s6 * yx) - s5 * zx
                x4y = c5 * (c6 * xy - s6 * yy) - s5 * zy
                x4z = c5 * (c6 * xz - s6 * yz) - s5 * zz
                X = p4x * c1 + p4y * s1
                Y = p4z - d1
                L2 = X * X + Y * Y
                c3 = (L2 - a2 * a2 - a3 * a3) / (2.0 * a2 * a3)
                if c3 > 1.0 or c3 < -1.0:
                    L = math.sqrt(L2)
                    far = L - (abs(a2) + abs(a3))
                    near = abs(abs(a2) - abs(a3)) - L
                    gap = far if far > near else near
                    if gap > _TOL:
                        miss = min(miss, gap)
                        continue
                    c3 = 1.0 if c3 > 0.0 else -1.0
                s3a = math.sqrt(max(0.0, 1.0 - c3 * c3))
                th3a = math.atan2(s3a, c3)
                th234 = math.atan2(x4z, x4x * c1 + x4y * s1)
                phi2 = math.atan2(Y, X) if L2 > 0.0 else h1
                # up: a2·a3·sin θ3 ≤ 0
                up_sign = -1.0 if a2 * a3 > 0.0 else 1.0
                for ke in range(2):
                    e = up_sign if ke == 0 else -up_sign
                    s3 = e * s3a
                    th3 = e * th3a
                    th2 = phi2 - math.atan2(a3 * s3, a2 + a3 * c3) if L2 > 0.0 else h1
                    th4 = th234 - th2 - th3
                    k = 4 * ks + 2 * ke + kw
                    buf[k, 0] = c[12] * (th1 - c[6])
                    buf[k, 1] = c[13] * (th2 - c[7])
                    buf[k, 2] = c[14] * (th3 - c[8])
                    buf[k, 3] = c[15] * (th4 - c[9])
                    buf[k, 4] = c[16] * (th5 - c[10])
                    buf[k, 5] = c[17] * (th6 - c[11])
                    buf[k, 6] = 1.0
        return 0.0 if miss == math.inf else miss

    return solve


#: The UR solver (``SOLVE.py_func`` is the Python reference).
SOLVE = Kernel(_build, (POSE_IN_FRAMES, WRIST6))
#: The UR solver with the nearest-solution selection, one compiled call.
SOLVE_NEAR = near_kernel(SOLVE)
#: The UR hot path's array form of the nearest solution (see
#: :func:`~controllers.ik.base.reference_kernel`), one compiled call.
SOLVE_NEAR_REFERENCE = reference_kernel(SOLVE_NEAR)

__all__ = ["SOLVE", "SOLVE_NEAR", "SOLVE_NEAR_REFERENCE", "WRIST6", "URParameters"]
