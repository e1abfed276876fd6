"""The plant's environment and fault actuators: wall, obstacle, payload, a push.

:class:`PlantActuators` is a part of :class:`sim.plant.Plant` (its base class): the methods
that change the simulated world while the loop runs, as fault injection and campaigns do.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from controllers.types import FloatArray
from sim.errors import ConfigError
from sim.plant_model import FAR, WALL_THICKNESS, PlantConfig


class PlantActuators:
    """The plant's environment and fault-injection methods (a base class of ``Plant``)."""

    config: PlantConfig
    model: Any
    data: Any
    wall_x: float | None
    _wall_body: int
    _obstacle: int
    _payload_body: int
    _tip_geom: int
    _link_geoms: list[int]
    _nominal: dict[str, FloatArray]
    _kinematics_stale: bool

    def set_wall(self, x: float | None) -> None:
        """Move the wall face to ``x`` along its push direction [m], or remove it (``None``).

        The push direction is base +X for the paper's wall, the plane's inward normal for a
        task's plane (``x`` = n·x of its face), and for a cylinder or sphere the inward normal
        at the path's start (``x`` = its displacement from the task's place). Removed, the
        wall is parked far away (its tip–wall pair then finds no contact).
        """
        from sim.plant_model import mount_pose

        m = self.model
        if x is not None and not math.isfinite(x):
            raise ConfigError("wall_x", x, "must be finite [m] or None")
        surface = self.config.surface
        b = self._wall_body
        if surface is None:
            m.body_pos[b, 0] = FAR if x is None else x + WALL_THICKNESS / 2.0
        elif surface.kind == "plane":
            m.body_pos[b] = mount_pose(replace(self.config, wall_x=x))[0]
        elif x is None:
            m.body_pos[b] = (FAR, 0.0, 0.0)
        else:
            m.body_pos[b] = surface.origin - x * surface.normal
        self.wall_x = x
        self._kinematics_stale = True  # the wall geom's pose follows at the next forward pass

    def set_obstacle(self, center: ArrayLike | None, radius: float = 0.05) -> None:
        """Place a rigid sphere obstacle [m] (touches the tip and the links), or remove it.

        Placing it switches on the collision bits: obstacle contype 1, conaffinity 3 (bit 0:
        the tip's contype, bit 1: the links'); MuJoCo's broad phase also filters by the
        bodies' bits (compiled from their geoms), so those are set too. Removing it restores
        the nominal bits (all 0: only the explicit tip–wall pair is tested).
        """
        m, g = self.model, self._obstacle
        nominal = self._nominal
        if center is None:
            m.geom_contype[:] = nominal["geom_contype"]
            m.geom_conaffinity[:] = nominal["geom_conaffinity"]
            m.body_contype[:] = nominal["body_contype"]
            m.body_conaffinity[:] = nominal["body_conaffinity"]
            m.geom_pos[g] = (FAR, 0.0, 0.0)
            return
        c = np.asarray(center, dtype=np.float64)
        if (
            c.shape != (3,)
            or not np.all(np.isfinite(c))
            or not (math.isfinite(radius) and radius > 0)
        ):
            raise ConfigError(
                "obstacle", (center, radius), "needs a finite centre (3,) [m] and radius > 0"
            )
        m.geom_pos[g] = c
        m.geom_size[g, 0] = radius
        m.geom_rbound[g] = radius
        m.geom_contype[g] = 1
        m.geom_conaffinity[g] = 3
        m.body_contype[m.geom_bodyid[g]] |= 1
        m.body_conaffinity[m.geom_bodyid[g]] |= 3
        for link in self._link_geoms:
            m.geom_contype[link] = 2
            m.body_contype[m.geom_bodyid[link]] |= 2
        m.geom_contype[self._tip_geom] = 1
        m.body_contype[m.geom_bodyid[self._tip_geom]] |= 1
        self._kinematics_stale = True

    def set_payload(self, mass: float) -> None:
        """Put an extra point mass [kg] at the tool point (not seen by the controller's model)."""
        if not (math.isfinite(mass) and mass >= 0):
            raise ConfigError("payload", mass, "must be a finite mass ≥ 0 [kg]")
        m, b = self.model, self._payload_body
        m.body_mass[b] = max(mass, 1e-9)
        m.body_inertia[b] = max(0.4 * mass * 0.03**2, 1e-12)  # a 3 cm solid sphere

    def set_external_force(self, force: ArrayLike | None) -> None:
        """Apply an external force [N] at the tool point, base frame (a push), or clear it.

        It acts on the ``payload`` body, on the robot's side of the force sensor: the sensor
        measures contact only, the push disturbs the motion.
        """
        f = np.zeros(3) if force is None else np.asarray(force, dtype=np.float64)
        if f.shape != (3,) or not np.all(np.isfinite(f)):
            raise ConfigError("external_force", force, "must be 3 finite numbers [N]")
        self.data.xfrc_applied[self._payload_body, :3] = f


__all__ = ["PlantActuators"]
