"""The error laws and the inner joint PD: the one implementation of each, compiled.

Each law gives the joint error itself (the customary law solves J e = X_ref ⊖ X), so the PD
never asks which law it has. What compiled code cannot do is asked of the caller by a status,
and the call is repeated with the answer in ``aux`` (the step changes nothing before it
returns DONE): the pseudo-inverse of a singular J (NEED_PINV), and an IK solution the
compiled closed form does not give (an unreachable pose) or outside the joint limits
(NEED_IK_MEAS, NEED_IK_REF), which the law answers through the robot's own ``ik``
(:meth:`controllers.schemes.laws.ModifiedLaw.target`). With ``FORCEGUARD_KERNELS=0`` the same
functions run interpreted.

The parameter vector ``prm`` every scheme kernel takes starts with the layout below
(:func:`controllers.kernels.params.servo_params` builds it); each family appends its own.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from controllers.ik import opw, ur
from controllers.ik.compiled import Kernel
from controllers.kernels.ik_kernel import SOLVED, ik_near
from controllers.kernels.jit import ENABLED, njit
from controllers.kernels.params import IK_NONE, IK_PUMA, IK_UR
from controllers.schemes.rotation import so3_log9
from controllers.types import FloatArray

#: ``prm`` indices of the shared head.
P_LAW = 0  # 0 customary, 1 modified
P_HAS_BOUNDS = 1  # 1 when the model has joint limits
P_LOWER = 2  # 6 lower joint limits [rad]
P_UPPER = 8  # 6 upper joint limits [rad]
P_IK = 14  # the 10 Puma IK constants (ik_kernel); for IK_UR, IK_OPW the index of theirs
P_W2 = 24  # ω_n² [1/s²]
P_2ZW = 25  # 2 ζ ω_n [1/s]
P_FF = 26  # 1 when the contact force is fed forward through Jᵀ
P_HAS_IK = 27  # which compiled IK: params.IK_NONE (asked for), IK_PUMA, IK_UR or IK_OPW
P_FAMILY = 28  # first index of the family's own parameters

#: Status: computed.
DONE = SOLVED
#: Status: J is singular; call again with its pseudo-inverse in ``aux`` (A_PINV, A_HAS_PINV).
NEED_PINV = 2
#: Status: the IK of the measured pose (position in ``ask[0:3]``, the tool's rotation) is off
#: the compiled path; call again with it in ``aux`` (A_QM, A_HAS_QM).
NEED_IK_MEAS = 3
#: Status: the IK of the target (position in ``ask[0:3]``, the reference's rotation; the q_m
#: it is compared with in ``ask[3:9]``) is not given by the compiled closed form or outside the
#: joint limits; call again with it in ``aux`` (A_QREF, A_HAS_QREF).
NEED_IK_REF = 4

#: ``aux`` layout: what the caller hands in after a NEED_* status (length AUX).
A_PINV = 0  # pinv(J), 36 floats, row-major
A_QM = 36  # IK of the measured pose, 6 floats [rad]
A_QREF = 42  # IK of the target, 6 floats [rad]
A_HAS_PINV = 48  # 1 when A_PINV is given
A_HAS_QM = 49
A_HAS_QREF = 50
AUX = 51


def _family_form(k: Kernel) -> Any:
    """A family solver's compiled form (its interpreted ``py_func`` with kernels off)."""
    return k.compiled() if ENABLED else k.py_func


#: The UR and OPW families' nearest solution of (R, p), the modified law's compiled IK on
#: those arms (the same kernel as their ``ik(T, near=q)``).
_UR_NEAR = _family_form(ur.SOLVE_NEAR_REFERENCE)
_OPW_NEAR = _family_form(opw.SOLVE_NEAR_REFERENCE)

#: Rotation vector of the rotation matrix E [rad]: :func:`controllers.schemes.rotation.so3_log9`
#: compiled (its one implementation).
so3_log = njit(so3_log9)


@njit
def solve6(J: FloatArray, b: FloatArray, x: FloatArray, A: FloatArray) -> bool:
    """Solve J x = b by Gaussian elimination with partial pivoting; False if J is singular.

    ``A`` is a (6, 7) scratch array. The result is also refused (False) when not finite, so
    that the caller's Python path (LAPACK, then least squares) decides.
    """
    for i in range(6):
        for j in range(6):
            A[i, j] = J[i, j]
        A[i, 6] = b[i]
    for col in range(6):
        piv = col
        big = abs(A[col, col])
        for r in range(col + 1, 6):
            a = abs(A[r, col])
            if a > big:
                big, piv = a, r
        if big == 0.0:
            return False
        if piv != col:
            for j in range(col, 7):
                A[col, j], A[piv, j] = A[piv, j], A[col, j]
        inv = 1.0 / A[col, col]
        for r in range(col + 1, 6):
            f = A[r, col] * inv
            if f != 0.0:
                for j in range(col + 1, 7):
                    A[r, j] -= f * A[col, j]
    s = 0.0
    for i in range(5, -1, -1):
        v = A[i, 6]
        for j in range(i + 1, 6):
            v -= A[i, j] * x[j]
        x[i] = v / A[i, i]
        s += x[i]
    return s - s == 0.0


@njit
def solve_given(
    J: FloatArray, b: FloatArray, x: FloatArray, A: FloatArray, aux: FloatArray
) -> bool:
    """X = J⁻¹ b, or pinv(J)·b when the caller handed the pseudo-inverse in; False: NEED_PINV."""
    if aux[A_HAS_PINV] == 0.0:
        return solve6(J, b, x, A)
    for i in range(6):
        v = 0.0
        for j in range(6):
            v += aux[A_PINV + 6 * i + j] * b[j]
        x[i] = v
    return True


@njit
def _within(prm: FloatArray, q: FloatArray) -> bool:
    if prm[P_HAS_BOUNDS] == 0.0:
        return True
    for i in range(6):  # noqa: SIM110 (no generator in compiled code)
        if not prm[P_LOWER + i] <= q[i] <= prm[P_UPPER + i]:
            return False
    return True


@njit
def law_error(
    prm: FloatArray,
    q: FloatArray,
    J: FloatArray,
    R_ref: FloatArray,
    pr: FloatArray,
    R_m: FloatArray,
    pm: FloatArray,
    actual: bool,
    err: FloatArray,
    qref: FloatArray,
    qm: FloatArray,
    A: FloatArray,
    aux: FloatArray,
    ask: FloatArray,
) -> int:
    """The law's joint error θ_ref − θ for target (R_ref, pr), measured pose (R_m, pm).

    Customary: J⁻¹ [pr − pm; log(R_ref R_mᵀ)^∨]. Modified: IK(X_ref) − IK(X_m), IK nearest q,
    IK(X_m) = q when ``actual``. ``qref`` receives IK(X_ref) (modified), ``qm`` (6,) and
    ``A`` (6, 7) are scratch; ``aux`` holds what the caller handed in, ``ask`` (9,) what a
    NEED_* status asks for. Returns DONE or a NEED_* status.
    """
    if prm[P_LAW] == 0.0:
        e00 = R_ref[0, 0] * R_m[0, 0] + R_ref[0, 1] * R_m[0, 1] + R_ref[0, 2] * R_m[0, 2]
        e01 = R_ref[0, 0] * R_m[1, 0] + R_ref[0, 1] * R_m[1, 1] + R_ref[0, 2] * R_m[1, 2]
        e02 = R_ref[0, 0] * R_m[2, 0] + R_ref[0, 1] * R_m[2, 1] + R_ref[0, 2] * R_m[2, 2]
        e10 = R_ref[1, 0] * R_m[0, 0] + R_ref[1, 1] * R_m[0, 1] + R_ref[1, 2] * R_m[0, 2]
        e11 = R_ref[1, 0] * R_m[1, 0] + R_ref[1, 1] * R_m[1, 1] + R_ref[1, 2] * R_m[1, 2]
        e12 = R_ref[1, 0] * R_m[2, 0] + R_ref[1, 1] * R_m[2, 1] + R_ref[1, 2] * R_m[2, 2]
        e20 = R_ref[2, 0] * R_m[0, 0] + R_ref[2, 1] * R_m[0, 1] + R_ref[2, 2] * R_m[0, 2]
        e21 = R_ref[2, 0] * R_m[1, 0] + R_ref[2, 1] * R_m[1, 1] + R_ref[2, 2] * R_m[1, 2]
        e22 = R_ref[2, 0] * R_m[2, 0] + R_ref[2, 1] * R_m[2, 1] + R_ref[2, 2] * R_m[2, 2]
        r0, r1, r2 = so3_log(e00, e01, e02, e10, e11, e12, e20, e21, e22)
        d = qm  # scratch: the Cartesian error X_ref ⊖ X
        d[0] = pr[0] - pm[0]
        d[1] = pr[1] - pm[1]
        d[2] = pr[2] - pm[2]
        d[3] = r0
        d[4] = r1
        d[5] = r2
        return DONE if solve_given(J, d, err, A, aux) else NEED_PINV
    if actual:
        for i in range(6):
            qm[i] = q[i]
    elif not solve_ik(prm, R_m, pm, q, aux, A_QM, A_HAS_QM, qm):
        for i in range(3):
            ask[i] = pm[i]
        return NEED_IK_MEAS
    if not solve_ik(prm, R_ref, pr, q, aux, A_QREF, A_HAS_QREF, qref):
        for i in range(3):
            ask[i] = pr[i]
        for i in range(6):
            ask[3 + i] = qm[i]
        return NEED_IK_REF
    for i in range(6):
        err[i] = qref[i] - qm[i]
    return DONE


@njit
def solve_ik(
    prm: FloatArray,
    R: FloatArray,
    p: FloatArray,
    q: FloatArray,
    aux: FloatArray,
    at: int,
    has: int,
    out: FloatArray,
) -> bool:
    """IK of (R, p) nearest q into ``out``; False when it must be asked for.

    Handed in (``aux[at:at+6]`` when ``aux[has]``), or the compiled closed form's, inside the
    joint limits.
    """
    if aux[has] != 0.0:
        for i in range(6):
            out[i] = aux[at + i]
        return True
    kind = prm[P_HAS_IK]
    if kind == IK_NONE:
        return False
    if kind == IK_PUMA:
        c = prm[P_IK : P_IK + 10]
        return ik_near(c, R, p[0], p[1], p[2], q, out) == SOLVED and _within(prm, out)
    c = prm[int(prm[P_IK]) :]
    pose = np.zeros((4, 4))
    pose[3, 3] = 1.0
    buf = np.zeros((9, 7))  # rows a branch does not reach keep flag 0 (column 6)
    if kind == IK_UR:  # noqa: SIM108 (compiled: two solvers are two types, one call each)
        status = _UR_NEAR(c, R, p, q, pose, buf)
    else:
        status = _OPW_NEAR(c, R, p, q, pose, buf)
    if status != -1.0:  # unreachable or bad input: the law's own rule decides
        return False
    for i in range(6):
        out[i] = buf[8, i]
    return _within(prm, out)


@njit
def law_pd(
    prm: FloatArray,
    q: FloatArray,
    dq: FloatArray,
    J: FloatArray,
    M: FloatArray,
    nle: FloatArray,
    R_ref: FloatArray,
    pr: FloatArray,
    R_m: FloatArray,
    pm: FloatArray,
    actual: bool,
    v_ref: FloatArray,
    use_f: bool,
    f: FloatArray,
    qref: FloatArray,
    tau: FloatArray,
    aux: FloatArray,
    ask: FloatArray,
) -> int:
    """The law's joint error (:func:`law_error`) and the PD torque (:func:`pd_torque`)."""
    err, qm, work, A = np.empty(6), np.empty(6), np.empty(12), np.empty((6, 7))
    status = law_error(prm, q, J, R_ref, pr, R_m, pm, actual, err, qref, qm, A, aux, ask)
    if status != DONE:
        return status
    return pd_torque(prm, J, M, nle, dq, err, v_ref, use_f, f, tau, work, A, aux)


@njit
def pd_torque(
    prm: FloatArray,
    J: FloatArray,
    M: FloatArray,
    nle: FloatArray,
    dq: FloatArray,
    err: FloatArray,
    v_ref: FloatArray,
    use_f: bool,
    f: FloatArray,
    tau: FloatArray,
    work: FloatArray,
    A: FloatArray,
    aux: FloatArray,
) -> int:
    """τ = N + K_p e + K_d (J⁻¹ v_ref − θ̇) + Jᵀ [f; 0] into ``tau``; DONE or NEED_PINV.

    ``err`` is the law's joint error. ``f`` (3,) is fed forward when ``use_f``. ``work`` is
    (12,) scratch, ``A`` (6, 7) scratch, ``aux`` what the caller handed in.
    """
    w2, k = prm[P_W2], prm[P_2ZW]
    s = work[6:]
    if not solve_given(J, v_ref, s, A, aux):
        return NEED_PINV
    for i in range(6):
        m = M[i, i]
        t = m * (w2 * err[i] + k * (s[i] - dq[i])) + nle[i]
        if use_f:
            t += J[0, i] * f[0] + J[1, i] * f[1] + J[2, i] * f[2]
        tau[i] = t
    return DONE


__all__ = [
    "AUX",
    "A_HAS_PINV",
    "A_HAS_QM",
    "A_HAS_QREF",
    "A_PINV",
    "A_QM",
    "A_QREF",
    "DONE",
    "NEED_IK_MEAS",
    "NEED_IK_REF",
    "NEED_PINV",
    "P_2ZW",
    "P_FAMILY",
    "P_FF",
    "P_HAS_BOUNDS",
    "P_HAS_IK",
    "P_IK",
    "P_LAW",
    "P_LOWER",
    "P_UPPER",
    "P_W2",
    "law_error",
    "law_pd",
    "pd_torque",
    "so3_log",
    "solve6",
    "solve_given",
    "solve_ik",
]
