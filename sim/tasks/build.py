"""From a task file to a run: the surface placed for an arm, the start, the reach checked.

:func:`build_task` turns a :class:`~sim.tasks.spec.TaskSpec` into a
:class:`~sim.tasks.runtime.SurfaceTask` for one arm and scheme family: with ``placement: site``
the file's coordinates are offsets from the arm's task site (:func:`sim.workspace.site_for`,
the point of its wall at the paper's circle centre); the path is checked to stay on the
surface; the start configuration is the IK of the start pose near the site's branch; and the
whole reference is checked to be reachable (:func:`check_reach`) **before** any run.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from controllers.errors import UnreachablePose
from controllers.robot.interface import Robot
from controllers.schemes.rotation import so3_exp
from controllers.types import FloatArray
from sim.errors import ConfigError
from sim.tasks.load import LoadedTask, TaskFileError, read_waypoints
from sim.tasks.paths import PathCurve, TimedCurve
from sim.tasks.runtime import ForceLaw, SurfaceTask
from sim.tasks.spec import (
    Circle,
    ConstantForce,
    Cylinder,
    Line,
    Plane,
    RampForce,
    Raster,
    SegmentForce,
    Sphere,
    Spiral,
    TaskSpec,
    Waypoints,
)
from sim.tasks.surfaces import SurfaceGeometry
from sim.workspace import TaskSite

if TYPE_CHECKING:
    from sim.plant import Plant, PlantConfig

#: Points per metre (and at least this many) at which a path is checked to stay on the surface.
CHECK_POINTS = 2000
#: Interval at which the reference is checked to be reachable [s].
REACH_STEP = 0.02


def _surface(spec: TaskSpec, origin: FloatArray) -> SurfaceGeometry:
    s = spec.surface
    k, mu = s.stiffness, s.friction
    if isinstance(s, Plane):
        return SurfaceGeometry.build(
            "plane", origin + s.point, np.asarray(s.normal), extent=s.size, stiffness=k,
            friction=mu,
        )  # fmt: skip
    if isinstance(s, Cylinder):
        return SurfaceGeometry.build(
            "cylinder", origin + s.point, np.asarray(s.axis), radius=s.radius,
            facing=np.asarray(s.facing), extent=(0.0, s.length), stiffness=k, friction=mu,
        )  # fmt: skip
    assert isinstance(s, Sphere)
    return SurfaceGeometry.build(
        "sphere", origin + s.center, np.asarray(s.facing), radius=s.radius,
        facing=np.asarray(s.facing), stiffness=k, friction=mu,
    )  # fmt: skip


def _force(spec: TaskSpec) -> ForceLaw:
    f = spec.force
    if isinstance(f, ConstantForce):
        return ForceLaw((1.0,), (f.force,), (f.force,))
    if isinstance(f, RampForce):
        return ForceLaw((1.0,), (f.start,), (f.end,))
    assert isinstance(f, SegmentForce)
    forces = tuple(s.force for s in f.segments)
    return ForceLaw(tuple(s.until for s in f.segments), forces, forces)


def _curve(
    spec: TaskSpec, surface: SurfaceGeometry, origin: FloatArray, base: Path, file: str
) -> tuple[PathCurve | None, TimedCurve | None, float]:
    p = spec.path
    if isinstance(p, Circle):
        curve = PathCurve.circle_path(p.center, 0.5 * p.diameter, math.radians(p.start_deg), p.laps)
        return curve, None, 2.0 * math.pi / p.period
    if isinstance(p, Line):
        if p.start == p.end:
            raise TaskFileError(file, "path.end", list(p.end), "must differ from path.start")
        return PathCurve.line(p.start, p.end), None, spec.speed.speed
    if isinstance(p, Raster):
        return PathCurve.raster(p.origin, p.width, p.stepover, p.passes), None, spec.speed.speed
    if isinstance(p, Spiral):
        return PathCurve.spiral_path(p.center, p.r_start, p.r_end, p.turns), None, spec.speed.speed
    assert isinstance(p, Waypoints)
    csv_path = Path(p.file) if Path(p.file).is_absolute() else base / p.file
    times, points = read_waypoints(csv_path, file)
    u, v, height = surface.project(points + origin)
    off = np.flatnonzero(np.abs(height) > p.tolerance)
    if off.size:
        i = int(off[0])
        raise TaskFileError(
            str(csv_path), f"row {i + 1}.position", points[i].tolist(),
            f"lies {height[i] * 1000:.1f} mm off the surface (tolerance "
            f"{p.tolerance * 1000:g} mm)",
        )  # fmt: skip
    return None, TimedCurve(times, np.stack((u, v), axis=1)), 0.0


def _check_on_surface(task: SurfaceTask, file: str, field: str) -> None:
    """Refuse a path that leaves the surface's extent, naming the first point off it."""
    if task.timed is not None:
        uv = task.timed.points
    else:
        assert task.curve is not None
        length = task.curve.length
        if not math.isfinite(length):
            length = 2.0 * math.pi  # a circle: one lap
        n = max(CHECK_POINTS, int(CHECK_POINTS * length))
        uv = task.curve.at(np.linspace(0.0, length, n))[0]
    ok = task.surface.inside(uv[:, 0], uv[:, 1])
    if not ok.all():
        i = int(np.flatnonzero(np.logical_not(ok))[0])
        eu, ev = task.surface.extent
        raise TaskFileError(
            file, field, [round(float(x), 6) for x in uv[i]],
            f"the path leaves the surface at (u, v) = ({uv[i, 0]:.4f}, {uv[i, 1]:.4f}) m; "
            f"the surface spans |u| ≤ {eu:.4g} m, |v| ≤ {ev:.4g} m",
        )  # fmt: skip


def start_configuration(task: SurfaceTask, robot: Robot, hint: FloatArray) -> FloatArray:
    """The arm's start: ``approach.distance`` off the path's start, tilted, IK near ``hint``.

    Raises:
        ConfigError: If the start pose is unreachable or outside the joint limits.
    """
    dist, _, _, tilt, axis = task.approach
    T = task.reference(0.0).pose
    if task.approach[1] == 0.0:  # the reference is on the surface from t = 0: start off it
        T[:3, 3] -= dist * task.reference(0.0).normal  # type: ignore[operator]
    ax = np.asarray(axis, dtype=np.float64)
    if tilt != 0.0:
        T[:3, :3] = so3_exp(ax / np.linalg.norm(ax) * math.radians(tilt)) @ T[:3, :3]
    try:
        q0 = robot.ik(T, near=np.asarray(hint))
    except UnreachablePose as exc:
        raise ConfigError(
            "task", task.name, f"the start pose {np.round(T[:3, 3], 4).tolist()} m is "
            f"unreachable for {robot.name}: {exc}",
        ) from None  # fmt: skip
    if not robot.limits.within(q0):
        raise ConfigError("q0", np.round(q0, 4).tolist(), f"outside {robot.name}'s joint limits")
    return q0


def check_reach(task: SurfaceTask, robot: Robot, *, duration: float | None = None) -> None:
    """Refuse a task the arm cannot follow, naming the first unreachable point.

    The reference is sampled every :data:`REACH_STEP` seconds over the run; each pose is
    solved nearest the previous solution (the branch the run stays on) and must be inside
    the joint limits.

    Raises:
        ConfigError: ``field`` = ``task``, naming the time and the position.
    """
    end = duration if duration is not None else task.nominal_duration
    times = np.arange(0.0, end + 1e-9, REACH_STEP)
    q = np.asarray(task.q0)
    limits = robot.limits
    for t, ref in zip(times.tolist(), task.references(times.tolist()), strict=True):
        problem = ""
        try:
            q = robot.ik(ref.pose, near=q)
        except UnreachablePose:
            problem = "no inverse kinematics solution"
        else:
            if not limits.within(q):
                problem = "reached only outside the joint limits"
        if problem:
            where = [round(float(x), 4) for x in ref.position]
            raise ConfigError(
                "task", task.name, f"the path leaves {robot.name}'s workspace at t = {t:.2f} s, "
                f"position {where} m (base frame): {problem}; the task is refused before the run",
            )  # fmt: skip


def build_task(
    loaded: LoadedTask,
    family: str,
    robot: Robot,
    site: TaskSite,
    *,
    tip_radius: float = 0.01,
    check: bool = True,
) -> SurfaceTask:
    """The run-time task of a task file for one scheme family on one arm.

    Args:
        loaded: The task file (:func:`sim.tasks.load_task`).
        family: ``impedance``, ``admittance`` or ``hybrid`` (its ``families`` replacements).
        robot: The arm.
        site: The arm's task site (``placement: site`` offsets from it).
        tip_radius: The plant's tip sphere radius [m].
        check: Check the reach (:func:`check_reach`) before returning.

    Raises:
        TaskFileError: A path off the surface, a bad waypoint file.
        ConfigError: An unreachable start or path.
    """
    spec = loaded.for_family(family)
    file = str(loaded.path)
    origin = np.zeros(3)
    if spec.placement == "site":
        origin = np.array((site.wall_x, site.center[0], site.center[1]))
    surface = _surface(spec, origin)
    curve, timed, rate = _curve(spec, surface, origin, loaded.path.parent, file)
    a = spec.approach
    draft = SurfaceTask(
        name=spec.name,
        family=family,
        surface=surface,
        curve=curve,
        timed=timed,
        rate=rate,
        ramp=spec.speed.ramp,
        force=_force(spec),
        depth=spec.depth,
        tip_radius=tip_radius,
        normal_orientation=spec.orientation.kind == "normal",
        approach=(a.distance, a.duration, a.settle, a.tilt_deg, a.tilt_axis),
        retract=None if spec.retract is None else (spec.retract.distance, spec.retract.duration),
    )
    _check_on_surface(draft, file, "path")
    q0 = start_configuration(draft, robot, np.asarray(site.hint))
    task = replace(draft, q0=q0)
    if check:
        check_reach(task, robot)
    return task


def setup_surface_task(
    loaded: LoadedTask,
    scheme: str,
    robot: Robot,
    config: PlantConfig | None = None,
    *,
    friction: float | None = None,
    check: bool = True,
) -> tuple[Plant, SurfaceTask]:
    """A plant with the task's surface at the arm's site, and the task for ``scheme``.

    Args:
        loaded: The task file.
        scheme: A scheme name or family.
        robot: The arm.
        config: Plant parameters (:class:`sim.plant.PlantConfig`); its wall is replaced by
            the task's surface.
        friction: Coulomb μ replacing the file's (None: the file's).
        check: Check the reach before returning (:func:`check_reach`).

    Returns:
        ``(plant, task)``, the plant reset to the task's start configuration.
    """
    from controllers.schemes.factory import parse_scheme
    from sim.plant import Plant, PlantConfig
    from sim.workspace import site_for

    base = config if config is not None else PlantConfig()
    family = scheme if scheme in ("impedance", "admittance", "hybrid") else parse_scheme(scheme)[1]
    site = site_for(robot, base.tip_radius)
    task = build_task(loaded, family, robot, site, tip_radius=base.tip_radius, check=check)
    surface = task.surface
    if friction is not None:
        if not (math.isfinite(friction) and friction >= 0.0):
            raise ConfigError("friction", friction, "must be a finite number ≥ 0")
        surface = replace(surface, friction=float(friction))
        task = replace(task, surface=surface)
    wall = float(-surface.normal @ surface.origin) if surface.kind == "plane" else 0.0
    plant = Plant(replace(base, wall_x=wall, surface=surface), robot)
    plant.reset(task.q0)
    return plant, task


def surface_scheme_settings(task: SurfaceTask) -> dict[str, object]:
    """The schemes' force predictor's model wall: the tangent plane at the path's start."""
    return {"fp_wall_offset": task.contact_x, "fp_wall_normal": task.push_normal}


__all__ = [
    "CHECK_POINTS",
    "REACH_STEP",
    "build_task",
    "check_reach",
    "setup_surface_task",
    "start_configuration",
    "surface_scheme_settings",
]
