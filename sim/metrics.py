"""Scalar results of a circle-task run (the CLI's metrics JSON) and the sweep's convergence test.

Definitions (F = force the tool applies to the wall along its normal, +X, = −wrench_true_x):

* ``time_to_contact_s``: first time F > :data:`CONTACT_ESTABLISHED_N` (``null`` if never).
* **Steady part**: t ≥ max(task.steady_start, time_to_contact + :data:`TRANSIENT_S`) —
  the reference moves at full speed and the contact transient (≤ 0.5 s) is over. Without
  contact the steady part starts at task.steady_start.
* ``rms_radial_error_m``: RMS over the steady part of | ‖(y, z) − c‖ − D/2 |.
* ``rms_force_error_n``: RMS over the steady part of F − F_D (F_D = 0 for impedance).
* ``peak_force_n``: largest ‖force‖ over the whole run.
* ``contact_fraction``: share of the steady part with F > :data:`IN_CONTACT_N`.
* ``diverged``: the loop diverged (non-finite state, a joint above 50 rad/s, MuJoCo's
  instability warning) or ended more than :data:`DIVERGED_POSITION_M` /
  :data:`DIVERGED_ANGLE_DEG` away from the reference. A run that a safety guard stopped on
  purpose (``stopped=True``) holds its stop pose while the reference moves on, so for it only
  the instability criteria count.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from controllers.types import FloatArray
from sim.loop import Trace
from sim.task import CircleTask

#: Force that establishes contact [N].
CONTACT_ESTABLISHED_N = 1.0
#: Force above which the tip counts as touching [N].
IN_CONTACT_N = 0.1
#: Contact transient excluded from the steady part [s].
TRANSIENT_S = 0.5
#: Final position error beyond which a run has diverged [m].
DIVERGED_POSITION_M = 0.1
#: Final orientation error beyond which a run has diverged [deg].
DIVERGED_ANGLE_DEG = 30.0
#: Convergence test of the sweep: over the last ``CONVERGED_WINDOW_S``, position and orientation
#: errors stay below these bounds [m], [deg].
CONVERGED_POSITION_M = 0.01
CONVERGED_ANGLE_DEG = 3.0
CONVERGED_WINDOW_S = 0.25


def orientation_error_deg(trace: Trace) -> FloatArray:
    """Angle of R_ref Rᵀ per row [deg]."""
    prod = np.einsum("nij,nkj->nik", trace.ref_rot, trace.tool_rot)
    c = np.clip((np.trace(prod, axis1=1, axis2=2) - 1.0) / 2.0, -1.0, 1.0)
    out: FloatArray = np.degrees(np.arccos(c))
    return out


def position_error_m(trace: Trace) -> FloatArray:
    """‖p_ref − p‖ per row [m]."""
    out: FloatArray = np.linalg.norm(trace.ref_pos - trace.tool_pos, axis=1)
    return out


def _rms(x: FloatArray) -> float | None:
    return float(np.sqrt(np.mean(x * x))) if x.size else None


def outcome(trace: Trace, *, stopped: bool = False) -> tuple[float, float, bool, bool]:
    """The run's final position [m] and orientation [deg] errors, ``diverged``, ``converged``.

    See the module docstring (``diverged``; the sweep's convergence test).
    """
    t = trace.t
    finite = bool(np.all(np.isfinite(trace.q)) and np.all(np.isfinite(trace.tool_pos)))
    pos_err = position_error_m(trace)
    ang_err = orientation_error_deg(trace)
    final_pos = float(pos_err[-1]) if finite else math.inf
    final_ang = float(ang_err[-1]) if finite else math.inf
    unstable = not math.isnan(trace.diverged_at) or not finite
    diverged = unstable or (
        not stopped and (final_pos > DIVERGED_POSITION_M or final_ang > DIVERGED_ANGLE_DEG)
    )
    window = t >= t[-1] - CONVERGED_WINDOW_S
    converged = (
        not diverged
        and float(np.max(pos_err[window])) <= CONVERGED_POSITION_M
        and float(np.max(ang_err[window])) <= CONVERGED_ANGLE_DEG
    )
    return final_pos, final_ang, bool(diverged), bool(converged)


def compute_metrics(trace: Trace, task: CircleTask, *, stopped: bool = False) -> dict[str, Any]:
    """The metrics dictionary (JSON-ready) of one run; see the module docstring.

    Args:
        trace: The run.
        task: Its task.
        stopped: Whether a safety guard ended the run in a stop (the final-error criteria of
            ``diverged`` then do not apply).
    """
    t = trace.t
    force = -trace.wrench_true[:, 0]
    finite = bool(np.all(np.isfinite(trace.q)) and np.all(np.isfinite(trace.tool_pos)))
    touched = np.flatnonzero(force > CONTACT_ESTABLISHED_N)
    t_contact = float(t[touched[0]]) if touched.size else None
    steady_from = task.steady_start
    if t_contact is not None:
        steady_from = max(steady_from, t_contact + TRANSIENT_S)
    steady = t >= steady_from
    yz = trace.tool_pos[:, 1:] - np.asarray(task.center)
    radial = np.hypot(yz[:, 0], yz[:, 1]) - task.radius
    f_err = force - trace.ref_wrench[:, 0]
    final_pos, final_ang, diverged, converged = outcome(trace, stopped=stopped)
    peak = float(np.max(np.linalg.norm(trace.wrench_true[:, :3], axis=1))) if finite else math.inf
    return {
        "scheme": trace.scheme,
        "duration_s": round(float(t[-1] + trace.control_period), 9),
        "steady_from_s": float(steady_from),
        "rms_radial_error_m": _rms(radial[steady]),
        "rms_force_error_n": _rms(f_err[steady]),
        "peak_force_n": peak,
        "time_to_contact_s": t_contact,
        "contact_fraction": float(np.mean(force[steady] > IN_CONTACT_N)) if steady.any() else 0.0,
        "mean_force_last_s_n": float(np.mean(force[t >= t[-1] - 1.0])),
        "final_position_error_m": final_pos,
        "final_orientation_error_deg": final_ang,
        "diverged": bool(diverged),
        "converged": bool(converged),
        "controller_errors": int(trace.controller_errors),
        "nonfinite_torques": int(trace.nonfinite_torques),
    }


__all__ = [
    "CONTACT_ESTABLISHED_N",
    "CONVERGED_ANGLE_DEG",
    "CONVERGED_POSITION_M",
    "CONVERGED_WINDOW_S",
    "DIVERGED_ANGLE_DEG",
    "DIVERGED_POSITION_M",
    "IN_CONTACT_N",
    "TRANSIENT_S",
    "compute_metrics",
    "orientation_error_deg",
    "outcome",
    "position_error_m",
]
