"""The MuJoCo plant: a six-axis arm, a compliant wall and a sensed tip, stepped in time.

The model (robot, tip, payload, wall on its spring mount, obstacle, collision filtering) is
described and built in :mod:`sim.plant_model`; its names are importable from here too.
:class:`Plant` owns the compiled model and its state:

* **Force sensor**: :meth:`Plant.wrench`, the environment's wrench on the tool at the tool
  point from the tip's contact forces (:mod:`sim.plant_sensor`), from the last physics
  sub-step.
* **Faults and environment**: :meth:`Plant.set_wall`, :meth:`Plant.set_obstacle` (switches
  on the collision bits by which the obstacle touches the tip and the arm's links),
  :meth:`Plant.set_payload` (a point mass at the tool point, on the robot's side of the
  sensor), :meth:`Plant.set_external_force`.
* **The drives' safety side** (:mod:`sim.plant_safety`): second encoders and joint torque
  sensors (:meth:`Plant.safety_readings`), safe torque off on two channels
  (:attr:`Plant.drive_powered`: no motor torque without power, whatever the command),
  two-channel brakes (:meth:`Plant.set_brakes`, :meth:`Plant.actuate`: joint damping
  ``brake_damping`` on each braked joint) and the drives' watchdog (:meth:`Plant.heartbeat`).
  The plant implements :class:`monitors.second_channel.SafetyIO`: a guard given the plant as
  its ``actuators`` switches STO and the brakes directly.

Every array leaving the plant is a copy (MuJoCo's arrays are views into its buffers). Poses
(``site_xpos``…) are brought up to date lazily after :meth:`Plant.step`, when first asked for.

For the closed loop, :meth:`Plant.recording` gives a :class:`Recording`: the state and wrench
of each cycle copied once, straight into preallocated trace rows, and handed out as read-only
views of those rows; :meth:`Plant.stepper` is :meth:`Plant.step` as a closure.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from controllers import Puma560
from controllers.robot.interface import Robot
from controllers.types import FloatArray, RobotState, Wrench
from monitors.inputs import CellInputs
from sim.errors import ConfigError
from sim.plant_actuators import PlantActuators
from sim.plant_model import (
    DEFAULT_K_ENV,
    DEFAULT_WALL_X,
    DISABLE,
    PlantConfig,
    ToolChain,
    build_mjcf,
    quiet_stage_timers,
)
from sim.plant_safety import PlantSafety
from sim.plant_sensor import Recording, TipForceReader, tip_contact_force_check

_new = object.__new__
#: Tangential speed below which the surface's friction is viscous (regularised Coulomb) [m/s].
FRICTION_SLIP_SPEED = 0.01
_ZERO_WRENCH = np.zeros(6)
_ZERO_WRENCH.setflags(write=False)  # shared by every wrench read without contact (immutable)


def _no_contact(ncon: int) -> tuple[float, float, float]:
    return 0.0, 0.0, 0.0


def _with_friction(
    read: Callable[[int], tuple[float, float, float]], friction: FloatArray
) -> Callable[[int], tuple[float, float, float]]:
    """A force reading that adds the friction force of the last step to the contact's."""

    def read_with(ncon: int) -> tuple[float, float, float]:
        fx, fy, fz = read(ncon)
        a, b, c = friction.tolist()
        return fx + a, fy + b, fz + c

    return read_with


class Plant(PlantActuators, PlantSafety):
    """The simulated robot, wall, tip and force sensor; owns simulated time.

    Args:
        config: Plant parameters.
        robot: The arm (any :class:`~controllers.robot.interface.Robot`; its description's MJCF
            is the plant's arm); the Puma 560 of ``config.params`` when None.

    Raises:
        ConfigError: If the configuration is invalid (checked when ``PlantConfig`` is built).
    """

    def __init__(self, config: PlantConfig | None = None, robot: Robot | None = None) -> None:
        cfg = config if config is not None else PlantConfig()
        self.config = cfg
        self.robot: Robot = Puma560(cfg.params) if robot is None else robot
        self.limits = self.robot.limits
        self.model = mujoco.MjModel.from_xml_string(build_mjcf(cfg, self.robot))
        self.data = mujoco.MjData(self.model)
        # Views into MjData's fixed buffers (not its per-step arena): valid for its lifetime,
        # and cheaper than an attribute access per read.
        self._qpos6 = self.data.qpos[:6]
        self._qvel6 = self.data.qvel[:6]
        self._ctrl = self.data.ctrl
        m = self.model
        self._n = cfg.substeps
        self._tau_max = np.asarray(self.limits.torque, dtype=np.float64).copy()
        ids = mujoco.mj_name2id
        self._tool_site = ids(m, mujoco.mjtObj.mjOBJ_SITE, "tool")
        self._tip_site = ids(m, mujoco.mjtObj.mjOBJ_SITE, "tip_site")
        self._tip_body = ids(m, mujoco.mjtObj.mjOBJ_BODY, "tip")
        self._payload_body = ids(m, mujoco.mjtObj.mjOBJ_BODY, "payload")
        self._wall_body = ids(m, mujoco.mjtObj.mjOBJ_BODY, "wall")
        self._wall_geom = ids(m, mujoco.mjtObj.mjOBJ_GEOM, "wall")
        self._obstacle = ids(m, mujoco.mjtObj.mjOBJ_GEOM, "obstacle")
        self._wall_qpos = int(m.jnt_qposadr[ids(m, mujoco.mjtObj.mjOBJ_JOINT, "wall_slide")])
        self._tip_geom = ids(m, mujoco.mjtObj.mjOBJ_GEOM, "tip")
        # wrench() reads one normal-force row per tip contact: every contact of the tip must be
        # frictionless (a contact's condim is the larger of its geoms'; the pair's is its own).
        if int(m.geom_condim[self._tip_geom]) != 1 or int(m.geom_condim[self._obstacle]) != 1:
            raise ConfigError("params", cfg.params, "the tip and obstacle geoms need condim 1")
        if np.any(m.pair_dim != 1):
            raise ConfigError("params", cfg.params, "the tip-wall pair needs condim 1")
        #: Coulomb μ of the surface, and the friction force on the tip of the last step [N]
        self._mu = 0.0 if cfg.surface is None else float(cfg.surface.friction)
        self._friction = np.zeros(3)
        for flag in DISABLE:
            m.opt.disableflags |= int(getattr(mujoco.mjtDisableBit, flag))
        quiet_stage_timers()  # MuJoCo's per-stage profiling clock: unread, ≈ 1.3 µs a cycle
        # The geoms the obstacle touches: the arm's links (bodies link1…link6) and the tip.
        link_bodies = {ids(m, mujoco.mjtObj.mjOBJ_BODY, f"link{i}") for i in range(1, 7)}
        self._link_geoms = [g for g in range(m.ngeom) if int(m.geom_bodyid[g]) in link_bodies]
        self._kinematics_stale = False
        self._chain = ToolChain.from_model(m, self.robot.name)
        self._forces: TipForceReader | None = None
        self._contact_read: Callable[[int], tuple[float, float, float]] = (
            _no_contact  # built at the first contact (its layout)
        )
        # Nominal values restored by reset().
        self._nominal = {
            "body_pos": m.body_pos.copy(),
            "body_mass": m.body_mass.copy(),
            "body_inertia": m.body_inertia.copy(),
            "dof_damping": m.dof_damping.copy(),
            "geom_pos": m.geom_pos.copy(),
            "geom_size": m.geom_size.copy(),
            "geom_rbound": m.geom_rbound.copy(),
            "geom_contype": m.geom_contype.copy(),
            "geom_conaffinity": m.geom_conaffinity.copy(),
            "body_contype": m.body_contype.copy(),
            "body_conaffinity": m.body_conaffinity.copy(),
            "geom_solref": m.geom_solref.copy(),
        }
        self.wall_x: float | None = cfg.wall_x
        #: The cell's safety inputs (stop demand, presence) the guard's monitors read; cleared
        #: by reset(), set by the run (``--presence``) and by the cell's faults.
        self.inputs = CellInputs()
        self.reset(np.zeros(6))

    # -- time and state ---------------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated time [s]."""
        return float(self.data.time)

    @property
    def control_period(self) -> float:
        """Control period [s]."""
        return self.config.control_period

    def reset(self, q0: ArrayLike, dq0: ArrayLike | None = None) -> None:
        """Restore the nominal model and set the state.

        Nominal: the wall, no obstacle, no payload, healthy drives, brakes off, cell inputs off.

        Args:
            q0: Joint positions, shape (6,) [rad].
            dq0: Joint velocities, shape (6,) [rad/s]; zero by default.
        """
        q = np.asarray(q0, dtype=np.float64)
        dq = np.zeros(6) if dq0 is None else np.asarray(dq0, dtype=np.float64)
        if (
            q.shape != (6,)
            or dq.shape != (6,)
            or not (np.all(np.isfinite(q)) and np.all(np.isfinite(dq)))
        ):
            raise ConfigError("q0", q0, "must be 6 finite joint angles [rad] (and dq0 6 speeds)")
        m, d = self.model, self.data
        for name, value in self._nominal.items():
            getattr(m, name)[:] = value
        mujoco.mj_resetData(m, d)  # (also clears the applied forces: friction, pushes)
        self._friction[:] = 0.0
        self.wall_x = self.config.wall_x
        self.set_wall(self.wall_x)
        self.inputs.clear()
        d.qpos[:6] = q
        d.qvel[:6] = dq
        mujoco.mj_forward(m, d)
        self._kinematics_stale = False
        self._reset_safety()

    def state(self) -> RobotState:
        """The true joint state (copied, read-only arrays)."""
        q = self._qpos6.copy()
        dq = self._qvel6.copy()
        q.setflags(write=False)  # (cheaper than .flags.writeable = False)
        dq.setflags(write=False)
        # Built without RobotState's re-validation (shape/dtype are MuJoCo's own, NaN allowed).
        s: RobotState = _new(RobotState)
        sd = s.__dict__
        sd["t"] = self.data.time
        sd["q"] = q
        sd["dq"] = dq
        return s

    def wrench(self) -> Wrench:
        """The environment's wrench on the tool at the tool point, base frame; stamp = now.

        F_env = Σ f_c over the tip's contacts c, with f_c the contact's constraint force on
        the tip, from the last physics sub-step; τ_env = 0 (see :mod:`sim.plant_sensor`).
        Without contact the vector is one shared read-only zero array.
        """
        d = self.data
        ncon = d.ncon
        if ncon:
            w = np.zeros(6)
            w[0], w[1], w[2] = self._force_reader().read(ncon)
            w.setflags(write=False)
        else:
            w = _ZERO_WRENCH
        out: Wrench = _new(Wrench)  # a (6,) float64 read-only array: no re-validation
        od = out.__dict__
        od["vector"] = w
        od["stamp"] = d.time
        return out

    def _tip_force(self, ncon: int) -> tuple[float, float, float]:
        """The contact force on the tip (fx, fy, fz) [N] from the first ``ncon`` (≥ 1) contacts."""
        self._force_reader()
        return self._contact_read(ncon)

    def _force_reader(self) -> TipForceReader:
        """The force sensor's reader, built from the current contacts the first time (ncon ≥ 1).

        Its ``read`` is the contact force, plus the friction force on a surface with friction.
        """
        if self._forces is None:
            self._forces = TipForceReader(self.data, self._tip_geom)
            self._contact_read = self._forces.read
            if self._mu > 0.0:
                self._forces.read = _with_friction(self._forces.read, self._friction)
        return self._forces

    def recording(self, n: int) -> Recording:
        """Preallocated trace rows for ``n`` control cycles of this plant's measurements."""
        return Recording(self.data, self._qpos6, self._qvel6, self._force_reader, n)

    def contact_force(self) -> FloatArray:
        """Total contact force on the tip from ``mj_contactForce``, base frame [N] (a check)."""
        return tip_contact_force_check(self.model, self.data, self._tip_geom)

    def step(self, tau: ArrayLike) -> None:
        """Advance one control period with joint torques ``tau`` [N·m], clipped to the limits.

        The motors' ``ctrlrange`` (= ±torque limit) makes MuJoCo clip the command; one
        ``mj_step`` call runs all the period's physics steps (no Python per physics step). The
        poses are brought up to date with the new state when next asked for. Without drive
        power (:attr:`drive_powered` False: STO, the watchdog, a supply loss) the motors give
        no torque whatever ``tau`` is. Each step is a control cycle of the drives' watchdog. On a
        surface with friction, the friction force of the step is set first
        (:meth:`_apply_friction`).
        """
        self._ctrl[:] = tau if self._powered else 0.0
        if self._mu > 0.0:
            self._apply_friction()
        mujoco.mj_step(self.model, self.data, nstep=self._n)
        self._kinematics_stale = True
        if self._since_beat is not None:
            self._tick_watchdog()

    def _apply_friction(self) -> None:
        """Coulomb friction of the surface on the tip (and back on the surface) for one step.

        F = −μ f_n v_t / max(‖v_t‖, :data:`FRICTION_SLIP_SPEED`), with f_n the contact's normal
        force and v_t the tip's velocity along the surface, both at the step's start; it acts
        at the tool point (its moment about the tool point, r n × F, is left out), and its
        reaction on the surface's body. The force sensor reads the contact's normal force plus
        this force. Below the slip speed friction is viscous (regularised Coulomb): one
        evaluation per control period stays stable.
        """
        d, fr = self.data, self._friction
        fr[:] = 0.0
        if d.ncon:
            f = np.asarray(self._tip_force(d.ncon))  # the surface's push on the tip [N]
            fn = float(np.linalg.norm(f))
            if fn > 0.0:
                n = f / fn
                twist = np.zeros(6)
                mujoco.mj_objectVelocity(
                    self.model, d, mujoco.mjtObj.mjOBJ_SITE, self._tip_site, twist, 0
                )
                v = twist[3:]
                vt = v - (v @ n) * n
                fr[:] = -self._mu * fn * vt / max(float(np.linalg.norm(vt)), FRICTION_SLIP_SPEED)
        d.xfrc_applied[self._tip_body, :3] = fr
        d.xfrc_applied[self._wall_body, :3] = -fr

    @property
    def friction_force(self) -> FloatArray:
        """The friction force on the tip during the last step [N], base frame (a copy)."""
        return self._friction.copy()

    def stepper(self) -> Callable[[FloatArray], None]:
        """:meth:`step` as a closure over the model, data and buffers (the loop's hot path).

        ``advance(tau)`` does exactly what ``step(tau)`` does, without its attribute look-ups.
        """
        plant, ctrl, model, data, n = self, self._ctrl, self.model, self.data, self._n
        mj_step = mujoco.mj_step

        def advance(tau: FloatArray) -> None:
            ctrl[:] = tau if plant._powered else 0.0
            mj_step(model, data, nstep=n)
            plant._kinematics_stale = True
            if plant._since_beat is not None:
                plant._tick_watchdog()

        if self._mu > 0.0:
            return self.step  # friction: set every step
        return advance

    def _kinematics(self) -> None:
        """Poses consistent with the current qpos (after a step, they are one sub-step old)."""
        if self._kinematics_stale:
            mujoco.mj_kinematics(self.model, self.data)
            self._kinematics_stale = False

    def applied_torque(self) -> FloatArray:
        """The torque applied during the last step (the command clipped to the limits) [N·m].

        Zero without drive power (the motors deliver nothing, whatever was commanded).
        """
        tau: FloatArray = np.clip(self.data.ctrl, -self._tau_max, self._tau_max)
        return tau

    def tool_poses(self, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Tool poses for many joint vectors at once, from the MuJoCo model's own chain.

        The same numbers as ``mj_kinematics`` row by row, up to round-off (checked by a test),
        at a fraction of the cost: the loop records its trace's tool poses this way (see
        :meth:`sim.plant_model.ToolChain.poses`).

        Args:
            q: Joint positions, shape (N, 6) [rad].

        Returns:
            ``(positions, rotations)``: shapes (N, 3) [m] and (N, 3, 3), base frame.
        """
        return self._chain.poses(q)

    @property
    def torque_limits(self) -> FloatArray:
        """Joint torque limits, shape (6,) [N·m] (a copy)."""
        return self._tau_max.copy()

    @property
    def tool_site_id(self) -> int:
        """MuJoCo id of the ``tool`` site."""
        return int(self._tool_site)

    def tool_pose(self) -> FloatArray:
        """Tool pose, 4×4, base frame (a copy)."""
        self._kinematics()
        d = self.data
        T = np.eye(4)
        T[:3, :3] = d.site_xmat[self._tool_site].reshape(3, 3)
        T[:3, 3] = d.site_xpos[self._tool_site]
        return T

    def tool_position(self) -> FloatArray:
        """Tool point position, shape (3,) [m], base frame (a copy)."""
        self._kinematics()
        p: FloatArray = self.data.site_xpos[self._tool_site].copy()
        return p

    def tool_velocity(self) -> FloatArray:
        """Tool twist [v; ω], shape (6,) [m/s, rad/s], base frame."""
        self._kinematics()
        buf = np.zeros(6)
        mujoco.mj_objectVelocity(
            self.model, self.data, mujoco.mjtObj.mjOBJ_SITE, self._tool_site, buf, 0
        )
        return np.concatenate((buf[3:], buf[:3]))

    @property
    def wall_deflection(self) -> float:
        """Deflection δ of the wall mount along +X [m]."""
        return float(self.data.qpos[self._wall_qpos])


__all__ = [
    "DEFAULT_K_ENV",
    "DEFAULT_WALL_X",
    "FRICTION_SLIP_SPEED",
    "Plant",
    "PlantConfig",
    "Recording",
    "build_mjcf",
]
