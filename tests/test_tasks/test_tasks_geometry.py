"""Surfaces, paths and references: the geometry is consistent and the references smooth."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from controllers import Puma560
from sim.tasks import SurfaceGeometry, build_task, load_task, task_names
from sim.workspace import PUMA_SITE

#: Round-trip tolerance of project(frames(u, v, h)) [m]: double-precision trigonometry.
ROUND_TRIP_M = 1e-9
#: Finite-difference step [s] and the tolerance of the velocity against it [m/s]: the
#: central difference's error is ≈ h²/6·|x⃛| ≤ 1e-7 m/s for these paths.
FD_STEP_S = 1e-5
FD_TOL = 1e-5

_unit3 = st.tuples(*(st.floats(-1, 1) for _ in range(3))).filter(
    lambda v: math.sqrt(sum(x * x for x in v)) > 0.2
)


@settings(max_examples=60, deadline=None)
@given(
    kind=st.sampled_from(("plane", "cylinder", "sphere")),
    direction=_unit3,
    u=st.floats(-0.2, 0.2),
    v=st.floats(-0.2, 0.2),
    h=st.floats(0.0, 0.02),
)
def test_project_inverts_frames(kind: str, direction: tuple[float, float, float],
                                u: float, v: float, h: float) -> None:  # fmt: skip
    facing = np.cross(direction, (0.3, 0.2, 0.9))
    s = SurfaceGeometry.build(kind, np.array((0.6, -0.1, 0.5)), np.asarray(direction),
                              radius=0.3, facing=facing, extent=(1.0, 1.0))  # fmt: skip
    fr = s.frames(np.array([u]), np.array([v]), h)
    pu, pv, ph = s.project(fr.x)
    np.testing.assert_allclose((pu[0], pv[0], ph[0]), (u, v, h), atol=ROUND_TRIP_M, rtol=0)
    frame = np.stack((fr.e_u[0], fr.e_v[0], fr.n[0]))
    np.testing.assert_allclose(frame @ frame.T, np.eye(3), atol=1e-12, rtol=0)  # orthonormal
    # (e_u, e_v) read as the paper wall's (y, z) seen from the robot: e_u × e_v = −n, so the
    # tool frame [−e_v, e_u, −n] is a rotation
    np.testing.assert_allclose(np.cross(fr.e_u[0], fr.e_v[0]), -fr.n[0], atol=1e-12, rtol=0)


def test_reference_velocity_is_the_derivative_of_the_position() -> None:
    robot = Puma560()
    for name in task_names():
        task = build_task(load_task(name), "hybrid", robot, PUMA_SITE, check=False)
        times = np.linspace(0.05, task.nominal_duration - 0.05, 40)
        refs = task.references(times.tolist())
        ahead = task.references((times + FD_STEP_S).tolist())
        back = task.references((times - FD_STEP_S).tolist())
        for r, a, b in zip(refs, ahead, back, strict=True):
            fd = (a.position - b.position) / (2 * FD_STEP_S)
            np.testing.assert_allclose(r.velocity[:3], fd, atol=FD_TOL, rtol=0, err_msg=name)
            assert r.normal is not None
            assert abs(float(r.normal @ r.normal) - 1.0) < 1e-12
            np.testing.assert_allclose(r.rotation[:, 2], r.normal, atol=1e-12, rtol=0)


def test_the_cylinder_normal_turns_along_the_line() -> None:
    task = build_task(load_task("cylinder-line"), "hybrid", Puma560(), PUMA_SITE, check=False)
    first = task.reference(task.path_start).normal
    last = task.reference(task.path_end).normal
    assert first is not None and last is not None
    turned = math.degrees(math.acos(float(first @ last)))
    assert abs(turned - math.degrees(0.12 / 0.1)) < 1e-6  # 0.12 m of arc on R = 0.1 m
    mid = task.reference(2.0)
    assert mid.normal is not None
    found = task.normals_at(np.array([mid.position]))[0]
    np.testing.assert_allclose(found, mid.normal, atol=1e-9, rtol=0)
