"""The closed loop: all six schemes run, the nominal acceptance figures, hooks and the trace."""

from __future__ import annotations

import numpy as np
import pytest

from controllers import SCHEMES, make_scheme
from sim.hooks import ChainHooks, DelayedForce, FrozenReference, NoHooks, Push
from sim.loop import Trace, simulate
from sim.metrics import compute_metrics
from sim.plant import Plant
from sim.task import make_task

# Acceptance (nominal task, after contact/steady part), in their units.
HYBRID_FORCE_RMS_N = 0.5
HYBRID_RADIAL_RMS_M = 1e-3
ADMITTANCE_FORCE_RMS_N = 1.0
ADMITTANCE_RADIAL_RMS_M = 2e-3


@pytest.fixture(scope="module")
def plant() -> Plant:
    return Plant()


def _run(plant: Plant, scheme: str, duration: float | None = None, hooks=None):  # type: ignore[no-untyped-def]
    task = make_task(scheme)
    plant.reset(task.q0)
    tr = simulate(
        plant, make_scheme(scheme, plant.robot), task, duration or task.nominal_duration, hooks,
        scheme=scheme,
    )  # fmt: skip
    return task, tr


@pytest.mark.parametrize("scheme", SCHEMES)
def test_every_scheme_reaches_the_wall_and_stays_finite(plant: Plant, scheme: str) -> None:
    task, tr = _run(plant, scheme, 2.0)
    m = compute_metrics(tr, task)
    assert len(tr) == 2000
    assert not m["diverged"]
    assert np.all(np.isfinite(tr.tau))
    assert m["time_to_contact_s"] is not None and m["time_to_contact_s"] < 0.5
    assert m["final_position_error_m"] < 0.01


@pytest.mark.slow
def test_modified_hybrid_nominal_acceptance(plant: Plant) -> None:
    task, tr = _run(plant, "modified-hybrid")
    m = compute_metrics(tr, task)
    assert m["rms_force_error_n"] <= HYBRID_FORCE_RMS_N
    assert m["rms_radial_error_m"] <= HYBRID_RADIAL_RMS_M
    assert m["contact_fraction"] == 1.0  # no loss of contact in the steady part
    assert not m["diverged"]


@pytest.mark.slow
def test_modified_admittance_nominal_acceptance(plant: Plant) -> None:
    task, tr = _run(plant, "modified-admittance")
    m = compute_metrics(tr, task)
    assert m["rms_force_error_n"] <= ADMITTANCE_FORCE_RMS_N
    assert m["rms_radial_error_m"] <= ADMITTANCE_RADIAL_RMS_M
    assert m["contact_fraction"] == 1.0
    assert not m["diverged"]


@pytest.mark.slow
def test_impedance_force_falls_toward_zero(plant: Plant) -> None:
    task, tr = _run(plant, "modified-impedance")
    m = compute_metrics(tr, task)
    assert m["peak_force_n"] > 10.0  # the initial impact
    assert m["mean_force_last_s_n"] < 0.1 * m["peak_force_n"]  # then the force decays
    assert not m["diverged"]


class _Counting(NoHooks):
    def __init__(self, lose: set[int]) -> None:
        self.calls, self.lose = 0, lose

    def delivered(self, t: float) -> bool:
        self.calls += 1
        return self.calls - 1 not in self.lose


class _NanTorque(NoHooks):
    def command(self, t: float, tau):  # type: ignore[no-untyped-def]
        return np.full(6, np.nan) if 0.1 <= t < 0.2 else tau


def test_lost_packets_keep_last_torque_and_nan_torque_is_zeroed(plant: Plant) -> None:
    hooks = ChainHooks([_Counting({10, 11, 12}), _NanTorque()])
    _, tr = _run(plant, "modified-admittance", 0.3, hooks)
    assert hooks.hooks[0].calls == 300  # type: ignore[attr-defined]
    assert not tr.delivered[10:13].any() and tr.delivered[:10].all()
    np.testing.assert_array_equal(tr.tau[10], tr.tau[9])
    assert tr.nonfinite_torques == 100
    np.testing.assert_array_equal(tr.tau[100:200], 0.0)


def test_sensed_wrench_differs_under_delay_and_freeze_holds_reference(plant: Plant) -> None:
    hooks = ChainHooks([DelayedForce(0.02, 1e-3), FrozenReference(1.5, 0.2)])
    _, tr = _run(plant, "modified-hybrid", 2.0, hooks)
    np.testing.assert_array_equal(tr.wrench_sensed[100:], tr.wrench_true[80:-20])
    frozen = (tr.t >= 1.5) & (tr.t < 1.7)
    assert np.ptp(tr.ref_pos[frozen], axis=0).max() == 0.0
    assert np.ptp(tr.ref_pos[tr.t >= 1.7], axis=0).max() > 0.0


def test_push_moves_the_tool(plant: Plant) -> None:
    _, base = _run(plant, "modified-impedance", 1.2)
    _, pushed = _run(plant, "modified-impedance", 1.2, Push(np.array([0.0, 300.0, 0.0]), 1.0, 0.02))
    i = np.searchsorted(base.t, 1.05)
    assert pushed.tool_pos[i, 1] - base.tool_pos[i, 1] > 1e-3


def test_the_loop_sends_torque_only_and_sto_removes_it(plant: Plant) -> None:
    from monitors.actuators import STOPPED_1

    class Pushing:
        def compute(self, state, reference, wrench):  # type: ignore[no-untyped-def]
            return np.full(6, 5.0)

        def reset(self) -> None:
            pass

    task = make_task("hybrid")
    plant.reset(task.q0)
    plant.actuate(STOPPED_1)  # what a stopped guard sends: STO (channel A) and the brakes
    tr = simulate(plant, Pushing(), task, 0.05)
    np.testing.assert_array_equal(tr.tau, 5.0)  # commanded (within every limit) …
    np.testing.assert_array_equal(plant.applied_torque(), 0.0)  # … but not delivered
    assert not plant.drive_powered and plant.brakes_on


def test_trace_round_trip(plant: Plant, tmp_path) -> None:  # type: ignore[no-untyped-def]
    _, tr = _run(plant, "customary-hybrid", 0.1)
    back = Trace.load(tr.save(tmp_path / "t.npz"))
    assert back.scheme == "customary-hybrid" and len(back) == len(tr)
    np.testing.assert_array_equal(back.q, tr.q)
    np.testing.assert_array_equal(back.wrench_true, tr.wrench_true)
