"""Where an arm draws the paper's circle: the wall, the circle's centre and the start branch.

The task's geometry is the same for every arm (a wall normal to base X, a circle in its Y–Z
plane, the tool's approach axis along +X; see :mod:`sim.task`); only its placement in the arm's
workspace differs. A :class:`TaskSite` holds that placement: the wall face ``wall_x``, the
circle centre ``center`` (y, z) and ``hint``, a regular configuration of the arm near which the
start pose is solved (its IK branch).

* The Puma 560 (``puma560``) keeps the paper's site: wall x = 0.61 m, centre
  (−0.15, 0.60) m, hint (0, 0.80, −3.42, 0, 1.04, 0) rad (right arm, elbow up, no flip; a
  survey of the classic Puma: |q5| ≥ 42°, cond J ≤ 9.2 along the circles).
* Any other arm gets its site from its reach (:func:`find_site`): candidate walls and centres
  on a grid scaled by the arm's reach R from its shoulder, each tried on every IK branch; a
  candidate counts when the largest circle (D = 0.3 m) and the tilted start pose off the wall
  are reached on one branch, continuously, inside the joint limits with a margin, with the
  elbow behind the wall, the circle's lowest point :data:`FLOOR_CLEARANCE` above the floor
  (:func:`floor_height`); the one with the smallest worst Jacobian condition number wins, and
  its branch's start configuration is the hint. Its task approaches the wall in
  :data:`APPROACH` seconds instead of the paper's step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from itertools import pairwise
from typing import TYPE_CHECKING, Any
from weakref import WeakKeyDictionary

import numpy as np

from controllers.errors import UnreachablePose
from controllers.robot.branch import Branch
from controllers.robot.description import placement
from controllers.robot.interface import Robot
from controllers.types import FloatArray
from sim.errors import ConfigError

if TYPE_CHECKING:
    from sim.plant import Plant, PlantConfig
    from sim.task import CircleTask

#: The arm of the paper's experiment, the default everywhere.
DEFAULT_ROBOT = "puma560"

#: The Puma's start-branch hint [rad]: right arm, elbow up, no flip.
PUMA_HINT = (0.0, 0.80, -3.42, 0.0, 1.04, 0.0)
#: Joint-limit margin every configuration of a found site keeps [rad] (10°).
LIMIT_MARGIN = math.radians(10.0)
#: Largest joint step between neighbouring circle points on one branch [rad]: more means the
#: branch passes near a singularity (points are 15° apart on the circle).
MAX_STEP = 0.5
#: Points on the circle a candidate site is checked at.
CIRCLE_POINTS = 24
#: Largest circle diameter of the task's families [m] (the hybrid's, §5).
LARGEST_DIAMETER = 0.3
#: How far behind the wall face the elbow must stay [m].
ELBOW_CLEARANCE = 0.05
#: Approach time of a found site's task [s]: the reference closes the start error (2 cm,
#: 10°) along a smootherstep in 0.5 s, peak 0.65 rad/s about the tilt axis and 0.075 m/s
#: toward the wall. The paper's step start, closed by the 50 rad/s inner PD, turns the wrist
#: at ≈ 3 rad/s: the UR e-Series' rated 180°/s (π rad/s), and it strikes the wall at
#: ≈ 0.2 m/s (a 25-110 N one-sample impact).
APPROACH = 0.5
#: How far above the floor (:func:`floor_height`, the guard's keep-in box floor) the
#: circle's lowest point must stay [m]: 2.5× the box's 40 mm tolerance band, so that the
#: task never enters the band (where the guard reduces speed) with the tool's tracking error.
FLOOR_CLEARANCE = 0.1
#: Fractions of the reach R: wall distance in front of the shoulder, circle centre's lateral
#: offset and height relative to the shoulder.
WALL_FRACTIONS = (0.45, 0.55, 0.65, 0.75)
LATERAL_FRACTIONS = (-0.3, -0.15, 0.0, 0.15, 0.3)
HEIGHT_FRACTIONS = (-0.3, -0.15, 0.0, 0.15, 0.3, 0.45)


@dataclass(frozen=True)
class TaskSite:
    """The placement of the circle task in an arm's workspace.

    Attributes:
        wall_x: Wall face position along base X [m].
        center: Circle centre (y, z) [m].
        hint: A configuration of the arm (6,) [rad] on the start pose's IK branch.
        condition: Worst Jacobian condition number along the largest circle (NaN: not
            measured, a site given by hand).
        approach: The task's approach time from its start pose to the wall [s]
            (:class:`sim.task.CircleTask` ``approach``; 0: the paper's step).
    """

    wall_x: float
    center: tuple[float, float]
    hint: tuple[float, ...]
    condition: float = math.nan
    approach: float = 0.0


#: The paper's site for the Puma 560 (the classic parameter set; the paper's Table 1 set,
#: ``puma560-paper``, does not reach its start pose there: 0.17 m beyond the wrist's reach).
PUMA_SITE = TaskSite(0.61, (-0.15, 0.60), PUMA_HINT)
#: Sites given by arm name.
KNOWN_SITES = {"puma560": PUMA_SITE}


def shoulder_and_reach(robot: Robot) -> tuple[FloatArray, float]:
    """The shoulder point (joint 2's origin at q = 0, base frame) [m] and the reach R from it.

    R is the length of the chain from joint 2 to the tool point with every link stretched:
    the sum of the joint origins' distances, the flange's and the tool offset.
    """
    desc = robot.description
    joints = desc.joints
    T = placement(joints[0].origin, joints[0].rpy) @ placement(joints[1].origin, joints[1].rpy)
    reach = sum(float(np.linalg.norm(j.origin)) for j in joints[2:])
    reach += float(np.linalg.norm(desc.flange[0])) + abs(desc.tool_offset)
    return T[:3, 3].copy(), reach


def floor_height(robot: Robot) -> float:
    """The floor the arm stands on, as a height in its base frame [m].

    The base plane z = 0 when the shoulder (joint 2's origin at q = 0) lies above it: the
    base frame is the mounting flange (the classic Puma 560 on its pedestal, the UR and KUKA
    arms). An arm whose base frame is at its shoulder (the paper's Table 1 Puma, S1 = 0) does
    not say where it is mounted: its floor is taken a reach R below the shoulder, out of reach.
    """
    (_, _, sz), reach = shoulder_and_reach(robot)
    return 0.0 if sz > 0.0 else float(sz) - reach


def site_for(robot: Robot, tip_radius: float = 0.01) -> TaskSite:
    """The arm's task site: its known one, else the one :func:`find_site` finds.

    A known site is the built-in arm's with its own tool: the same arm with another tool
    offset (a zero one, say) gets the site that :func:`find_site` finds for it.

    Raises:
        ConfigError: If no candidate site fits the arm.
    """
    known = KNOWN_SITES.get(robot.name)
    if known is not None and _as_built(robot):
        return known
    return find_site(robot, tip_radius)


def _as_built(robot: Robot) -> bool:
    """Whether ``robot`` has its built-in arm's tool offset (a known site is for that tool)."""
    from controllers.robot.arms import BUILT_IN

    spec = BUILT_IN.get(robot.name)
    return spec is not None and spec.make().tool_offset == robot.description.tool_offset


def find_site(robot: Robot, tip_radius: float = 0.01) -> TaskSite:
    """Search the arm's workspace for a site of the circle task (see the module docstring).

    Args:
        robot: The arm.
        tip_radius: The tip sphere's radius [m] (the tool point is this far from the wall).

    Raises:
        ConfigError: If no candidate site fits the arm.
    """
    found = _FOUND.setdefault(robot, {})
    if tip_radius not in found:
        found[tip_radius] = _find_site(robot, tip_radius)
    return found[tip_radius]


#: Sites found per arm (instance) and tip radius: one search per arm.
_FOUND: WeakKeyDictionary[Robot, dict[float, TaskSite]] = WeakKeyDictionary()


def _find_site(robot: Robot, tip_radius: float) -> TaskSite:
    from sim.task import STANDOFF, TILT_AXIS, TILT_DEG, WALL_ROTATION, initial_pose

    shoulder, reach = shoulder_and_reach(robot)
    floor = floor_height(robot)
    r = 0.5 * LARGEST_DIAMETER
    phis = np.linspace(0.0, 2.0 * math.pi, CIRCLE_POINTS, endpoint=False)
    best: TaskSite | None = None
    for fw in WALL_FRACTIONS:
        wall_x = round(float(shoulder[0] + fw * reach), 3)
        x = wall_x - tip_radius
        for fy in LATERAL_FRACTIONS:
            yc = round(float(shoulder[1] + fy * reach), 3)
            for fz in HEIGHT_FRACTIONS:
                zc = round(float(shoulder[2] + fz * reach), 3)
                if zc - r < floor + FLOOR_CLEARANCE:
                    continue
                poses = []
                start = np.eye(4)
                start[:3, :3] = WALL_ROTATION
                start[:3, 3] = (x, yc + r, zc)
                poses.append(initial_pose(start, STANDOFF, TILT_DEG, TILT_AXIS))
                for phi in phis:
                    T = start.copy()
                    T[:3, 3] = (x, yc + r * math.cos(phi), zc + r * math.sin(phi))
                    poses.append(T)
                site = _score(robot, poses, wall_x, (yc, zc))
                if site is not None and (best is None or site.condition < best.condition):
                    best = site
    if best is None:
        raise ConfigError(
            "robot",
            robot.name,
            f"no wall and circle centre on the grid around the shoulder (reach {reach:.3f} m) "
            "is reached on one IK branch inside the joint limits",
        )
    return best


def _score(
    robot: Robot,
    poses: list[FloatArray],
    wall_x: float,
    center: tuple[float, float],
) -> TaskSite | None:
    """The best branch's site for these poses (start first, then the circle), or None.

    A branch drops out at the first pose it misses or reaches outside the limits' margin (so
    a candidate without any branch costs few IK calls).
    """
    limits = robot.limits
    per_pose: list[dict[Branch, FloatArray]] = []
    common: set[Branch] | None = None
    for T in poses:
        try:
            sols = robot.ik(T)
        except UnreachablePose:
            return None
        here = {
            b: q
            for b, q in sols
            if (common is None or b in common) and limits.within(q, margin=LIMIT_MARGIN)
        }
        common = set(here)
        if not common:
            return None
        per_pose.append(here)
    assert common is not None
    best: TaskSite | None = None
    for branch in sorted(common, key=str):
        qs = [d[branch] for d in per_pose]
        ring = qs[1:] + qs[1:2]
        steps = [
            np.abs((b - a + math.pi) % (2 * math.pi) - math.pi).max() for a, b in pairwise(ring)
        ]
        if max(steps) > MAX_STEP:
            continue
        if any(robot.elbow_position(q)[0] > wall_x - ELBOW_CLEARANCE for q in qs):
            continue
        cond = max(float(np.linalg.cond(robot.jacobian(q))) for q in qs)
        if best is None or cond < best.condition:
            best = TaskSite(wall_x, center, tuple(float(v) for v in qs[0]), cond, APPROACH)
    return best


def arm(name: str = DEFAULT_ROBOT) -> Robot:
    """The built-in arm ``name`` (:func:`controllers.robot`).

    Raises:
        controllers.errors.ConfigError: If the name is unknown (one line listing the names).
    """
    from controllers.robot import robot

    return robot(name)


def setup(
    scheme: str,
    robot: str | Robot = DEFAULT_ROBOT,
    config: PlantConfig | None = None,
    **overrides: Any,
) -> tuple[Plant, CircleTask]:
    """A plant of the arm with its wall at the task's site, and the circle task of ``scheme``.

    Args:
        scheme: A scheme name or family (sizes the task).
        robot: A built-in arm's name or any :class:`~controllers.robot.interface.Robot`.
        config: Plant parameters; its ``wall_x`` is replaced by the site's, its ``params``
            is unused (the arm is ``robot``).
        **overrides: :class:`~sim.task.CircleTask` fields.

    Returns:
        ``(plant, task)``, the plant reset to the task's start configuration.
    """
    from sim.plant import Plant, PlantConfig
    from sim.task import make_task

    r = arm(robot) if isinstance(robot, str) else robot
    base = config if config is not None else PlantConfig()
    site = site_for(r, base.tip_radius)
    plant = Plant(replace(base, wall_x=site.wall_x), r)
    task = make_task(scheme, tip_radius=base.tip_radius, robot=r, site=site, **overrides)
    plant.reset(task.q0)
    return plant, task


def scheme_settings(task: CircleTask) -> dict[str, float]:
    """Scheme configuration the task's placement fixes: the force predictor's model wall.

    ``fp_wall_offset`` = the task's contact x (n·x of the tool point at first touch; the
    schemes' default, 0.60 m, is the Puma site's).
    """
    return {"fp_wall_offset": task.contact_x}


__all__ = [
    "APPROACH",
    "DEFAULT_ROBOT",
    "FLOOR_CLEARANCE",
    "KNOWN_SITES",
    "PUMA_HINT",
    "PUMA_SITE",
    "TaskSite",
    "arm",
    "find_site",
    "floor_height",
    "scheme_settings",
    "setup",
    "shoulder_and_reach",
    "site_for",
]
