"""One step per scheme family — the family's filter, the law and the inner PD — written once.

Each ``*_step`` is its family's whole control law after the shared preamble (measurement
checks, the time step, the model terms and the force predictor, in
:class:`~controllers.schemes.servo.SchemeBase`), compiled with numba; with
``FORCEGUARD_KERNELS=0`` the same function runs interpreted, and its ``py_func`` is the
interpreted reference in the tests. The family's state lives in a float64 array ``st``; a step
writes it only when it returns DONE, so a step that asks for something (a NEED_* status of
:mod:`controllers.kernels.servo_kernel`: a pseudo-inverse, an IK solution) is simply called
again with the answer in ``aux``. ``qref`` receives the modified law's IK(X_ref) (the law
remembers it as its last reachable target).

Arguments shared by the three: ``prm`` (parameters, :mod:`controllers.kernels.servo_kernel`
layout), ``st``, the measured ``q``/``dq`` (6,), this step's model terms ``M`` (6, 6), ``nle``
(6,), ``J`` (6, 6), ``T`` (4, 4), the delay-compensated wrench on the tool ``w`` (6,), the
reference position ``pref`` (3,), rotation ``Rref`` (3, 3), twist ``vref`` (6,), the time
step ``dt`` [s], ``tau`` (6,) for the torque, ``aux`` (``servo_kernel.AUX``,) what the caller hands
in and ``ask`` (9,) what a NEED_* status asks for; ``fd`` is the reference wrench F_D (its
first three elements are the force set-point [N]); ``nd`` (3,) is the reference's surface
normal n (unit, pointing into the surface), or zeros when the reference has none.

**Force axes.** Each step works on the components of the force, the offsets and the
integrals along three axes a_k (the rows of :func:`force_frame`'s matrix), each on or off:
with a surface normal there is one axis, a_0 = n, so the force subspace turns with the
surface every step (the hybrid's S = I − n nᵀ); without one the axes are the base axes e_k
(all three for impedance and admittance, the configured ``force_axes`` for the hybrid). The
family's state holds the components along the axes, so an integral carries over as n turns.
"""

from __future__ import annotations

import math

import numpy as np

from controllers.kernels.jit import njit
from controllers.kernels.servo_kernel import DONE, P_FAMILY, P_FF, law_pd
from controllers.types import FloatArray


@njit
def force_frame(nd: FloatArray, m0: float, m1: float, m2: float, A: FloatArray) -> None:
    """The force axes as the rows of ``A`` (3, 4): a_k in ``A[k, :3]``, on/off in ``A[k, 3]``.

    With a surface normal (``nd`` non-zero) one axis, n; else the base axes e_k, on where
    ``m_k`` is non-zero.
    """
    for k in range(3):
        for i in range(3):
            A[k, i] = 0.0
        A[k, 3] = 0.0
    if nd[0] != 0.0 or nd[1] != 0.0 or nd[2] != 0.0:
        A[0, 0], A[0, 1], A[0, 2], A[0, 3] = nd[0], nd[1], nd[2], 1.0
        return
    A[0, 0], A[1, 1], A[2, 2] = 1.0, 1.0, 1.0
    A[0, 3] = 1.0 if m0 != 0.0 else 0.0
    A[1, 3] = 1.0 if m1 != 0.0 else 0.0
    A[2, 3] = 1.0 if m2 != 0.0 else 0.0


@njit
def _along(A: FloatArray, k: int, v: FloatArray) -> float:
    """a_k · v[:3]."""
    out: float = A[k, 0] * v[0] + A[k, 1] * v[1] + A[k, 2] * v[2]
    return out


@njit
def impedance_step(
    prm: FloatArray,
    st: FloatArray,
    q: FloatArray,
    dq: FloatArray,
    M: FloatArray,
    nle: FloatArray,
    J: FloatArray,
    T: FloatArray,
    w: FloatArray,
    pref: FloatArray,
    Rref: FloatArray,
    vref: FloatArray,
    fd: FloatArray,
    nd: FloatArray,
    dt: float,
    qref: FloatArray,
    tau: FloatArray,
    aux: FloatArray,
    ask: FloatArray,
) -> int:
    """Impedance (``ImpedanceController.compute``); family prm: 1/m, 2ζω, ω² of eq. 4.

    ``fd`` (the reference wrench) is not used: impedance control has no force set-point (the
    argument keeps the three steps' signatures equal).

    ``st`` = (e, ė): X_I − X_D [m] and its rate [m/s] along the force axes, 6 floats.
    """
    inv_m, d, k = prm[P_FAMILY], prm[P_FAMILY + 1], prm[P_FAMILY + 2]
    A = np.empty((3, 4))
    force_frame(nd, 1.0, 1.0, 1.0, A)
    buf = np.empty(18)
    e, de = buf[0:3], buf[3:6]
    for j in range(3):
        e[j], de[j] = st[j], st[3 + j]
    if dt > 0.0:
        for j in range(3):
            if A[j, 3] != 0.0:
                de[j] += dt * (inv_m * _along(A, j, w) - d * de[j] - k * e[j])
                e[j] += dt * de[j]
    p, v, f = buf[6:9], buf[9:15], buf[15:18]
    for i in range(3):
        oe = ode = 0.0
        for j in range(3):
            if A[j, 3] != 0.0:
                oe += A[j, i] * e[j]
                ode += A[j, i] * de[j]
        p[i] = pref[i] + oe
        v[i] = vref[i] + ode
        v[3 + i] = vref[3 + i]
        f[i] = -w[i]
    status = law_pd(
        prm, q, dq, J, M, nle, Rref, p, T[:3, :3], T[:3, 3], True, v, prm[P_FF] != 0.0, f,
        qref, tau, aux, ask,
    )  # fmt: skip
    if status != DONE:
        return status
    for i in range(3):
        st[i], st[3 + i] = e[i], de[i]
    return DONE


@njit
def admittance_step(
    prm: FloatArray,
    st: FloatArray,
    q: FloatArray,
    dq: FloatArray,
    M: FloatArray,
    nle: FloatArray,
    J: FloatArray,
    T: FloatArray,
    w: FloatArray,
    pref: FloatArray,
    Rref: FloatArray,
    vref: FloatArray,
    fd: FloatArray,
    nd: FloatArray,
    dt: float,
    qref: FloatArray,
    tau: FloatArray,
    aux: FloatArray,
    ask: FloatArray,
) -> int:
    """Admittance (``AdmittanceController.compute``); ``fd`` = F_D (3,) [N].

    Family prm: k_p, k_i, k_d, τ_d, max_offset, max_force_error. ``st`` = (k_i ∫E dt (3),
    filtered E (3) along the force axes, first-step flag).
    """
    kp, ki, kd = prm[P_FAMILY], prm[P_FAMILY + 1], prm[P_FAMILY + 2]
    tau_d, lim, e_max = prm[P_FAMILY + 3], prm[P_FAMILY + 4], prm[P_FAMILY + 5]
    A = np.empty((3, 4))
    force_frame(nd, 1.0, 1.0, 1.0, A)
    buf = np.empty(15)
    integral, filt, p, f, xc = buf[0:3], buf[3:6], buf[6:9], buf[9:12], buf[12:15]
    first = st[6] != 0.0
    a = dt / (tau_d + dt) if dt > 0.0 else 0.0
    ki_dt = ki * dt
    for j in range(3):
        integral[j], filt[j] = st[j], st[3 + j]
        xc[j] = 0.0
        if A[j, 3] == 0.0:
            continue
        ei = _along(A, j, fd) + _along(A, j, w)  # E = F_D − f along a_j
        x_c = kp * ei
        if first:
            filt[j] = ei
        elif dt > 0.0:
            step = a * (ei - filt[j])
            filt[j] += step
            x_c += kd * step / dt
            held = x_c + integral[j]
            if -e_max <= ei <= e_max and not (
                (held >= lim and ei > 0.0) or (held <= -lim and ei < 0.0)
            ):
                v = integral[j] + ki_dt * ei
                integral[j] = lim if v > lim else (-lim if v < -lim else v)
        x_c += integral[j]
        xc[j] = lim if x_c > lim else (-lim if x_c < -lim else x_c)
    for i in range(3):
        off = 0.0
        for j in range(3):
            if A[j, 3] != 0.0:
                off += A[j, i] * xc[j]
        p[i] = pref[i] + off
        f[i] = -w[i]
    status = law_pd(
        prm, q, dq, J, M, nle, Rref, p, T[:3, :3], T[:3, 3], True, vref, prm[P_FF] != 0.0, f,
        qref, tau, aux, ask,
    )  # fmt: skip
    if status != DONE:
        return status
    for i in range(3):
        st[i], st[3 + i] = integral[i], filt[i]
    st[6] = 0.0
    return DONE


@njit
def hybrid_step(
    prm: FloatArray,
    st: FloatArray,
    q: FloatArray,
    dq: FloatArray,
    M: FloatArray,
    nle: FloatArray,
    J: FloatArray,
    T: FloatArray,
    w: FloatArray,
    pref: FloatArray,
    Rref: FloatArray,
    vref: FloatArray,
    fd: FloatArray,
    nd: FloatArray,
    dt: float,
    qref: FloatArray,
    tau: FloatArray,
    aux: FloatArray,
    ask: FloatArray,
) -> int:
    """Hybrid (``HybridController.compute``); ``fd`` = F_D (3,) [N].

    Family prm: the force-axis mask (3, used without a surface normal), k_p, k_i,
    max_integral, contact_threshold, contact_loss_time, contact_loss_distance,
    approach_depth. ``st`` = (k_i ∫E dt along the force axes (3), in-contact flag, time below
    the threshold [s], contact losses). S = I − Σ a_j a_jᵀ over the force axes.
    """
    P = P_FAMILY
    kp, ki, lim = prm[P + 3], prm[P + 4], prm[P + 5]
    thr, loss_time, loss_dist, depth = prm[P + 6], prm[P + 7], prm[P + 8], prm[P + 9]
    A = np.empty((3, 4))
    force_frame(nd, prm[P], prm[P + 1], prm[P + 2], A)
    buf = np.empty(24)
    u, integral, p, pm, f, v_ref, fk = (
        buf[0:3], buf[3:6], buf[6:9], buf[9:12], buf[12:15], buf[15:21], buf[21:24]
    )  # fmt: skip
    # F_D's direction in the force subspace (1 along an axis where F_D is zero), the contact
    # test along it
    n2 = 0.0
    for j in range(3):
        fk[j] = _along(A, j, fd)
        if A[j, 3] != 0.0:
            n2 += fk[j] * fk[j]
    n = math.sqrt(n2)
    for i in range(3):
        ui = 0.0
        for j in range(3):
            if A[j, 3] != 0.0:
                ui += A[j, i] * (fk[j] / n if n > 0.0 else 1.0)
        u[i] = ui
    s = 0.0
    for i in range(3):
        s -= w[i] * u[i]
        integral[i] = st[i]
        p[i] = pref[i]
    touching = s > thr
    in_contact, below, losses = st[3] != 0.0, st[4], st[5]
    if not in_contact:
        if touching:
            in_contact, below = True, 0.0
    else:
        back = 0.0
        for i in range(3):
            back += (p[i] - T[i, 3]) * u[i]
        # lost: off the surface (short of X_D), or no force asked for (F_D = 0: a retract)
        if touching or (back <= loss_dist and n > 0.0):
            below = 0.0
        else:
            below += dt
            if below >= loss_time:
                in_contact, below = False, 0.0
                for i in range(3):
                    integral[i] = 0.0
                losses += 1.0
    if not in_contact:
        for i in range(3):
            p[i] += depth * u[i]
            f[i] = -w[i]
        status = law_pd(
            prm, q, dq, J, M, nle, Rref, p, T[:3, :3], T[:3, 3], True, vref, prm[P_FF] != 0.0, f,
            qref, tau, aux, ask,
        )  # fmt: skip
    else:
        ff = prm[P_FF] != 0.0
        # per force axis a_j: the PI force law (into fk), and the components of the measured
        # position, the desired position, the wrench and the reference velocity along a_j
        tk, pk, wk, vk = np.empty(3), np.empty(3), np.empty(3), np.empty(3)
        for j in range(3):
            tk[j] = A[j, 0] * T[0, 3] + A[j, 1] * T[1, 3] + A[j, 2] * T[2, 3]
            pk[j], wk[j], vk[j] = _along(A, j, p), _along(A, j, w), _along(A, j, vref)
            if A[j, 3] != 0.0:
                ej = fk[j] + wk[j]
                if dt > 0.0:
                    v = integral[j] + ki * dt * ej
                    integral[j] = lim if v > lim else (-lim if v < -lim else v)
                fk[j] = fk[j] + kp * ej + integral[j]
        for i in range(3):
            v_ref[3 + i] = vref[3 + i]
            t_f = p_f = w_f = v_f = f_f = 0.0  # the force-subspace parts (I − S)·
            for j in range(3):
                if A[j, 3] != 0.0:
                    a = A[j, i]
                    t_f += a * tk[j]
                    p_f += a * pk[j]
                    w_f += a * wk[j]
                    v_f += a * vk[j]
                    f_f += a * fk[j]
            # the measured position with its force-subspace part := the desired one
            pm[i] = (T[i, 3] - t_f) + p_f
            v_ref[i] = vref[i] - v_f
            f[i] = (-(w[i] - w_f) if ff else 0.0) + f_f
        status = law_pd(
            prm, q, dq, J, M, nle, Rref, p, T[:3, :3], pm, False, v_ref, True, f, qref, tau, aux,
            ask,
        )  # fmt: skip
    if status != DONE:
        return status
    for i in range(3):
        st[i] = integral[i]
    st[3] = 1.0 if in_contact else 0.0
    st[4] = below
    st[5] = losses
    return DONE


#: The compiled step of each scheme family, by family name.
STEPS = {"impedance": impedance_step, "admittance": admittance_step, "hybrid": hybrid_step}

__all__ = ["STEPS", "admittance_step", "force_frame", "hybrid_step", "impedance_step"]
