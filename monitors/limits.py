"""Joint position limits with a margin, and torque command limits."""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass

from monitors.base import (
    PASS,
    MonitorBase,
    count,
    new_verdict,
    positive,
    scale,
    stop_reaction,
    tolerance,
)
from monitors.errors import InvalidLimit
from monitors.observation import Observation
from monitors.presets import UR_TOLERANCE_JOINT_POSITION
from monitors.verdict import Reaction, Verdict


@dataclass(frozen=True)
class JointLimitsConfig:
    """Joint position limits, kept with a margin.

    The monitor grades the smallest distance to a hard limit, d = min_i min(q_i − lower_i,
    upper_i − q_i): d ≥ margin + tolerance passes, margin ≤ d < margin + tolerance reduces,
    d < margin stops.

    Attributes:
        lower: Hard lower limits, 6 values [rad].
        upper: Hard upper limits, 6 values [rad].
        margin: Distance to a hard limit that is never entered [rad] (default 5°).
        tolerance: Band above the margin [rad] (default 5°, UR's joint-position tolerance).
        stop: Reaction inside the margin (default STOP0, as UR does).
        limit_scale: Reduction inside the band.
    """

    lower: tuple[float, ...]
    upper: tuple[float, ...]
    margin: float = math.radians(5.0)
    tolerance: float = UR_TOLERANCE_JOINT_POSITION
    stop: Reaction = Reaction.STOP0
    limit_scale: float = 0.5

    def __post_init__(self) -> None:
        if len(self.lower) != 6 or len(self.upper) != 6:
            raise InvalidLimit("JointLimitsConfig.lower/upper", (self.lower, self.upper), "6 each")
        positive("JointLimitsConfig.margin", self.margin)
        if not (math.isfinite(self.tolerance) and self.tolerance >= 0):
            tolerance("JointLimitsConfig.tolerance", self.tolerance, math.inf)
        for i, (lo, hi) in enumerate(zip(self.lower, self.upper, strict=True)):
            if not (math.isfinite(lo) and math.isfinite(hi) and hi - lo > 2 * self.margin):
                raise InvalidLimit(
                    f"JointLimitsConfig.upper[{i}]", hi, f"finite and > lower + 2·margin = "
                    f"{lo + 2 * self.margin:.4g}"
                )  # fmt: skip
        stop_reaction("JointLimitsConfig.stop", self.stop)
        scale("JointLimitsConfig.limit_scale", self.limit_scale)


class JointLimitsMonitor(MonitorBase):
    """SF-JOINT-LIMITS: the joint nearest its hard limit is graded. Latency 1 cycle."""

    monitor_id = "joint_limits"
    safety_function_id = "SF-JOINT-LIMITS"

    def __init__(self, config: JointLimitsConfig) -> None:
        self.config = config
        self._lo = [float(v) for v in config.lower]
        self._hi = [float(v) for v in config.upper]
        # lower + margin + tolerance ≤ q ≤ upper − margin − tolerance, widened by 1e-9 rad
        # against the round-off of the sums: inside, every joint passes
        band = config.margin + config.tolerance + 1e-9
        self._quick_lo = [v + band for v in self._lo]
        self._quick_hi = [v - band for v in self._hi]

    def quick(self, obs: Observation) -> Verdict | None:
        """:meth:`check` for the guard's fast path (``None``: a pass)."""
        q0, q1, q2, q3, q4, q5 = obs.q
        a0, a1, a2, a3, a4, a5 = self._quick_lo
        b0, b1, b2, b3, b4, b5 = self._quick_hi
        if (  # (a NaN fails every comparison: the full check then)
            a0 <= q0 <= b0 and a1 <= q1 <= b1 and a2 <= q2 <= b2
            and a3 <= q3 <= b3 and a4 <= q4 <= b4 and a5 <= q5 <= b5
        ):  # fmt: skip
            return None
        return self.check(obs)

    def check(self, obs: Observation) -> Verdict:
        """Grade the smallest distance to a hard joint limit [rad]."""
        c = self.config
        q = obs.q
        below = list(map(operator.sub, q, self._lo))  # q − lower
        above = list(map(operator.sub, self._hi, q))  # upper − q
        d = min(min(below), min(above))
        if d >= c.margin + c.tolerance:
            return new_verdict(
                Verdict, (self.monitor_id, self.safety_function_id, PASS, d, c.margin, "", 1.0)
            )
        if d != d:  # NaN: find it, it never passes
            d = -math.inf
        i = below.index(d) if d in below else (above.index(d) if d in above else 0)
        return self._grade_low(
            d,
            c.margin,
            c.tolerance,
            c.stop,
            f"joint {i + 1} distance to limit [rad]",
            c.limit_scale,
        )


@dataclass(frozen=True)
class TorqueLimitConfig:
    """Torque command limits.

    The guard always clips its output to the limits (the actuator's range), so a request
    beyond them is already bounded; saturation is normal for a few cycles (a start from an
    off-pose, a contact onset). This monitor grades the wrapped controller's raw request
    r = max_i |τ_i| / τ_max,i and asks for the stop when r > 1 for more than
    ``max_saturated_cycles`` consecutive cycles: the controller has lost authority (a
    runaway, a lost actuator, an unreachable demand).

    Attributes:
        max_torque: Limits, 6 values [N·m] (default: the robot's).
        max_saturated_cycles: Consecutive saturated cycles tolerated (default 200 = 0.2 s,
            above the longest start-up saturation of the six nominal tasks).
        stop: Reaction after that (default STOP1).
    """

    max_torque: tuple[float, ...]
    max_saturated_cycles: int = 200
    stop: Reaction = Reaction.STOP1

    def __post_init__(self) -> None:
        if len(self.max_torque) != 6:
            raise InvalidLimit("TorqueLimitConfig.max_torque", self.max_torque, "6 limits [N·m]")
        for i, v in enumerate(self.max_torque):
            positive(f"TorqueLimitConfig.max_torque[{i}]", v)
        count("TorqueLimitConfig.max_saturated_cycles", self.max_saturated_cycles)
        stop_reaction("TorqueLimitConfig.stop", self.stop)


class TorqueLimitMonitor(MonitorBase):
    """SF-TORQUE-LIMIT: persistent saturation of the torque request.

    Latency: the request is seen one cycle after it is made, and the stop comes after
    ``max_saturated_cycles`` further cycles: (max_saturated_cycles + 2) cycles.
    """

    monitor_id = "torque_limit"
    safety_function_id = "SF-TORQUE-LIMIT"

    def __init__(self, config: TorqueLimitConfig) -> None:
        self.config = config
        self._inv = [1.0 / float(v) for v in config.max_torque]
        # |τ_k| ≤ τ_max,k·(1 − 1e-12) puts the rounded ratio |τ_k·(1/τ_max,k)| below 1 for sure
        # (two roundings add ≈ 2e-16): the pass test without computing the ratio
        self._safe = tuple(
            x for v in config.max_torque for x in (-v * (1 - 1e-12), v * (1 - 1e-12))
        )
        self.latency_cycles = config.max_saturated_cycles + 2
        self.reset()

    def reset(self) -> None:
        """Forget the saturation count."""
        self._saturated = 0
        self._ratio = 0.0  # the latest request ratio that passed…
        self._request: list[float] | None = None  # …or the request it is yet to be computed of

    def check(self, obs: Observation) -> Verdict:
        """Count consecutive saturated cycles; stop beyond the tolerated number."""
        v = self.quick(obs)
        return self.passed(obs) if v is None else v

    def ratio(self, tau: list[float]) -> float:
        """max_k |τ_k| / τ_max,k of a request ``tau`` (6 floats [N·m]); NaN if τ_0 is NaN."""
        # |τ_k|·(1/τ_max,k) == |τ_k·(1/τ_max,k)| exactly (IEEE products are sign-symmetric);
        # max_k |r_k| as max(r_k, −r_k) (no abs calls; the same result, NaN included: a NaN
        # first wins, a NaN later never does, as with abs)
        t0, t1, t2, t3, t4, t5 = tau
        i0, i1, i2, i3, i4, i5 = self._inv
        r0, r1, r2, r3, r4, r5 = t0 * i0, t1 * i1, t2 * i2, t3 * i3, t4 * i4, t5 * i5
        return max(r0, -r0, r1, -r1, r2, -r2, r3, -r3, r4, -r4, r5, -r5)

    def quick(self, obs: Observation) -> Verdict | None:
        """:meth:`check` without building a pass verdict (``None``; see :meth:`passed`)."""
        tau = obs.tau_request
        if tau is None:
            self._ratio, self._request = 0.0, None
            return None
        t0, t1, t2, t3, t4, t5 = tau
        a0, b0, a1, b1, a2, b2, a3, b3, a4, b4, a5, b5 = self._safe
        if (  # well within every limit (the usual case): the ratio only when asked for
            a0 <= t0 <= b0 and a1 <= t1 <= b1 and a2 <= t2 <= b2
            and a3 <= t3 <= b3 and a4 <= t4 <= b4 and a5 <= t5 <= b5
        ):  # fmt: skip
            self._saturated = 0
            self._request = tau
            return None
        r = self.ratio(tau)
        self._ratio, self._request = r, None
        if r <= 1.0:
            self._saturated = 0
            return None
        self._saturated += 1
        if self._saturated > self.config.max_saturated_cycles or r != r:
            return self._stop(
                self.config.stop, r, 1.0, f"torque request saturated for {self._saturated} cycles"
            )
        return None

    def passed(self, obs: Observation) -> Verdict:
        """The pass verdict of the latest :meth:`quick`."""
        r = self._ratio if self._request is None else self.ratio(self._request)
        return new_verdict(
            Verdict, (self.monitor_id, self.safety_function_id, PASS, r, 1.0, "", 1.0)
        )


__all__ = ["JointLimitsConfig", "JointLimitsMonitor", "TorqueLimitConfig", "TorqueLimitMonitor"]
