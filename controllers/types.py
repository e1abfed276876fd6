"""Immutable values that cross the controller boundary.

Conventions, used everywhere in forceguard:

* SI units: metres, radians, seconds, newtons, newton-metres.
* Every Cartesian quantity is expressed in the robot's **base frame**.
* Twists and wrenches are 6-vectors ordered **[linear; angular]**: a twist is
  ``[v_x, v_y, v_z, ω_x, ω_y, ω_z]`` [m/s, rad/s], a wrench is
  ``[f_x, f_y, f_z, τ_x, τ_y, τ_z]`` [N, N·m].
* A wrench measured by the force sensor is the force the **environment exerts on the tool**.

Arrays are copied and made read-only when a value is built, so a value never aliases a
simulator's or a caller's buffer.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from controllers.errors import InputError

FloatArray = NDArray[np.float64]

N_JOINTS = 6


def frozen_array(
    value: ArrayLike, shape: tuple[int, ...], name: str, *, finite: bool = True
) -> FloatArray:
    """Return a read-only float64 copy of ``value`` after checking its shape (and finiteness).

    Args:
        value: Anything ``numpy.asarray`` accepts.
        shape: The required shape.
        name: The argument's name, used in the error message.
        finite: Whether NaN and infinite elements are refused.

    Returns:
        A new, read-only array of the given shape.

    Raises:
        InputError: If the shape is wrong, or ``finite`` and any element is NaN or infinite.
    """
    try:
        arr = np.array(value, dtype=np.float64, copy=True)
    except (TypeError, ValueError) as exc:
        raise InputError(name, f"cannot be read as a float array: {exc}") from exc
    if arr.shape != shape:
        raise InputError(name, f"has shape {arr.shape}, expected {shape}")
    if finite and not np.all(np.isfinite(arr)):
        raise InputError(name, "contains NaN or infinite values")
    arr.flags.writeable = False
    return arr


@dataclass(frozen=True)
class RobotState:
    """Measured joint state at one control instant.

    A measurement may carry NaN or infinite values (a failed encoder): they are kept, so that a
    safety monitor can see them; :attr:`finite` tells, and every controller refuses them.

    Attributes:
        t: Time [s].
        q: Joint positions, shape (6,) [rad].
        dq: Joint velocities, shape (6,) [rad/s].
    """

    t: float
    q: FloatArray
    dq: FloatArray

    def __post_init__(self) -> None:
        if not np.isfinite(self.t):
            raise InputError("t", "is not finite")
        object.__setattr__(self, "q", frozen_array(self.q, (N_JOINTS,), "q", finite=False))
        object.__setattr__(self, "dq", frozen_array(self.dq, (N_JOINTS,), "dq", finite=False))

    @property
    def finite(self) -> bool:
        """Whether every joint position and velocity is finite."""
        return bool(np.all(np.isfinite(self.q)) and np.all(np.isfinite(self.dq)))


#: Tolerance of the orthonormality check of a rotation matrix [-].
ROTATION_ATOL = 1e-6
#: Tolerance of the unit-length check of a reference's surface normal, on |n|² [-].
NORMAL_ATOL = 1e-6


def _is_rotation(rot: FloatArray) -> bool:
    """Whether ``rot`` is orthonormal within :data:`ROTATION_ATOL` and right-handed.

    Written with scalars: it runs for every reference built in a control loop.
    """
    (a, b, c), (d, e, f), (g, h, i) = (tuple(float(x) for x in row) for row in rot.tolist())
    cols = ((a, d, g), (b, e, h), (c, f, i))
    for j in range(3):
        for k in range(j, 3):
            dot = sum(x * y for x, y in zip(cols[j], cols[k], strict=True))
            if abs(dot - (1.0 if j == k else 0.0)) > ROTATION_ATOL:
                return False
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    return det > 0.0


def _zeros3() -> FloatArray:
    return np.zeros(3)


def _zeros6() -> FloatArray:
    return np.zeros(6)


@dataclass(frozen=True)
class CartesianReference:
    """Desired tool motion and contact wrench at one control instant, in the base frame.

    Attributes:
        position: Desired tool-point position X_D, shape (3,) [m].
        rotation: Desired tool orientation R_D, shape (3, 3), a rotation matrix.
        velocity: Desired tool twist Ẋ_D [linear; angular], shape (6,) [m/s, rad/s].
        acceleration: Desired tool acceleration Ẍ_D [linear; angular], shape (6,)
            [m/s², rad/s²].
        wrench: Desired contact wrench F_D that the tool applies to the environment,
            [force; torque], shape (6,) [N, N·m]. Zero for pure motion.
        normal: The surface normal at the contact point, a unit vector pointing from the
            tool into the surface (the direction the tool presses), shape (3,) [-]; or
            ``None`` (a task without a surface model: the schemes' configured force axes
            apply). The schemes' force axes follow it every step (the hybrid's selection
            matrix S = I − n nᵀ, the impedance and admittance force axis n).
    """

    position: FloatArray
    rotation: FloatArray
    velocity: FloatArray = field(default_factory=_zeros6)
    acceleration: FloatArray = field(default_factory=_zeros6)
    wrench: FloatArray = field(default_factory=_zeros6)
    normal: FloatArray | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", frozen_array(self.position, (3,), "position"))
        rot = frozen_array(self.rotation, (3, 3), "rotation")
        if not _is_rotation(rot):
            raise InputError("rotation", "is not a rotation matrix (RᵀR ≠ I or det R < 0)")
        object.__setattr__(self, "rotation", rot)
        object.__setattr__(self, "velocity", frozen_array(self.velocity, (6,), "velocity"))
        object.__setattr__(
            self, "acceleration", frozen_array(self.acceleration, (6,), "acceleration")
        )
        object.__setattr__(self, "wrench", frozen_array(self.wrench, (6,), "wrench"))
        if self.normal is not None:
            n = frozen_array(self.normal, (3,), "normal")
            if abs(float(n @ n) - 1.0) > NORMAL_ATOL:
                raise InputError("normal", f"is not a unit vector (|n| = {float(np.sqrt(n @ n))})")
            object.__setattr__(self, "normal", n)

    @property
    def pose(self) -> FloatArray:
        """The desired pose as a 4×4 homogeneous transform in the base frame."""
        T = np.eye(4)
        T[:3, :3] = self.rotation
        T[:3, 3] = self.position
        return T


@dataclass(frozen=True)
class Wrench:
    """A measured wrench, [force; torque] in the base frame, shape (6,) [N, N·m].

    This is the wrench the environment exerts on the tool, at the tool point. Like
    :class:`RobotState` it may carry non-finite values (a failed sensor); :attr:`finite` tells.

    Attributes:
        vector: The wrench, shape (6,) [N, N·m].
        stamp: Time the sensor took this sample [s], or ``None`` when unknown. A sample that is
            not refreshed keeps its old stamp, which is how a stale signal is seen.
    """

    vector: FloatArray = field(default_factory=_zeros6)
    stamp: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "vector", frozen_array(self.vector, (6,), "wrench", finite=False))
        if self.stamp is not None and not np.isfinite(self.stamp):
            raise InputError("stamp", "is not finite")

    @property
    def finite(self) -> bool:
        """Whether every component is finite."""
        return bool(np.all(np.isfinite(self.vector)))

    @property
    def force(self) -> FloatArray:
        """Force part, shape (3,) [N]."""
        return self.vector[:3]

    @property
    def torque(self) -> FloatArray:
        """Torque part, shape (3,) [N·m]."""
        return self.vector[3:]


@runtime_checkable
class Controller(Protocol):
    """What every controller (and every guarded controller) offers.

    ``compute`` returns the joint torque command τ, shape (6,) [N·m]; the reference is passed
    on every call and never stored; all integrator and filter state is explicit and cleared
    by ``reset``.
    """

    def compute(
        self, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        """Return the joint torque command, shape (6,) [N·m]."""
        ...

    def reset(self) -> None:
        """Clear integrator and filter state."""
        ...


class StepTerms(Protocol):
    """The model quantities a controller evaluated in its last ``compute`` call.

    Every scheme publishes them (attribute ``step_terms``, ``None`` before the first
    ``compute`` and after ``reset``). A guard reuses them only when asked to
    (``guard(..., share_model=True)``): by default it evaluates its own model, an independent
    channel (sharing the terms is the common-cause path FMEA-028 names). They are the
    controller's working arrays: read them, do not write or keep them past the next
    ``compute``. ``q`` and ``dq`` are the very array objects of the
    :class:`RobotState` they were computed from, so a consumer checks ``terms.q is state.q``
    (and ``terms.dq is state.dq``) before trusting them.

    Attributes:
        q: Joint positions the terms belong to, shape (6,) [rad] (the state's own array).
        dq: Joint speeds the terms belong to, shape (6,) [rad/s] (the state's own array).
        T: Tool pose at q, 4×4 homogeneous transform, base frame.
        J: Geometric Jacobian at the tool point at q, 6×6, rows [v; ω], base frame.
        M: Joint-space inertia M(q), 6×6, symmetric (armature included) [kg·m²].
        nle: N(q, q̇) = C(q, q̇)q̇ + g(q), shape (6,) [N·m].
        ik_reference_of: The reference object whose pose's IK nearest q the step solved, or
            None (the modified hybrid in contact solves IK(X_D) of the reference itself).
        ik_reference: That solution, 6 floats [rad] (None when ``ik_reference_of`` is).
    """

    @property
    def q(self) -> FloatArray:
        """Joint positions the terms belong to (6,) [rad]."""
        ...

    @property
    def dq(self) -> FloatArray:
        """Joint speeds the terms belong to (6,) [rad/s]."""
        ...

    @property
    def T(self) -> FloatArray:
        """Tool pose at q, (4, 4)."""
        ...

    @property
    def J(self) -> FloatArray:
        """Jacobian at q, (6, 6)."""
        ...

    @property
    def M(self) -> FloatArray:
        """Joint-space inertia at q, (6, 6) [kg·m²]."""
        ...

    @property
    def nle(self) -> FloatArray:
        """C(q, q̇)q̇ + g(q), (6,) [N·m]."""
        ...

    @property
    def ik_reference_of(self) -> CartesianReference | None:
        """The reference whose IK nearest q the step solved, or None."""
        ...

    @property
    def ik_reference(self) -> list[float] | None:
        """IK of ``ik_reference_of``'s pose nearest q, 6 floats [rad], or None."""
        ...


__all__ = [
    "NORMAL_ATOL",
    "N_JOINTS",
    "CartesianReference",
    "Controller",
    "FloatArray",
    "RobotState",
    "StepTerms",
    "Wrench",
    "frozen_array",
]
