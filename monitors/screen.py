"""The guard's pass screen: the pass tests of the stateless monitors, checked in one go.

Most control steps are far from every limit. Instead of calling each stateless monitor's
``quick`` (a Python call, attribute look-ups and a few comparisons each), the guard first asks
the :class:`PassScreen`: one function that evaluates, on the same observation, exactly the
pass tests those ``quick`` methods evaluate, with their own precomputed thresholds:

=================  ==========================================================================
finite_values      ``obs.finite``
contact_force      ‖F‖ ≤ max_force − tolerance (covered only without per-axis limits)
cartesian_error    position error ≤ max − tol and orientation error ≤ max − tol
joint_error        IK(X_ref) known and |IK_i − q_i| ≤ max − tol − 1e-9 (unwrapped)
joint_speed        |q̇_i| ≤ min_k(limit_k − tol)
tcp_speed          ‖v_tool‖ ≤ max − tol
elbow_speed        ‖v_elbow‖ ≤ max − tol
joint_limits       lower_i + margin + tol + 1e-9 ≤ q_i ≤ upper_i − margin − tol − 1e-9
singularity        each factor ≥ (1 + tol)(1 + 1e-12)·its minimum
ik_jump            no previous IK, or |IK_i − IK_prev,i| ≤ max_jump − 1e-9 (unwrapped)
watchdog           missed ≤ max_missed
workspace          inside the box shrunk by tolerance + 1 µm (covered only without planes)
=================  ==========================================================================

(the margins: see each monitor's ``quick``). These monitors keep no history, so not calling
them has no side effect. When the screen passes, every covered monitor's ``quick`` would
have returned ``None`` (a pass); when it does not, the guard calls the covered monitors'
``quick`` one by one — the exact path, which then grades whatever is near its limit. Only
monitors of exactly these classes are covered (a subclass may judge differently); any other
monitor, and every monitor with history (force rate, torque saturation, sensor sanity), is
always called. A property test checks that the screen never passes where a covered
monitor's ``quick`` does not.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from monitors.base import Monitor, within_band
from monitors.error_bounds import CartesianErrorMonitor, JointErrorMonitor
from monitors.finite import FiniteValuesMonitor
from monitors.force import ContactForceMonitor
from monitors.limits import JointLimitsMonitor
from monitors.observation import Observation
from monitors.singularity import IkJumpMonitor, SingularityMonitor
from monitors.speed import ElbowSpeedMonitor, JointSpeedMonitor, TcpSpeedMonitor
from monitors.watchdog import WatchdogMonitor
from monitors.workspace import WorkspaceMonitor

_INF = math.inf


def _coverable(m: Monitor) -> bool:
    """Whether the screen reproduces ``m.quick``'s pass test (exact class, supported config)."""
    kind, config = type(m), getattr(m, "config", None)
    if kind is ContactForceMonitor:
        return getattr(config, "max_axis", None) is None
    if kind is WorkspaceMonitor:
        return not getattr(config, "planes", ())
    return kind in (
        FiniteValuesMonitor, CartesianErrorMonitor, JointErrorMonitor, JointSpeedMonitor,
        TcpSpeedMonitor, ElbowSpeedMonitor, JointLimitsMonitor, SingularityMonitor,
        IkJumpMonitor, WatchdogMonitor,
    )  # fmt: skip


class PassScreen:
    """The pass tests of the coverable monitors among ``monitors``, as one call.

    Thresholds of absent monitors are ±inf (their test always holds for finite values); the
    costlier tests (Cartesian error, joint error, singularity, IK jump) are skipped when
    their monitor is absent.

    Args:
        monitors: The guard's monitors (any order); the coverable ones are read.

    Attributes:
        covered: Indices into ``monitors`` of the monitors the screen stands for.
    """

    def __init__(self, monitors: Sequence[Monitor]) -> None:
        # (one monitor per class: the guard refuses duplicate ids; a second is not covered)
        by_type: dict[type, Any] = {}
        covered = []
        for i, mon in enumerate(monitors):
            if _coverable(mon) and type(mon) not in by_type:
                by_type[type(mon)] = mon
                covered.append(i)
        self.covered: tuple[int, ...] = tuple(covered)
        get = by_type.get
        m: Any = get(ContactForceMonitor)
        force = _INF if m is None else m._quick_pass
        m = get(JointSpeedMonitor)
        speed = _INF if m is None else m._quick_pass
        m = get(TcpSpeedMonitor)
        tcp = _INF if m is None else m._quick_pass
        m = get(ElbowSpeedMonitor)
        elbow = _INF if m is None else m._quick_pass
        m = get(WatchdogMonitor)
        missed = _INF if m is None else m.config.max_missed
        self._scalars: tuple[float, ...] = (force, speed, tcp, elbow, missed)
        m = get(JointLimitsMonitor)
        self._joint_box: tuple[float, ...] = (
            (-_INF,) * 6 + (_INF,) * 6 if m is None else (*m._quick_lo, *m._quick_hi)
        )
        m = get(WorkspaceMonitor)
        self._tool_box: tuple[float, ...] = (
            (-_INF,) * 3 + (_INF,) * 3 if m is None else m._quick_box
        )
        m = get(CartesianErrorMonitor)
        self._cartesian: tuple[float, float] | None = (
            None if m is None else (m._quick_position, m._quick_angle)
        )
        m = get(JointErrorMonitor)
        self._joint_error: float | None = None if m is None else m._quick_pass
        m = get(IkJumpMonitor)
        self._ik_jump: float | None = None if m is None else m._quick_pass
        m = get(SingularityMonitor)
        self._singularity: tuple[float, ...] | None = (
            None if m is None else (m.config.a2, m.config.a3, m.config.d4, *m._quick)
        )

    def __call__(self, obs: Observation) -> bool:
        """Whether every covered monitor's ``quick`` passes ``obs`` (False: ask them)."""
        force, speed, tcp, elbow, missed = self._scalars
        if not (
            obs.finite
            and obs.force_norm <= force
            and obs.tcp_speed <= tcp
            and obs.elbow_speed <= elbow
            and obs.missed <= missed
        ):
            return False
        q0, q1, q2, q3, q4, q5 = obs.q
        d0, d1, d2, d3, d4, d5 = obs.dq
        a0, a1, a2, a3, a4, a5, b0, b1, b2, b3, b4, b5 = self._joint_box
        m = -speed
        if not (  # (a NaN fails every comparison)
            a0 <= q0 <= b0 and a1 <= q1 <= b1 and a2 <= q2 <= b2
            and a3 <= q3 <= b3 and a4 <= q4 <= b4 and a5 <= q5 <= b5
            and m <= d0 <= speed and m <= d1 <= speed and m <= d2 <= speed
            and m <= d3 <= speed and m <= d4 <= speed and m <= d5 <= speed
        ):  # fmt: skip
            return False
        p0, p1, p2 = obs.tool_position
        c0, c1, c2, e0, e1, e2 = self._tool_box
        if not (c0 <= p0 <= e0 and c1 <= p1 <= e1 and c2 <= p2 <= e2):
            return False
        band = self._joint_error
        if band is not None:  # JointErrorMonitor.quick's test
            ik = obs.ik_reference
            if ik is None or not within_band(ik, obs.q, band):
                return False
        band = self._ik_jump
        if band is not None:  # IkJumpMonitor.quick's test
            ik, prev = obs.ik_reference, obs.ik_reference_prev
            if ik is not None and prev is not None and not within_band(ik, prev, band):
                return False
        sing = self._singularity
        if sing is not None:  # SingularityMonitor.quick's test
            a2, a3, d4, mw, me, ms, mm = sing
            s5 = abs(math.sin(q4))
            el = abs(d4 * math.cos(q2) + a3 * math.sin(q2))
            q23 = q1 + q2
            sh = abs(a2 * math.cos(q1) + a3 * math.cos(q23) - d4 * math.sin(q23))
            if not (s5 >= mw and el >= me and sh >= ms and el * sh * s5 >= mm):
                return False
        cart = self._cartesian
        if cart is not None:  # CartesianErrorMonitor.quick's test
            limit, angle = cart
            if not (obs.position_error <= limit and obs.orientation_error <= angle):
                return False
        return True


__all__ = ["PassScreen"]
