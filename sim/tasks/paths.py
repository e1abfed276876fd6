"""Paths in surface coordinates (u, v) and the speed profile that runs along them.

A path is a curve (u, v)(λ) of a parameter λ ∈ [0, Λ]: the arc length [m] for lines, rasters
and spirals, the angle [rad] for a circle (so the paper's circle keeps its angular law
exactly). :meth:`PathCurve.at` gives (u, v) and its first and second derivatives in λ.

The parameter runs by :func:`profile`: held at 0, then its rate rises from 0 to the cruise
rate over ``ramp`` seconds along the smootherstep s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (no step in
velocity or acceleration), cruises, and falls back to 0 over ``ramp`` seconds at λ = Λ (no
end for an endless circle). Waypoints bring their own timing (:class:`TimedCurve`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from controllers.types import FloatArray

Derivs = tuple[FloatArray, FloatArray, FloatArray]  # (N, 2) each: (u, v), d/dλ, d²/dλ²


def smootherstep(tau: FloatArray) -> Derivs:
    """s(τ), s′(τ), s″(τ) of the smootherstep on [0, 1] (clipped outside)."""
    t = np.clip(tau, 0.0, 1.0)
    t2 = t * t
    s = t2 * t * (10.0 - 15.0 * t + 6.0 * t2)
    ds = 30.0 * t2 * (1.0 - 2.0 * t + t2)
    dds = 60.0 * t * (1.0 - 3.0 * t + 2.0 * t2)
    inside = (tau > 0.0) & (tau < 1.0)
    return s, np.where(inside, ds, 0.0), np.where(inside, dds, 0.0)


@dataclass(frozen=True)
class Segment:
    """One piece of a piecewise path: a line or a circular arc in (u, v).

    Attributes:
        start: Arc length at which it starts [m]. length: its length [m].
        kind: ``"line"`` or ``"arc"``.
        a: Line start (u, v), or arc centre. b: line unit direction, or (radius, start
            angle [rad]). turn: arc direction (+1 counter-clockwise, −1 clockwise).
    """

    start: float
    length: float
    kind: str
    a: tuple[float, float]
    b: tuple[float, float]
    turn: float = 1.0


@dataclass(frozen=True)
class PathCurve:
    """A path in (u, v) of its parameter λ (see the module docstring).

    Attributes:
        length: Λ, the parameter's end (``math.inf``: endless).
        segments: The pieces, by arc length (lines, rasters); empty for a circle or spiral.
        circle: (centre u, centre v, radius, start angle) of a circle, else None.
        spiral: (centre u, centre v, r_start, r_end, turns) of a spiral, else None.
    """

    length: float
    segments: tuple[Segment, ...] = ()
    circle: tuple[float, float, float, float] | None = None
    spiral: tuple[float, float, float, float, float] | None = None
    _table: tuple[FloatArray, FloatArray] | None = None
    _starts: FloatArray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_starts", np.array([s.start for s in self.segments]))

    @classmethod
    def line(cls, start: tuple[float, float], end: tuple[float, float]) -> PathCurve:
        """A straight line."""
        du, dv = end[0] - start[0], end[1] - start[1]
        n = math.hypot(du, dv)
        return cls(n, (Segment(0.0, n, "line", start, (du / n, dv / n)),))

    @classmethod
    def raster(
        cls, origin: tuple[float, float], width: float, stepover: float, passes: int
    ) -> PathCurve:
        """A zig-zag of passes along u, joined by half circles of diameter ``stepover``."""
        segs: list[Segment] = []
        s = 0.0
        u0, v0 = origin
        r = 0.5 * stepover
        for k in range(passes):
            right = k % 2 == 0
            v = v0 + k * stepover
            start = (u0, v) if right else (u0 + width, v)
            segs.append(Segment(s, width, "line", start, (1.0 if right else -1.0, 0.0)))
            s += width
            if k < passes - 1:
                cu = u0 + width if right else u0
                # right end: turn counter-clockwise from −π/2; left end: clockwise from −π/2
                segs.append(
                    Segment(s, math.pi * r, "arc", (cu, v + r), (r, -0.5 * math.pi),
                            1.0 if right else -1.0)
                )  # fmt: skip
                s += math.pi * r
        return cls(s, tuple(segs))

    @classmethod
    def circle_path(
        cls, center: tuple[float, float], radius: float, start: float, laps: float | None
    ) -> PathCurve:
        """A circle parametrised by its angle λ from ``start`` [rad]."""
        end = math.inf if laps is None else 2.0 * math.pi * laps
        return cls(end, circle=(center[0], center[1], radius, start))

    @classmethod
    def spiral_path(
        cls, center: tuple[float, float], r0: float, r1: float, turns: float
    ) -> PathCurve:
        """An Archimedean spiral, by arc length (a dense table of the angle's arc length)."""
        phi = np.linspace(0.0, 2.0 * math.pi * turns, 4096)
        k = (r1 - r0) / (2.0 * math.pi * turns)
        speed = np.hypot(k, r0 + k * phi)  # |d(u, v)/dφ|
        arc = np.concatenate(([0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(phi))))
        return cls(float(arc[-1]), spiral=(center[0], center[1], r0, r1, turns), _table=(arc, phi))

    def at(self, lam: FloatArray) -> Derivs:
        """(u, v), d(u, v)/dλ, d²(u, v)/dλ² at parameters ``lam`` (N,), each (N, 2)."""
        lam = np.asarray(lam, dtype=np.float64)
        if self.circle is not None:
            cu, cv, r, a0 = self.circle
            ang = a0 + lam
            c, s = np.cos(ang), np.sin(ang)
            p = np.stack((cu + r * c, cv + r * s), axis=1)
            d1 = np.stack((-r * s, r * c), axis=1)
            return p, d1, np.stack((-r * c, -r * s), axis=1)
        if self.spiral is not None:
            return self._spiral(lam)
        return self._pieces(lam)

    def _spiral(self, lam: FloatArray) -> Derivs:
        assert self.spiral is not None and self._table is not None
        cu, cv, r0, r1, turns = self.spiral
        arc, table = self._table
        k = (r1 - r0) / (2.0 * math.pi * turns)
        phi = np.interp(lam, arc, table)
        r = r0 + k * phi
        c, s = np.cos(phi), np.sin(phi)
        dp = np.stack((k * c - r * s, k * s + r * c), axis=1)  # d/dφ
        ddp = np.stack((-2 * k * s - r * c, 2 * k * c - r * s), axis=1)
        g = np.hypot(dp[:, 0], dp[:, 1])  # ds/dφ
        dphi = 1.0 / g
        dg = (dp * ddp).sum(axis=1) / g  # d(ds/dφ)/dφ
        ddphi = -dg * dphi**3
        p = np.stack((cu + r * c, cv + r * s), axis=1)
        return p, dp * dphi[:, None], ddp * (dphi * dphi)[:, None] + dp * ddphi[:, None]

    def _pieces(self, lam: FloatArray) -> Derivs:
        starts = self._starts
        idx = np.clip(np.searchsorted(starts, lam, side="right") - 1, 0, len(starts) - 1)
        n = lam.shape[0]
        p, d1, d2 = np.zeros((n, 2)), np.zeros((n, 2)), np.zeros((n, 2))
        first, last = (int(idx.min()), int(idx.max())) if n else (0, -1)
        for i in range(first, last + 1):  # the pieces this block of parameters touches
            seg = self.segments[i]
            sel: slice | FloatArray = slice(None) if first == last else idx == i
            ds = np.clip(lam[sel] - seg.start, 0.0, seg.length)
            if ds.size == 0:
                continue
            if seg.kind == "line":
                p[sel] = np.asarray(seg.a) + ds[:, None] * np.asarray(seg.b)
                d1[sel] = seg.b
                continue
            r, a0 = seg.b
            ang = a0 + seg.turn * ds / r
            c, s = np.cos(ang), np.sin(ang)
            p[sel, 0], p[sel, 1] = seg.a[0] + r * c, seg.a[1] + r * s
            d1[sel, 0], d1[sel, 1] = -seg.turn * s, seg.turn * c
            d2[sel, 0], d2[sel, 1] = -c / r, -s / r
        return p, d1, d2


@dataclass(frozen=True)
class TimedCurve:
    """Waypoints in (u, v) at given times, joined by smootherstep moves (stops at each)."""

    times: FloatArray
    points: FloatArray  # (K, 2)

    def at_time(self, t: FloatArray) -> Derivs:
        """(u, v) and its first and second time derivatives at times ``t`` from the start."""
        ts, pts = self.times, self.points
        i = np.clip(np.searchsorted(ts, t, side="right") - 1, 0, len(ts) - 2)
        dt = ts[i + 1] - ts[i]
        s, ds, dds = smootherstep((t - ts[i]) / dt)
        gap = pts[i + 1] - pts[i]
        p = pts[i] + s[:, None] * gap
        return p, (ds / dt)[:, None] * gap, (dds / (dt * dt))[:, None] * gap


def profile(
    t: FloatArray, rate: float, ramp: float, length: float
) -> tuple[FloatArray, FloatArray, FloatArray, float]:
    """λ, λ̇, λ̈ at times ``t`` from the path's start, and the time the path ends.

    Args:
        t: Times from the start of the path [s], (N,).
        rate: Cruise rate of λ [m/s or rad/s].
        ramp: Time of each ramp [s].
        length: Λ (``math.inf``: no ramp down).

    Returns:
        ``(λ, λ̇, λ̈, end)``; a path shorter than one ramp up and down is run slower.
    """
    if math.isfinite(length) and rate * ramp > length:
        rate = length / ramp
    end = ramp + (length - rate * ramp) / rate + ramp if math.isfinite(length) else math.inf
    if t.size and float(t.min()) >= ramp and float(t.max()) <= end - ramp:  # cruising only
        return rate * (0.5 * ramp + (t - ramp)), np.full(t.shape, rate), np.zeros(t.shape), end
    tau = t / ramp
    t2 = np.clip(tau, 0.0, 1.0) ** 2
    ti = np.clip(tau, 0.0, 1.0)
    up = rate * ramp * t2 * t2 * (2.5 - 3.0 * ti + t2)
    s, ds, _ = smootherstep(tau)
    lam = np.where(tau >= 1.0, rate * (0.5 * ramp + (t - ramp)), up)
    dlam = rate * s
    ddlam = rate * ds / ramp
    if not math.isfinite(length):
        return lam, dlam, ddlam, math.inf
    back = end - t  # the ramp down mirrors the ramp up
    tb = back / ramp
    tb2 = np.clip(tb, 0.0, 1.0) ** 2
    tbi = np.clip(tb, 0.0, 1.0)
    s_b, ds_b, _ = smootherstep(tb)
    down = tb < 1.0
    lam = np.where(down, length - rate * ramp * tb2 * tb2 * (2.5 - 3.0 * tbi + tb2), lam)
    dlam = np.where(down, rate * s_b, dlam)
    ddlam = np.where(down, -rate * ds_b / ramp, ddlam)
    return lam, dlam, ddlam, end


__all__ = ["PathCurve", "Segment", "TimedCurve", "profile", "smootherstep"]
