"""Scalar results of a run on a task file's surface (the CLI's metrics JSON).

Definitions, per control cycle, with n the surface's normal into the surface at the point
nearest the tool point (from the surface model, not from the reference), F the force the tool
applies (−wrench_true) and F_D the reference's:

* ``rms_force_error_n``: RMS over the steady part of F·n − F_D·n [N].
* ``rms_path_error_m``: RMS over the steady part of ‖(I − n nᵀ)(p_ref − p)‖ [m]: the error
  in the tangent plane (along n the force decides where the tool is).
* ``rms_tangential_force_n``: RMS over the steady part of ‖(I − n nᵀ) F‖ [N]: the force off
  the normal (the friction force when the surface has friction).
* ``rms_radial_error_m``: on a circle path, as :mod:`sim.metrics` (in surface coordinates);
  ``null`` on other paths.
* ``mean_friction_force_n``: its mean over the steady part, and ``friction_ratio`` its mean
  over the mean normal force (≈ μ when sliding).
* **Steady part**: from max(the path's full speed, contact + :data:`~sim.metrics.TRANSIENT_S`)
  to the end of full speed.
* ``peak_force_n``, ``time_to_contact_s``, ``contact_fraction``, ``diverged``, ``converged``:
  as for the circle task (:mod:`sim.metrics`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from controllers.types import FloatArray
from sim.metrics import CONTACT_ESTABLISHED_N, IN_CONTACT_N, TRANSIENT_S, outcome
from sim.tasks.runtime import SurfaceTask
from sim.trace import Trace


def _rms(x: FloatArray) -> float | None:
    return float(np.sqrt(np.mean(x * x))) if x.size else None


def surface_metrics(trace: Trace, task: SurfaceTask, *, stopped: bool = False) -> dict[str, Any]:
    """The metrics dictionary (JSON-ready) of one run on a task file; see the module docstring.

    Args:
        trace: The run.
        task: Its task.
        stopped: Whether a safety guard ended the run in a stop.
    """
    t = trace.t
    finite = bool(np.all(np.isfinite(trace.q)) and np.all(np.isfinite(trace.tool_pos)))
    n = task.normals_at(np.nan_to_num(trace.tool_pos)) if finite else np.zeros_like(trace.tool_pos)
    f = -trace.wrench_true[:, :3]
    fn = np.einsum("ij,ij->i", f, n)
    fd = np.einsum("ij,ij->i", trace.ref_wrench[:, :3], n)
    ft = np.linalg.norm(f - fn[:, None] * n, axis=1)
    d = trace.ref_pos - trace.tool_pos
    path = np.linalg.norm(d - np.einsum("ij,ij->i", d, n)[:, None] * n, axis=1)
    touched = np.flatnonzero(fn > CONTACT_ESTABLISHED_N)
    t_contact = float(t[touched[0]]) if touched.size else None
    start = task.steady_start
    if t_contact is not None:
        start = max(start, t_contact + TRANSIENT_S)
    end = min(task.steady_end, float(t[-1]))
    steady = (t >= start) & (t <= end)
    final_pos, final_ang, diverged, converged = outcome(trace, stopped=stopped)
    radial = None
    if task.curve is not None and task.curve.circle is not None:  # a circle: as sim.metrics
        cu, cv, r, _ = task.curve.circle
        u, v, _ = task.surface.project(trace.tool_pos)
        radial = _rms((np.hypot(u - cu, v - cv) - r)[steady])
    mean_fn = float(np.mean(fn[steady])) if steady.any() else 0.0
    mean_ft = float(np.mean(ft[steady])) if steady.any() else 0.0
    peak = float(np.max(np.linalg.norm(f, axis=1))) if finite else math.inf
    return {
        "scheme": trace.scheme,
        "task": task.name,
        "surface": task.surface.kind,
        "friction": task.surface.friction,
        "duration_s": round(float(t[-1] + trace.control_period), 9),
        "steady_from_s": float(start),
        "steady_to_s": float(end),
        "rms_force_error_n": _rms((fn - fd)[steady]),
        "rms_path_error_m": _rms(path[steady]),
        "rms_radial_error_m": radial,
        "rms_tangential_force_n": _rms(ft[steady]),
        "mean_friction_force_n": mean_ft,
        "friction_ratio": mean_ft / mean_fn if mean_fn > 0.0 else None,
        "peak_force_n": peak,
        "time_to_contact_s": t_contact,
        "contact_fraction": float(np.mean(fn[steady] > IN_CONTACT_N)) if steady.any() else 0.0,
        "final_position_error_m": final_pos,
        "final_orientation_error_deg": final_ang,
        "diverged": bool(diverged),
        "converged": bool(converged),
        "controller_errors": int(trace.controller_errors),
        "nonfinite_torques": int(trace.nonfinite_torques),
    }


def surface_figure(trace: Trace, task: SurfaceTask, out: Any) -> Any:
    """The path on the surface (u, v) [mm], reference and tool, and the normal force [N]."""
    from sim.plots import _pyplot

    plt = _pyplot()
    u_r, v_r, _ = task.surface.project(trace.ref_pos)
    u, v, _ = task.surface.project(trace.tool_pos)
    n = task.normals_at(trace.tool_pos)
    fn = np.einsum("ij,ij->i", -trace.wrench_true[:, :3], n)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4), dpi=120)
    a1.plot(1000 * u_r, 1000 * v_r, "k--", lw=0.8, label="reference")
    a1.plot(1000 * u, 1000 * v, lw=0.9, label="tool")
    a1.set_xlabel("u [mm]")
    a1.set_ylabel("v [mm]")
    a1.set_aspect("equal", adjustable="datalim")
    a1.legend(fontsize=7)
    a1.grid(alpha=0.3)
    a2.plot(trace.t, fn, lw=0.9, label="F·n (normal force)")
    a2.plot(trace.t, np.einsum("ij,ij->i", trace.ref_wrench[:, :3], n), "k--", lw=0.8, label="F_D")
    a2.set_xlabel("t [s]")
    a2.set_ylabel("F [N]")
    a2.legend(fontsize=7)
    a2.grid(alpha=0.3)
    fig.suptitle(f"{trace.scheme or task.family} on {task.name} ({task.surface.kind})")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out


__all__ = ["surface_figure", "surface_metrics"]
