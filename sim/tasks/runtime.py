"""A task file's run-time form: the reference at any time, built in blocks for the loop.

Timeline (t from 0): the approach move onto the surface over ``approach.duration`` (the
reference slides from ``approach.distance`` off the surface to the path's start along the
normal), the settle at the start, the path (:mod:`sim.tasks.paths`), then the retract (F_D
drops to 0 and the reference leaves the surface along the normal), then a hold.

Each reference carries, besides the pose and its derivatives, the force the tool is to apply
F_D = F(progress)·(−n) and the surface normal into the surface, −n (``reference.normal``):
the schemes' force axes follow it. With ``orientation: normal`` the tool's approach axis z is
−n and its x axis −e_v (the paper's wall orientation R_D generalised): R_D = [−e_v, e_u, −n];
its angular velocity is n × ṅ (the turn of the normal).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from itertools import repeat

import numpy as np

from controllers.types import CartesianReference, FloatArray
from sim.tasks.paths import PathCurve, TimedCurve, profile, smootherstep
from sim.tasks.surfaces import SurfaceGeometry

_new = object.__new__
#: Time the reference holds after the path (and the retract) in the nominal duration [s].
FINAL_HOLD = 0.5


def _ro(a: FloatArray) -> FloatArray:
    a.setflags(write=False)
    return a


@dataclass(frozen=True)
class ForceLaw:
    """F_D [N] as a function of the path's progress p ∈ [0, 1].

    Attributes:
        ends: Progress at which each piece ends (increasing, the last 1).
        start: F at each piece's start. end: F at each piece's end (a ramp when different).
    """

    ends: tuple[float, ...]
    start: tuple[float, ...]
    end: tuple[float, ...]

    def at(self, progress: FloatArray) -> FloatArray:
        """F_D [N] at each progress, (N,)."""
        p = np.clip(progress, 0.0, 1.0)
        i = np.minimum(np.searchsorted(np.asarray(self.ends), p, side="left"), len(self.ends) - 1)
        lo = np.concatenate(([0.0], self.ends[:-1]))[i]
        hi = np.asarray(self.ends)[i]
        frac = np.where(hi > lo, (p - lo) / np.where(hi > lo, hi - lo, 1.0), 0.0)
        f0, f1 = np.asarray(self.start)[i], np.asarray(self.end)[i]
        out: FloatArray = f0 + frac * (f1 - f0)
        return out


@dataclass(frozen=True)
class SurfaceTask:
    """A contact task on a surface (immutable); see the module docstring.

    Attributes:
        name: The task's name. family: the scheme family it is built for.
        surface: Its surface, base frame.
        curve: The path in (u, v) (None for waypoints). timed: the waypoints (or None).
        rate: Cruise rate of the path's parameter [m/s or rad/s]. ramp: ramp time [s].
        force: F_D along the path. depth: reference depth into the surface [m].
        tip_radius: Tip sphere radius [m] (the tool point's height above the surface).
        normal_orientation: The tool follows the normal (else: the start's orientation).
        approach: (distance [m], duration [s], settle [s], tilt [deg], tilt axis (3,)).
        retract: (distance [m], duration [s]) or None.
        q0: Initial joint positions [rad].
        fixed_rotation: The tool orientation at the path's start (3, 3).
    """

    name: str
    family: str
    surface: SurfaceGeometry
    curve: PathCurve | None
    timed: TimedCurve | None
    rate: float
    ramp: float
    force: ForceLaw
    depth: float
    tip_radius: float
    normal_orientation: bool
    approach: tuple[float, float, float, float, tuple[float, float, float]]
    retract: tuple[float, float] | None
    q0: FloatArray = field(default_factory=lambda: np.zeros(6))
    fixed_rotation: FloatArray = field(default_factory=lambda: np.eye(3))
    _path_end: float = field(init=False, repr=False, compare=False)
    _plane: tuple[FloatArray, FloatArray] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "q0", _ro(np.array(self.q0, dtype=np.float64)))
        if self.timed is not None:
            end = float(self.timed.times[-1])
        else:
            assert self.curve is not None
            end = profile(np.zeros(1), self.rate, self.ramp, self.curve.length)[3]
        object.__setattr__(self, "_path_end", end)
        start = self._raw(np.array([self.path_start]))
        object.__setattr__(self, "fixed_rotation", _ro(start[3][0].copy()))
        object.__setattr__(self, "_plane", (self.fixed_rotation, _ro(start[5][0].copy())))

    # -- timeline -------------------------------------------------------------------------
    @property
    def path_start(self) -> float:
        """Time the path starts [s] (after the approach move and the settle)."""
        return self.approach[1] + self.approach[2]

    @property
    def path_end(self) -> float:
        """Time the path ends [s] (``inf``: an endless circle)."""
        return self.path_start + self._path_end

    @property
    def steady_start(self) -> float:
        """Time from which the path runs at full speed [s]."""
        return self.path_start + (self.ramp if self.timed is None else 0.0)

    @property
    def steady_end(self) -> float:
        """Time the path leaves full speed [s] (``inf`` for an endless circle)."""
        if self.timed is not None:
            return self.path_end
        return self.path_end - self.ramp

    @property
    def nominal_duration(self) -> float:
        """The whole task [s]: to the retract's end and a hold (an endless circle: one lap)."""
        if not math.isfinite(self.path_end):
            return self.path_start + self.ramp + 2.0 * math.pi / self.rate
        back = self.retract[1] if self.retract is not None else 0.0
        return self.path_end + back + FINAL_HOLD

    @property
    def contact_x(self) -> float:
        """n·x of the tool point at first touch [m] along the push direction, at the start.

        The force predictor's model wall (``fp_wall_offset``, with ``fp_wall_normal`` =
        :attr:`push_normal`): the tangent plane at the path's start.
        """
        ref = self.reference(self.path_start)
        return float(np.dot(ref.position, self.push_normal) - self.depth)

    @property
    def push_normal(self) -> tuple[float, float, float]:
        """The direction the tool presses at the path's start (−n), base frame."""
        ref = self.reference(self.path_start)
        assert ref.normal is not None
        return (float(ref.normal[0]), float(ref.normal[1]), float(ref.normal[2]))

    # -- references -----------------------------------------------------------------------
    def _raw(
        self, t: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
        """(position, twist, acceleration, rotation, force-applied, normal-in) rows at t."""
        n_t = t.shape[0]
        tp = t - self.path_start
        if self.timed is not None:
            span = self._path_end
            uv, duv, dduv = self.timed.at_time(np.clip(tp, 0.0, span))
            moving = (tp > 0.0) & (tp < span)
            duv = np.where(moving[:, None], duv, 0.0)
            dduv = np.where(moving[:, None], dduv, 0.0)
            progress = np.clip(tp / span, 0.0, 1.0)
        else:
            assert self.curve is not None
            lam, dlam, ddlam, _ = profile(np.maximum(tp, 0.0), self.rate, self.ramp,
                                          self.curve.length)  # fmt: skip
            uv, d1, d2 = self.curve.at(lam)
            duv = d1 * dlam[:, None]
            dduv = d2 * (dlam * dlam)[:, None] + d1 * ddlam[:, None]
            length = self.curve.length
            progress = lam / length if math.isfinite(length) else np.zeros(n_t)
        u, v = uv[:, 0], uv[:, 1]
        du, dv = duv[:, 0:1], duv[:, 1:2]
        ddu, ddv = dduv[:, 0:1], dduv[:, 1:2]
        fr = self.surface.frames(u, v, self.tip_radius - self.depth)
        pos = fr.x
        curved = self.surface.kind != "plane"
        vel = fr.x_u * du + fr.x_v * dv
        acc = fr.x_u * ddu + fr.x_v * ddv
        n = fr.n
        dn = ddn = fr.n_u  # zeros on a plane
        if curved:
            acc += fr.x_uu * du * du + 2.0 * fr.x_uv * du * dv + fr.x_vv * dv * dv
            dn = fr.n_u * du + fr.n_v * dv
            ddn = fr.n_uu * du * du + 2.0 * fr.n_uv * du * dv + fr.n_vv * dv * dv
            ddn = ddn + fr.n_u * ddu + fr.n_v * ddv
        # approach and retract: offsets along the normal
        dist, dur = self.approach[0], self.approach[1]
        if dist > 0.0 and dur > 0.0 and float(t.min()) < dur:
            s, ds, dds = smootherstep(t / dur)
            k, dk, ddk = dist * (1.0 - s), -dist * ds / dur, -dist * dds / (dur * dur)
            pos = pos + k[:, None] * n
            vel += dk[:, None] * n + k[:, None] * dn
            acc += ddk[:, None] * n
        force = self.force.at(progress)
        if self.retract is not None and float(t.max()) > self.path_end:
            rd, rt = self.retract
            s, ds, dds = smootherstep((t - self.path_end) / rt)
            pos = pos + (rd * s)[:, None] * n
            vel += (rd * ds / rt)[:, None] * n
            acc += (rd * dds / (rt * rt))[:, None] * n
            force = np.where(t >= self.path_end, 0.0, force)
        twist = np.zeros((n_t, 6))
        twist[:, :3] = vel
        accel = np.zeros((n_t, 6))
        accel[:, :3] = acc
        if self.normal_orientation and curved:
            rot = np.stack((-fr.e_v, fr.e_u, -n), axis=2)  # columns x, y, z of the tool
            twist[:, 3:] = np.cross(n, dn)
            accel[:, 3:] = np.cross(n, ddn)
        elif self.normal_orientation:
            rot = np.stack((-fr.e_v[:1], fr.e_u[:1], -n[:1]), axis=2)  # one frame: a plane's
        else:
            rot = np.broadcast_to(self.fixed_rotation, (n_t, 3, 3))
        wrench = np.zeros((n_t, 6))
        wrench[:, :3] = -force[:, None] * n
        return pos, twist, accel, rot, wrench, -n

    def references(self, times: Sequence[float]) -> list[CartesianReference]:
        """The references at many times at once (the loop's blocks); each row read-only."""
        t = np.array(times, dtype=np.float64).reshape(-1)
        pos, vel, acc, rot, wrench, normal = self._raw(t)
        arrays = [np.ascontiguousarray(a) for a in (pos, vel, acc, wrench, normal)]
        for a in arrays:
            a.setflags(write=False)
        pos, vel, acc, wrench, normal = arrays
        rotations: Iterable[FloatArray]
        normals: Iterable[FloatArray]
        if self.surface.kind == "plane":  # one normal and one orientation: shared by every row
            rotations, normals = repeat(self._plane[0]), repeat(self._plane[1])
        else:
            normals = normal
            fixed = not self.normal_orientation
            rotations = repeat(self.fixed_rotation) if fixed else _ro(np.ascontiguousarray(rot))
        out: list[CartesianReference] = []
        append = out.append
        for p, r, v, a, w, n in zip(pos, rotations, vel, acc, wrench, normals, strict=False):
            ref: CartesianReference = _new(CartesianReference)
            rd = ref.__dict__
            rd["position"] = p
            rd["rotation"] = r
            rd["velocity"] = v
            rd["acceleration"] = a
            rd["wrench"] = w
            rd["normal"] = n
            append(ref)
        return out

    def reference(self, t: float) -> CartesianReference:
        """The reference at time t [s]."""
        return self.references([t])[0]

    def start_pose(self) -> FloatArray:
        """The desired pose at the path's start, 4×4, base frame."""
        ref = self.reference(self.path_start)
        return ref.pose

    def normals_at(self, points: FloatArray) -> FloatArray:
        """The surface's normal into the surface (−n) nearest each point, (N, 3)."""
        out: FloatArray = -self.surface.normals_at(points)
        return out


__all__ = ["FINAL_HOLD", "ForceLaw", "SurfaceTask"]
