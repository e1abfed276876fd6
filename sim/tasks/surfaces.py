"""Surface geometry in the base frame: points, normals and their derivatives in (u, v).

Each surface maps its coordinates (u, v) [m] to a point and an **outward** unit normal n
(toward the tool); the tool point (the tip sphere's centre) at height h above the surface is
X(u, v) = P(u, v) + h n(u, v). Every function here is vectorized over N points.

* **Plane** (point c, normal n, in-plane axes e_v = base Z projected on the plane, or base X
  when the plane is horizontal, and e_u = n × e_v): P = c + u e_u + v e_v.
* **Cylinder** (axis point c, unit axis a, radius R, ``facing`` d₀ ⊥ a, b = d₀ × a):
  θ = u/R, n = cos θ d₀ + sin θ b, P = c + v a + R n.
* **Sphere** (centre c, radius R, ``facing`` d₀, w = base Z made normal to d₀, b = d₀ × w):
  θ = u/R, φ = v/R, n = cos φ (cos θ d₀ + sin θ b) + sin φ w, P = c + R n.

At (0, 0) every surface's frame (e_u, e_v, n) is the same as the plane's with the same
normal, so a path reads the same on each. The frame reads (u, v) as the paper wall's (y, z)
seen from the robot (n = −X): e_u × e_v = −n, and the tool frame [−e_v, e_u, −n] is a
rotation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from controllers.types import FloatArray
from sim.errors import ConfigError

#: Largest latitude a sphere's path may reach [rad] (its frame degenerates at the poles).
MAX_LATITUDE = math.radians(80.0)


def _unit(v: FloatArray) -> FloatArray:
    out: FloatArray = v / np.linalg.norm(v)
    return out


def _perpendicular(v: FloatArray, n: FloatArray) -> FloatArray:
    """``v`` made normal to the unit ``n`` and unit (base X if ``v`` is along ``n``)."""
    p = v - (v @ n) * n
    if np.linalg.norm(p) < 1e-9:
        x = np.array((1.0, 0.0, 0.0))
        p = x - (x @ n) * n
    return _unit(p)


@dataclass(frozen=True)
class SurfaceFrames:
    """The tool point and the normal at N surface points, with their (u, v) derivatives.

    Attributes:
        x: Tool points X (N, 3) [m]. x_u, x_v, x_uu, x_uv, x_vv: its derivatives.
        n: Outward unit normals (N, 3). n_u, n_v, n_uu, n_uv, n_vv: their derivatives [1/m…].
        e_u: Unit tangent along u (N, 3). e_v: unit tangent along v (N, 3).
    """

    x: FloatArray
    x_u: FloatArray
    x_v: FloatArray
    x_uu: FloatArray
    x_uv: FloatArray
    x_vv: FloatArray
    n: FloatArray
    n_u: FloatArray
    n_v: FloatArray
    n_uu: FloatArray
    n_uv: FloatArray
    n_vv: FloatArray
    e_u: FloatArray
    e_v: FloatArray


@dataclass(frozen=True)
class SurfaceGeometry:
    """A task's surface in the base frame (see the module docstring).

    Attributes:
        kind: ``"plane"``, ``"cylinder"`` or ``"sphere"``.
        origin: The plane's point, the cylinder's axis point, the sphere's centre (3,) [m].
        normal: The plane's outward normal, else the facing direction d₀ (3,).
        axis: The plane's e_v, the cylinder's axis, the sphere's w (3,).
        side: The third axis: e_u (plane), b (cylinder, sphere) (3,).
        radius: Radius [m] (0 for a plane).
        extent: Half extents of (u, v) [m]: the plane's size, (π R, length) for a cylinder,
            (π R, R·MAX_LATITUDE) for a sphere.
        stiffness: K_E [N/m].
        friction: Coulomb μ [-].
    """

    kind: str
    origin: FloatArray
    normal: FloatArray
    axis: FloatArray
    side: FloatArray
    radius: float
    extent: tuple[float, float]
    stiffness: float
    friction: float

    @classmethod
    def build(
        cls,
        kind: str,
        origin: FloatArray,
        direction: FloatArray,
        *,
        radius: float = 0.0,
        facing: FloatArray | None = None,
        extent: tuple[float, float] = (0.5, 0.5),
        stiffness: float = 1.0e4,
        friction: float = 0.0,
    ) -> SurfaceGeometry:
        """A surface from its defining data (``direction``: the plane's normal, the axis).

        Raises:
            ConfigError: On an unknown kind.
        """
        z = np.array((0.0, 0.0, 1.0))
        o = np.asarray(origin, dtype=np.float64).copy()
        d = _unit(np.asarray(direction, dtype=np.float64))
        face = np.array((-1.0, 0.0, 0.0)) if facing is None else np.asarray(facing, float)
        if kind == "plane":
            e_v = _perpendicular(z, d)
            return cls(kind, o, d, e_v, np.cross(d, e_v), 0.0, extent, stiffness, friction)
        if kind == "cylinder":
            d0 = _perpendicular(face, d)
            return cls(
                kind, o, d0, d, np.cross(d0, d), radius, (math.pi * radius, extent[1]),
                stiffness, friction,
            )  # fmt: skip
        if kind == "sphere":
            d0 = _unit(face)
            w = _perpendicular(z, d0)
            ext = (math.pi * radius, radius * MAX_LATITUDE)
            return cls(kind, o, d0, w, np.cross(d0, w), radius, ext, stiffness, friction)
        raise ConfigError("surface.kind", kind, "valid: plane, cylinder, sphere")

    def frames(self, u: FloatArray, v: FloatArray, h: float) -> SurfaceFrames:
        """The tool point at height ``h`` [m] above (u, v) and the normal, with derivatives."""
        u = np.asarray(u, dtype=np.float64)[:, None]
        v = np.asarray(v, dtype=np.float64)[:, None]
        zero = np.zeros((u.shape[0], 3))
        if self.kind == "plane":
            n = np.broadcast_to(self.normal, zero.shape)
            e_u = np.broadcast_to(self.side, zero.shape)
            e_v = np.broadcast_to(self.axis, zero.shape)
            x = self.origin + u * self.side + v * self.axis + h * self.normal
            return SurfaceFrames(
                x, e_u, e_v, zero, zero, zero, n, zero, zero, zero, zero, zero, e_u, e_v
            )
        R, d0, b, a = self.radius, self.normal, self.side, self.axis
        th = u / R
        c, s = np.cos(th), np.sin(th)
        rho = R + h
        if self.kind == "cylinder":
            n = c * d0 + s * b
            n_t = -s * d0 + c * b  # dn/dθ (unit)
            n_u, n_uu = n_t / R, -n / (R * R)
            x = self.origin + v * a + rho * n
            return SurfaceFrames(
                x, rho * n_u, zero + a, rho * n_uu, zero, zero,
                n, n_u, zero, n_uu, zero, zero, n_t, zero + a,
            )  # fmt: skip
        ph = v / R
        cp, sp = np.cos(ph), np.sin(ph)
        ring = c * d0 + s * b
        ring_t = -s * d0 + c * b
        n = cp * ring + sp * a
        n_th = cp * ring_t
        n_ph = -sp * ring + cp * a
        n_thth = -cp * ring
        n_thph = -sp * ring_t
        n_phph = -n
        r2 = R * R
        n_u, n_v = n_th / R, n_ph / R
        n_uu, n_uv, n_vv = n_thth / r2, n_thph / r2, n_phph / r2
        x = self.origin + rho * n
        return SurfaceFrames(
            x, rho * n_u, rho * n_v, rho * n_uu, rho * n_uv, rho * n_vv,
            n, n_u, n_v, n_uu, n_uv, n_vv, ring_t, n_ph,
        )  # fmt: skip

    def project(self, points: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """The surface coordinates (u, v) of points, and their height above the surface [m].

        Args:
            points: (N, 3) [m], base frame.

        Returns:
            ``(u, v, height)``, each (N,); height along the outward normal.
        """
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3) - self.origin
        d0, a, b = self.normal, self.axis, self.side
        if self.kind == "plane":
            return p @ b, p @ a, p @ d0
        R = self.radius
        if self.kind == "cylinder":
            v = p @ a
            radial = p - v[:, None] * a
            th = np.arctan2(radial @ b, radial @ d0)
            return R * th, v, np.linalg.norm(radial, axis=1) - R
        r = np.linalg.norm(p, axis=1)
        ph = np.arcsin(np.clip((p @ a) / np.where(r > 0, r, 1.0), -1.0, 1.0))
        th = np.arctan2(p @ b, p @ d0)
        return R * th, R * ph, r - R

    def normals_at(self, points: FloatArray) -> FloatArray:
        """The outward unit normal at the surface point nearest each point, (N, 3)."""
        u, v, _ = self.project(points)
        return self.frames(u, v, 0.0).n.copy()

    def inside(self, u: FloatArray, v: FloatArray) -> NDArray[np.bool_]:
        """Whether each (u, v) lies within the surface's extent, (N,) bool."""
        eu, ev = self.extent
        tol = 1e-9
        out: NDArray[np.bool_] = (np.abs(u) <= eu + tol) & (np.abs(v) <= ev + tol)
        return out


__all__ = ["MAX_LATITUDE", "SurfaceFrames", "SurfaceGeometry"]
