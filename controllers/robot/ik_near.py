"""The nearest-branch closed-form IK, ``ik(T, near=q)``: the hot path of the modified schemes.

Same geometry and conventions as :mod:`controllers.robot.ik`; this module adds the exact and
fast selection of the solution nearest a joint vector: the distance between joint vectors is the
Euclidean norm of the component-wise differences, each wrapped to [−π, π).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from controllers.errors import InputError
from controllers.robot.checks import ROTATION_TOL, pose_flat
from controllers.robot.ik import WRIST_SINGULAR_EPS, PumaIK
from controllers.types import FloatArray

_PI = math.pi
_TWO_PI = 2.0 * math.pi

#: Largest accepted magnitude of a ``near`` element [rad] (larger is refused as corrupt).
MAX_NEAR = 1.0e3
_array = np.array
_empty = np.empty
_F64 = np.float64
# Expansion order of the four arm branches in solve_near, by the closest branch first.
_ORDERS = ((0, 1, 2, 3), (1, 0, 2, 3), (2, 0, 1, 3), (3, 0, 1, 2))


class NearestIK(PumaIK):
    """:class:`PumaIK` plus :meth:`solve_near`.

    The common path (regular shoulder, elbow and wrist) runs compiled
    (:mod:`controllers.kernels.ik_kernel`, ≈ 1.5 µs from lists instead of ≈ 3 µs), the rest in
    Python; with the kernels off (``FORCEGUARD_KERNELS=0``) everything runs in Python.
    """

    _kernel: Any = None  # the compiled path on lists: None until loaded, False when off
    _kernel_rp: Any = False  # the compiled path on (R, p) arrays (loaded with _kernel)
    _c: Any = None

    def solve_near(self, pose: list[float], near: list[float], checked: bool = True) -> list[float]:
        """The solution nearest ``near`` in wrapped distance, expressed as near + Δ (Δ wrapped).

        ``pose`` (16 floats, row-major) and ``near`` are validated here (InputError naming
        ``T`` or ``near``), so callers may pass unchecked ``tolist()`` output; with
        ``checked=False`` they are not (≈ 0.5 µs): only for a pose known to be a rigid
        transform with finite entries (e.g. from the model's own forward kinematics) and a
        finite ``near``.

        Exact, and fast. With e_i the wrapped differences to ``near``, the four arm branches
        have e1 from two q1 roots and e3 from two q3 roots; e1² + e3² is a lower bound of the
        full squared distance of each branch's two wrist solutions. Branches are expanded (q2,
        then the wrist) closest bound first, and a branch is skipped when its bound is not
        below the best full distance found, so the result is the nearest of all eight; in
        tracking use only one branch is expanded. Singular and boundary poses take the general
        path (:meth:`arms`), which also raises for unreachable poses.

        Raises:
            UnreachablePose: If the pose is out of reach.
        """
        if checked:
            self._check(pose, near)
        kern = self._kernel
        if kern is None:
            kern = self._load_kernel()
        if kern is not False and len(pose) == 16 and len(near) == 6:
            out = _empty(6)
            if kern(self._c, _array(pose, _F64), _array(near, _F64), out) == 0:
                sol: list[float] = out.tolist()
                return sol
        return self._solve_near_py(pose, near)

    def solve_near_arrays(
        self, R: FloatArray, p: FloatArray, near: FloatArray
    ) -> list[float] | None:
        """The compiled common path for a pose given as arrays, or None for the Python path.

        Args:
            R: Rotation, (3, 3) float64, known to be a rotation (not checked).
            p: Position, (3,) float64 [m].
            near: (6,) float64 [rad].

        Returns:
            The solution nearest ``near`` (as :meth:`solve_near`), or None when the kernels are
            off or the pose or ``near`` needs the Python path (which checks and raises).
        """
        if self._kernel is None:
            self._load_kernel()
        kern = self._kernel_rp
        if kern is False:
            return None
        out = _empty(6)
        if kern(self._c, R, p, near, out) != 0:
            return None
        sol: list[float] = out.tolist()
        return sol

    def _load_kernel(self) -> Any:
        """The compiled common paths (:mod:`controllers.kernels.ik_kernel`), or False if off."""
        from controllers.kernels import jit  # lazy: `import controllers` loads no numba

        kern: Any = False
        self._kernel_rp = False
        if jit.ENABLED:
            from controllers.kernels.ik_kernel import ik_near_flat, ik_near_rp

            kern, self._kernel_rp = ik_near_flat, ik_near_rp
            self._c = np.array(self.constants)
        self._kernel = kern
        return kern

    def _check(self, pose: list[float], near: list[float]) -> None:
        """The input checks of :meth:`solve_near` (InputError naming ``T`` or ``near``)."""
        r00, r01, r02, px, r10, r11, r12, py, r20, r21, r22, pz, w0, w1, w2, w3 = pose
        n0, n1, n2, n3, n4, n5 = near
        # the pose checks of checks.pose_flat, inlined (this is the hot path)
        tol = ROTATION_TOL
        if not (
            px - px == 0.0
            and py - py == 0.0
            and pz - pz == 0.0
            and w0 == 0.0
            and w1 == 0.0
            and w2 == 0.0
            and w3 == 1.0
            and -tol <= r00 * r00 + r10 * r10 + r20 * r20 - 1.0 <= tol
            and -tol <= r01 * r01 + r11 * r11 + r21 * r21 - 1.0 <= tol
            and -tol <= r00 * r01 + r10 * r11 + r20 * r21 <= tol
            and -tol <= r10 * r21 - r20 * r11 - r02 <= tol
            and -tol <= r20 * r01 - r00 * r21 - r12 <= tol
            and -tol <= r00 * r11 - r10 * r01 - r22 <= tol
        ):
            pose_flat(np.array(pose).reshape(4, 4), "T")  # raises with the details
        B = MAX_NEAR
        if not (
            -B <= n0 <= B
            and -B <= n1 <= B
            and -B <= n2 <= B
            and -B <= n3 <= B
            and -B <= n4 <= B
            and -B <= n5 <= B
        ):
            raise InputError("near", f"has an element that is not finite or exceeds {B:g}")

    def _solve_near_py(self, pose: list[float], near: list[float]) -> list[float]:
        """:meth:`solve_near` in Python, on checked inputs (the general path, and the reference)."""
        PI, TWO, atan2, sqrt = _PI, _TWO_PI, math.atan2, math.sqrt
        r00, r01, r02, px, r10, r11, r12, py, r20, r21, r22, pz = pose[:12]
        n0, n1, n2, n3, n4, n5 = near
        t, sg, D, d1, a2, rho, cb, sb, k0, inv = self._consts
        wx = px - t * r02
        wy = py - t * r12
        wz = pz - t * r22 - d1
        rr = wx * wx + wy * wy
        h2 = rr - D * D
        L2 = h2 + wz * wz
        cg = (L2 - k0) * inv
        if h2 <= 0.0 or not -1.0 < cg < 1.0 or L2 <= 0.0:
            return self._near_general(pose, near)
        h = sqrt(h2)
        sgm = sqrt(1.0 - cg * cg)
        sD = sg * D
        hx, hy, dx, dy = h * wx, h * wy, sD * wx, sD * wy
        # shoulder roots: right (x1 = +h) and left (x1 = −h)
        eR = (atan2(hy + dx, hx - dy) - n0 + PI) % TWO - PI
        eL = (atan2(dx - hy, -hx - dy) - n0 + PI) % TWO - PI
        # elbow roots: q3 = −β ∓ γ  (m: sin(q3 + β) = −sin γ, p: +sin γ)
        a, b, c, d = cg * cb, sgm * sb, sgm * cb, cg * sb
        c3m, s3m, c3p, s3p = a - b, -c - d, a + b, c - d
        em = (atan2(s3m, c3m) - n2 + PI) % TWO - PI
        ep = (atan2(s3p, c3p) - n2 + PI) % TWO - PI
        bR, bL, bm, bp = eR * eR, eL * eL, em * em, ep * ep
        # branches 0..3 = right-up (root m), right-down (p), left-up (p), left-down (m)
        bounds = (bR + bm, bR + bp, bL + bp, bL + bm)
        k0, b0 = 0, bounds[0]
        if bounds[1] < b0:
            k0, b0 = 1, bounds[1]
        if bounds[2] < b0:
            k0, b0 = 2, bounds[2]
        if bounds[3] < b0:
            k0 = 3
        y1 = sg * wz
        u = a2 + cg * rho
        v0 = rho * sgm
        yu, hu = y1 * u, h * u
        best = math.inf
        best_q = near
        for k in _ORDERS[k0]:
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
            f1 = (atan2(s2, c2) - n1 + PI) % TWO - PI
            d123 = bound + f1 * f1
            if d123 >= best:
                continue
            c1 = (side * hx - dy) / rr
            s1 = (side * hy + dx) / rr
            c23 = c2 * c3 - s2 * s3
            s23 = s2 * c3 + c2 * s3
            # wrist: R36 = R03ᵀ R = Rz(q4) Ry(−σ q5) Rz(q6), ZYZ angles (a, b, c)
            ssg = sg * s23
            k2 = c1 * r02 + s1 * r12
            m02 = c23 * k2 + ssg * r22
            m12 = c1 * r12 - s1 * r02
            sbeta = sqrt(m02 * m02 + m12 * m12)
            if sbeta < WRIST_SINGULAR_EPS:
                dw, f3, f4, f5 = self._wrist_near(pose, c1, s1, c23, s23, near)
            else:
                m22 = c23 * r22 - ssg * k2
                bw = sg * atan2(sbeta, m22)
                q4 = atan2(m12, m02)
                # q6 from the well-conditioned 2×2 block of R36 (see wrists)
                m00 = c23 * (c1 * r00 + s1 * r10) + ssg * r20
                m01 = c23 * (c1 * r01 + s1 * r11) + ssg * r21
                m10 = c1 * r10 - s1 * r00
                m11 = c1 * r11 - s1 * r01
                if m22 >= 0.0:
                    q6 = atan2(m10 - m01, m00 + m11) - q4
                else:
                    q6 = q4 - atan2(-(m10 + m01), m11 - m00)
                f3 = (q4 - n3 + PI) % TWO - PI
                f5 = (q6 - n5 + PI) % TWO - PI
                f4 = (-bw - n4 + PI) % TWO - PI  # noflip: q5 = −σ·b, b ∈ [0, π]
                g4 = (bw - n4 + PI) % TWO - PI  # flip: (q4 + π, −q5, q6 + π)
                g3 = f3 - PI if f3 >= 0.0 else f3 + PI
                g5 = f5 - PI if f5 >= 0.0 else f5 + PI
                dw = f3 * f3 + f4 * f4 + f5 * f5
                df = g3 * g3 + g4 * g4 + g5 * g5
                if df < dw:
                    dw, f3, f4, f5 = df, g3, g4, g5
            dist = d123 + dw
            if dist < best:
                best = dist
                best_q = [n0 + f0, n1 + f1, n2 + f2, n3 + f3, n4 + f4, n5 + f5]
        return best_q

    def _wrist_near(
        self,
        pose: list[float],
        c1: float,
        s1: float,
        c23: float,
        s23: float,
        near: list[float],
    ) -> tuple[float, float, float, float]:
        """Nearer wrist solution of one arm branch: (squared distance, Δq4, Δq5, Δq6)."""
        n3, n4, n5 = near[3], near[4], near[5]
        best = (math.inf, 0.0, 0.0, 0.0)
        for w in self.wrists(pose, (0.0, 0.0, 0.0, c1, s1, c23, s23), n3):
            f3 = (w[0] - n3 + _PI) % _TWO_PI - _PI
            f4 = (w[1] - n4 + _PI) % _TWO_PI - _PI
            f5 = (w[2] - n5 + _PI) % _TWO_PI - _PI
            dist = f3 * f3 + f4 * f4 + f5 * f5
            if dist < best[0]:
                best = (dist, f3, f4, f5)
        return best

    def _near_general(self, pose: list[float], near: list[float]) -> list[float]:
        """:meth:`solve_near` through the general :meth:`arms` (boundary and singular poses)."""
        n0, n1, n2, n3, n4, n5 = near
        partial = []
        for arm in self.arms(pose, n0):
            f0 = (arm[0] - n0 + _PI) % _TWO_PI - _PI
            f1 = (arm[1] - n1 + _PI) % _TWO_PI - _PI
            f2 = (arm[2] - n2 + _PI) % _TWO_PI - _PI
            partial.append((f0 * f0 + f1 * f1 + f2 * f2, f0, f1, f2, arm))
        partial.sort(key=_first)
        best = math.inf
        best_q = near
        for d123, f0, f1, f2, arm in partial:
            if d123 >= best:
                break
            for w in self.wrists(pose, arm, n3):
                f3 = (w[0] - n3 + _PI) % _TWO_PI - _PI
                f4 = (w[1] - n4 + _PI) % _TWO_PI - _PI
                f5 = (w[2] - n5 + _PI) % _TWO_PI - _PI
                dist = d123 + f3 * f3 + f4 * f4 + f5 * f5
                if dist < best:
                    best = dist
                    best_q = [n0 + f0, n1 + f1, n2 + f2, n3 + f3, n4 + f4, n5 + f5]
        return best_q


def _first(item: tuple[float, float, float, float, tuple[float, ...]]) -> float:
    return item[0]


__all__ = ["MAX_NEAR", "NearestIK"]
