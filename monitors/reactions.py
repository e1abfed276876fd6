"""How the guard carries out a reaction: the reduced reference and the stop (hold) reference."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from controllers.types import CartesianReference
from monitors.base import duration, positive
from monitors.errors import InvalidLimit
from monitors.observation import Observation
from monitors.presets import REDUCED_TCP_SPEED

_ZERO6 = np.zeros(6)
_ZERO6.flags.writeable = False


@dataclass(frozen=True)
class GuardConfig:
    """How the guard reacts.

    Attributes:
        control_period: Nominal control period Δt [s] (default 1 ms, as Franka's FCI).
        strict: Raise :class:`monitors.MonitorTripped` on every stop (for tests).
        limit_speed: In LIMIT, the reference position moves at most this fast, times the
            requested reduction factor [m/s] (default 250 mm/s, ISO 10218-1 reduced speed).
        limit_release_time: LIMIT is left after this long with every verdict passing and the
            reduced reference caught up [s] (default 0.1 s).
        standstill_speed: STOP1 removes torque once every |q̇_i| is below this [rad/s]
            (default 0.02 rad/s)…
        standstill_time: …for this long [s] (default 20 ms)…
        stop1_timeout: …or at the latest this long after the stop began [s] (default 1.0 s,
            the UR CB3 de-energising time).
        contact_release: Whether a stop in contact releases the clamp (default True). While
            a controlled stop (STOP2, STOP1) holds with torque on and the sensed ‖F‖ exceeds
            ``contact_force`` — at the trip or at any later time while stopping (a wall or a
            person still moving into the tool) — the hold pose is moved away from what the
            tool pushes on, at ``release_speed``, by at most ``max_release`` in all, and STOP1
            keeps torque on while it does (within ``stop1_timeout``). The direction: with a
            trusted sensor, along the sensed force (the environment's push on the tool); when
            a sensor check asked for the stop, the sensor is suspect, so along the task's
            contact normal −F_D/‖F_D‖ of the reference at the trip (no release when the task
            had no force set-point). ISO/TS 15066 power and force limiting: a quasi-static
            (clamping) contact must be ended so that the body part can be freed; a
            category-0 stop in contact (brakes) instead holds the clamp. False only for the
            test that shows the clamp without the release; never in operation.
        release_speed: The release motion's speed [m/s] (default 0.25 m/s, the ISO 10218-1
            reduced speed; faster than the 0.2 m/s wall of the ``wall_shift`` scenario)…
        max_release: …and its total distance [m] (default 0.05 m).
        contact_force: Sensed ‖F‖ above which the robot counts as in contact [N] (default 2 N).
        hold_tolerance: Stop monitoring: during a controlled stop the tool must stay within
            this distance of the stop pose — of the release path, from the pose at the trip
            to the hold pose now, while releasing — else stop category 0 [m] (default
            0.05 m).
        suspect_hold_tolerance: The same, tighter, for a stop a sensor check asked for
            (force sensor suspect) [m] (default 0.02 m). Such a stop may have an actuator or
            model cause — the model residual sees an actuator that does not deliver and an
            unmodelled payload as well as a sensor error — and then the controlled stop cannot
            hold (a residual trip in contact is a category-1 stop, for the release:
            ``SensorSanityConfig.residual_contact_stop``); this bound turns such a stop into
            STOP0 early. 20 mm: measured on the ``payload`` scenario (25 kg ± 10 %, seeds
            0-2) with every residual trip in contact made a category-1 stop
            (``residual_contact_force`` = 2 N), the tool then sags 28-37 mm in all (41-51 mm
            with 30 mm, 67 mm with 50 mm; the hazard is 60 mm), while the residual-tripped
            release of the ``wall_shift`` example never comes near it.
        finite_check: The guard's built-in non-finite containment (SF-FINITE), default on.
            False switches it off: no default finite-value monitor is added, a non-finite
            observation reaches the monitors and the controller, and a controller or guard
            exception or a non-finite torque is no longer turned into a category-0 stop (it
            propagates / is returned). Only for the hazard-trace mutation proof of SF-FINITE
            (its mitigation removed); never in operation.
        share_model: Whether the guard may build its observation from the wrapped
            controller's own model terms of the step (``step_terms``: T, J, M, C q̇ + g at the
            very state it was given) instead of evaluating its own. Default False: the guard
            is an independent channel — it evaluates its own model instance (a copy of the
            robot model it is given: its own Pinocchio data and caches) from the measured
            state: forward kinematics, Jacobian, inverse dynamics by RNEA (a different
            algorithm from the controllers' CRBA + non-linear effects) and the IK of the
            reference, and never reads the controller's arrays. True is the explicit opt-in to
            the common-cause path of FMEA-028: the monitors that use the model (tool pose →
            cartesian_error and workspace, tool speed → tcp_speed, the force residual →
            sensor_sanity, the stop pose) then see the controller's model evaluation, so one
            fault in it (a corrupted model, a wrong frame, a data buffer written in the wrong
            place) misleads controller and monitors alike; it saves the guard's own
            evaluation (FK, Jacobian, RNEA: ``benchmarks/bench_guard.py`` measures both). It
            needs a controller that publishes ``step_terms`` (every scheme does). In both
            modes the controller is stepped first while running (RUN) with the task reference,
            and stepped again at the same time (Δt = 0) with the reduced or hold reference if a
            reaction begins at that step (whose torque is then sent); the verdicts and
            reactions of both modes are the same (a property test checks it).
        model_residual: Whether the observation carries the model residual of the sensed
            wrench (default True). False only for hand-made states that need not obey the
            rigid-body model (tests); never in operation.
        channels: The architecture (default 1). 1: the guard judges the readings the
            controller is given, and switches the safety outputs (STO, brakes) on channel A
            only, when it has ``actuators``. 2: the guard is the monitoring channel
            (:mod:`monitors.second_channel`): it judges its own readings from its
            ``actuators`` (second encoders, joint torque sensors, the drives' feedback),
            cross-monitors them against the controller's, switches both STO and both brake
            channels and sends the drives' watchdog a heartbeat every step; it needs
            ``actuators`` that implement :class:`monitors.second_channel.SafetyIO`, and
            excludes ``share_model``.
    """

    control_period: float = 1e-3
    strict: bool = False
    limit_speed: float = REDUCED_TCP_SPEED
    limit_release_time: float = 0.1
    standstill_speed: float = 0.02
    standstill_time: float = 0.02
    stop1_timeout: float = 1.0
    contact_release: bool = True
    release_speed: float = 0.25
    max_release: float = 0.05
    contact_force: float = 2.0
    hold_tolerance: float = 0.05
    suspect_hold_tolerance: float = 0.02
    finite_check: bool = True
    share_model: bool = False
    model_residual: bool = True
    channels: int = 1

    def __post_init__(self) -> None:
        duration("GuardConfig.control_period", self.control_period)
        positive("GuardConfig.limit_speed", self.limit_speed)
        duration("GuardConfig.limit_release_time", self.limit_release_time)
        positive("GuardConfig.standstill_speed", self.standstill_speed)
        duration("GuardConfig.standstill_time", self.standstill_time)
        duration("GuardConfig.stop1_timeout", self.stop1_timeout)
        positive("GuardConfig.release_speed", self.release_speed)
        if not (math.isfinite(self.max_release) and 0 <= self.max_release <= 0.2):
            raise InvalidLimit("GuardConfig.max_release", self.max_release, "in [0, 0.2] m")
        positive("GuardConfig.contact_force", self.contact_force)
        positive("GuardConfig.hold_tolerance", self.hold_tolerance)
        positive("GuardConfig.suspect_hold_tolerance", self.suspect_hold_tolerance)
        if self.suspect_hold_tolerance > self.hold_tolerance:
            raise InvalidLimit(
                "GuardConfig.suspect_hold_tolerance",
                self.suspect_hold_tolerance,
                f"at most hold_tolerance ({self.hold_tolerance} m)",
            )
        if not isinstance(self.finite_check, bool):
            raise InvalidLimit("GuardConfig.finite_check", self.finite_check, "a bool")
        if not isinstance(self.contact_release, bool):
            raise InvalidLimit("GuardConfig.contact_release", self.contact_release, "a bool")
        for name in ("share_model", "model_residual"):
            if not isinstance(getattr(self, name), bool):
                raise InvalidLimit(f"GuardConfig.{name}", getattr(self, name), "a bool")
        if self.channels not in (1, 2) or isinstance(self.channels, bool):
            raise InvalidLimit("GuardConfig.channels", self.channels, "1 or 2")
        if self.channels == 2 and self.share_model:
            raise InvalidLimit(
                "GuardConfig.share_model", self.share_model, "False with channels=2 (own model)"
            )


def hold_reference(obs: Observation) -> CartesianReference:
    """The reference a controlled stop holds: the tool's pose now, at rest, no force set-point."""
    rot = np.array(obs.tool_rotation)
    u, _, vt = np.linalg.svd(rot)  # re-orthonormalise (FK round-off)
    return CartesianReference(position=np.array(obs.tool_position), rotation=u @ vt)


def path_distance(p: Sequence[float], a: Sequence[float], b: Sequence[float]) -> float:
    """Distance from point ``p`` to the segment from ``a`` to ``b`` [m] (3-vectors)."""
    d0, d1, d2 = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    e0, e1, e2 = p[0] - a[0], p[1] - a[1], p[2] - a[2]
    n2 = d0 * d0 + d1 * d1 + d2 * d2
    k = 0.0 if n2 <= 0.0 else min(1.0, max(0.0, (e0 * d0 + e1 * d1 + e2 * d2) / n2))
    return math.sqrt((e0 - k * d0) ** 2 + (e1 - k * d1) ** 2 + (e2 - k * d2) ** 2)


def release_direction(obs: Observation, trust_force: bool) -> tuple[float, float, float] | None:
    """Unit direction the hold moves to release a clamp, fixed at the trip.

    With a trusted sensor ``None``: the sensed force of each sample is followed. With a
    suspect sensor the task's contact normal −F_D/‖F_D‖ of the reference at the trip (F_D is
    what the tool applies to the environment), never the suspect reading; a reference
    without a force set-point gives the zero vector: no direction is known, no release.
    """
    if trust_force:
        return None
    f0, f1, f2 = obs.reference.wrench[:3].tolist()
    n = math.sqrt(f0 * f0 + f1 * f1 + f2 * f2)
    if not (n > 0.0 and math.isfinite(n)):
        return (0.0, 0.0, 0.0)
    return (-f0 / n, -f1 / n, -f2 / n)


def released(
    hold: CartesianReference,
    obs: Observation,
    config: GuardConfig,
    dt: float,
    direction: tuple[float, float, float] | None = None,
) -> tuple[CartesianReference, float]:
    """The hold moved ``release_speed``·Δt along ``direction`` (None: the sensed force).

    Returns the new hold and the distance moved [m] (0 for a zero direction).
    """
    step = config.release_speed * dt
    if direction is None:
        f = np.array(obs.force) * (step / obs.force_norm)
    elif direction == (0.0, 0.0, 0.0):
        return hold, 0.0
    else:
        f = np.array(direction) * step
    return CartesianReference(position=hold.position + f, rotation=hold.rotation), step


class ReferenceGovernor:
    """Rate-limits the reference position and scales the force set-point (the LIMIT reaction).

    p_g ← p_g + clip(p_ref − p_g, v_max·s·Δt), F_D ← s·F_D, with s the reduction factor.
    """

    def __init__(self, config: GuardConfig) -> None:
        self._speed = config.limit_speed
        self._dt = config.control_period
        self.position: list[float] | None = None

    def reset(self) -> None:
        """Forget the governed position."""
        self.position = None

    def caught_up(self, reference: CartesianReference) -> bool:
        """Whether the governed position has reached the reference (within 1 mm)."""
        if self.position is None:
            return True
        r = reference.position.tolist()
        g = self.position
        return math.dist(r, g) <= 1e-3

    def apply(self, reference: CartesianReference, factor: float, dt: float) -> CartesianReference:
        """The reduced reference for this step."""
        r = reference.position.tolist()
        if self.position is None:
            self.position = r
        g = self.position
        step = self._speed * factor * max(dt, self._dt)
        d = [r[0] - g[0], r[1] - g[1], r[2] - g[2]]
        n = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
        velocity = np.array(reference.velocity, dtype=np.float64)
        if n > step:
            k = step / n
            self.position = [g[0] + k * d[0], g[1] + k * d[1], g[2] + k * d[2]]
            velocity[:3] = np.array(d) * (k / max(dt, self._dt))
        else:
            self.position = r
            vn = float(np.linalg.norm(velocity[:3]))
            vmax = self._speed * factor
            if vn > vmax:
                velocity[:3] *= vmax / vn
        return CartesianReference(
            position=np.array(self.position),
            rotation=reference.rotation,
            velocity=velocity,
            acceleration=_ZERO6,
            wrench=reference.wrench * factor,
        )


__all__ = [
    "GuardConfig",
    "ReferenceGovernor",
    "hold_reference",
    "path_distance",
    "release_direction",
    "released",
]
