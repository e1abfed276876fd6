"""A robot model evaluated in one compiled call: the guard's own channel.

:func:`observe` evaluates, from the measured state and a Cartesian reference, everything a
runtime monitor needs of the model: the forward kinematics of every joint frame and of the tool
point, the geometric Jacobian at the tool point, the tool twist, the elbow point, the pose
error to the reference, the IK of the reference nearest q (the arm's own compiled closed form,
:func:`controllers.kernels.servo_kernel.solve_ik`), and the model residual of the sensed wrench
by the recursive Newton–Euler algorithm. The chain is the description's (joint placements,
axes, inertials, armature, tool), so this model is a second, independent implementation of the
Pinocchio model the controllers use (its agreement with Pinocchio is tested).

Chain parameters ``mp`` (:func:`controllers.robot.compiled_model.chain_parameters` builds
them): per joint i, at ``i * JOINT``, the placement's rotation (9, row-major) and origin (3)
in the parent joint's frame, the axis (3), the mass (1), the centre of mass (3) and the inertia
about it (9, row-major) in the joint's frame, the armature (1); then the tool frame in joint
6's frame (rotation 9, origin 3) at ``TOOL`` and gravity (3) at ``GRAVITY``.
"""

from __future__ import annotations

import math

import numpy as np

from controllers.kernels.jit import njit
from controllers.kernels.servo_kernel import solve_ik
from controllers.types import FloatArray

#: Stride of one joint's parameters in ``mp``.
JOINT = 29
#: Index of the tool frame in ``mp``.
TOOL = 6 * JOINT
#: Index of the gravity vector in ``mp``.
GRAVITY = TOOL + 12
#: Length of ``mp``.
CHAIN = GRAVITY + 3

#: ``hist`` layout: the previous joint speeds (6), the torque applied since (6), 1/Δt, and flags.
H_DQ_PREV = 0
H_TAU = 6
H_INV_DT = 12
H_RESIDUAL = 13  # 1: compute the residual (a previous dq and an applied torque are there)
H_SHARED = 14  # 1: T, J, M and nle are given (the controller's terms), not computed
H_SKIP_IK = 15  # 1: the IK of the reference is given by the caller (not solved)
HIST = 16

#: ``out`` layout (after T and J, which have their own arrays).
O_TWIST = 0  # J·q̇, 6 [m/s, rad/s]
O_ELBOW = 6  # the elbow point, 3 [m]
O_POSITION_ERROR = 9  # ‖p_ref − p_tool‖ [m]
O_ANGLE = 10  # angle of R_refᵀ·R_tool [rad]
O_TCP_SPEED = 11  # ‖v‖ [m/s]
O_IK = 12  # IK of the reference nearest q, 6 [rad]
O_RESIDUAL = 18  # the model residual, 6 [N·m]
O_SCALE = 24  # max |(Jᵀ·F)_i| [N·m]
O_TOOL = 25  # the tool point, 3 [m]
OUT = 28

#: Status of :func:`observe`: the IK of the reference is in ``out``.
IK_SOLVED = 0
#: Status: the compiled closed form gives no answer (unreachable, bad input, no compiled IK):
#: the caller asks the robot's own ``ik`` (which answers or says why not).
IK_ASK = 1


@njit
def _joint_rotation(ax: float, ay: float, az: float, q: float, out: FloatArray) -> None:
    """Rotation by q [rad] about the unit axis (ax, ay, az) (Rodrigues), into ``out`` (3, 3)."""
    c, s = math.cos(q), math.sin(q)
    v = 1.0 - c
    out[0, 0] = c + ax * ax * v
    out[0, 1] = ax * ay * v - az * s
    out[0, 2] = ax * az * v + ay * s
    out[1, 0] = ay * ax * v + az * s
    out[1, 1] = c + ay * ay * v
    out[1, 2] = ay * az * v - ax * s
    out[2, 0] = az * ax * v - ay * s
    out[2, 1] = az * ay * v + ax * s
    out[2, 2] = c + az * az * v


@njit
def chain_frames(
    mp: FloatArray, q: FloatArray, Rw: FloatArray, P: FloatArray, Z: FloatArray, T: FloatArray
) -> None:
    """Forward kinematics of every joint frame and of the tool point.

    Args:
        mp: The chain parameters (module docstring).
        q: Joint positions (6,) [rad].
        Rw: Out: joint i's frame rotation in the base frame, (6, 3, 3).
        P: Out: joint i's frame origin, rows 0–5, and the tool point, row 6, (7, 3) [m].
        Z: Out: joint i's axis in the base frame, (6, 3).
        T: Out: the tool pose, (4, 4).
    """
    Rp = np.eye(3)
    pp = np.zeros(3)
    A = np.empty((3, 3))
    B = np.empty((3, 3))
    for i in range(6):
        k = i * JOINT
        for r in range(3):  # the placement: B = Rp · R_place, P_i = pp + Rp · p_place
            P[i, r] = pp[r] + Rp[r, 0] * mp[k + 9] + Rp[r, 1] * mp[k + 10] + Rp[r, 2] * mp[k + 11]
            for col in range(3):
                B[r, col] = (
                    Rp[r, 0] * mp[k + col] + Rp[r, 1] * mp[k + 3 + col] + Rp[r, 2] * mp[k + 6 + col]
                )
        ax, ay, az = mp[k + 12], mp[k + 13], mp[k + 14]
        for r in range(3):
            Z[i, r] = B[r, 0] * ax + B[r, 1] * ay + B[r, 2] * az
        _joint_rotation(ax, ay, az, q[i], A)
        for r in range(3):
            for col in range(3):
                Rw[i, r, col] = B[r, 0] * A[0, col] + B[r, 1] * A[1, col] + B[r, 2] * A[2, col]
            pp[r] = P[i, r]
        for r in range(3):
            for col in range(3):
                Rp[r, col] = Rw[i, r, col]
    k = TOOL
    for r in range(3):
        P[6, r] = pp[r] + Rp[r, 0] * mp[k + 9] + Rp[r, 1] * mp[k + 10] + Rp[r, 2] * mp[k + 11]
        for col in range(3):
            T[r, col] = (
                Rp[r, 0] * mp[k + col] + Rp[r, 1] * mp[k + 3 + col] + Rp[r, 2] * mp[k + 6 + col]
            )
        T[r, 3] = P[6, r]
        T[3, r] = 0.0
    T[3, 3] = 1.0


@njit
def _cross(a: FloatArray, b: FloatArray, out: FloatArray) -> None:
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]


@njit
def rnea(
    mp: FloatArray,
    Rw: FloatArray,
    P: FloatArray,
    Z: FloatArray,
    dq: FloatArray,
    ddq: FloatArray,
    tau: FloatArray,
) -> None:
    """τ = M(q)·q̈ + C(q, q̇)·q̇ + g(q) by the recursive Newton–Euler algorithm, into ``tau``.

    In the base frame, moments about each joint's origin; the armature adds its a_i·q̈_i.

    Args:
        mp: The chain parameters.
        Rw: Joint frame rotations, P their origins, Z their axes (:func:`chain_frames`).
        P: See ``Rw``.
        Z: See ``Rw``.
        dq: Joint speeds (6,) [rad/s].
        ddq: Joint accelerations (6,) [rad/s²].
        tau: Out: joint torques (6,) [N·m].
    """
    w = np.zeros(3)  # angular velocity of the previous link
    dw = np.zeros(3)  # its angular acceleration
    a = np.empty(3)  # linear acceleration of the current joint's origin (gravity: a₀ = −g)
    for r in range(3):
        a[r] = -mp[GRAVITY + r]
    F = np.empty((6, 3))  # force on link i (about its centre of mass)
    N = np.empty((6, 3))  # moment on link i about its centre of mass
    C = np.empty((6, 3))  # centre of mass of link i relative to joint i's origin, base frame
    t1 = np.empty(3)
    t2 = np.empty(3)
    d = np.empty(3)
    Iw = np.empty(3)
    for i in range(6):
        k = i * JOINT
        if i > 0:  # the origin of joint i is fixed in link i − 1
            for r in range(3):
                d[r] = P[i, r] - P[i - 1, r]
            _cross(dw, d, t1)
            _cross(w, d, t2)
            _cross(w, t2, d)
            for r in range(3):
                a[r] += t1[r] + d[r]
        zi = Z[i]
        _cross(w, zi, t1)  # ω_{i−1} × z_i
        for r in range(3):
            dw[r] += zi[r] * ddq[i] + t1[r] * dq[i]
            w[r] += zi[r] * dq[i]
        R = Rw[i]
        for r in range(3):
            C[i, r] = R[r, 0] * mp[k + 16] + R[r, 1] * mp[k + 17] + R[r, 2] * mp[k + 18]
        _cross(dw, C[i], t1)
        _cross(w, C[i], t2)
        _cross(w, t2, d)
        m = mp[k + 15]
        for r in range(3):
            F[i, r] = m * (a[r] + t1[r] + d[r])
        # the inertia in the base frame, I = R I_local Rᵀ, applied to ω and ω̇
        for r in range(3):
            s_w = 0.0
            s_dw = 0.0
            for j in range(3):
                i_rj = 0.0
                for u in range(3):
                    for v in range(3):
                        i_rj += R[r, u] * mp[k + 19 + 3 * u + v] * R[j, v]
                s_w += i_rj * w[j]
                s_dw += i_rj * dw[j]
            Iw[r] = s_w
            N[i, r] = s_dw
        _cross(w, Iw, t1)
        for r in range(3):
            N[i, r] += t1[r]
    f = np.zeros(3)
    n = np.zeros(3)
    for i in range(5, -1, -1):
        # n_i = N_i + c_i × F_i + n_{i+1} + (p_{i+1} − p_i) × f_{i+1}, f_i = F_i + f_{i+1}
        if i < 5:
            for r in range(3):
                d[r] = P[i + 1, r] - P[i, r]
            _cross(d, f, t1)
            for r in range(3):
                n[r] += t1[r]
        _cross(C[i], F[i], t2)
        for r in range(3):
            n[r] += N[i, r] + t2[r]
            f[r] += F[i, r]
        zi = Z[i]
        tau[i] = n[0] * zi[0] + n[1] * zi[1] + n[2] * zi[2] + mp[i * JOINT + 28] * ddq[i]


@njit
def observe(
    mp: FloatArray,
    ikp: FloatArray,
    q: FloatArray,
    dq: FloatArray,
    wrench: FloatArray,
    R_ref: FloatArray,
    p_ref: FloatArray,
    hist: FloatArray,
    T: FloatArray,
    J: FloatArray,
    M: FloatArray,
    nle: FloatArray,
    out: FloatArray,
) -> int:
    """The model's part of one observation, into ``T``, ``J`` and ``out`` (module docstring).

    Args:
        mp: The chain parameters.
        ikp: The arm's compiled IK parameters (:func:`controllers.kernels.params.servo_params`
            layout; joint limits not applied).
        q: Measured joint positions (6,) [rad].
        dq: Measured joint speeds (6,) [rad/s].
        wrench: Sensed wrench [force; moment] (6,) [N, N·m].
        R_ref: The reference's rotation (3, 3).
        p_ref: The reference's position (3,) [m].
        hist: The previous step's dq, the torque applied since, 1/Δt and the flags (``H_*``);
            ``hist[H_DQ_PREV:]`` is set to ``dq`` for the next step.
        T: The tool pose (4, 4): out, or in when ``hist[H_SHARED]`` (the controller's).
        J: The Jacobian at the tool point (6, 6), rows [v; ω]: out, or in when shared.
        M: The controller's M(q) (6, 6) when shared (else unused).
        nle: The controller's C(q, q̇)q̇ + g(q) (6,) when shared (else unused).
        out: Out: the ``O_*`` quantities, (OUT,).

    Returns:
        :data:`IK_SOLVED`, or :data:`IK_ASK` (also when ``hist[H_SKIP_IK]``).
    """
    shared = hist[H_SHARED] != 0.0
    Rw = np.empty((6, 3, 3))
    P = np.empty((7, 3))
    Z = np.empty((6, 3))
    if not shared:
        chain_frames(mp, q, Rw, P, Z, T)
        for i in range(6):  # J_i = [z_i × (p_tool − p_i); z_i]
            ex = P[6, 0] - P[i, 0]
            ey = P[6, 1] - P[i, 1]
            ez = P[6, 2] - P[i, 2]
            zx, zy, zz = Z[i, 0], Z[i, 1], Z[i, 2]
            J[0, i] = zy * ez - zz * ey
            J[1, i] = zz * ex - zx * ez
            J[2, i] = zx * ey - zy * ex
            J[3, i] = zx
            J[4, i] = zy
            J[5, i] = zz
        for r in range(3):
            out[O_ELBOW + r] = P[2, r]
    else:
        chain_frames(mp, q, Rw, P, Z, np.empty((4, 4)))  # (the elbow point only)
        for r in range(3):
            out[O_ELBOW + r] = P[2, r]
    for r in range(6):
        s = 0.0
        for j in range(6):
            s += J[r, j] * dq[j]
        out[O_TWIST + r] = s
    for r in range(3):
        out[O_TOOL + r] = T[r, 3]
    out[O_TCP_SPEED] = math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2])
    ex, ey, ez = p_ref[0] - T[0, 3], p_ref[1] - T[1, 3], p_ref[2] - T[2, 3]
    out[O_POSITION_ERROR] = math.sqrt(ex * ex + ey * ey + ez * ez)
    tr = 0.0
    for r in range(3):
        for j in range(3):
            tr += R_ref[r, j] * T[r, j]
    cos = 0.5 * (tr - 1.0)
    if -1.0 <= cos <= 1.0:  # (clamped against round-off; a NaN stays NaN)
        out[O_ANGLE] = math.acos(cos)
    elif cos != cos:
        out[O_ANGLE] = math.nan
    else:
        out[O_ANGLE] = 0.0 if cos > 1.0 else math.pi
    status = IK_ASK
    if hist[H_SKIP_IK] == 0.0:
        ik = np.empty(6)
        if solve_ik(ikp, R_ref, p_ref, q, np.zeros(1), 0, 0, ik):
            for i in range(6):
                out[O_IK + i] = ik[i]
            status = IK_SOLVED
    if hist[H_RESIDUAL] != 0.0:
        inv_dt = hist[H_INV_DT]
        ddq = np.empty(6)
        for i in range(6):
            ddq[i] = (dq[i] - hist[H_DQ_PREV + i]) * inv_dt
        b = np.empty(6)
        if shared:  # M·q̈ + nle from the controller's terms
            for r in range(6):
                s = nle[r]
                for j in range(6):
                    s += M[r, j] * ddq[j]
                b[r] = s
        else:
            rnea(mp, Rw, P, Z, dq, ddq, b)
        scale = 0.0
        for i in range(6):
            jtf = 0.0
            for r in range(6):
                jtf += J[r, i] * wrench[r]
            out[O_RESIDUAL + i] = b[i] - hist[H_TAU + i] - jtf
            scale = max(scale, abs(jtf))
        out[O_SCALE] = scale
    for i in range(6):
        hist[H_DQ_PREV + i] = dq[i]
    return status


__all__ = [
    "CHAIN",
    "GRAVITY",
    "HIST",
    "IK_ASK",
    "IK_SOLVED",
    "JOINT",
    "OUT",
    "TOOL",
    "chain_frames",
    "observe",
    "rnea",
]
