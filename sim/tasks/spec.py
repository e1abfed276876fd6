"""The task file: a pydantic model of what a contact task is (surface, path, orientation, force).

A task file is YAML, validated strictly (``extra="forbid"``: an unknown or misspelt field is
an error, never silently dropped). Coordinates are in the robot's base frame [m], or, with
``placement: site``, relative to the arm's task site (:mod:`sim.workspace`: the point of its
wall at the centre of the paper's circle, axes parallel to the base's), so that one file
fits any arm. Surface coordinates (u, v) [m] are the path's: on a plane, along its in-plane
axes e_u, e_v; on a cylinder, the arc length around the axis and the distance along it; on a
sphere, the arc lengths along the longitude and the latitude (see :mod:`sim.tasks.surfaces`).

The JSON Schema (``forceguard schema task``) is :func:`task_schema`.
"""

from __future__ import annotations

import math
from itertools import pairwise
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictStr, field_validator, model_validator

#: Tolerance of the unit-length check of a direction given in a task file, on |n| [-].
UNIT_TOLERANCE = 1e-6

Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]
Positive = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
Finite = Annotated[float, Field(allow_inf_nan=False)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


def _unit(value: Vec3) -> Vec3:
    norm = math.sqrt(sum(v * v for v in value))
    if abs(norm - 1.0) > UNIT_TOLERANCE:
        raise ValueError(f"must be a unit vector; |{list(value)}| = {norm:.9g}")
    return value


class _SurfaceBase(_Strict):
    stiffness: Positive = Field(1.0e4, description="Contact stiffness K_E [N/m].")
    friction: NonNegative = Field(0.0, description="Coulomb friction coefficient μ [-].")


class Plane(_SurfaceBase):
    """A plane through ``point`` with outward unit ``normal`` (toward the tool)."""

    kind: Literal["plane"]
    point: Vec3 = Field(description="A point of the plane [m].")
    normal: Vec3 = Field(description="Outward unit normal, toward the tool [-].")
    size: tuple[Positive, Positive] = Field(
        (0.5, 0.5), description="Half extents along e_u, e_v from the point [m]."
    )

    _normal = field_validator("normal")(_unit)


class Cylinder(_SurfaceBase):
    """A cylinder of ``radius`` about the line through ``point`` along unit ``axis``."""

    kind: Literal["cylinder"]
    point: Vec3 = Field(description="The point of the axis at v = 0 [m].")
    axis: Vec3 = Field(description="Unit axis direction (e_v) [-].")
    radius: Positive = Field(description="Radius [m].")
    length: Positive = Field(0.5, description="Half length along the axis from the point [m].")
    facing: Vec3 = Field(
        (-1.0, 0.0, 0.0), description="Outward normal at u = 0 (made normal to the axis) [-]."
    )

    _axis = field_validator("axis", "facing")(_unit)


class Sphere(_SurfaceBase):
    """A sphere of ``radius`` about ``center``."""

    kind: Literal["sphere"]
    center: Vec3 = Field(description="Centre [m].")
    radius: Positive = Field(description="Radius [m].")
    facing: Vec3 = Field((-1.0, 0.0, 0.0), description="Outward normal at (u, v) = (0, 0) [-].")

    _facing = field_validator("facing")(_unit)


Surface = Annotated[Plane | Cylinder | Sphere, Field(discriminator="kind")]


class Circle(_Strict):
    """A circle of ``diameter`` about ``center`` (u, v), from ``start_deg``, counter-clockwise."""

    kind: Literal["circle"]
    center: Vec2 = (0.0, 0.0)
    diameter: Positive
    start_deg: Finite = 0.0
    period: Positive = Field(4.0, description="Time of one lap at full speed [s].")
    laps: Positive | None = Field(None, description="Laps to draw; none: endless.")


class Line(_Strict):
    """A straight line in (u, v) from ``start`` to ``end``."""

    kind: Literal["line"]
    start: Vec2
    end: Vec2


class Raster(_Strict):
    """A zig-zag of ``passes`` passes of ``width`` along u, ``stepover`` apart along v.

    The passes are joined by half circles of diameter ``stepover`` (no corner: the speed
    stays smooth).
    """

    kind: Literal["raster"]
    origin: Vec2 = Field(description="Start of the first pass (u, v) [m].")
    width: Positive
    stepover: Positive
    passes: Annotated[int, Field(ge=1, le=100)]


class Spiral(_Strict):
    """An Archimedean spiral about ``center`` from radius ``r_start`` to ``r_end``."""

    kind: Literal["spiral"]
    center: Vec2 = (0.0, 0.0)
    r_start: NonNegative
    r_end: Positive
    turns: Positive


class Waypoints(_Strict):
    """Waypoints from a CSV file of ``time,x,y,z`` rows (header optional), on the surface.

    Times [s] are from the start of the path and strictly increasing; positions [m] are in
    the task's coordinates (base, or the site's with ``placement: site``) and lie on the
    surface (within ``tolerance``). Between waypoints the motion follows a smootherstep in
    time: it stops at each waypoint with no step in velocity or acceleration.
    """

    kind: Literal["waypoints"]
    file: StrictStr = Field(description="CSV path, relative to the task file's folder.")
    tolerance: Positive = Field(1e-3, description="Largest distance off the surface [m].")


Path = Annotated[Circle | Line | Raster | Spiral | Waypoints, Field(discriminator="kind")]


class Speed(_Strict):
    """The speed profile along the path: smootherstep ramps up and down, a cruise between."""

    speed: Positive = Field(0.05, description="Cruise speed along the path [m/s].")
    ramp: Positive = Field(0.5, description="Time of each ramp [s].")


class NormalOrientation(_Strict):
    """The tool's approach axis along the surface normal at the contact point, every step."""

    kind: Literal["normal"]


class FixedOrientation(_Strict):
    """The tool orientation of the path's start, kept along the whole path."""

    kind: Literal["fixed"]


Orientation = Annotated[NormalOrientation | FixedOrientation, Field(discriminator="kind")]


class ConstantForce(_Strict):
    """F_D = ``force`` along the normal, the whole path."""

    kind: Literal["constant"]
    force: NonNegative = Field(description="Pressing force [N].")


class RampForce(_Strict):
    """F_D from ``start`` to ``end`` linearly along the path's progress."""

    kind: Literal["ramp"]
    start: NonNegative
    end: NonNegative


class ForceSegment(_Strict):
    """F_D = ``force`` until the path's progress reaches ``until`` (a fraction, 0…1]."""

    until: Annotated[float, Field(gt=0.0, le=1.0)]
    force: NonNegative


class SegmentForce(_Strict):
    """F_D per segment of the path (by progress); the last segment ends at 1."""

    kind: Literal["segments"]
    segments: list[ForceSegment] = Field(min_length=1)

    @model_validator(mode="after")
    def _increasing(self) -> SegmentForce:
        ends = [s.until for s in self.segments]
        if any(b <= a for a, b in pairwise(ends)):
            raise ValueError(f"segment ends must increase; got {ends}")
        if ends[-1] != 1.0:
            raise ValueError(f"the last segment must end at until: 1; got {ends[-1]}")
        return self


Force = Annotated[ConstantForce | RampForce | SegmentForce, Field(discriminator="kind")]


class Approach(_Strict):
    """The start off the surface and the move onto it.

    The robot starts ``distance`` back from the path's start along the normal, its
    orientation turned ``tilt_deg`` about ``tilt_axis`` (base frame). The reference moves
    onto the surface over ``duration`` (0: it is there from the start, the controller's
    approach mode closes the gap) and holds the start for ``settle`` seconds.
    """

    distance: NonNegative = 0.02
    duration: NonNegative = 0.0
    settle: NonNegative = 1.0
    tilt_deg: Finite = 0.0
    tilt_axis: Vec3 = (0.0, 1.0, 1.0)


class Retract(_Strict):
    """After the path, F_D drops to 0 and the reference leaves ``distance`` along the normal."""

    distance: NonNegative = 0.02
    duration: Positive = 0.5


class TaskSpec(_Strict):
    """A contact task: a surface, a path on it, the tool orientation and a force profile."""

    schema_version: Literal[1] = 1
    name: StrictStr
    description: StrictStr = ""
    placement: Literal["base", "site"] = Field(
        "site", description="Coordinates in the base frame, or relative to the arm's site."
    )
    surface: Surface
    path: Path
    speed: Speed = Speed()
    orientation: Orientation = NormalOrientation(kind="normal")
    force: Force = ConstantForce(kind="constant", force=15.0)
    depth: Finite = Field(0.0, description="Reference depth into the surface [m].")
    approach: Approach = Approach()
    retract: Retract | None = None
    families: dict[Literal["impedance", "admittance", "hybrid"], dict[str, object]] = Field(
        default_factory=dict,
        description="Per scheme family, fields replacing the task's (as in the file).",
    )

    @model_validator(mode="after")
    def _retract_needs_an_end(self) -> TaskSpec:
        if self.retract is not None and isinstance(self.path, Circle) and self.path.laps is None:
            raise ValueError("retract needs a path with an end (an endless circle has none)")
        return self


def task_schema() -> dict[str, object]:
    """The JSON Schema of a task file."""
    return TaskSpec.model_json_schema()


__all__ = [
    "UNIT_TOLERANCE",
    "Approach",
    "Circle",
    "ConstantForce",
    "Cylinder",
    "FixedOrientation",
    "ForceSegment",
    "Line",
    "NormalOrientation",
    "Plane",
    "RampForce",
    "Raster",
    "Retract",
    "SegmentForce",
    "Speed",
    "Sphere",
    "Spiral",
    "TaskSpec",
    "Waypoints",
    "task_schema",
]
