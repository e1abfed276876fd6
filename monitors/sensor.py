"""Force-sensor sanity: out of range, stale, frozen, spikes, excessive noise."""

from __future__ import annotations

import math
from dataclasses import dataclass

from monitors.base import (
    PASS,
    MonitorBase,
    count,
    duration,
    new_verdict,
    positive,
    scale,
    stop_reaction,
)
from monitors.observation import Observation
from monitors.verdict import Reaction, Verdict


@dataclass(frozen=True)
class SensorSanityConfig:
    """Plausibility limits of the force/torque sensor signal.

    Attributes:
        force_range: Measuring range of the sensor's force ‖F‖ [N]; beyond it the reading is
            saturated or broken (default 500 N).
        moment_range: Range of the sensor's moment ‖M‖ [N·m] (default 50 N·m).
        stale_deadline: A sample older than this (t − stamp) is stale [s] (default 5 ms =
            5 cycles at 1 kHz).
        frozen_cycles: Consecutive cycles with a bit-identical force while ‖F‖ ≥
            ``frozen_min_force`` that mean a frozen signal (default 10). A live sensor in
            contact never repeats its reading exactly; free space reads exactly 0.
        frozen_min_force: See above [N] (default 1 N).
        spike_jump: A spike is a one-sample jump ‖F_k − F_(k−1)‖ larger than this that comes
            back (‖F_(k+1) − F_(k−1)‖ < spike_jump / 2) at the next sample [N] (default
            60 N). A jump out of free space (‖F_(k−1)‖ < ``frozen_min_force``) into a
            contact that stays (‖F_(k+1)‖ ≥ ``frozen_min_force``) is a contact onset, not a
            spike: striking a surface at 0.2 m/s, the plate's and the tool's masses are
            stopped within about one sample, and the sampled force peaks for that sample
            (25-110 N on every built-in arm, the Puma included, depending on where in the
            sampling period the impact falls). A spike in contact, or one in free space that
            comes back to 0, is still one.
        max_noise: Limit on the noise standard deviation per force component [N], estimated
            from second differences (blind to ramps): σ² ≈ EWMA(‖F_k − 2F_(k−1) +
            F_(k−2)‖²) / 18 for white noise on 3 axes, each sample's contribution capped at
            (2·max_noise)²·18 so that a burst of kinks (a bouncing contact onset) cannot
            trip it (default 4 N; the nominal contact onsets reach 2.5 N, the noise
            example is 8 N).
        noise_time_constant: Time constant of that EWMA [s] (default 50 ms).
        max_residual: Limit on the low-passed model residual max_i |r̄_i| [N·m], plus
            ``residual_relative`` × max_i |(JᵀF)_i| (see
            :attr:`monitors.Observation.residual`): the sensed wrench must agree with the one
            the joint torques and the rigid-body model imply. This is what sees a bias or
            gain error, an actuator that does not deliver the commanded torque, and an
            unmodelled payload — no other check can (default 5 N·m: 3× the largest value of
            the six nominal tasks, 1.6 N·m at a contact onset).
        residual_relative: The part of the limit proportional to the sensed load (default
            0.05: model and sampling errors grow with the force; a wall pushed into the tool
            at 0.2 m/s with 180 N gives 6.6 N·m, 4 %).
        residual_reach: …plus this lever arm [m] times the low-passed sample-to-sample force
            change: a force sampled at the end of a cycle is up to one cycle out of step with
            the motion over the cycle (default 0.9 m, the rtb Puma's reach).
        residual_time_constant: Time constant of the residual's low-pass [s] (default 30 ms:
            long enough that the force-sampling transients of a contact impact do not trip it).
        residual_stop: Reaction to a residual above its limit out of contact (default
            STOP0: the disagreement may be an actuator that does not deliver, so a controlled
            stop cannot be relied on; the brakes hold).
        residual_contact_stop: Reaction to a residual above its limit while in contact
            (sensed ‖F‖ > ``residual_contact_force``) with the force signal otherwise healthy
            — the residual is checked last, so range, stale, frozen, spike and noise have all
            passed at that sample (default STOP1). Braking a robot in contact (STOP0) clamps
            whatever it touches when that still moves (a wall pushed into the tool at
            0.2 m/s reached 747 N with the brakes on); a controlled stop lets the guard back
            the tool off first (:class:`monitors.GuardConfig` ``contact_release``). The
            actuator-fault cause stays bounded: the guard's hold monitoring turns a stop
            that does not hold (tool > ``suspect_hold_tolerance`` off the stop pose) into
            STOP0, and STOP1 removes torque by ``stop1_timeout`` at the latest. IEC 60204-1
            §9.2.2: category 1 is a controlled stop with power removed at standstill.
        residual_contact_force: See above [N] (default 25 N: the UR e-Series safety limit
            "tool force (clamping force)" tolerance, PolyScope 5 manual). A brake holding less
            is no clamping hazard (the ISO/TS 15066 quasi-static limits are 65-220 N), so
            below it STOP0 stays, the safer choice for the actuator and payload causes:
            measured on the fault scenarios with 2 N instead, a 10 %-gain sensor (true
            40-50 N, read 4-5 N) overshot 12 N more in a controlled stop than braked, and a
            25 kg payload sagged 67 mm under control (hold monitoring at 50 mm).
        stop: Reaction to the other checks (default STOP1).
    """

    force_range: float = 500.0
    moment_range: float = 50.0
    stale_deadline: float = 5e-3
    frozen_cycles: int = 10
    frozen_min_force: float = 1.0
    spike_jump: float = 60.0
    max_noise: float = 4.0
    noise_time_constant: float = 0.05
    max_residual: float = 5.0
    residual_relative: float = 0.05
    residual_reach: float = 0.9
    residual_time_constant: float = 0.03
    residual_stop: Reaction = Reaction.STOP0
    residual_contact_stop: Reaction = Reaction.STOP1
    residual_contact_force: float = 25.0
    stop: Reaction = Reaction.STOP1
    limit_scale: float = 0.5

    def __post_init__(self) -> None:
        positive("SensorSanityConfig.force_range", self.force_range)
        positive("SensorSanityConfig.moment_range", self.moment_range)
        duration("SensorSanityConfig.stale_deadline", self.stale_deadline)
        count("SensorSanityConfig.frozen_cycles", self.frozen_cycles, minimum=2)
        positive("SensorSanityConfig.frozen_min_force", self.frozen_min_force)
        positive("SensorSanityConfig.spike_jump", self.spike_jump)
        positive("SensorSanityConfig.max_noise", self.max_noise)
        duration("SensorSanityConfig.noise_time_constant", self.noise_time_constant)
        positive("SensorSanityConfig.max_residual", self.max_residual)
        if not (math.isfinite(self.residual_relative) and 0 <= self.residual_relative < 1):
            scale("SensorSanityConfig.residual_relative", self.residual_relative)
        positive("SensorSanityConfig.residual_reach", self.residual_reach)
        duration("SensorSanityConfig.residual_time_constant", self.residual_time_constant)
        stop_reaction("SensorSanityConfig.residual_stop", self.residual_stop)
        stop_reaction("SensorSanityConfig.residual_contact_stop", self.residual_contact_stop)
        positive("SensorSanityConfig.residual_contact_force", self.residual_contact_force)
        stop_reaction("SensorSanityConfig.stop", self.stop)
        scale("SensorSanityConfig.limit_scale", self.limit_scale)


class SensorSanityMonitor(MonitorBase):
    """SF-SENSOR-SANITY: the first failing plausibility check asks for the stop.

    Latencies (cycles of period Δt): out of range 1, spike 2; stale
    ceil(stale_deadline/Δt) + 1; frozen ``frozen_cycles``; noise about 3 time constants
    (the EWMA reaches 95 %) — the stated latency is the largest of these.
    """

    monitor_id = "sensor_sanity"
    safety_function_id = "SF-SENSOR-SANITY"
    checks_sensor = True

    def __init__(self, config: SensorSanityConfig | None = None) -> None:
        self.config = c = config or SensorSanityConfig()
        self._cap = 18.0 * (2.0 * c.max_noise) ** 2
        # the config as one tuple: read with one unpacking on the hot path
        self._k = (
            c.force_range, c.moment_range, c.stale_deadline, c.frozen_min_force,
            c.frozen_cycles - 1, c.spike_jump, 0.5 * c.spike_jump, c.noise_time_constant,
            self._cap, c.max_noise, c.residual_time_constant, c.max_residual,
            c.residual_relative, c.residual_reach,
        )  # fmt: skip
        self.reset()

    def latency(self, control_period: float) -> float:
        """Worst-case detection latency [s] over the checks (for a violation 2× the limit)."""
        c = self.config
        stale = (math.ceil(c.stale_deadline / control_period) + 1) * control_period
        frozen = c.frozen_cycles * control_period
        noise = 3.0 * c.noise_time_constant + control_period
        residual = math.log(2.0) * c.residual_time_constant + 2 * control_period
        return max(stale, frozen, noise, residual)

    def reset(self) -> None:
        """Forget the frozen counter and the noise estimate."""
        self._same = 0
        self._noise2 = 0.0
        self._pp: list[float] | None = None  # the force two samples back
        self._jumped = False  # the previous sample jumped by more than spike_jump
        self._res = [0.0] * 6  # low-passed model residual [N·m]
        self._dforce = 0.0  # low-passed ‖F_k − F_(k−1)‖ [N]
        self.residual = 0.0  # its largest component, for inspection
        self._measured, self._pass_limit = 0.0, self.config.spike_jump  # the latest pass verdict's
        self._dt, self._gains = math.nan, (0.0, 0.0)  # Δt and its (noise, residual) EWMA gains

    def check(self, obs: Observation) -> Verdict:
        """Range, stale, frozen, spike, noise and model-residual checks, in that order."""
        v = self.quick(obs)
        return self.passed(obs) if v is None else v

    def passed(self, obs: Observation) -> Verdict:
        """The pass verdict of the latest :meth:`quick` (the last check's value and limit)."""
        return new_verdict(
            Verdict,
            (
                self.monitor_id,
                self.safety_function_id,
                PASS,
                self._measured,
                self._pass_limit,
                "",
                1.0,
            ),
        )

    def quick(self, obs: Observation) -> Verdict | None:
        """:meth:`check` without building a pass verdict (``None``; see :meth:`passed`)."""
        (
            force_range, moment_range, stale, frozen_min, frozen_after, spike, spike_back,
            noise_tc, cap, max_noise, residual_tc, max_residual, relative, reach,
        ) = self._k  # fmt: skip
        fn = obs.force_norm
        if not fn <= force_range:
            c = self.config
            return self._stop(c.stop, fn, force_range, f"force ‖F‖={fn:.4g} N out of range")
        if not obs.moment_norm <= moment_range:
            return self._stop(
                self.config.stop, obs.moment_norm, moment_range, "moment ‖M‖ out of range [N·m]"
            )
        stamp = obs.stamp
        if stamp is not None:
            age = obs.t - stamp
            if age > stale:
                return self._stop(self.config.stop, age, stale, f"force sample {age:.4g} s old")
        p = obs.force_prev
        if p is None:
            self._same = 0
            self._pp = None
            self._measured, self._pass_limit = 0.0, spike
            return None
        f0, f1, f2 = obs.force
        p0, p1, p2 = p
        d0, d1, d2 = f0 - p0, f1 - p1, f2 - p2
        d2sum = d0 * d0 + d1 * d1 + d2 * d2
        if d2sum == 0.0 and fn >= frozen_min:
            self._same += 1
            if self._same >= frozen_after:
                return self._stop(
                    self.config.stop,
                    float(self._same + 1),
                    float(frozen_after + 1),
                    f"force frozen at {fn:.4g} N for {self._same + 1} samples",
                )
        else:
            self._same = 0
        jump = math.sqrt(d2sum)
        pp, self._pp = self._pp, p
        jumped, self._jumped = self._jumped, jump > spike
        if pp is None:
            self._measured, self._pass_limit = jump, spike
            return None
        q0, q1, q2 = pp
        # a jump out of free space (exactly 0 there) into a contact that stays is the contact
        # onset: striking a surface, the sampled force peaks for about one sample
        onset = q0 * q0 + q1 * q1 + q2 * q2 < frozen_min * frozen_min and fn >= frozen_min
        if jumped and not onset:
            e0, e1, e2 = f0 - q0, f1 - q1, f2 - q2
            if math.sqrt(e0 * e0 + e1 * e1 + e2 * e2) < spike_back:
                return self._stop(
                    self.config.stop, math.dist(p, pp), spike, "force spike (jumped and came back)"
                )
        s0, s1, s2 = d0 - (p0 - q0), d1 - (p1 - q1), d2 - (p2 - q2)
        dt = obs.dt
        if dt == self._dt:  # the EWMA gains of the previous step's Δt (the usual case)
            alpha, a = self._gains
        else:
            alpha, a = min(1.0, dt / noise_tc), min(1.0, dt / residual_tc)
            self._dt, self._gains = dt, (alpha, a)
        sample = s0 * s0 + s1 * s1 + s2 * s2
        if cap < sample:  # (min(sample, cap) without the call)
            sample = cap
        n2 = self._noise2 = self._noise2 + alpha * (sample - self._noise2)
        noise = math.sqrt(n2 / 18.0)
        if noise > max_noise:
            return self._stop(self.config.stop, noise, max_noise, f"force noise {noise:.4g} N RMS")
        r = obs.residual
        if r is not None:
            x0, x1, x2, x3, x4, x5 = self._res
            y0, y1, y2, y3, y4, y5 = r
            x0 += a * (y0 - x0)
            x1 += a * (y1 - x1)
            x2 += a * (y2 - x2)
            x3 += a * (y3 - x3)
            x4 += a * (y4 - x4)
            x5 += a * (y5 - x5)
            self._res = [x0, x1, x2, x3, x4, x5]
            # max_i |x_i| as max(x_i, −x_i) (no abs calls); 0.0 first: a NaN never becomes
            # the largest
            worst = max(0.0, x0, -x0, x1, -x1, x2, -x2, x3, -x3, x4, -x4, x5, -x5)
            self.residual = worst
            dforce = self._dforce = self._dforce + a * (jump - self._dforce)
            limit = max_residual + relative * obs.residual_scale + reach * dforce
            if not worst <= limit:
                # in contact, with every other check passed: a controlled stop (see config)
                c = self.config
                contact = fn > c.residual_contact_force
                return self._stop(
                    c.residual_contact_stop if contact else c.residual_stop, worst, limit,
                    f"sensed wrench disagrees with the torques and the model by {worst:.4g} N·m",
                )  # fmt: skip
        self._measured, self._pass_limit = noise, max_noise
        return None


__all__ = ["SensorSanityConfig", "SensorSanityMonitor"]
