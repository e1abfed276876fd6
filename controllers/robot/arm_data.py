"""The built-in arms' published parameters: one function per arm returning its description.

Sources (each arm's ``description.source`` repeats its own):

* ``puma560``, ``puma560-paper`` — :mod:`controllers.robot.parameters`.
* ``ur5e``, ``ur10e`` — Universal Robots, "DH parameters for calculations of kinematics and
  dynamics" (standard DH, link masses and centres of mass in the DH frames). UR publishes no
  inertia tensors for these arms: each link's is a solid cylinder along the link, of the
  link's published mass, about its published centre of mass (*unverified estimate*). Position
  limits ±360° on every joint, speeds and maximum joint torques as UR's e-Series data sheets
  give them (UR5e: 180°/s, 150 N·m on joints 1–3 and 28 N·m on 4–6; UR10e: 120°/s on joints
  1–2 and 180°/s on 3–6, 330, 330, 150, 56, 56, 56 N·m) *(as recalled, unverified here)*.
  Each joint's reflected motor inertia J_m·G² is 0.1 kg·m², the armature of MuJoCo Menagerie's
  UR5e and UR10e models (stated there as not carefully tuned), through a 101:1 harmonic drive
  (*unverified estimate*): UR publishes neither figure, and without any the wrist joints weigh
  about a hundredth of what a geared joint does (M₆₆ ≈ 4·10⁻⁴ kg·m² on the UR5e).
* ``ur5`` (CB3) — the joint origins, axes and link inertials of the ROS-Industrial
  ``ur_description`` UR5 URDF (as shipped by example-robot-data), whose geometry is UR's
  published CB3 DH (d1 = 0.089159, a2 = −0.425, a3 = −0.39225, d4 = 0.10915, d5 = 0.09465,
  d6 = 0.0823 m) and whose masses are UR's; its centres of mass and inertia tensors are that
  URDF's cylinder estimates (*unverified*). The flange is that URDF's ``tool0`` frame (z the
  approach axis). Limits: ±360°, 3.15 rad/s (joints 1–3), 3.2 rad/s (4–6), 150 N·m (1–3),
  28 N·m (4–6), the URDF's.
* ``kr6r700sixx`` (KUKA KR 6 R700 sixx) — the OPW parameters of Brandstötter, Angerer &
  Hofbaur 2014 style as published for this arm (a1 = 0.025, a2 = −0.035, b = 0, c1 = 0.400,
  c2 = 0.315, c3 = 0.365, c4 = 0.080 m; offset −90° on joint 2; signs −1 on joints 1, 4, 6,
  the ROS-Industrial convention that equals KUKA's axis values). KUKA publishes no inertials:
  link masses and cylinder inertias are *unverified estimates* (total ≈ 50 kg, the arm's
  published weight). Position and speed limits as in KUKA's KR AGILUS sixx specification
  (A1 ±170°, A2 −190…+45°, A3 −120…+156°, A4 ±185°, A5 ±120°, A6 ±350°; 360, 300, 360, 381,
  388, 615 °/s) *(as recalled, unverified here)*; torque limits are *unverified estimates*.
"""

from __future__ import annotations

import math

import numpy as np

from controllers.robot.description import (
    Inertia6,
    JointFrame,
    JointLimits,
    LinkParameters,
    RobotDescription,
    Vec3,
    inertia6,
    inertia_matrix,
)

_DEG = math.pi / 180.0
_HALF_PI = 0.5 * math.pi


def cylinder_inertia(mass: float, length: float, radius: float, axis: Vec3) -> Inertia6:
    """Inertia of a solid cylinder about its centre, its axis along ``axis`` [kg·m²]."""
    d = np.asarray(axis, dtype=float)
    d /= np.linalg.norm(d)
    i_ax = 0.5 * mass * radius**2
    i_perp = mass * (3.0 * radius**2 + length**2) / 12.0
    return inertia6(i_perp * np.eye(3) + (i_ax - i_perp) * np.outer(d, d))


def _limits(
    lower_deg: tuple[float, ...],
    upper_deg: tuple[float, ...],
    speed: tuple[float, ...],
    torque: tuple[float, ...],
) -> JointLimits:
    return JointLimits(
        lower=np.radians(lower_deg),
        upper=np.radians(upper_deg),
        velocity=np.array(speed),
        torque=np.array(torque),
    )


# -- UR e-Series (UR's published DH, masses and centres of mass) ---------------------------------
#: Gear ratio of every UR e-Series joint (harmonic drives) [-] (unverified here).
UR_GEAR_RATIO = 101.0
#: Reflected motor inertia J_m·G² of every UR e-Series joint [kg·m²]: the armature of MuJoCo
#: Menagerie's UR5e and UR10e models (stated there as not carefully tuned): an unverified
#: estimate, of the order of a small frameless motor's rotor (≈ 1e-5 kg·m²) through 101:1.
UR_ARMATURE = 0.1
#: The motor-side rotor inertia that gives :data:`UR_ARMATURE` [kg·m²].
UR_MOTOR_INERTIA = UR_ARMATURE / UR_GEAR_RATIO**2
_UR_ALPHA = (_HALF_PI, 0.0, 0.0, _HALF_PI, -_HALF_PI, 0.0)
# per link: cylinder (length [m], radius [m], axis in the DH frame) of the inertia estimate
_UR_SHAPES = (
    (0.15, 0.06, (0.0, 1.0, 0.0)),
    (None, 0.06, (1.0, 0.0, 0.0)),
    (None, 0.05, (1.0, 0.0, 0.0)),
    (0.12, 0.045, (0.0, 1.0, 0.0)),
    (0.12, 0.045, (0.0, 1.0, 0.0)),
    (0.05, 0.045, (0.0, 0.0, 1.0)),
)


def _ur_e(
    name: str,
    d: tuple[float, ...],
    a: tuple[float, ...],
    mass: tuple[float, ...],
    com: tuple[Vec3, ...],
    limits: JointLimits,
    source: str,
) -> RobotDescription:
    links = []
    for i in range(6):
        length, radius, axis = _UR_SHAPES[i]
        length = abs(a[i]) if length is None else length
        links.append(
            LinkParameters(
                d=d[i],
                a=a[i],
                alpha=_UR_ALPHA[i],
                mass=mass[i],
                com=com[i],
                inertia=cylinder_inertia(mass[i], length, radius, axis),
                motor_inertia=UR_MOTOR_INERTIA,
                gear_ratio=UR_GEAR_RATIO,
            )
        )
    return RobotDescription(
        name=name, links=tuple(links), limits=limits, tool_offset=0.0, source=source
    )


_UR_SOURCE = (
    "Universal Robots, 'DH parameters for calculations of kinematics and dynamics' (DH, masses, "
    "centres of mass); inertia tensors: solid-cylinder estimates (unverified); reflected motor "
    "inertia 0.1 kg·m² per joint: MuJoCo Menagerie's armature (unverified); limits: UR "
    "e-Series data sheet values (joint range, speeds, maximum joint torques; unverified here)"
)


def ur5e() -> RobotDescription:
    """The UR5e (see the module docstring)."""
    return _ur_e(
        "ur5e",
        d=(0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996),
        a=(0.0, -0.425, -0.3922, 0.0, 0.0, 0.0),
        mass=(3.761, 8.058, 2.846, 1.37, 1.3, 0.365),
        com=(
            (0.0, -0.02561, 0.00193),
            (0.2125, 0.0, 0.11336),
            (0.15, 0.0, 0.0265),
            (0.0, -0.0018, 0.01634),
            (0.0, 0.0018, 0.01634),
            (0.0, 0.0, -0.001159),
        ),
        limits=_limits(
            (-360.0,) * 6, (360.0,) * 6, (math.pi,) * 6, (150.0, 150.0, 150.0, 28.0, 28.0, 28.0)
        ),
        source=_UR_SOURCE,
    )


def ur10e() -> RobotDescription:
    """The UR10e (see the module docstring)."""
    return _ur_e(
        "ur10e",
        d=(0.1807, 0.0, 0.0, 0.17415, 0.11985, 0.11655),
        a=(0.0, -0.6127, -0.57155, 0.0, 0.0, 0.0),
        mass=(7.369, 13.051, 3.989, 2.1, 1.98, 0.615),
        com=(
            (0.021, 0.0, 0.027),
            (0.38, 0.0, 0.158),
            (0.24, 0.0, 0.068),
            (0.0, 0.007, 0.018),
            (0.0, 0.007, 0.018),
            (0.0, 0.0, -0.026),
        ),
        limits=_limits(
            (-360.0,) * 6,
            (360.0,) * 6,
            (2.0944, 2.0944, math.pi, math.pi, math.pi, math.pi),
            (330.0, 330.0, 150.0, 56.0, 56.0, 56.0),
        ),
        source=_UR_SOURCE,
    )


# -- UR5 (CB3) from the ur_description URDF's joint origins and inertials ------------------------
def ur5() -> RobotDescription:
    """The UR5 (CB3) as a general chain (see the module docstring)."""
    r = _HALF_PI
    rows: tuple[tuple[str, Vec3, Vec3, Vec3, float, Vec3, Inertia6], ...] = (
        (
            "shoulder_pan_joint",
            (0.0, 0.0, 0.089159),
            (0.0, 0.0, 0.0),
            (0.0, 0.0, 1.0),
            3.7,
            (0.0, 0.0, 0.0),
            (0.010267495893, 0.010267495893, 0.00666, 0.0, 0.0, 0.0),
        ),
        (
            "shoulder_lift_joint",
            (0.0, 0.13585, 0.0),
            (0.0, r, 0.0),
            (0.0, 1.0, 0.0),
            8.393,
            (0.0, 0.0, 0.28),
            (0.22689067591, 0.22689067591, 0.0151074, 0.0, 0.0, 0.0),
        ),
        (
            "elbow_joint",
            (0.0, -0.1197, 0.425),
            (0.0, 0.0, 0.0),
            (0.0, 1.0, 0.0),
            2.275,
            (0.0, 0.0, 0.25),
            (0.049443313556, 0.049443313556, 0.004095, 0.0, 0.0, 0.0),
        ),
        (
            "wrist_1_joint",
            (0.0, 0.0, 0.39225),
            (0.0, r, 0.0),
            (0.0, 1.0, 0.0),
            1.219,
            (0.0, 0.0, 0.0),
            (0.111172755531, 0.111172755531, 0.21942, 0.0, 0.0, 0.0),
        ),
        (
            "wrist_2_joint",
            (0.0, 0.093, 0.0),
            (0.0, 0.0, 0.0),
            (0.0, 0.0, 1.0),
            1.219,
            (0.0, 0.0, 0.0),
            (0.111172755531, 0.111172755531, 0.21942, 0.0, 0.0, 0.0),
        ),
        (
            "wrist_3_joint",
            (0.0, 0.0, 0.09465),
            (0.0, 0.0, 0.0),
            (0.0, 1.0, 0.0),
            0.1879,
            (0.0, 0.0, 0.0),
            (0.0171364731454, 0.0171364731454, 0.033822, 0.0, 0.0, 0.0),
        ),
    )
    joints = tuple(
        JointFrame(origin=o, rpy=rpy, axis=ax, mass=m, com=c, inertia=i, name=n)
        for n, o, rpy, ax, m, c, i in rows
    )
    return RobotDescription(
        name="ur5",
        links=(),
        joints=joints,
        flange=((0.0, 0.0823, 0.0), (-r, 0.0, 0.0)),
        limits=_limits(
            (-360.0,) * 6,
            (360.0,) * 6,
            (3.15, 3.15, 3.15, 3.2, 3.2, 3.2),
            (150.0, 150.0, 150.0, 28.0, 28.0, 28.0),
        ),
        tool_offset=0.0,
        source="ROS-Industrial ur_description UR5 URDF (as in example-robot-data): UR's CB3 DH "
        "geometry and masses; its centres of mass and inertia tensors are the URDF's "
        "estimates (unverified); flange = its tool0 frame; limits the URDF's",
    )


# -- OPW arms -----------------------------------------------------------------------------------
def opw_chain(
    a1: float,
    a2: float,
    b: float,
    c1: float,
    c2: float,
    c3: float,
    c4: float,
    offsets: tuple[float, ...],
    signs: tuple[float, ...],
    masses: tuple[float, ...],
    radii: tuple[float, ...],
) -> tuple[tuple[JointFrame, ...], tuple[Vec3, Vec3]]:
    """The chain and flange of an OPW arm (geometry of :mod:`controllers.ik.opw`).

    q = 0 at θ̃ = −o; each link's inertial is a solid cylinder of the given mass and radius from
    its joint to the next (unverified estimates).
    """
    g_axes = (
        (0.0, 0.0, 1.0),
        (0.0, 1.0, 0.0),
        (0.0, 1.0, 0.0),
        (0.0, 0.0, 1.0),
        (0.0, 1.0, 0.0),
        (0.0, 0.0, 1.0),
    )
    pts = [
        (0.0, 0.0, 0.0),
        (a1, b, c1),
        (a1, b, c1 + c2),
        (a1 + a2, b, c1 + c2),
        (a1 + a2, b, c1 + c2 + c3),
        (a1 + a2, b, c1 + c2 + c3),
        (a1 + a2, b, c1 + c2 + c3 + c4),
    ]
    joints = []
    for i in range(6):
        g = np.array(g_axes[i])
        # joint frame i = geometric frame i turned by −o_i about its axis: θ̃ = s·q − o
        rot = _axis_angle(g, -offsets[i])
        seg = np.subtract(pts[i + 1], pts[i])
        length = float(np.linalg.norm(seg))
        direction = seg / length if length > 0.0 else g
        com_g = 0.5 * seg
        inertia_g = np.array(
            inertia_matrix(cylinder_inertia(masses[i], length, radii[i], tuple(direction)))
        )
        com = rot.T @ com_g
        inertia = rot.T @ inertia_g @ rot
        origin = np.subtract(pts[i], pts[i - 1]) if i > 0 else np.zeros(3)
        joints.append(
            JointFrame(
                origin=_vec3(origin),
                rpy=_rpy(rot),
                axis=_vec3(signs[i] * g),
                mass=masses[i],
                com=_vec3(com),
                inertia=inertia6(inertia),
                name=f"a{i + 1}",
            )
        )
    return tuple(joints), ((0.0, 0.0, c4), (0.0, 0.0, 0.0))


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    x, y, z = axis
    K = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    R: np.ndarray = np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)
    return R


def _rpy(R: np.ndarray) -> Vec3:
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    return (math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0]))


def _vec3(v: object) -> Vec3:
    a = np.asarray(v, dtype=float)
    return (float(a[0]), float(a[1]), float(a[2]))


def kr6r700sixx() -> RobotDescription:
    """The KUKA KR 6 R700 sixx (see the module docstring)."""
    joints, flange = opw_chain(
        a1=0.025,
        a2=-0.035,
        b=0.0,
        c1=0.400,
        c2=0.315,
        c3=0.365,
        c4=0.080,
        offsets=(0.0, -_HALF_PI, 0.0, 0.0, 0.0, 0.0),
        signs=(-1.0, 1.0, 1.0, -1.0, 1.0, -1.0),
        masses=(18.0, 12.0, 9.0, 4.0, 2.0, 0.5),
        radii=(0.12, 0.08, 0.07, 0.05, 0.045, 0.04),
    )
    return RobotDescription(
        name="kr6r700sixx",
        links=(),
        joints=joints,
        flange=flange,
        limits=_limits(
            (-170.0, -190.0, -120.0, -185.0, -120.0, -350.0),
            (170.0, 45.0, 156.0, 185.0, 120.0, 350.0),
            tuple(v * _DEG for v in (360.0, 300.0, 360.0, 381.0, 388.0, 615.0)),
            (200.0, 200.0, 100.0, 30.0, 30.0, 20.0),
        ),
        tool_offset=0.0,
        source="OPW parameters of the KUKA KR 6 R700 sixx (Brandstötter et al. 2014 form; "
        "ROS-Industrial joint convention); inertials and torque limits: unverified estimates; "
        "position and speed limits: KUKA KR AGILUS sixx specification (unverified here)",
    )


__all__ = ["cylinder_inertia", "kr6r700sixx", "opw_chain", "ur5", "ur5e", "ur10e"]
