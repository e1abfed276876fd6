"""The plant's MuJoCo model: its parameters, its MJCF text and its serial chain.

The MJCF is built from :func:`controllers.robot.mjcf_robot` text, edited as XML:

* **Robot**: the MJCF (joints ``j1``…``j6``, motors ``m1``…``m6`` with ``ctrlrange`` = ±torque
  limit), timestep ≤ 0.5 ms, integrator ``Euler`` (see :data:`INTEGRATOR`), solver PGS (see
  :data:`SOLVER`), constraint islands off (:data:`DISABLE`).
* **Tip**: body ``tip`` welded to ``link6`` at the ``tool`` site (same frame), carrying a
  frictionless sphere of radius ``tip_radius`` centred on the tool point, so the tool point is
  the sphere's centre and touches the wall when x_tool = ``wall_x − tip_radius``. A
  ``payload`` body at the same point (before the sensor) carries the plant's payload mass.
* **Wall**: a plate normal to base X whose face (toward the robot) lies at ``wall_x``, mounted
  on a slide joint along X with spring stiffness **K_E = ``k_env``** [N/m] and damping
  2 ζ_E √(K_E m_E). The paper's environment is rigid and K_E is the force sensor's compliance
  (§3.1); here that compliant element is the wall mount, so the contact force is
  F = K_E·δ + c·δ̇ + m_E·δ̈ with δ the mount deflection. The tip–wall contact itself is stiff
  (``solref`` time constant 1 ms, ≈ 10⁶ N/m in series, i.e. < 1 % softer than K_E, checked
  by a test).
* **Collisions**: only what can touch is tested. The tip–wall contact is an explicit
  ``<pair>``; every geom has ``contype = conaffinity = 0`` while the obstacle is off, so the
  broad phase has nothing to do. **Obstacle**: a sphere geom parked at :data:`FAR`, inactive
  until the plant places it and switches on its collision bits.

:class:`ToolChain` reads the compiled model's chain world → link1 … link6 → ``tool`` site back,
to compute many tool poses at once (the loop's trace).
"""

from __future__ import annotations

import ctypes
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np
from defusedxml.ElementTree import fromstring as safe_fromstring
from numpy.typing import ArrayLike
from threadpoolctl import threadpool_limits

from controllers.robot import mjcf_robot
from controllers.robot.interface import Robot
from controllers.types import FloatArray
from sim.errors import ConfigError
from sim.tasks.surfaces import SurfaceGeometry

#: Default contact (sensor/environment) stiffness K_E [N/m].
DEFAULT_K_ENV = 1.0e4
#: Default wall face position along base X [m] (circles around (y, z) = (−0.15, 0.60) stay
#: inside the limits with |q5| ≥ 42°, cond J ≤ 9.2; a survey of the classic Puma).
DEFAULT_WALL_X = 0.61
#: Where inactive geoms are parked [m].
FAR = 100.0
#: Thickness of the wall plate along X [m].
WALL_THICKNESS = 0.02
_WALL_HALF = 2.0  # half side [m]: a tool sliding up a frictionless wall must not pass its edge
_SOLREF = "0.001 1"  # contact time constant 1 ms, critically damped
_SOLIMP = "0.95 0.99 0.0005"
#: MuJoCo integrator. ``Euler`` integrates joint damping (the brakes, the wall mount's damper)
#: implicitly; ``implicitfast`` adds the velocity derivatives of actuator and passive forces,
#: which are zero here (pure torque motors, no fluid forces), so both give the same motion
#: (measured: bitwise the same nominal runs) and Euler is cheaper.
INTEGRATOR = "Euler"
#: MuJoCo options that change cost, not results: constraint islands only pay off for many
#: independent contacts (here: one); measured bitwise the same nominal runs without them.
#: Measured and not taken (``mj_step`` from the same recorded states, none beyond
#: ±0.2 µs of noise per 1 ms cycle of ≈ 8 µs): disabling filterparent, midphase, warmstart,
#: autoreset, native CCD, refsafe or sensors; a dense Jacobian; 20 solver iterations; no light;
#: the tip body fused into its parent (−0.09 µs). MuJoCo 4's stage timers run regardless.
DISABLE = ("mjDSBL_ISLAND",)
#: Constraint solver. PGS solves the same convex problem as the default Newton solver to the
#: same tolerance (``opt.tolerance`` 1e-8); with the one frictionless contact and the joint
#: limits of this model it is cheaper (≈ 0.4 µs per physics step). Measured on the nominal
#: runs: joint positions within 1e-8 rad of Newton's, every metric within 2e-5 relative.
SOLVER = "PGS"


def _zero_clock() -> float:
    """A clock that always reads 0 (compiled by :func:`quiet_stage_timers`)."""
    return 0.0


_QUIET: list[Any] = []  # [compiled cfunc, its ctypes pointer]: kept alive while installed


def quiet_stage_timers() -> bool:
    """Stop MuJoCo's per-stage profiling clock (``data.timer``), unless a clock is set.

    Without an ``mjcb_time`` callback, MuJoCo 4 reads the system clock around every stage of
    its pipeline: about 60 reads per 1 ms control cycle here, ≈ 1.3 µs of the ≈ 8 µs that the
    two physics steps cost (measured from the same recorded states). Nothing in forceguard
    reads ``data.timer``, so this installs a compiled clock (a numba ``cfunc``) that reads 0:
    the stage timers then stay at 0, and the physics is untouched (bitwise, checked by a test).
    MuJoCo's callback is process-wide: a clock already set with ``mujoco.set_mjcb_time`` is
    kept, and setting one afterwards replaces this one (profiling works as before).

    Returns:
        Whether the zero clock is installed (False: a clock was set, or the compiled code is
        off: ``FORCEGUARD_KERNELS=0`` or numba missing).
    """
    current = mujoco.get_mjcb_time()
    if _QUIET and current is _QUIET[1]:
        return True
    if current is not None:
        return False
    if not _QUIET:
        from controllers.kernels import jit

        if not jit.ENABLED:  # FORCEGUARD_KERNELS=0 (or no numba): nothing compiled at all
            return False
        import numba

        compiled = numba.cfunc(numba.float64(), cache=True)(_zero_clock)
        address = compiled.address
        if address is None:  # pragma: no cover - a compiled cfunc always has one
            return False
        _QUIET[:] = [compiled, ctypes.cast(address, ctypes.CFUNCTYPE(ctypes.c_double))]
    mujoco.set_mjcb_time(_QUIET[1])
    return True


@dataclass(frozen=True)
class PlantConfig:
    """Plant parameters (frozen, validated).

    Attributes:
        params: Robot parameter set, ``"classic"`` or ``"paper"``.
        wall_x: Wall face position along base X [m]; ``None``: no wall.
        k_env: Contact stiffness K_E of the wall mount [N/m].
        env_damping_ratio: Damping ratio ζ_E of the wall mount [-].
        wall_mass: Moving mass m_E of the wall plate [kg].
        tip_radius: Radius of the tip sphere [m].
        timestep: Physics timestep [s], ≤ 0.5 ms.
        control_period: Control period [s], a whole number of timesteps.
        brake_damping: Joint damping while the brakes hold [N·m·s/rad].
        surface: A task's surface (plane, cylinder, sphere) in place of the wall; its
            stiffness and friction replace ``k_env`` and the frictionless contact, and
            ``wall_x`` is then its offset along its push direction (see :func:`build_mjcf`).
    """

    params: str = "classic"
    wall_x: float | None = DEFAULT_WALL_X
    k_env: float = DEFAULT_K_ENV
    env_damping_ratio: float = 0.7
    wall_mass: float = 0.2
    tip_radius: float = 0.01
    timestep: float = 5e-4
    control_period: float = 1e-3
    brake_damping: float = 1e5
    surface: SurfaceGeometry | None = None

    def __post_init__(self) -> None:
        for name in ("k_env", "wall_mass", "tip_radius", "timestep", "control_period"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ConfigError(name, value, "must be a finite number > 0")
        for name in ("env_damping_ratio", "brake_damping"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
                raise ConfigError(name, value, "must be a finite number ≥ 0")
        if self.wall_x is not None and not (
            isinstance(self.wall_x, int | float) and math.isfinite(self.wall_x)
        ):
            raise ConfigError("wall_x", self.wall_x, "must be a finite number [m] or None")
        if self.timestep > 5e-4 + 1e-15:
            raise ConfigError("timestep", self.timestep, "must be ≤ 0.0005 s")
        ratio = self.control_period / self.timestep
        if abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio) or round(ratio) < 1:
            raise ConfigError(
                "control_period",
                self.control_period,
                f"must be a whole number of physics timesteps ({self.timestep} s); "
                f"it is {ratio:.6g} of them",
            )

    @property
    def substeps(self) -> int:
        """Physics steps per control period."""
        return round(self.control_period / self.timestep)


def build_mjcf(config: PlantConfig, robot: Robot) -> str:
    """The plant's MJCF text: the robot's MJCF plus tip, payload, wall, obstacle and contact pair.

    Args:
        config: Plant parameters (timestep, wall, tip radius, mount stiffness and damping).
        robot: The robot whose one description gives the arm's MJCF.

    Returns:
        The MJCF document as text, ready for ``mujoco.MjModel.from_xml_string``.
    """
    root = safe_fromstring(mjcf_robot(robot.description, timestep=config.timestep))
    option = root.find("option")
    if option is None:  # pragma: no cover - the robot's MJCF always has one
        option = ET.SubElement(root, "option")
    option.set("integrator", INTEGRATOR)
    option.set("solver", SOLVER)
    default_geom = root.find("default/geom")
    if default_geom is not None:  # the arm's geoms: no collision until an obstacle is set
        default_geom.set("contype", "0")
        default_geom.set("conaffinity", "0")
    link6 = root.find(".//body[@name='link6']")
    tool = root.find(".//site[@name='tool']")
    if link6 is None or tool is None:  # pragma: no cover - the robot's MJCF names both
        raise ConfigError("robot", robot.name, "robot MJCF lacks link6 or the tool site")
    pos, quat = tool.get("pos", "0 0 0"), tool.get("quat", "1 0 0 0")
    r = config.tip_radius
    payload = ET.SubElement(link6, "body", name="payload", pos=pos, quat=quat)
    ET.SubElement(payload, "inertial", pos="0 0 0", mass="1e-9", diaginertia="1e-12 1e-12 1e-12")
    tip = ET.SubElement(payload, "body", name="tip")
    ET.SubElement(tip, "inertial", pos="0 0 0", mass="1e-9", diaginertia="1e-12 1e-12 1e-12")
    ET.SubElement(tip, "site", name="tip_site", size="0.005")
    # contype/conaffinity all 0: the tip touches the wall through the explicit pair below, and
    # the obstacle through bits Plant.set_obstacle switches on.
    ET.SubElement(
        tip, "geom", name="tip", type="sphere", size=repr(r), contype="0", conaffinity="0",
        mass="0", rgba="0.9 0.2 0.2 1", condim="1", solref=_SOLREF, solimp=_SOLIMP,
    )  # fmt: skip
    world = root.find("worldbody")
    assert world is not None
    ET.SubElement(world, "light", name="sun", pos="0 0 3", dir="0 0 -1", directional="true")
    k, m_e = config.k_env, config.wall_mass
    if config.surface is not None:
        k = config.surface.stiffness
    c = 2.0 * config.env_damping_ratio * math.sqrt(k * m_e)
    if config.surface is None or config.surface.kind == "plane":
        mount = mount_pose(config)
        wall = ET.SubElement(world, "body", name="wall", pos=_vec(mount[0]))
        if mount[1] is not None:
            wall.set("quat", _vec(mount[1]))
        ET.SubElement(
            wall, "joint", name="wall_slide", type="slide", axis="1 0 0", stiffness=repr(k),
            damping=repr(c), springref="0",
        )  # fmt: skip
        ET.SubElement(
            wall, "geom", name="wall", type="box", mass=repr(m_e), contype="0", conaffinity="0",
            size=f"{WALL_THICKNESS / 2.0!r} {_WALL_HALF!r} {_WALL_HALF!r}",
            rgba="0.6 0.7 0.9 0.5", condim="1", solref=_SOLREF, solimp=_SOLIMP,
        )  # fmt: skip
    else:
        _curved_surface(world, config.surface, k, c, m_e)
    ET.SubElement(
        world, "geom", name="obstacle", type="sphere", size="0.05", pos=f"{FAR!r} 0 0",
        contype="0", conaffinity="0", condim="1", solref="0.001 1", rgba="0.9 0.6 0.1 1",
    )  # fmt: skip
    contact = ET.SubElement(root, "contact")
    ET.SubElement(
        contact,
        "pair",
        name="tip_wall",
        geom1="tip",
        geom2="wall",
        condim="1",
        solref=_SOLREF,
        solimp=_SOLIMP,
    )
    return ET.tostring(root, encoding="unicode")


def _vec(v: ArrayLike) -> str:
    return " ".join(repr(float(x)) for x in np.asarray(v, dtype=np.float64).reshape(-1))


def _quat(R: FloatArray) -> FloatArray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, dtype=np.float64).reshape(9))
    return q


def mount_pose(config: PlantConfig) -> tuple[FloatArray, FloatArray | None]:
    """The wall body's position and quaternion (None: unrotated) for ``config.wall_x``.

    A plane's body frame has x along the push direction (into the plate), y along e_u and z
    along e_v; the face lies at ``wall_x`` along the push direction, on the line through the
    base origin. Without a surface the wall is the plane normal to base X.
    """
    offset = (config.wall_x if config.wall_x is not None else FAR) + WALL_THICKNESS / 2.0
    surface = config.surface
    if surface is None:
        return np.array((offset, 0.0, 0.0)), None
    push = -surface.normal
    R = np.column_stack((push, surface.side, surface.axis))
    return offset * push, None if np.array_equal(R, np.eye(3)) else _quat(R)


def _curved_surface(
    world: ET.Element, surface: SurfaceGeometry, k: float, c: float, m: float
) -> None:
    """A cylinder or sphere on slide joints spanning its normals (stiffness K_E each way).

    A cylinder's normals span the plane normal to its axis: two springs there (its body's x,
    y axes; z is the axis) give the stiffness K_E along every normal, as a sphere's three do.
    """
    a = surface.axis
    if surface.kind == "cylinder":
        R = np.column_stack((surface.side, surface.normal, a))
        axes: tuple[str, ...] = ("1 0 0", "0 1 0")
        half = surface.extent[1] + 0.05
        size, kind = f"{surface.radius!r} {half!r}", "cylinder"
    else:
        R = np.eye(3)
        axes = ("1 0 0", "0 1 0", "0 0 1")
        size, kind = repr(surface.radius), "sphere"
    body = ET.SubElement(world, "body", name="wall", pos=_vec(surface.origin), quat=_vec(_quat(R)))
    for i, axis in enumerate(axes):
        ET.SubElement(
            body, "joint", name="wall_slide" if i == 0 else f"wall_slide{i + 1}", type="slide",
            axis=axis, stiffness=repr(k), damping=repr(c), springref="0",
        )  # fmt: skip
    ET.SubElement(
        body, "geom", name="wall", type=kind, mass=repr(m), contype="0", conaffinity="0",
        size=size, rgba="0.6 0.7 0.9 0.5", condim="1", solref=_SOLREF, solimp=_SOLIMP,
    )  # fmt: skip


#: One joint of the chain: body offset in its parent (3,) [m], body rotation (3, 3), joint axis
#: cross-product matrix K (3, 3) and K² (3, 3), joint qpos address.
ChainLink = tuple[FloatArray, FloatArray, FloatArray, FloatArray, int]


@dataclass(frozen=True)
class ToolChain:
    """The serial chain world → link1 … link6 → ``tool`` site of a compiled plant model.

    Attributes:
        links: Per joint j1…j6, a :data:`ChainLink`.
        site_pos: The tool site's offset in link6, (3,) [m].
        site_rot: The tool site's rotation in link6, (3, 3).
    """

    links: tuple[ChainLink, ...]
    site_pos: FloatArray
    site_rot: FloatArray

    @classmethod
    def from_model(cls, model: Any, robot: str = "puma560") -> ToolChain:
        """Read the chain from a compiled model built by :func:`build_mjcf`.

        Args:
            model: The ``mujoco.MjModel``.
            robot: The arm's name (named in the error).

        Raises:
            ConfigError: If the links are not a serial chain with joints at the body origins.
        """
        m = model
        ids = mujoco.mj_name2id
        links: list[ChainLink] = []
        parent = 0
        for i in range(1, 7):
            b = ids(m, mujoco.mjtObj.mjOBJ_BODY, f"link{i}")
            j = ids(m, mujoco.mjtObj.mjOBJ_JOINT, f"j{i}")
            if int(m.body_parentid[b]) != parent or np.any(m.jnt_pos[j] != 0.0):
                raise ConfigError("robot", robot, "robot MJCF is not a serial chain")
            rot = np.zeros(9)
            mujoco.mju_quat2Mat(rot, m.body_quat[b])
            axis = m.jnt_axis[j]
            K = np.array(
                [[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]]
            )
            links.append((m.body_pos[b].copy(), rot.reshape(3, 3), K, K @ K, int(m.jnt_qposadr[j])))
            parent = b
        site = ids(m, mujoco.mjtObj.mjOBJ_SITE, "tool")
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, m.site_quat[site])
        return cls(tuple(links), m.site_pos[site].copy(), rot.reshape(3, 3))

    def poses(self, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Tool poses for many joint vectors at once.

        Per joint, R ← R · R_body · (I + sin θ K + (1 − cos θ) K²) (Rodrigues) and
        p ← p + R · offset, then the site's offset and rotation: the same numbers as
        ``mj_kinematics`` row by row, up to round-off (checked by a test). The N rotations are
        kept stacked as one (3N, 3) matrix, so that each product with a constant matrix is one
        BLAS call: R · Rⱼ = R + sin θ (R K) + (1 − cos θ)(R K²). The products run on one
        BLAS thread: they are memory-bound, and OpenBLAS's threads waiting for a busy core made
        them ≈ 20× slower on a loaded two-core machine (measured: 20,000 poses in 0.04 s on one
        thread, 0.81 s on two).

        Args:
            q: Joint positions, shape (N, 6) [rad].

        Returns:
            ``(positions, rotations)``: shapes (N, 3) [m] and (N, 3, 3), base frame.

        Raises:
            ConfigError: If ``q`` is not (N, 6).
        """
        qa = np.asarray(q, dtype=np.float64)
        if qa.ndim != 2 or qa.shape[1] != 6:
            raise ConfigError("q", qa.shape, "must have shape (N, 6)")
        with threadpool_limits(limits=1, user_api="blas"):
            return self._poses(qa)

    def _poses(self, qa: FloatArray) -> tuple[FloatArray, FloatArray]:
        n = qa.shape[0]
        R = np.tile(np.eye(3), (n, 1))  # (3N, 3): rows 3k…3k+2 are the k-th rotation
        p = np.zeros((n, 3))
        for offset, rot, K, K2, adr in self.links:
            p += (R @ offset).reshape(n, 3)
            R = R @ rot
            th = qa[:, adr]
            RK = R @ K
            RK.reshape(n, 9)[:] *= np.sin(th)[:, None]
            RK2 = R @ K2
            RK2.reshape(n, 9)[:] *= (1.0 - np.cos(th))[:, None]
            R += RK
            R += RK2
        p += (R @ self.site_pos).reshape(n, 3)
        return p, (R @ self.site_rot).reshape(n, 3, 3)


__all__ = [
    "DEFAULT_K_ENV",
    "DEFAULT_WALL_X",
    "DISABLE",
    "FAR",
    "INTEGRATOR",
    "SOLVER",
    "WALL_THICKNESS",
    "ChainLink",
    "PlantConfig",
    "ToolChain",
    "build_mjcf",
    "mount_pose",
    "quiet_stage_timers",
]
