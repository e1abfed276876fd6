"""A latched controlled stop (category 2 or 1): the hold pose, the clamp release, standstill.

When a controlled stop begins (IEC 60204-1 §9.2.2 stop category 2 or 1) the guard holds the
tool's pose at the trip under control. In contact it first releases the clamp (ISO/TS 15066
power and force limiting: a quasi-static contact must be ended): the hold pose backs off along
the sensed force (trusted sensor) or the task's contact normal −F_D (suspect sensor: a sensor
check asked for the stop), at ``release_speed``, at most ``max_release`` in all. Stop
monitoring bounds how far the tool may leave that release path (tighter when the sensor is
suspect: the cause may be an actuator); a category-1 stop removes torque at standstill (or at
``stop1_timeout``), once no release is under way. See :class:`monitors.GuardConfig`.
"""

from __future__ import annotations

from controllers.types import CartesianReference
from monitors.observation import Observation
from monitors.reactions import (
    GuardConfig,
    hold_reference,
    path_distance,
    release_direction,
    released,
)
from monitors.verdict import Reaction, Verdict

#: Stop monitoring's verdict while the stop holds (it is reported as the Cartesian bound).
HOLDING = Verdict("cartesian_error", "SF-CART-ERROR", Reaction.PASS, 0.0, 0.0)


class ControlledStop:
    """The state of one controlled stop, from its trip until the guard's reset.

    Args:
        config: How the guard reacts (release, standstill, hold tolerances).

    Attributes:
        hold: The pose the stop holds (None before a trip, or when the trip's observation was
            not finite: then nothing can be held and torque is removed).
        trust_force: Whether the force sensor is trusted (no sensor check asked for the stop).
    """

    def __init__(self, config: GuardConfig) -> None:
        self._cfg = config
        self.clear()

    def clear(self) -> None:
        """No stop (after a successful reset)."""
        self.hold: CartesianReference | None = None
        self.trust_force = True
        self._released = 0.0  # release distance so far [m]
        self._direction: tuple[float, float, float] | None = None  # None: the sensed force
        self._start: list[float] | None = None  # the tool position at the trip [m]
        self._t_stop = 0.0  # time of the trip [s]
        self._still_since: float | None = None

    def begin(self, obs: Observation, trust_force: bool) -> None:
        """A controlled stop trips at ``obs``: hold the tool's pose there."""
        self.trust_force = trust_force
        self._t_stop = obs.t
        if obs.finite:
            self.hold = hold_reference(obs)
            self._start = list(obs.tool_position)
            self._released = 0.0
            self._direction = release_direction(obs, trust_force)

    def reference(self, obs: Observation) -> CartesianReference:
        """The hold reference of this step: moved on along the release while in contact.

        Only after :meth:`begin` with a finite observation (``hold`` set).
        """
        cfg, hold = self._cfg, self.hold
        assert hold is not None  # (the guard removes torque instead)
        if (
            cfg.contact_release
            and obs.force_norm > cfg.contact_force
            and (self._released < cfg.max_release)
        ):
            hold, moved = released(hold, obs, cfg, cfg.control_period, self._direction)
            self.hold = hold
            self._released += moved
            if moved:
                self._still_since = None
        return hold

    def releasing(self, obs: Observation) -> bool:
        """Whether a clamp release is under way (a category-1 stop keeps torque on for it)."""
        cfg = self._cfg
        return (
            cfg.contact_release
            and self._direction != (0.0, 0.0, 0.0)
            and obs.force_norm > cfg.contact_force
            and self._released < cfg.max_release
            and obs.t - self._t_stop < cfg.stop1_timeout
        )

    def standstill(self, obs: Observation) -> bool:
        """Whether a category-1 stop may remove torque: at rest long enough, or timed out."""
        cfg = self._cfg
        if obs.t - self._t_stop >= cfg.stop1_timeout:
            return True
        if max(abs(v) for v in obs.dq) < cfg.standstill_speed:
            if self._still_since is None:
                self._still_since = obs.t
            return obs.t - self._still_since >= cfg.standstill_time
        self._still_since = None
        return False

    def verdict(self, obs: Observation, torque_on: bool) -> Verdict:
        """Stop monitoring: the tool must stay near the hold pose while torque is on.

        Near the release path, that is: the segment from the pose at the trip to the hold
        pose now (the same point without a release). A tool lagging behind a release (a
        hybrid scheme's force-controlled axis barely tracks a position) is not a stop that
        fails to hold; a tool sagging or running off that path is.
        """
        hold, cfg = self.hold, self._cfg
        if hold is None or not torque_on:
            return HOLDING
        h = hold.position.tolist()
        start = self._start
        d = path_distance(obs.tool_position, h if start is None else start, h)
        # tighter when a sensor check asked for the stop: it may be an actuator/model cause
        tol = cfg.hold_tolerance if self.trust_force else cfg.suspect_hold_tolerance
        if d <= tol:
            return HOLDING
        return Verdict(
            "cartesian_error", "SF-CART-ERROR", Reaction.STOP0, d, tol,
            f"controlled stop not holding: {d:.4g} m from the stop pose",
        )  # fmt: skip


__all__ = ["HOLDING", "ControlledStop"]
