"""The closed loop: plant ⇄ controller at the control period, through the hooks.

Each cycle (t = plant time)::

    hooks.plant(t, plant)
    state, wrench = hooks.measurement(t, plant.state(), plant.wrench())
    ref = hooks.reference(t, task.reference(t))
    if hooks.delivered(t):                      # else: controller not called, last torque kept
        τ = controller.compute(state, ref, wrench)   # a ControllersError counts as a lost cycle
    τ = hooks.command(t, τ)                     # actuator faults
    non-finite τ → 0 (counted)
    plant.step(τ)                               # no motor torque while the drives have no power

The loop sends torque only. Safe torque off and the brakes are not the loop's business: a guard
built with ``actuators=plant`` switches them on the plant itself at every step
(:mod:`monitors.actuators`), so no loop, this one or a user's, can lose a stop.

``plant.state()``/``plant.wrench()`` are read through the plant's :class:`~sim.plant.Recording`
(the same values, written once into the trace's rows); without hooks nothing else is recorded
per cycle but the torque and the reference.

The run stops early when the robot diverges (non-finite state, a joint faster than
:data:`DIVERGED_SPEED`, or MuJoCo's own instability warning); the trace then ends there and
``diverged_at`` says when.
"""

from __future__ import annotations

import gc
import math
from itertools import repeat
from operator import attrgetter, is_
from typing import Any, Protocol

import mujoco
import numpy as np

from controllers.errors import ControllersError
from controllers.types import CartesianReference, Controller, FloatArray
from sim.errors import ConfigError, TaskError
from sim.hooks import LoopHooks
from sim.plant import Plant
from sim.trace import Trace

#: A joint speed above this means the loop diverged [rad/s].
DIVERGED_SPEED = 50.0
_CHECK_EVERY = 50  # cycles between divergence checks
#: Cycles per block of references asked from a task that offers ``references`` (see Task):
#: numpy's per-call cost spread over more references (measured: 250 → 1000 saves ≈ 130 ns of
#: ≈ 770 per reference); a block abandoned off the predicted clock costs ≈ 0.6 ms once.
REFERENCE_BLOCK = 1000


class Task(Protocol):
    """What the loop needs from a task.

    A task may also offer ``references(times) -> list[CartesianReference]``, the references at
    many times at once, equal to ``[reference(t) for t in times]`` (as
    :meth:`sim.task.CircleTask.references`): the loop then asks for blocks of
    :data:`REFERENCE_BLOCK` cycles at the times the plant's clock will show, and uses a block's
    entry only when the cycle's time is exactly the one predicted (otherwise, and for a task
    without it, ``reference(t)`` every cycle).
    """

    def reference(self, t: float) -> CartesianReference:
        """The reference at time t [s]."""
        ...


def simulate(
    plant: Plant,
    controller: Controller,
    task: Task,
    duration: float,
    hooks: LoopHooks | None = None,
    *,
    scheme: str = "",
) -> Trace:
    """Run the closed loop for ``duration`` seconds from the plant's current state.

    Python's cyclic garbage collector is paused while the loop runs (and restored after, also
    on an exception): the loop's objects are freed by reference counting, and a full
    collection landing in a run scans every object of the process (≈ 36 ms here, measured:
    ≈ 1 µs per cycle of a 5.5 s run on average, and an outlier cycle of that length).

    Args:
        plant: The plant, already reset to the start state.
        controller: Any :class:`~controllers.types.Controller` (guarded or not).
        task: Gives the reference each cycle.
        duration: Simulated time [s] (> 0).
        hooks: Fault/disturbance hooks; none by default.
        scheme: Label stored in the trace.

    Returns:
        The :class:`Trace`.
    """
    if not (math.isfinite(duration) and duration > 0):
        raise ConfigError("duration", duration, "must be a finite number > 0 [s]")
    collecting = gc.isenabled()
    gc.disable()
    try:
        return _run(plant, controller, task, duration, hooks, scheme)
    finally:
        if collecting:
            gc.enable()


def _run(
    plant: Plant,
    controller: Controller,
    task: Task,
    duration: float,
    hooks: LoopHooks | None,
    scheme: str,
) -> Trace:
    """:func:`simulate`'s loop (arguments checked)."""
    n = max(1, round(duration / plant.control_period))
    # The true state and wrench go straight into preallocated rows (the values handed to the
    # controller are read-only views of them); the torque row is copied (a controller's torque
    # array may be its own buffer); the references are kept by reference (immutable values)
    # and stacked once at the end. What the controller saw differs from the truth only
    # through hooks: recorded only with hooks.
    rec = plant.recording(n)
    measure = rec.measure
    btau = np.zeros((n, 6))
    delivered = np.ones(n, dtype=bool)
    refs: list[CartesianReference] = []  # since the last flush into the rows below
    keep_ref = refs.append
    ref_rows = (np.zeros((n, 3)), np.zeros((n, 3, 3)), np.zeros((n, 6)))
    flushed = 0
    sensed: list[Any] = []
    keep_sensed = sensed.append
    data = plant.data
    warn = data.warning[int(mujoco.mjtWarning.mjWARN_BADQACC)]
    warn0 = int(warn.number)
    tau_max = plant.torque_limits
    last = np.zeros(6)
    zero = np.zeros(6)
    errors = nonfinite = 0
    diverged_at = math.nan
    reference = task.reference
    # References in blocks, at the times the plant's clock will show: MuJoCo advances it by
    # `timestep` per physics step (t ← t + h, substeps times per cycle), checked every cycle.
    references = getattr(task, "references", None)
    h, nsub = float(plant.model.opt.timestep), plant.config.substeps
    block_t: list[float] = []
    block: list[CartesianReference] = []
    j = nb = 0
    compute = controller.compute
    plant_step = plant.stepper()
    k = 0
    for k in range(n):
        t = data.time
        if hooks is not None:
            hooks.plant(t, plant)
        state, wrench = measure(k, t)
        if j < nb and block_t[j] == t:
            ref = block[j]
            j += 1
        elif references is not None and j == nb:  # first block, or the last one used up
            block_t = _cycle_times(t, h, nsub, min(REFERENCE_BLOCK, n - k))
            block = references(block_t)
            if len(block) != len(block_t):
                raise TaskError(
                    f"task.references gave {len(block)} references for {len(block_t)} times"
                )
            ref, j, nb = block[0], 1, len(block)
        else:  # off the predicted clock (or no batch form): one by one from here on
            references, nb = None, 0
            ref = reference(t)
        ok = True
        if hooks is not None:
            state, wrench = hooks.measurement(t, state, wrench)
            ref = hooks.reference(t, ref)
            ok = hooks.delivered(t)
            keep_sensed(wrench.vector)
        keep_ref(ref)
        tau = last
        if ok:
            try:
                tau = compute(state, ref, wrench)
            except ControllersError:
                errors += 1
                ok = False
        if not ok:
            delivered[k] = False
        if hooks is not None:
            tau = hooks.command(t, tau)
        c = sum(tau.tolist())  # x − x is 0 for finite x, NaN otherwise (cheaper than τ·τ)
        if c - c != 0.0:
            nonfinite += 1
            tau = zero
        last = tau
        plant_step(tau)
        btau[k] = tau
        if k % _CHECK_EVERY == 0:
            if _diverged(data, warn, warn0):
                diverged_at = t
                break
            if len(refs) >= REFERENCE_BLOCK:
                # stacked a block at a time: the references die with their block instead of
                # living to the end of the run (fewer objects for the garbage collector to
                # promote: fewer full collections)
                flushed = _flush_references(refs, ref_rows, flushed)
    m = k + 1
    _flush_references(refs, ref_rows, flushed)
    if math.isnan(diverged_at) and _diverged(data, warn, warn0):
        diverged_at = float(data.time)
    q = rec.q[:m].copy()
    # The tool pose after each cycle's step: at the next cycle's joint positions (the plant's
    # own chain, batched; the joints are not moved between a step and the next cycle).
    q_after = np.concatenate((q[1:], data.qpos[None, :6]))
    tool_pos, tool_rot = plant.tool_poses(q_after)
    tau_out = btau[:m]
    np.clip(tau_out, -tau_max, tau_max, out=tau_out)
    wrench_true = rec.wrench[:m].copy()
    ref_pos, ref_rot, ref_wrench = (a[:m].copy() for a in ref_rows)
    return Trace(
        t=rec.t[:m].copy(),
        q=q,
        dq=rec.dq[:m].copy(),
        tau=tau_out,
        tool_pos=tool_pos,
        tool_rot=tool_rot,
        wrench_true=wrench_true,
        wrench_sensed=wrench_true.copy() if hooks is None else np.array(sensed).reshape(m, 6),
        ref_pos=ref_pos,
        ref_rot=ref_rot,
        ref_wrench=ref_wrench,
        delivered=delivered[:m].copy(),
        control_period=plant.control_period,
        controller_errors=errors,
        nonfinite_torques=nonfinite,
        diverged_at=diverged_at,
        scheme=scheme,
    )


def _flush_references(
    refs: list[CartesianReference], rows: tuple[FloatArray, FloatArray, FloatArray], start: int
) -> int:
    """Write the references' positions, rotations and wrenches into rows ``start…``; clear them.

    A field that is one and the same array in every reference (a task's constant orientation
    and force set-point) is broadcast instead of stacked.

    Returns:
        The next free row.
    """
    end = start + len(refs)
    for name, out in zip(("position", "rotation", "wrench"), rows, strict=True):
        if not refs:
            break
        values = list(map(attrgetter(name), refs))
        first = values[0]
        out[start:end] = first if all(map(is_, values, repeat(first))) else np.array(values)
    refs.clear()
    return end


def _cycle_times(t: float, h: float, substeps: int, count: int) -> list[float]:
    """The plant's clock at the next ``count`` cycle starts from ``t``: t, then + h per step.

    ``np.add.accumulate`` adds in sequence, as MuJoCo's clock does (t ← t + h per step): the
    same floats as a Python loop of ``t += h``, at a quarter of its cost.
    """
    steps = np.full(count * substeps, h)
    steps[0] = t
    times: list[float] = np.add.accumulate(steps)[::substeps].tolist()
    return times


def _diverged(data: Any, warn: Any, warn0: int) -> bool:
    dq = data.qvel[:6]
    peak = float(np.max(np.abs(dq)))
    return (not math.isfinite(peak)) or peak > DIVERGED_SPEED or int(warn.number) > warn0


__all__ = ["DIVERGED_SPEED", "REFERENCE_BLOCK", "Task", "Trace", "simulate"]
