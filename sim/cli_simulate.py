"""``forceguard simulate``: the paper's circle task, or a task file, with one scheme (or all six).

With ``--out OUT`` it writes, for each scheme, under ``OUT/<scheme>/``: ``circle.png`` (the
path on the Y–Z plane with the contact force along it, Figs 8–10), ``force.png`` (force vs time,
Figs 11–13), ``trace.npz`` and ``metrics.json``; without ``--out`` it writes no file. It prints
the metrics (``--json``: as one JSON document, a list when ``--scheme all``). ``--fault SPEC``
(repeatable) injects faults from :mod:`sim.faults`; ``--guard`` wraps the controller in
:func:`monitors.guard` with :func:`sim.monitor_set.monitor_set` (the monitors the safety
functions of the records folder define, for the arm; ``--hazards DIR``, else the folder rule),
and the metrics then carry ``events``, ``safe_state`` and ``monitor_set`` (the folder and the
limits' fingerprint).
``--robot NAME`` runs a built-in arm, its plant and task placed by :func:`sim.workspace.setup`.
``--task NAME|FILE`` runs a built-in task or a task file instead (:mod:`sim.tasks`: its surface
in the plant, its metrics in the surface's terms, ``path.png``), refused before the run when the
arm cannot follow it; ``--friction MU`` replaces its surface's Coulomb friction.

Importing this module is cheap (the plugin registry imports it): MuJoCo, Pinocchio and
matplotlib are loaded by the handler.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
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


def add_task_argument(p: argparse.ArgumentParser) -> None:
    """``--task NAME|FILE``: a built-in task (``forceguard tasks``) or a task file."""
    p.add_argument(
        "--task",
        metavar="NAME|FILE",
        help="built-in task (see `forceguard tasks`) or a task file (default: the paper's circle)",
    )


def load_task_argument(value: str | None) -> Any:
    """The task file of ``--task`` (None: the paper's circle); a bad file is a UsageError."""
    if value is None:
        return None
    from sim.tasks import TaskFileError, load_task

    try:
        return load_task(value)
    except TaskFileError as exc:
        raise UsageError(str(exc)) from None


def task_duration(task: Any, scheme: str, robot: Any) -> float | None:
    """The nominal duration [s] of a task file's run (None: the paper's circle, or no task)."""
    if task is None:
        return None
    from controllers.schemes.factory import parse_scheme
    from sim.errors import SimError
    from sim.tasks import build_task
    from sim.workspace import site_for

    try:
        built = build_task(task, parse_scheme(scheme)[1], robot, site_for(robot), check=False)
    except SimError as exc:
        raise UsageError(str(exc)) from None
    return built.nominal_duration


def parse_friction(value: str | None, task: Any) -> float | None:
    """``--friction MU``: a number ≥ 0, only with ``--task``."""
    if value is None:
        return None
    if task is None:
        raise UsageError("--friction needs --task (the paper's wall is frictionless)")
    try:
        mu = float(value)
    except ValueError:
        mu = math.nan
    if not (math.isfinite(mu) and mu >= 0.0):
        raise UsageError(f"invalid --friction {value!r}; valid: a number ≥ 0")
    return mu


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
    video: Path | None = None,
    still: bool = False,
    presence: bool = False,
    task: Any = None,
    friction: float | None = None,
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
        video: Write the run's video here (``.mp4`` or ``.gif``, :mod:`sim.video`).
        still: Write ``still.png`` (the last frame rendered) under ``out_dir/scheme``.
        presence: The cell's presence input is on for the whole run (a person may be in the
            working area): with the guard, the TCP speed is limited to the ISO 10218-1
            reduced speed, 250 mm/s (SF-REDUCED-SPEED).
        task: A task file (:func:`sim.tasks.load_task`); the paper's circle when None.
        friction: Coulomb μ of the task's surface, replacing the file's (with ``task``).
        hazards: The records folder whose safety functions define the monitors (default:
            forceguard's own records).

    Returns:
        The metrics dictionary (plus ``events``/``safe_state`` with the guard, ``files``).
    """
    from controllers.schemes.factory import make_scheme
    from sim.loop import simulate
    from sim.metrics import compute_metrics
    from sim.workspace import scheme_settings, setup

    if task is not None:
        from sim.tasks.build import setup_surface_task, surface_scheme_settings
        from sim.workspace import arm

        loaded = task
        plant, task = setup_surface_task(
            loaded, scheme, arm(robot) if isinstance(robot, str) else robot, friction=friction
        )
        fixed: dict[str, Any] = surface_scheme_settings(task)
    else:
        plant, task = setup(scheme, robot)
        fixed = scheme_settings(task)
    model: Any = plant.robot  # any Robot; the schemes' own protocol is narrower in its typing
    controller: Any = make_scheme(scheme, model, **{**fixed, **(settings or {})})
    hooks: Any = None
    if faults:
        from sim.faults import FaultSet, parse_fault_spec

        hooks = FaultSet([parse_fault_spec(f) for f in faults], seed=seed)
    guarded: Any = None
    plant.inputs.presence = presence
    if use_guard:
        from monitors import guard
        from sim.monitor_set import MonitorSet, monitor_set

        mset = (
            hazards
            if isinstance(hazards, MonitorSet)
            else monitor_set(plant.robot, hazards, inputs=plant.inputs)
        )
        guarded = guard(
            controller,
            mset,
            kinematics=plant.robot,
            control_period=plant.control_period,
            actuators=plant,
            **mset.guard_options,
        )
        controller = guarded
    states: Any = None
    if guarded is not None and (video is not None or still):
        from sim.video import GuardStates

        states = controller = GuardStates(guarded)
    trace = simulate(
        plant, controller, task, duration or task.nominal_duration, hooks, scheme=scheme
    )
    stopped = guarded is not None and guarded.safe_state.name.startswith("STOP")
    surface_task = not hasattr(task, "center")
    if surface_task:
        from sim.tasks.metrics import surface_metrics

        metrics = surface_metrics(trace, task, stopped=stopped)
    else:
        metrics = compute_metrics(trace, task, stopped=stopped)
    if faults:
        metrics["faults"] = list(faults)
    if settings:
        metrics["settings"] = dict(settings)
    if presence:
        metrics["presence"] = True
    if plant.robot.name != "puma560":
        metrics["robot"] = plant.robot.name
    if guarded is not None:
        metrics["events"] = [e.to_dict() for e in guarded.events]
        metrics["safe_state"] = guarded.safe_state.name
        metrics["monitor_set"] = {"records": mset.source, "fingerprint": mset.fingerprint}
    folder = None if out_dir is None else out_dir / scheme
    still_path = folder / "still.png" if still and folder is not None else None
    files = _render(scheme, plant, trace, states, video, still_path)
    if folder is not None:
        folder.mkdir(parents=True, exist_ok=True)
        files["trace"] = str(trace.save(folder / "trace.npz"))
        if figures and surface_task:
            from sim.tasks.metrics import surface_figure

            files["path"] = str(surface_figure(trace, task, folder / "path.png"))
        elif figures:
            from sim.plots import circle_figure, force_figure

            files["circle"] = str(circle_figure(trace, task, folder / "circle.png"))
            files["force"] = str(
                force_figure(trace, task, folder / "force.png", metrics["steady_from_s"])
            )
        metrics_path = folder / "metrics.json"
        files["metrics"] = str(metrics_path)
        metrics["files"] = files
        metrics_path.write_text(json.dumps(metrics, indent=2, sort_keys=True) + "\n")
    elif files:
        metrics["files"] = files
    return metrics


def _render(
    scheme: str, plant: Any, trace: Any, states: Any, video: Path | None, still: Path | None
) -> dict[str, str]:
    """The run's video and still (:mod:`sim.video`), when asked; a note when they are skipped."""
    if video is None and still is None:
        return {}
    from sim.video import render_outputs

    if still is not None:
        still.parent.mkdir(parents=True, exist_ok=True)
    files, skipped = render_outputs(plant, trace, states, video=video, still=still)
    if skipped is not None:
        print(f"note: {scheme}: video and still skipped: {skipped}", file=sys.stderr)
    return files


def _summary(m: dict[str, Any]) -> str:
    def num(key: str, fmt: str) -> str:
        v = m.get(key)
        return "n/a" if v is None else format(v, fmt)

    if "task" in m:
        line = (
            f"{m['scheme']:<22} {m['task']}: rms path {num('rms_path_error_m', '.2e')} m  "
            f"rms force err {num('rms_force_error_n', '.3f')} N  "
            f"rms tangential {num('rms_tangential_force_n', '.3f')} N  "
            f"friction {num('mean_friction_force_n', '.3f')} N  peak {num('peak_force_n', '.1f')} N"
            f"  diverged {m['diverged']}  converged {m['converged']}"
        )
    else:
        line = (
            f"{m['scheme']:<22} rms radial {num('rms_radial_error_m', '.2e')} m  "
            f"rms force err {num('rms_force_error_n', '.3f')} N  "
            f"peak {num('peak_force_n', '.1f')} N  "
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


def check_video(value: str | None, schemes: tuple[str, ...]) -> Path | None:
    """``--video FILE``, checked before the run (one scheme, a known suffix).

    An ``.mp4`` without its encoder is a note, not an error: the run goes on without a video.

    Raises:
        UsageError: With several schemes, or on a suffix other than ``.mp4`` or ``.gif``.
    """
    if value is None:
        return None
    if len(schemes) != 1:
        raise UsageError(f"--video {value}: one video per run; valid: with one --scheme")
    from sim.errors import ConfigError
    from sim.video import VideoUnavailableError, check_video_path

    try:
        return check_video_path(value)
    except ConfigError as exc:
        raise UsageError(f"--video {value}: {exc.reason}") from None
    except VideoUnavailableError as exc:
        print(f"note: video skipped: {exc.missing}", file=sys.stderr)
        return None


def handle(args: argparse.Namespace) -> int:
    """Run the sub-command; returns the exit code (2 on a usage error)."""
    schemes = parse_schemes(args.scheme)
    duration = parse_duration(args.duration)
    settings = parse_settings(args.set)
    from sim.errors import SimError
    from sim.workspace import arm

    robot = arm(parse_robot(args.robot))
    check_settings(schemes, settings, robot)
    task = load_task_argument(args.task)
    friction = parse_friction(args.friction, task)
    check_faults(args.fault, schemes, duration or task_duration(task, schemes[0], robot))
    from sim.monitor_set import cli_monitor_set

    hazards = cli_monitor_set(robot, args.hazards).source if args.guard else None
    out = None if args.out is None else Path(args.out)
    video = check_video(args.video, schemes)
    if args.still and out is None:
        raise UsageError("--still writes OUT/<scheme>/still.png; valid: with --out OUT")
    results = []
    for scheme in schemes:
        try:
            m = run_scheme(
                scheme,
                out,
                settings=settings,
                duration=duration,
                faults=tuple(args.fault or ()),
                use_guard=args.guard,
                seed=args.seed,
                robot=robot,
                video=video,
                still=args.still,
                presence=args.presence,
                task=task,
                friction=friction,
                hazards=hazards,
            )
        except SimError as exc:  # a task the arm cannot do, a bad waypoint file: before the run
            if task is None:
                raise
            raise UsageError(str(exc)) from None
        results.append(m)
        if not args.json:
            print(_summary(m))
    if args.json:
        doc: Any = results if args.scheme == "all" else results[0]
        print(json.dumps(doc, indent=2, sort_keys=True))
    elif out is not None:
        print(f"figures, traces and metrics under {out}/")
    return 0


def register(subparsers: Any) -> None:
    """Add ``simulate`` to the ``forceguard`` command line."""
    p = subparsers.add_parser(
        "simulate",
        help="run the circle task or a task file with one of the six schemes; figures, metrics",
        description=(
            "Run the paper's circle task, or a task file (--task), with one scheme (or all six) "
            "and print the metrics; with --out OUT, also write OUT/<scheme>/{circle.png, "
            "force.png (path.png for a task file), trace.npz, metrics.json}."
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
    p.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help="write figures, trace and metrics under DIR/<scheme>/ (default: write no file)",
    )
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
    p.add_argument(
        "--video",
        metavar="FILE",
        help="render the run headless into FILE (.mp4 or .gif): path, contact force, guard state",
    )
    p.add_argument(
        "--still",
        action="store_true",
        help="with --out: also render OUT/<scheme>/still.png (the run's last frame)",
    )
    p.add_argument(
        "--presence",
        action="store_true",
        help="the cell's presence input is on (a person may be in the working area): with "
        "--guard the TCP speed is limited to 250 mm/s (ISO 10218-1 reduced speed)",
    )
    add_task_argument(p)
    p.add_argument(
        "--friction",
        metavar="MU",
        help="Coulomb friction μ of the task's surface, replacing the file's (with --task)",
    )
    add_robot_argument(p)
    add_set_argument(
        p, "scheme configuration override, e.g. ki=0.002 or pd_omega_n=40 (repeatable)"
    )
    p.set_defaults(func=handle)


__all__ = [
    "MAX_DURATION",
    "UsageError",
    "add_robot_argument",
    "add_task_argument",
    "check_faults",
    "check_video",
    "handle",
    "load_task_argument",
    "parse_duration",
    "parse_friction",
    "parse_robot",
    "parse_schemes",
    "register",
    "run_scheme",
    "task_duration",
]
