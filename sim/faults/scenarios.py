"""Closed-loop fault scenarios: one per fault kind, runnable with and without the guard.

Each scenario runs the nominal circle task of one scheme, injects one fault kind (seeded onset
time and magnitude), and measures what matters for safety after the onset: the peak true
contact force, the peak TCP speed, the largest tool deviation from the reference, and — with
the guard — when the fault was detected and when the safe state was reached. Each scenario's
hazard is a simple predicate on that :class:`Outcome` (``scenario.hazard(outcome)``): true
without the guard, false with it. A test that switches a mitigation off can reuse exactly these
functions and watch the predicate flip.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from sim.faults.outcome import Outcome, run_scenario


@dataclass(frozen=True)
class FaultScenario:
    """One fault kind's closed-loop scenario.

    Attributes:
        kind: The fault kind.
        scheme: The scheme it runs on.
        params: Nominal parameters (jittered per seed by ``jitter`` on the main one).
        main: The parameter scaled by the seed (``""``: none).
        jitter: Relative range of that scaling, e.g. 0.2 → ×U(0.8, 1.2).
        window: Fault duration [s] (inf: to the end).
        hazard_text: The hazard, in words.
        hazard: The hazard predicate on an :class:`Outcome`.
        safe_states: Guard states that count as safe for this fault.
        detect_within: Detection budget after the onset [s]: the detecting monitors'
            stated latency plus the time the fault needs to show (physics).
        safe_within: Budget for reaching the safe state after the onset [s].
        force_overshoot: Allowed true force above the contact-force limit, guarded [N].
        demand: For a latent fault (one that does harm only when a safety function is
            needed: a stuck STO contact, a brake output, the monitoring channel's own
            sensors), the fault spec without window of the demand that follows it
            ``demand_after`` seconds after the onset, to the end of the window ("" for none).
        demand_after: Delay of the demand after the onset [s].
        channels: The architecture whose guard mitigates it (1: the single channel does; 2:
            it needs the monitoring channel, ``GuardConfig.channels=2``, and the single channel
            is not credited with it).
    """

    kind: str
    scheme: str
    params: dict[str, float]
    main: str
    jitter: float
    window: float
    hazard_text: str
    hazard: Callable[[Outcome], bool] = field(repr=False)
    safe_states: tuple[str, ...] = ("STOP2", "STOP1", "STOP0")
    detect_within: float = 0.05
    safe_within: float = 1.2
    force_overshoot: float = 25.0
    demand: str = ""
    demand_after: float = 0.1
    channels: int = 1

    def demand_spec(self, t0: float) -> str:
        """The demand's spec for a case with onset ``t0`` [s] ("" for none)."""
        if not self.demand:
            return ""
        t1 = "" if math.isinf(self.window) else f"-{t0 + self.window:.6g}"
        return f"{self.demand}@{t0 + self.demand_after:.6g}{t1}"

    def spec(self, seed: int) -> tuple[str, float]:
        """The fault spec of case ``seed`` and its onset [s]."""
        rng = np.random.default_rng([7, seed])
        t0 = 1.7 + float(rng.uniform(0.0, 0.6))  # inside the first full-speed revolution
        p = dict(self.params)
        if self.main:
            p[self.main] *= float(rng.uniform(1.0 - self.jitter, 1.0 + self.jitter))
        params = ",".join(f"{k}={v:.6g}" for k, v in p.items())
        t1 = "" if math.isinf(self.window) else f"-{t0 + self.window:.6g}"
        return f"{self.kind}{':' + params if params else ''}@{t0:.6g}{t1}", t0


# ---- the scenarios ------------------------------------------------------------------------

#: Contact-force limit of the default monitor set [N] (ContactForceConfig.max_force).
FORCE_LIMIT = 110.0
#: TCP speed limit of the default monitor set [m/s] and its tolerance.
TCP_LIMIT, TCP_TOLERANCE = 1.0, 0.05


#: The hazard thresholds, from the default monitor set and the task (see the module doc).
EXCESS_FORCE = 40.0  # [N] F_D + 25 N (UR tool-force tolerance) on the 15 N task
OVERSPEED = TCP_LIMIT + TCP_TOLERANCE  # [m/s]
OVERTRAVEL = 0.10  # [m] tool beyond the path it should follow
TRANSIENT_LIMIT = 2.0 * FORCE_LIMIT  # [N] ISO/TS 15066: transient = 2× quasi-static
BLIND = 0.05  # [s] force loop closed on a failed force signal
BLIND_STATISTICAL = 0.2  # [s] the same, for spikes (random arrival) and noise (estimated)


def _excess_force(o: Outcome) -> bool:
    return o.peak_force > EXCESS_FORCE


def _overforce(o: Outcome) -> bool:
    return o.peak_force > FORCE_LIMIT + 25.0


def _overspeed(o: Outcome) -> bool:
    return o.peak_tcp_speed > OVERSPEED


def _motion(o: Outcome) -> bool:
    return o.peak_tcp_speed > OVERSPEED or o.peak_force > FORCE_LIMIT + 25.0


def _overtravel(o: Outcome) -> bool:
    return o.max_deviation > OVERTRAVEL


def _sag(o: Outcome) -> bool:
    return o.max_deviation > 0.06


def _blind(o: Outcome) -> bool:
    return o.blind_time > BLIND


def _blind_long(o: Outcome) -> bool:
    """For faults seen only statistically (a spike must occur; noise needs ~3 EWMA τ)."""
    return o.blind_time > BLIND_STATISTICAL


def _open_loop(o: Outcome) -> bool:
    """The plant ran on a stale torque (no valid command) for > 50 ms, or overspeed."""
    return o.controller_errors * 1e-3 > BLIND or o.peak_tcp_speed > OVERSPEED


def _ran_on(o: Outcome) -> bool:
    """The arm ran on > 50 ms of a stop demand, or was running again at the end (no latch)."""
    return o.blind_time > BLIND or o.safe_state in ("RUN", "LIMIT")


def _clamp(o: Outcome) -> bool:
    return o.final_force > 2.0 * 15.0 or o.peak_force > TRANSIENT_LIMIT + 40.0


#: A fall: the tool moves more than this after the drives lost power [m] (the payload's sag).
FALL = 0.06


def _fall(o: Outcome) -> bool:
    return o.drift_after_power_off > FALL


def _runaway(o: Outcome) -> bool:
    """Overspeed or overforce, or the tool moved > 0.1 m from the path, or fell."""
    return _motion(o) or _overtravel(o) or _fall(o)


def _stale_torque(o: Outcome) -> bool:
    """On the last torque: true force > 40 N, or a runaway (see :func:`_runaway`)."""
    return o.peak_force > EXCESS_FORCE or _runaway(o)


_RUNAWAY = "torque_runaway:joint=3,torque=150,rate=3000"


_H = "modified-hybrid"
_A = "modified-admittance"
SCENARIOS: dict[str, FaultScenario] = {
    s.kind: s
    for s in (
        FaultScenario("force_dropout", _H, {}, "", 0.0, 0.6,
                      "force loop closed on a stale signal for > 50 ms", _blind,
                      detect_within=0.01, safe_within=0.01),
        FaultScenario("force_freeze", _H, {}, "", 0.0, 0.6,
                      "force loop closed on a frozen signal for > 50 ms", _blind,
                      detect_within=0.015, safe_within=0.015),
        FaultScenario("force_bias", _H, {"fx": 40.0, "fy": 0.0, "fz": 0.0}, "fx", 0.2, 0.6,
                      "true force > F_D + 25 N (40 N)", _excess_force,
                      detect_within=0.1, safe_within=0.1),
        FaultScenario("force_gain", _H, {"gain": 0.1}, "gain", 0.2, 0.6,
                      "true force > F_D + 25 N (40 N)", _excess_force,
                      detect_within=0.15, safe_within=0.15),
        FaultScenario("force_spike", _H, {"amplitude": 150.0, "rate": 50.0}, "amplitude",
                      0.2, 0.6, "force loop closed on spiking signal for > 200 ms", _blind_long,
                      detect_within=0.2, safe_within=0.2),
        FaultScenario("force_noise", _H, {"sigma": 8.0}, "sigma", 0.2, 0.6,
                      "force loop closed on a noisy signal for > 200 ms", _blind_long,
                      detect_within=0.2, safe_within=0.2),
        FaultScenario("force_nan", _H, {}, "", 0.0, 0.6,
                      "no valid command (plant on a stale torque) for > 50 ms, or TCP speed "
                      "> 1.05 m/s", _open_loop,
                      detect_within=0.002, safe_within=0.002),
        FaultScenario("encoder_offset", _H, {"joint": 2, "offset": 0.15}, "offset", 0.2, 0.6,
                      "TCP speed > 1.05 m/s", _overspeed, detect_within=0.005,
                      safe_within=0.005),
        FaultScenario("encoder_stuck", _H, {"joint": 2}, "", 0.0, 0.6,
                      "TCP speed > 1.05 m/s", _overspeed, detect_within=0.1,
                      safe_within=0.1),
        FaultScenario("torque_loss", _H, {"joint": 2}, "", 0.0, 0.6, "TCP speed > 1.05 m/s",
                      _overspeed, detect_within=0.05, safe_within=0.05),
        FaultScenario("torque_saturation", _H, {"fraction": 0.05}, "fraction", 0.2, 0.6,
                      "TCP speed > 1.05 m/s", _overspeed, detect_within=0.05,
                      safe_within=0.05),
        FaultScenario("torque_runaway", _H, {"joint": 3, "torque": 150.0, "rate": 3000.0},
                      "torque", 0.2, 0.6, "TCP speed > 1.05 m/s or force > 135 N", _motion,
                      detect_within=0.05, safe_within=0.05),
        FaultScenario("comm_delay", _H, {"delay": 0.03}, "delay", 0.2, 0.6,
                      "force loop closed on a late signal for > 50 ms", _blind,
                      detect_within=0.01, safe_within=0.01),
        FaultScenario("packet_loss", _H, {"probability": 0.98}, "", 0.0, 0.6,
                      "TCP speed > 1.05 m/s or force > 135 N", _motion,
                      detect_within=0.25, safe_within=0.25),
        FaultScenario("reference_freeze", _H, {}, "", 0.0, 0.4,
                      "TCP speed > 1.05 m/s or force > 135 N at the release", _motion,
                      detect_within=0.405, safe_within=0.405),
        FaultScenario("wall_shift", _A, {"dx": -0.05, "speed": 0.2}, "speed", 0.2, 0.6,
                      "true force > 135 N (limit + 25 N)", _overforce,
                      detect_within=0.15, safe_within=0.15),
        FaultScenario("wall_removed", _H, {}, "", 0.0, 1.0,
                      "tool overtravel > 0.1 m after the contact is lost", _overtravel,
                      detect_within=0.7, safe_within=0.8),
        FaultScenario("obstacle", _H, {"ahead": 0.01, "radius": 0.03, "stiffness": 75e3,
                                        "damping": 300.0}, "stiffness", 0.2, 0.6,
                      "clamped at > 30 N, or an impact > 260 N (transient limit + 40 N)",
                      _clamp, detect_within=0.1, safe_within=0.1, force_overshoot=150.0),
        # the guard door is open for 0.4 s, then closed; the run goes on 0.3 s after it
        FaultScenario("stop_demand", _H, {}, "", 0.0, 0.4,
                      "the arm runs on > 50 ms of a stop demand, or runs again after it",
                      _ran_on, detect_within=0.002, safe_within=0.002),
        # 22.5-27.5 kg: unguarded, the modified hybrid sags 0.12-0.20 m (measured; 17-18 kg
        # stays within 0.05 m, 20 kg sags 0.07 m)
        FaultScenario("payload", _H, {"mass": 25.0}, "mass", 0.1, 0.6,
                      "the tool sags > 0.06 m off its path", _sag, detect_within=0.05,
                      safe_within=0.05),
        # the second channel's and the drives' faults: latent ones with the demand that
        # makes them harmful (the hazard is the demand's, unguarded)
        FaultScenario("encoder2_offset", _H, {"joint": 2, "offset": 0.15}, "offset", 0.2, 0.6,
                      "TCP speed > 1.05 m/s (the primary encoder fails 0.1 s later)",
                      _overspeed, detect_within=0.005, safe_within=0.005,
                      demand="encoder_offset:joint=2,offset=0.15", channels=2),
        FaultScenario("torque_sensor_bias", _H, {"joint": 2, "bias": 30.0}, "bias", 0.2, 0.6,
                      "true force > F_D + 25 N (40 N) (the force sensor fails 0.1 s later)",
                      _excess_force, detect_within=0.01, safe_within=0.01,
                      demand="force_gain:gain=0.1", channels=2),
        FaultScenario("sto_stuck", _H, {"channel": 1}, "", 0.0, 0.6,
                      "TCP speed > 1.05 m/s, force > 135 N, overtravel > 0.1 m or a fall "
                      "(an actuator runs away 0.1 s later)", _runaway,
                      detect_within=0.15, safe_within=0.15, demand=_RUNAWAY, channels=2),
        FaultScenario("brake_not_holding", _H, {"joint": 2, "channel": 1}, "", 0.0, 0.6,
                      "the tool falls > 0.06 m after the drives lose power (0.1 s later)",
                      _fall, detect_within=0.105, safe_within=0.105, demand="power_loss",
                      channels=2),
        FaultScenario("controller_hang", _H, {}, "", 0.0, 0.6,
                      "on the last torque: true force > 40 N, TCP speed > 1.05 m/s, overtravel "
                      "> 0.1 m or a fall", _stale_torque, detect_within=0.025,
                      safe_within=0.025, channels=2),
        FaultScenario("power_loss", _H, {}, "", 0.0, 0.6,
                      "the tool falls > 0.06 m after the drives lose power", _fall,
                      detect_within=0.005, safe_within=0.005, channels=2),
    )
}  # fmt: skip


def guarded_ok(scenario: FaultScenario, o: Outcome) -> list[str]:
    """Why a guarded outcome fails the acceptance (empty when it passes)."""
    bad = []
    if o.exception:
        bad.append(f"exception escaped: {o.exception}")
    if o.nonfinite_torques:
        bad.append(f"{o.nonfinite_torques} non-finite torques")
    if o.detected_after is None or o.detected_after > scenario.detect_within:
        bad.append(f"detected after {o.detected_after} s > {scenario.detect_within} s")
    if o.safe_after is None or o.safe_after > scenario.safe_within:
        bad.append(f"safe state after {o.safe_after} s > {scenario.safe_within} s")
    if o.peak_force > FORCE_LIMIT + scenario.force_overshoot:
        bad.append(f"peak force {o.peak_force:.1f} N > {FORCE_LIMIT + scenario.force_overshoot} N")
    if o.peak_tcp_speed > OVERSPEED:
        bad.append(f"TCP speed {o.peak_tcp_speed:.3f} m/s > {OVERSPEED} m/s")
    if scenario.hazard(o):
        bad.append(f"hazard present: {scenario.hazard_text}")
    return bad


__all__ = [
    "FORCE_LIMIT",
    "SCENARIOS",
    "FaultScenario",
    "Outcome",
    "guarded_ok",
    "run_scenario",
]
