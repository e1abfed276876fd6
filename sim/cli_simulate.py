"""``forceguard simulate``: run the paper's circle task with one scheme (or all six).

For each scheme it writes, under ``OUT/<scheme>/``: ``circle.png`` (the path on the Y–Z plane
with the contact force along it, Figs 8–10), ``force.png`` (force vs time, Figs 11–13),
``trace.npz`` and ``metrics.json``; it prints the metrics (``--json``: as one JSON document,
a list when ``--scheme all``). ``--fault SPEC`` (repeatable) injects faults from
:mod:`sim.faults`; ``--guard`` wraps the controller in :func:`monitors.guard` with
:func:`sim.monitor_set.monitor_set` (the monitors the safety functions of the records folder
define, for the arm; ``--hazards DIR``, else the folder rule), and the metrics then carry
``events``, ``safe_state`` and ``monitor_set`` (the folder and the limits' fingerprint).
``--robot NAME`` runs a built-in arm, its plant and task placed by :func:`sim.workspace.setup`.

Importing this module is cheap (the plugin registry imports it): MuJoCo, Pinocchio and
matplotlib are loaded by the handler.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

from safety.cli import UsageError, add_set_argument
from safety.folder import add_hazards_argument

#: Longest accepted ``--duration`` [s].
MAX_DURATION = 600.0


def scheme_names() -> tuple[str, ...]:
    """The valid ``--scheme`` values (the six schemes, then ``all``)."""
    from controllers.schemes.factory import SCHEMES

    return (*SCHEMES, "all")


def parse_schemes(value: str) -> tuple[str, ...]:
    """``all`` or one scheme name → the schemes to run."""
    from controllers.schemes.factory import SCHEMES

    if value == "all":
        return SCHEMES
    if value not in SCHEMES:
        raise UsageError(f"unknown scheme {value!r}; valid: {', '.join(scheme_names())}")
    return (value,)


def parse_duration(value: str | None) -> float | None:
    """A duration in (0, MAX_DURATION] seconds, or ``None`` for the task's nominal duration."""
    if value is None:
        return None
    try:
        d = float(value)
    except ValueError:
        d = math.nan
    if not (math.isfinite(d) and 0.0 < d <= MAX_DURATION):
        raise UsageError(
            f"invalid duration {value!r}; valid: a number of seconds in (0, {MAX_DURATION:g}]"
        )
    return d


def parse_settings(items: list[str] | None) -> dict[str, float | bool]:
    """``KEY=VALUE`` pairs (numbers, ``true``/``false``) → controller overrides."""
    out: dict[str, float | bool] = {}
    for item in items or ():
        key, sep, raw = item.partition("=")
        if not sep or not key:
            raise UsageError(f"invalid --set {item!r}; valid: KEY=VALUE, e.g. ki=0.002")
        low = raw.strip().lower()
        if low in ("true", "false"):
            out[key.strip()] = low == "true"
            continue
        try:
            out[key.strip()] = float(raw)
        except ValueError:
            raise UsageError(f"invalid --set {item!r}; valid: a number or true/false") from None
    return out


def parse_robot(name: str) -> str:
    """A built-in arm's name, checked; an unknown one is a one-line UsageError listing them."""
    from controllers.robot import robot_names

    if name not in robot_names():
        raise UsageError(f"unknown robot {name!r}; valid: {', '.join(robot_names())}")
    return name


def add_robot_argument(p: argparse.ArgumentParser) -> None:
    """``--robot NAME``: the arm of the experiment (default the paper's Puma 560)."""
    from sim.workspace import DEFAULT_ROBOT

    p.add_argument(
        "--robot",
        default=DEFAULT_ROBOT,
        metavar="NAME",
        help=f"built-in arm (see `forceguard robots`; default {DEFAULT_ROBOT})",
    )


def check_settings(
    schemes: tuple[str, ...], settings: dict[str, float | bool], robot: Any = None
) -> None:
    """Build each scheme once with the overrides; a bad one becomes a one-line UsageError."""
    if not settings:
        return
    from controllers import ConfigError, Puma560, make_scheme

    robot = Puma560() if robot is None else robot
    for scheme in schemes:
        try:
            make_scheme(scheme, robot, **settings)
        except ConfigError as exc:
            raise UsageError(f"{scheme}: {exc}") from None


def run_scheme(
    scheme: str,
    out_dir: Path | None,
    *,
    settings: dict[str, float | bool] | None = None,
    duration: float | None = None,
    faults: tuple[str, ...] = (),
    use_guard: bool = False,
    seed: int = 0,
    figures: bool = True,
    robot: Any = "puma560",
    hazards: Any = None,
) -> dict[str, Any]:
    """Run one nominal circle task; write figures, trace and metrics under ``out_dir/scheme``.

    Args:
        scheme: One of :data:`controllers.SCHEMES`.
        out_dir: Output root (``None``: write nothing).
        settings: Controller configuration overrides (see :func:`controllers.make_scheme`).
        duration: Simulated time [s]; the task's nominal duration by default.
        faults: Fault specs for :func:`sim.faults.parse_fault_spec`.
        use_guard: Wrap the controller in the monitors of the records (``hazards``).
        seed: Seed of the fault set.
        figures: Whether to write the PNG figures.
        robot: A built-in arm's name or a :class:`controllers.Robot`; the plant, the task's
            site and the controller's model are this arm.
        hazards: The records folder whose safety functions define the monitors, or a
            :class:`sim.monitor_set.MonitorSet` (default: forceguard's own records).

    Returns:
        The metrics dictionary (plus ``events``/``safe_state`` with the guard, ``files``).
    """
    from controllers.schemes.factory import make_scheme
    from sim.loop import simulate
    from sim.metrics import compute_metrics
    from sim.workspace import scheme_settings, setup

    plant, task = setup(scheme, robot)
    model: Any = plant.robot  # any Robot; the schemes' own protocol is narrower in its typing
    controller: Any = make_scheme(scheme, model, **{**scheme_settings(task), **(settings or {})})
    hooks: Any = None
    if faults:
        from sim.faults import FaultSet, parse_fault_spec

        hooks = FaultSet([parse_fault_spec(f) for f in faults], seed=seed)
    guarded: Any = None
    if use_guard:
        from monitors import guard
        from sim.monitor_set import MonitorSet, monitor_set

        mset = hazards if isinstance(hazards, MonitorSet) else monitor_set(plant.robot, hazards)
        guarded = guard(
            controller,
            mset,
            kinematics=plant.robot,
            control_period=plant.control_period,
            **mset.guard_options,
        )
        controller = guarded
    trace = simulate(
        plant, controller, task, duration or task.nominal_duration, hooks, scheme=scheme
    )
    stopped = guarded is not None and guarded.safe_state.name.startswith("STOP")
    metrics = compute_metrics(trace, task, stopped=stopped)
    if faults:
        metrics["faults"] = list(faults)
    if settings:
        metrics["settings"] = dict(settings)
    if plant.robot.name != "puma560":
        metrics["robot"] = plant.robot.name
    if guarded is not None:
        metrics["events"] = [e.to_dict() for e in guarded.events]
        metrics["safe_state"] = guarded.safe_state.name
        metrics["monitor_set"] = {"records": mset.source, "fingerprint": mset.fingerprint}
    if out_dir is not None:
        folder = out_dir / scheme
        folder.mkdir(parents=True, exist_ok=True)
        files = {"trace": str(trace.save(folder / "trace.npz"))}
        if figures:
            from sim.plots import circle_figure, force_figure

            files["circle"] = str(circle_figure(trace, task, folder / "circle.png"))
            files["force"] = str(
                force_figure(trace, task, folder / "force.png", metrics["steady_from_s"])
            )
        metrics_path = folder / "metrics.json"
        files["metrics"] = str(metrics_path)
        metrics["files"] = files
        metrics_path.write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
    return metrics


def _summary(m: dict[str, Any]) -> str:
    def num(key: str, fmt: str) -> str:
        v = m.get(key)
        return "n/a" if v is None else format(v, fmt)

    line = (
        f"{m['scheme']:<22} rms radial {num('rms_radial_error_m', '.2e')} m  "
        f"rms force err {num('rms_force_error_n', '.3f')} N  peak {num('peak_force_n', '.1f')} N  "
        f"contact at {num('time_to_contact_s', '.3f')} s  "
        f"contact {num('contact_fraction', '.3f')}  "
        f"diverged {m['diverged']}"
    )
    if "safe_state" in m:
        line += f"  safe_state {m['safe_state']} ({len(m['events'])} events)"
    return line


def check_faults(specs: list[str] | None, schemes: tuple[str, ...], duration: float | None) -> None:
    """Parse every ``--fault``; refuse one whose window starts after the run has ended.

    Raises:
        UsageError: On a malformed spec, or a fault that would never act.
    """
    if not specs:
        return
    from sim.faults import FaultSpecError, parse_fault_spec
    from sim.task import make_task

    end = min(duration or make_task(s).nominal_duration for s in schemes)
    for spec in specs:
        try:
            fault = parse_fault_spec(spec)
        except FaultSpecError as exc:
            raise UsageError(str(exc).splitlines()[0]) from exc
        if fault.t0 >= end:
            raise UsageError(
                f"--fault {spec!r}: starts at {fault.t0:g} s, when the {end:g} s run has ended; "
                f"valid: a window starting before {end:g} s (or a longer --duration)"
            )


def handle(args: argparse.Namespace) -> int:
    """Run the sub-command; returns the exit code (2 on a usage error)."""
    schemes = parse_schemes(args.scheme)
    duration = parse_duration(args.duration)
    settings = parse_settings(args.set)
    from sim.workspace import arm

    robot = arm(parse_robot(args.robot))
    check_settings(schemes, settings, robot)
    check_faults(args.fault, schemes, duration)
    from sim.monitor_set import cli_monitor_set

    hazards = cli_monitor_set(robot, args.hazards) if args.guard else None
    out = Path(args.out)
    results = []
    for scheme in schemes:
        m = run_scheme(
            scheme,
            out,
            settings=settings,
            duration=duration,
            faults=tuple(args.fault or ()),
            use_guard=args.guard,
            seed=args.seed,
            robot=robot,
            hazards=hazards,
        )
        results.append(m)
        if not args.json:
            print(_summary(m))
    if args.json:
        doc: Any = results if args.scheme == "all" else results[0]
        print(json.dumps(doc, indent=2, sort_keys=True))
    else:
        print(f"figures, traces and metrics under {out}/")
    return 0


def register(subparsers: Any) -> None:
    """Add ``simulate`` to the ``forceguard`` command line."""
    p = subparsers.add_parser(
        "simulate",
        help="run the circle task with one of the six schemes; figures, trace, metrics",
        description=(
            "Run the paper's circle task with one scheme (or all six); write OUT/<scheme>/"
            "{circle.png, force.png, trace.npz, metrics.json} and print the metrics."
        ),
    )
    p.add_argument(
        "--scheme",
        required=True,
        metavar="S",
        help="{customary,modified}-{impedance,admittance,hybrid} or all",
    )
    p.add_argument(
        "--duration", metavar="T", help="simulated time [s] (default: the task's, 5.5 s)"
    )
    p.add_argument("--out", default="out", metavar="DIR", help="output folder (default: out)")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.add_argument(
        "--fault",
        action="append",
        metavar="SPEC",
        help="KIND:PARAMS@T0-T1 (repeatable; see `forceguard faults`)",
    )
    p.add_argument(
        "--guard",
        action="store_true",
        help="wrap the controller in the safety monitors the records' safety functions define",
    )
    add_hazards_argument(p)
    p.add_argument("--seed", type=int, default=0, help="seed of the fault set (default 0)")
    add_robot_argument(p)
    add_set_argument(
        p, "scheme configuration override, e.g. ki=0.002 or pd_omega_n=40 (repeatable)"
    )
    p.set_defaults(func=handle)


__all__ = [
    "MAX_DURATION",
    "UsageError",
    "add_robot_argument",
    "check_faults",
    "handle",
    "parse_duration",
    "parse_robot",
    "parse_schemes",
    "register",
    "run_scheme",
]
