"""The plant's and the loop's fast paths give exactly what the general routes give.

The fast contact-force reader against the generic one, the loop's preallocated measurement rows
against ``Plant.state()``/``Plant.wrench()``, and the stacked references against per-row stacking.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from controllers import make_scheme
from controllers.types import CartesianReference
from sim.hooks import NoHooks
from sim.loop import _flush_references, simulate
from sim.plant import Plant
from sim.plant_model import quiet_stage_timers
from sim.plant_sensor import TipForceReader, tip_contact_wrench
from sim.task import WALL_ROTATION, make_task


@pytest.fixture(scope="module")
def plant() -> Plant:
    return Plant()


def _bits(a: object) -> bytes:
    return np.asarray(a, dtype=np.float64).tobytes()


def test_reader_needs_a_contact_to_learn_the_layout(plant: Plant) -> None:
    plant.reset(make_task("hybrid").q0)  # off the wall: no contact
    assert plant.data.ncon == 0
    with pytest.raises(ValueError, match="ncon"):
        TipForceReader(plant.data, 0)


def test_reader_is_bitwise_the_generic_sum_along_a_pressing_run(plant: Plant) -> None:
    task = make_task("modified-hybrid")
    plant.reset(task.q0)
    ctrl = make_scheme("modified-hybrid", plant.robot)
    tip = plant._tip_geom
    seen = 0
    for k in range(800):
        s, w = plant.state(), plant.wrench()
        ncon = plant.data.ncon
        want = tip_contact_wrench(plant.data, tip, ncon) if ncon else (0.0,) * 6
        assert _bits(w.vector) == _bits(want), k
        seen += ncon > 0
        plant.step(ctrl.compute(s, task.reference(s.t), w))
    assert seen > 500  # the run pressed on the wall most of the time


def test_reader_sums_several_contacts_and_skips_those_off_the_tip(plant: Plant) -> None:
    task = make_task("hybrid")
    q = plant.robot.ik(task.start_pose(), near=task.q0)
    plant.reset(q)
    mujoco.mj_forward(plant.model, plant.data)
    p = plant.tool_position()
    # the wall 1 mm into the tip, an obstacle under the tip and one on the elbow
    plant.set_wall(p[0] + plant.config.tip_radius - 1e-3)
    plant.set_obstacle(p + np.array([0.0, 0.0, -0.0395]), radius=0.03)
    mujoco.mj_forward(plant.model, plant.data)
    d = plant.data
    assert d.ncon >= 2
    tip = plant._tip_geom
    reader = TipForceReader(d, tip)
    got = reader(d, d.ncon)
    assert _bits(got) == _bits(tip_contact_wrench(d, tip, d.ncon)[:3])
    np.testing.assert_allclose(got, plant.contact_force(), atol=1e-9, rtol=1e-12)
    assert got[0] < 0.0 and got[2] > 0.0  # pushed back by the wall and up by the obstacle


def test_measure_rows_are_the_plant_readings_and_stay_put(plant: Plant) -> None:
    task = make_task("modified-admittance")
    plant.reset(task.q0)
    ctrl = make_scheme("modified-admittance", plant.robot)
    n = 300
    rec = plant.recording(n)
    kept = []
    for k in range(n):
        t = plant.data.time
        s, w = rec.measure(k, t)
        s0, w0 = plant.state(), plant.wrench()
        assert s.t == s0.t == t and w.stamp == w0.stamp == t
        for a, b in ((s.q, s0.q), (s.dq, s0.dq), (w.vector, w0.vector)):
            assert _bits(a) == _bits(b)
            assert not a.flags.writeable
        kept.append((s.q.copy(), w.vector.copy(), s, w))
        plant.step(ctrl.compute(s, task.reference(t), w))
    # a value handed out earlier does not change as later rows are written
    for qk, wk, s, w in kept:
        assert _bits(s.q) == _bits(qk) and _bits(w.vector) == _bits(wk)
    assert np.any(rec.wrench[:, 0] < 0.0)  # it touched the wall


def test_trace_without_hooks_equals_the_trace_with_hooks_that_change_nothing(
    plant: Plant,
) -> None:
    task = make_task("modified-hybrid")
    traces = []
    for hooks in (None, NoHooks()):
        plant.reset(task.q0)
        ctrl = make_scheme("modified-hybrid", plant.robot)
        traces.append(simulate(plant, ctrl, task, 0.4, hooks))
    a, b = traces
    for name in ("t", "q", "dq", "tau", "wrench_true", "wrench_sensed", "ref_pos", "ref_rot"):
        assert _bits(getattr(a, name)) == _bits(getattr(b, name)), name
    np.testing.assert_array_equal(a.delivered, b.delivered)
    assert a.delivered.all() and a.wrench_true.flags.writeable
    assert not np.shares_memory(a.wrench_true, a.wrench_sensed)


def test_flushed_references_equal_row_by_row_stacking() -> None:
    task = make_task("hybrid")
    shared = task.references([0.0, 0.5, 1.2, 2.0])
    own = [
        CartesianReference(
            r.position, WALL_ROTATION.copy(), r.velocity, r.acceleration, np.arange(6.0) * i
        )
        for i, r in enumerate(shared)
    ]
    for refs in (shared, own, shared[:1]):
        want = [_bits([getattr(r, f) for r in refs]) for f in ("position", "rotation", "wrench")]
        rows = (np.full((9, 3), np.nan), np.full((9, 3, 3), np.nan), np.full((9, 6), np.nan))
        batch = list(refs)
        assert _flush_references(batch, rows, 2) == 2 + len(refs)
        assert batch == []  # handed over
        for got, w in zip(rows, want, strict=True):
            assert _bits(got[2 : 2 + len(refs)]) == w
            assert np.isnan(got[:2]).all() and np.isnan(got[2 + len(refs) :]).all()


def test_quiet_stage_timers_keep_the_physics_and_leave_a_user_clock_alone() -> None:
    task = make_task("modified-hybrid")
    step_timer = int(mujoco.mjtTimer.mjTIMER_STEP)
    traces = []
    try:
        for quiet in (True, False):
            mujoco.set_mjcb_time(None)
            plant = Plant()  # installs the zero clock when no clock is set
            assert quiet_stage_timers()
            if not quiet:
                mujoco.set_mjcb_time(None)  # MuJoCo's own clock again
            plant.reset(task.q0)
            ctrl = make_scheme("modified-hybrid", plant.robot)
            traces.append(simulate(plant, ctrl, task, 0.3))
            assert (plant.data.timer[step_timer].duration == 0.0) == quiet
        for name in ("q", "dq", "tau", "wrench_true"):
            assert _bits(getattr(traces[0], name)) == _bits(getattr(traces[1], name)), name

        def user_clock() -> float:
            return 1.0

        mujoco.set_mjcb_time(user_clock)
        assert not quiet_stage_timers()
        Plant()
        assert mujoco.get_mjcb_time() is user_clock
    finally:
        mujoco.set_mjcb_time(None)
        quiet_stage_timers()


@pytest.mark.parametrize("enabled", [True, False])
def test_the_loop_pauses_the_garbage_collector_and_restores_it(plant: Plant, enabled: bool) -> None:
    import gc

    task = make_task("modified-admittance")
    seen: list[bool] = []

    class Probe:
        def __init__(self) -> None:
            self.inner = make_scheme("modified-admittance", plant.robot)

        def compute(self, state, reference, wrench):  # type: ignore[no-untyped-def]
            seen.append(gc.isenabled())
            return self.inner.compute(state, reference, wrench)

        def reset(self) -> None:
            self.inner.reset()

    class Boom(Probe):
        def compute(self, state, reference, wrench):  # type: ignore[no-untyped-def]
            raise RuntimeError("a controller bug")

    was = gc.isenabled()
    try:
        (gc.enable if enabled else gc.disable)()
        plant.reset(task.q0)
        simulate(plant, Probe(), task, 0.01)
        assert seen and not any(seen)  # paused during the loop
        assert gc.isenabled() == enabled  # and restored
        plant.reset(task.q0)
        with pytest.raises(RuntimeError):
            simulate(plant, Boom(), task, 0.01)
        assert gc.isenabled() == enabled  # restored on an exception too
    finally:
        (gc.enable if was else gc.disable)()
