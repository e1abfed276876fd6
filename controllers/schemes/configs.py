"""Frozen, validated configurations of the three scheme families.

Every field is checked at construction; a bad value raises :class:`~controllers.ConfigError`
naming the field. The defaults are the seed paper's where it gives them (inner joint PD
ζ = 0.8, ω_n = 50 rad/s, eq. 14–16; target impedance ζ = 0.8, ω_n = 15.6 rad/s, §5) and,
where it only shows a figure legend (the force gains), values tuned on forceguard's plant for
its default contact stiffness K_E = 1·10⁴ N/m (:data:`sim.plant.DEFAULT_K_ENV`); the
admittance gains scale as 1/K_E (paper §3.2: "the value of the A matrix should decrease as
the stiffness of the environment increases").
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from typing import Any, TypeVar

from controllers.errors import ConfigError
from controllers.schemes.force_prediction import ForcePredictionConfig, finite_number

#: Contact stiffness the default force gains are tuned for [N/m].
NOMINAL_K_ENV = 1.0e4


def _positive(name: str, value: float, *, allow_zero: bool = False) -> None:
    value = finite_number(name, value)
    if value < 0 or (value == 0 and not allow_zero):
        raise ConfigError(name, value, "must be ≥ 0" if allow_zero else "must be > 0")


def _flag(name: str, value: object) -> None:
    if not isinstance(value, bool):
        raise ConfigError(name, value, "must be true or false")


def _prediction(value: object) -> None:
    if not isinstance(value, ForcePredictionConfig):
        raise ConfigError("force_prediction", value, "must be a ForcePredictionConfig")


@dataclass(frozen=True)
class JointPDConfig:
    """Inner joint-space PD loop, eq. 14–16: K_p = ω_n² M', K_d = 2 ζ ω_n M', M' = diag M(q).

    Attributes:
        zeta: Damping ratio ζ [-].
        omega_n: Natural frequency ω_n [rad/s].
        contact_feedforward: Add the paper's J^T K_E (X − X_E) feed-forward. forceguard's
            force sensor *is* the compliant element K_E (the wall is rigid, §3.1), so
            K_E (X − X_E) is the force the tool applies, −F_sensed; the term is J^T (−F_sensed).
        max_dt: Longest interval [s] a filter or integrator integrates over in one call (a
            long gap between calls, e.g. after lost packets, is clamped to it).
    """

    zeta: float = 0.8
    omega_n: float = 50.0
    contact_feedforward: bool = True
    max_dt: float = 0.02

    def __post_init__(self) -> None:
        _positive("zeta", self.zeta)
        _positive("omega_n", self.omega_n)
        _flag("contact_feedforward", self.contact_feedforward)
        _positive("max_dt", self.max_dt)


@dataclass(frozen=True)
class ImpedanceConfig:
    """Target impedance of eq. 4 on the three translational axes, plus the inner PD.

    M ẍ_I + D ẋ_I + K x_I = −F + M ẍ_D + D ẋ_D + K x_D with, per axis,
    K = M ω_n², D = 2 ζ ω_n M; F is the force the tool applies to the environment.

    The contact feed-forward J^T F is **off** by default here: with it, the inner loop holds
    X = X_I rigidly, so the wall closes a loop of stiffness K + K_E around the target impedance
    (ω ≈ √((K + K_E)/M) ≈ 101 rad/s, ζ ≈ 0.12 for K_E = 10⁴ N/m), faster than the 50 rad/s
    inner PD: measured, the tip then bounces on and off the wall at ≈ 15 Hz with 10 N spikes
    (perhaps the paper's Fig. 8 "on and off contact"). Without it the force decays smoothly.

    Attributes:
        zeta: Target damping ratio ζ [-].
        omega_n: Target natural frequency ω_n [rad/s].
        mass: Target inertia M per axis [kg] (the paper fixes only ζ and ω_n).
        pd: Inner joint PD loop.
        force_prediction: Delay compensation of the sensed force (the same for both laws).
    """

    zeta: float = 0.8
    omega_n: float = 15.6
    mass: float = 1.0
    pd: JointPDConfig = field(default_factory=lambda: JointPDConfig(contact_feedforward=False))
    force_prediction: ForcePredictionConfig = field(default_factory=ForcePredictionConfig)

    def __post_init__(self) -> None:
        _positive("zeta", self.zeta)
        _positive("omega_n", self.omega_n)
        _positive("mass", self.mass)
        if not isinstance(self.pd, JointPDConfig):
            raise ConfigError("pd", self.pd, "must be a JointPDConfig")
        _prediction(self.force_prediction)

    @property
    def stiffness(self) -> float:
        """Target stiffness K = M ω_n² [N/m]."""
        return self.mass * self.omega_n**2

    @property
    def damping(self) -> float:
        """Target damping D = 2 ζ ω_n M [N·s/m]."""
        return 2.0 * self.zeta * self.omega_n * self.mass


@dataclass(frozen=True)
class AdmittanceConfig:
    """PID force compensator of eq. 9–10 on the three translational axes, plus the inner PD.

    X_C = k_p E + k_i ∫E dt + k_d dE/dt with E = F_D − F (the tool's applied force), the
    derivative taken on a first-order filtered E (time constant ``tau_d``), and
    X_ref = X_D + X_C.

    Anti-windup (conditional integration), per axis: the integral is held while X_C is at
    its bound and E would drive it further out, and while |E| exceeds ``max_force_error``
    (an impact or a contact the compensator cannot correct, e.g. the tool pushed from the
    side or behind; the proportional term still acts). The integral itself stays within
    ``max_offset``.

    Attributes:
        kp: Proportional admittance k_p [m/N].
        ki: Integral admittance k_i [m/(N·s)].
        kd: Derivative admittance k_d [m·s/N].
        tau_d: Derivative filter time constant [s].
        max_offset: Bound on each component of X_C [m] (anti-windup).
        max_force_error: Largest |E| [N] the integral integrates; beyond it, it is held.
        pd: Inner joint PD loop.
        force_prediction: Delay compensation of the sensed force (the same for both laws).
    """

    kp: float = 0.2 / NOMINAL_K_ENV
    ki: float = 12.0 / NOMINAL_K_ENV
    kd: float = 0.0
    tau_d: float = 0.005
    max_offset: float = 0.05
    max_force_error: float = 100.0
    pd: JointPDConfig = field(default_factory=JointPDConfig)
    force_prediction: ForcePredictionConfig = field(default_factory=ForcePredictionConfig)

    def __post_init__(self) -> None:
        _positive("kp", self.kp, allow_zero=True)
        _positive("ki", self.ki, allow_zero=True)
        _positive("kd", self.kd, allow_zero=True)
        _positive("tau_d", self.tau_d)
        _positive("max_offset", self.max_offset)
        _positive("max_force_error", self.max_force_error)
        if not isinstance(self.pd, JointPDConfig):
            raise ConfigError("pd", self.pd, "must be a JointPDConfig")
        _prediction(self.force_prediction)


@dataclass(frozen=True)
class HybridConfig:
    """Hybrid position/force control (Fig. 3/6): PD in the position subspace, PI in the force one.

    S = diag(s_j) selects position control (s_j = 1) or force control (s_j = 0) per
    translational axis of the base frame; orientation is always position-controlled. A
    reference that carries a surface normal n (:class:`controllers.types.CartesianReference`)
    replaces ``force_axes`` with n at every step: S = I − n nᵀ. The
    force law is τ_f = J^T (I − S) [F_D + k_p E + k_i ∫E dt], E = F_D − F. Until the
    contact force exceeds ``contact_threshold`` the controller is a pure position
    controller whose target lies ``approach_depth`` beyond X_D along the desired force
    (§5: "switch to a pure position controller until the contact is established"). Contact
    is lost when the force stays below ``contact_threshold`` for ``contact_loss_time`` with
    the tool more than ``contact_loss_distance`` short of X_D (knocked off the surface), or
    with no force asked for (F_D = 0 on the force axes: a retract from the surface); the
    controller then returns to that approach mode (the force axes have no position
    restoring term) until contact is established again. A force that vanishes with the tool
    at or beyond X_D (surface gone, sensor fault) is left to the monitors.

    Attributes:
        force_axes: Which base axes (x, y, z) are force-controlled (s_j = 0).
        kp: Proportional force gain k_p [-].
        ki: Integral force gain k_i [1/s].
        max_integral: Bound on each component of k_i ∫E [N] (anti-windup).
        contact_threshold: Applied force [N] that establishes contact.
        contact_loss_time: How long [s] the force must stay below ``contact_threshold``
            for contact to count as lost.
        contact_loss_distance: How far [m] the tool must be short of X_D along the desired
            force for contact to count as lost.
        approach_depth: How far beyond X_D the approach target lies [m].
        pd: Inner joint PD loop (position subspace).
        force_prediction: Delay compensation of the sensed force (the same for both laws).
    """

    force_axes: tuple[bool, bool, bool] = (True, False, False)
    kp: float = 0.3
    ki: float = 20.0
    max_integral: float = 50.0
    contact_threshold: float = 2.0
    contact_loss_time: float = 0.03
    contact_loss_distance: float = 0.01
    approach_depth: float = 0.002
    pd: JointPDConfig = field(default_factory=JointPDConfig)
    force_prediction: ForcePredictionConfig = field(default_factory=ForcePredictionConfig)

    def __post_init__(self) -> None:
        axes = self.force_axes
        ok = isinstance(axes, tuple) and len(axes) == 3
        if not (ok and all(isinstance(a, bool) for a in axes)):
            raise ConfigError("force_axes", axes, "must be a tuple of three booleans (x, y, z)")
        if not any(axes):
            raise ConfigError("force_axes", axes, "at least one axis must be force-controlled")
        _positive("kp", self.kp, allow_zero=True)
        _positive("ki", self.ki, allow_zero=True)
        _positive("max_integral", self.max_integral)
        _positive("contact_threshold", self.contact_threshold)
        _positive("contact_loss_time", self.contact_loss_time)
        _positive("contact_loss_distance", self.contact_loss_distance, allow_zero=True)
        _positive("approach_depth", self.approach_depth, allow_zero=True)
        if not isinstance(self.pd, JointPDConfig):
            raise ConfigError("pd", self.pd, "must be a JointPDConfig")
        _prediction(self.force_prediction)


SchemeConfig = ImpedanceConfig | AdmittanceConfig | HybridConfig
C = TypeVar("C", ImpedanceConfig, AdmittanceConfig, HybridConfig, JointPDConfig)


#: Nested configurations settable through prefixed override keys: prefix → field name.
_NESTED = {"pd_": "pd", "fp_": "force_prediction"}


def with_overrides(config: C, overrides: dict[str, Any]) -> C:
    """Return ``config`` with fields replaced; prefixed keys set a nested configuration's fields.

    ``pd_<name>`` sets the inner PD's field ``<name>``, ``fp_<name>`` the force prediction's
    (:class:`~controllers.schemes.force_prediction.ForcePredictionConfig`).

    Args:
        config: A scheme configuration.
        overrides: Field names and values, e.g. ``{"ki": 1e-3, "pd_omega_n": 40.0,
            "fp_enabled": False}``.

    Returns:
        A new, validated configuration.

    Raises:
        ConfigError: On an unknown field (the message lists the valid ones) or a bad value.
    """
    own = {f.name for f in fields(config)}
    nested_fields = {
        prefix: {f.name for f in fields(getattr(config, name))}
        for prefix, name in _NESTED.items()
        if name in own
    }
    direct: dict[str, Any] = {}
    nested: dict[str, dict[str, Any]] = {}
    for key, value in overrides.items():
        prefix = key[:3]
        if key in own:
            direct[key] = value
        elif prefix in nested_fields and key[3:] in nested_fields[prefix]:
            nested.setdefault(prefix, {})[key[3:]] = value
        else:
            valid = set(own) - {_NESTED[p] for p in nested_fields}
            for p, names in nested_fields.items():
                valid |= {p + n for n in names}
            raise ConfigError(key, value, f"unknown parameter; valid: {', '.join(sorted(valid))}")
    for prefix, values in nested.items():
        name = _NESTED[prefix]
        base = direct.get(name, getattr(config, name))
        if type(base) is not type(getattr(config, name)):
            raise ConfigError(name, base, f"must be a {type(getattr(config, name)).__name__}")
        try:
            direct[name] = replace(base, **values)
        except ConfigError as exc:  # name the key as the caller wrote it
            raise ConfigError(prefix + exc.field, exc.value, exc.reason) from None
    return replace(config, **direct)


__all__ = [
    "NOMINAL_K_ENV",
    "AdmittanceConfig",
    "HybridConfig",
    "ImpedanceConfig",
    "JointPDConfig",
    "SchemeConfig",
    "with_overrides",
]
