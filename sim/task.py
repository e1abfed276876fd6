"""The paper's task: draw a circle on the wall in the Y–Z plane while pressing on it (§5).

Geometry (base frame): the wall face is the plane x = ``wall_x``; the tool point is the tip
sphere's centre, so it touches the wall at x_c = ``wall_x − tip_radius``, which is the
reference's x. The circle, of diameter D (0.3 m hybrid, 0.2 m admittance and impedance), is
centred at (y, z) = ``center`` and starts at φ = 0, the point (x_c, y_c + D/2, z_c)::

    X_D(t) = (x_c, y_c + r cos φ(t), z_c + r sin φ(t)),   r = D/2

The reference stays at the start point for ``settle`` seconds (approach and contact), then
φ̇ rises from 0 to Ω = 2π/``period`` over ``ramp`` seconds along the smootherstep
s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ — no step in velocity or acceleration — and stays at Ω.

Orientation: the tool's approach axis z points along +X into the wall, x_tool = −Z_base:
R_D = [[0, 0, 1], [0, 1, 0], [−1, 0, 0]].

Force: the desired force the **tool applies to the wall** is F_D = (+F, 0, 0) [N] along +X
(15 N for admittance and hybrid; 0 for impedance, which has no force set-point); the sensed
wrench (the wall's force on the tool) is then ≈ (−F, 0, 0).

Start (as in the paper): the robot starts off the wall, ``standoff`` metres back along −X
from the start point, with its orientation turned ``tilt_deg`` about the axis ``tilt_axis``.
With ``approach`` = 0 (the paper's, and the Puma 560's site) the reference is at the start
point from t = 0: a step the inner PD closes at its own pace. With ``approach`` > 0 the
reference moves from the start pose to the start point over ``approach`` seconds along the
same smootherstep (position along X, orientation about the tilt axis), then holds it: an arm
whose rated joint speeds the step would exceed (the UR e-Series wrists, 180°/s) meets the wall
gently (see :data:`sim.workspace.APPROACH`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from controllers.robot.interface import Robot
from controllers.schemes.factory import parse_scheme
from controllers.schemes.rotation import so3_exp
from controllers.types import CartesianReference, FloatArray
from sim.errors import ConfigError
from sim.workspace import PUMA_HINT, PUMA_SITE, TaskSite

#: R_D: tool z along +X (into the wall), tool x along −Z.
WALL_ROTATION = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
#: The Puma's joint guess that picks the IK branch of its start pose (right arm, elbow up, no
#: flip); any arm's is its :class:`sim.workspace.TaskSite` ``hint``.
BRANCH_HINT = np.array(PUMA_HINT)
#: Start pose: distance back from the start point along −X [m], orientation error [deg] and
#: its axis (base frame), as in the paper.
STANDOFF = 0.02
TILT_DEG = 10.0
TILT_AXIS = (0.0, 1.0, 1.0)
#: Circle diameter per scheme family [m] (§5).
DIAMETERS = {"hybrid": 0.3, "admittance": 0.2, "impedance": 0.2}
#: Pressing force per scheme family [N] (§5).
FORCES = {"hybrid": 15.0, "admittance": 15.0, "impedance": 0.0}
#: Reference depth beyond the contact point per family [m].
DEPTHS = {"hybrid": 0.0, "admittance": 0.0, "impedance": 0.005}
_new = object.__new__


def _readonly(a: FloatArray) -> FloatArray:
    a.setflags(write=False)
    return a


def trusted_reference(
    position: FloatArray,
    rotation: FloatArray,
    velocity: FloatArray,
    acceleration: FloatArray,
    wrench: FloatArray,
) -> CartesianReference:
    """A :class:`CartesianReference` from arrays the caller guarantees valid (no re-check).

    ``CartesianReference.__init__`` validates the rotation (≈ 38 µs, more than a whole
    control step); the task's arrays are valid by construction (the rotation is checked once
    when the task is built), so the hot path builds the value directly. The arrays are made
    read-only; they must not be modified afterwards.
    """
    position.setflags(write=False)
    velocity.setflags(write=False)
    acceleration.setflags(write=False)
    ref: CartesianReference = object.__new__(CartesianReference)
    ref.__dict__.update(
        position=position,
        rotation=rotation,
        velocity=velocity,
        acceleration=acceleration,
        wrench=wrench,
    )
    return ref


@dataclass(frozen=True)
class CircleTask:
    """The circle-drawing task (immutable).

    Attributes:
        family: Scheme family the task is sized for (``impedance``/``admittance``/``hybrid``).
        diameter: Circle diameter D [m].
        force: Desired pressing force F [N] (the tool on the wall, along +X).
        wall_x: Wall face position along base X [m].
        tip_radius: Tip sphere radius [m].
        center: Circle centre (y, z) [m].
        settle: Time the reference holds the start point [s].
        ramp: Time over which the angular speed rises to Ω [s].
        period: Time of one revolution at full speed [s].
        standoff: Initial distance of the tool point back from the contact point [m].
        tilt_deg: Initial orientation error [deg].
        tilt_axis: Axis of the initial orientation error (base frame).
        depth: How far beyond the contact point the reference lies along +X [m] (impedance:
            the target path is pressed slightly into the wall, so that contact happens and its
            force can be seen to fall toward the small K·depth).
        approach: Time the reference takes from the start pose to the start point [s]
            (0: a step at t = 0, the paper's start); at most ``settle``.
        q0: Initial joint positions [rad] (computed from the above by IK).
    """

    family: str
    diameter: float
    force: float
    wall_x: float
    tip_radius: float
    q0: FloatArray
    center: tuple[float, float] = PUMA_SITE.center
    settle: float = 1.0
    ramp: float = 0.5
    period: float = 4.0
    standoff: float = STANDOFF
    tilt_deg: float = TILT_DEG
    tilt_axis: tuple[float, float, float] = TILT_AXIS
    depth: float = 0.0
    approach: float = 0.0
    _wrench: FloatArray = field(init=False, repr=False, compare=False)
    _consts: tuple[float, ...] = field(init=False, repr=False, compare=False)
    _tilt: FloatArray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for name in ("diameter", "settle", "ramp", "period"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ConfigError(name, v, "must be a finite number > 0")
        if not (math.isfinite(self.force) and self.force >= 0):
            raise ConfigError("force", self.force, "must be a finite number ≥ 0 [N]")
        if not (math.isfinite(self.approach) and 0.0 <= self.approach <= self.settle):
            raise ConfigError(
                "approach",
                self.approach,
                f"must be a number of seconds in [0, settle = {self.settle:g}]",
            )
        q0 = np.array(self.q0, dtype=np.float64)
        if q0.shape != (6,) or not np.all(np.isfinite(q0)):
            raise ConfigError("q0", self.q0, "must be 6 finite joint angles [rad]")
        object.__setattr__(self, "q0", _readonly(q0))
        w = np.zeros(6)
        w[0] = self.force
        object.__setattr__(self, "_wrench", _readonly(w))
        # Constants of the hot path (reference() runs every control cycle).
        consts = (
            self.wall_x - self.tip_radius + self.depth,
            float(self.center[0]),
            float(self.center[1]),
            0.5 * self.diameter,
            2.0 * math.pi / self.period,
        )
        object.__setattr__(self, "_consts", consts)
        if self.approach > 0.0:
            axis = np.asarray(self.tilt_axis, dtype=np.float64)
            n = float(np.linalg.norm(axis))
            if not n > 0:
                raise ConfigError("tilt_axis", self.tilt_axis, "must be a non-zero 3-vector")
            tilt = _readonly(axis / n * math.radians(self.tilt_deg))
        else:
            tilt = _readonly(np.zeros(3))
        object.__setattr__(self, "_tilt", tilt)

    @property
    def contact_x(self) -> float:
        """Tool-point x at which the tip touches the wall [m]."""
        return self.wall_x - self.tip_radius

    @property
    def radius(self) -> float:
        """Circle radius D/2 [m]."""
        return 0.5 * self.diameter

    @property
    def steady_start(self) -> float:
        """Time from which the reference moves at full speed [s]."""
        return self.settle + self.ramp

    @property
    def nominal_duration(self) -> float:
        """Settle, ramp and one revolution at full speed [s]."""
        return self.settle + self.ramp + self.period

    def phase(self, t: float) -> tuple[float, float, float]:
        """(φ, φ̇, φ̈) at time t [rad, rad/s, rad/s²]."""
        omega = self._consts[4]
        tau = (t - self.settle) / self.ramp
        if tau <= 0.0:
            return 0.0, 0.0, 0.0
        if tau < 1.0:
            t2 = tau * tau
            t3 = t2 * tau
            s = t3 * (10.0 - 15.0 * tau + 6.0 * t2)
            ds = 30.0 * t2 * (1.0 - 2.0 * tau + t2)
            integral = t2 * t2 * (2.5 - 3.0 * tau + t2)  # ∫₀^τ s
            return omega * self.ramp * integral, omega * s, omega * ds / self.ramp
        return omega * (self.ramp * 0.5 + (t - self.settle - self.ramp)), omega, 0.0

    def _approaching(self, t: float) -> CartesianReference:
        """The reference at a time t < ``approach``: from the start pose to the start point."""
        tau = max(0.0, t / self.approach)
        t2 = tau * tau
        s = tau * t2 * (10.0 - 15.0 * tau + 6.0 * t2)
        ds = 30.0 * t2 * (1.0 - 2.0 * tau + t2) / self.approach
        dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / self.approach**2
        x, yc, zc, r, _ = self._consts
        back, tilt = self.standoff, self._tilt
        pos = np.array((x - (1.0 - s) * back, yc + r, zc))
        rot = _readonly(so3_exp((1.0 - s) * tilt) @ WALL_ROTATION)
        vel = np.array((ds * back, 0.0, 0.0, *(-ds * tilt)))
        acc = np.array((dds * back, 0.0, 0.0, *(-dds * tilt)))
        return trusted_reference(pos, rot, vel, acc, self._wrench)

    def reference(self, t: float) -> CartesianReference:
        """The reference at time t [s] (smooth; F_D along +X)."""
        if t < self.approach and self.approach > 0.0:
            return self._approaching(t)
        phi, dphi, ddphi = self.phase(t)
        x, yc, zc, r, _ = self._consts
        c, s = math.cos(phi), math.sin(phi)
        pos = np.array((x, yc + r * c, zc + r * s))
        vel = np.array((0.0, -r * s * dphi, r * c * dphi, 0.0, 0.0, 0.0))
        w2 = dphi * dphi
        acc = np.array((0.0, -r * (s * ddphi + c * w2), r * (c * ddphi - s * w2), 0.0, 0.0, 0.0))
        return trusted_reference(pos, _ROTATION, vel, acc, self._wrench)

    def references(self, times: Sequence[float]) -> list[CartesianReference]:
        """The references at many times at once: ``[reference(t) for t in times]``, bitwise.

        The phase is evaluated on the whole column of times with the same IEEE operations, in
        the same order, as :meth:`phase` does per time (each branch computed everywhere, the
        right one selected), and its cos/sin per time with ``math.cos``/``math.sin`` as
        :meth:`reference` does: the same results. Each reference's arrays are read-only rows
        of three (N, 3)/(N, 6) blocks: a fraction of :meth:`reference`'s cost per time (the
        loop asks for blocks of cycles).

        Args:
            times: Times [s], any order.

        Returns:
            One reference per time.
        """
        n = len(times)
        x, yc, zc, r, omega = self._consts
        settle, ramp = self.settle, self.ramp
        t = np.array(times, dtype=np.float64).reshape(n)
        with np.errstate(over="ignore", invalid="ignore"):  # branches not selected may overflow
            tau = (t - settle) / ramp
            t2 = tau * tau
            t3 = t2 * tau
            ramping = (tau > 0.0) & (tau < 1.0)
            steady = ~(tau <= 0.0) & ~(tau < 1.0)  # also NaN, as phase()'s final branch
            phi = np.where(
                ramping,
                omega * ramp * (t2 * t2 * (2.5 - 3.0 * tau + t2)),
                np.where(steady, omega * (ramp * 0.5 + (t - settle - ramp)), 0.0),
            )
            dph = np.where(
                ramping,
                omega * (t3 * (10.0 - 15.0 * tau + 6.0 * t2)),
                np.where(steady, omega, 0.0),
            )
            ddph = np.where(ramping, omega * (30.0 * t2 * (1.0 - 2.0 * tau + t2)) / ramp, 0.0)
        phis = phi.tolist()
        cph = np.fromiter(map(math.cos, phis), np.float64, n)
        sph = np.fromiter(map(math.sin, phis), np.float64, n)
        pos = np.empty((n, 3))
        pos[:, 0] = x
        pos[:, 1] = yc + r * cph
        pos[:, 2] = zc + r * sph
        vel = np.zeros((n, 6))
        vel[:, 1] = -r * sph * dph
        vel[:, 2] = r * cph * dph
        w2 = dph * dph
        acc = np.zeros((n, 6))
        acc[:, 1] = -r * (sph * ddph + cph * w2)
        acc[:, 2] = r * (cph * ddph - sph * w2)
        for a in (pos, vel, acc):
            a.setflags(write=False)  # and so every row view
        rot, wrench = _ROTATION, self._wrench
        out: list[CartesianReference] = []
        append = out.append
        for p, v, a in zip(pos, vel, acc, strict=True):
            ref: CartesianReference = _new(CartesianReference)
            rd = ref.__dict__
            rd["position"] = p
            rd["rotation"] = rot
            rd["velocity"] = v
            rd["acceleration"] = a
            rd["wrench"] = wrench
            append(ref)
        if self.approach > 0.0:
            approach = self.approach
            for i, ti in enumerate(t.tolist()):
                if ti < approach:
                    out[i] = self._approaching(ti)
        return out

    def start_pose(self) -> FloatArray:
        """The start point's desired pose (where the circle begins), 4×4, base frame."""
        x, yc, zc, r, _ = self._consts
        T = np.eye(4)
        T[:3, :3] = WALL_ROTATION
        T[:3, 3] = (x, yc + r, zc)
        return T


_ROTATION = _readonly(WALL_ROTATION.copy())


def initial_pose(
    start: FloatArray, standoff: float, tilt_deg: float, tilt_axis: tuple[float, float, float]
) -> FloatArray:
    """Start pose ``standoff`` back along −X, rotated ``tilt_deg`` about ``tilt_axis`` (base)."""
    axis = np.asarray(tilt_axis, dtype=np.float64)
    n = float(np.linalg.norm(axis))
    if not n > 0:
        raise ConfigError("tilt_axis", tilt_axis, "must be a non-zero 3-vector")
    T = start.copy()
    T[:3, :3] = so3_exp(axis / n * math.radians(tilt_deg)) @ start[:3, :3]
    T[0, 3] -= standoff
    return T


def make_task(
    scheme: str,
    *,
    wall_x: float | None = None,
    tip_radius: float = 0.01,
    params: str = "classic",
    robot: Robot | None = None,
    site: TaskSite | None = None,
    **overrides: float,
) -> CircleTask:
    """The paper's circle task for a scheme (or family) name, placed in an arm's workspace.

    Args:
        scheme: A scheme name (``"modified-hybrid"``) or a family (``"hybrid"``).
        wall_x: Wall face x [m]; the site's when ``None``.
        tip_radius: Tip sphere radius [m] (the plant's).
        params: Puma 560 parameter set solving the start pose's IK when ``robot`` is None.
        robot: The arm whose IK gives the start configuration (default: the Puma 560).
        site: Where the task lies (wall, centre, start branch); the arm's own
            (:func:`sim.workspace.site_for`) when ``None``.
        **overrides: Other :class:`CircleTask` fields (``settle``, ``period``, ``center``, …).

    Raises:
        ConfigError: On an unknown scheme/family or a bad value.
        ConfigError: If the start pose is unreachable or outside the arm's joint limits, or
            no site fits the arm.
    """
    from controllers import Puma560  # the IK of the start pose
    from controllers.errors import UnreachablePose
    from sim.workspace import site_for

    arm: Robot = Puma560(params) if robot is None else robot
    where = site_for(arm, tip_radius) if site is None else site
    family = scheme if scheme in DIAMETERS else parse_scheme(scheme)[1]
    wx = where.wall_x if wall_x is None else wall_x
    fields: dict[str, object] = {
        "family": family,
        "diameter": DIAMETERS[family],
        "force": FORCES[family],
        "wall_x": wx,
        "tip_radius": tip_radius,
        "depth": DEPTHS[family],
        "center": where.center,
        "approach": where.approach,
        "q0": np.zeros(6),
    }
    fields.update(overrides)
    draft = CircleTask(**fields)  # type: ignore[arg-type]
    T0 = initial_pose(draft.start_pose(), draft.standoff, draft.tilt_deg, draft.tilt_axis)
    try:
        q0 = arm.ik(T0, near=np.array(where.hint))
    except UnreachablePose as exc:
        raise ConfigError(
            "robot", arm.name, f"the task's start pose is unreachable: {exc}"
        ) from None
    if not arm.limits.within(q0):
        raise ConfigError("q0", np.round(q0, 4).tolist(), f"outside {arm.name}'s joint limits")
    fields["q0"] = q0
    return CircleTask(**fields)  # type: ignore[arg-type]


__all__ = [
    "BRANCH_HINT",
    "DIAMETERS",
    "FORCES",
    "STANDOFF",
    "TILT_AXIS",
    "TILT_DEG",
    "WALL_ROTATION",
    "CircleTask",
    "initial_pose",
    "make_task",
    "trusted_reference",
]
