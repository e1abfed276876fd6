"""Write ``docs/performance.md`` (and ``docs/performance.json``) from one benchmark run.

:func:`render` turns the run's JSON — the machine it ran on and every benchmark's own JSON
output — into Markdown tables. The page's structure depends only on the keys, so two runs'
pages differ only in the figures. ``benchmarks/run_all.py`` (``make bench``) calls
:func:`write` with the run it just made; nothing on the page is typed by hand.
"""

from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import re
from collections.abc import Mapping
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "performance.md"
DATA = ROOT / "docs" / "performance.json"

#: The packages whose versions the page states (forceguard, its engines and its peers).
PACKAGES = (
    "forceguard",
    "numpy",
    "pin",
    "mujoco",
    "numba",
    "dd",
    "pyganak",
    "roboticstoolbox-python",
    "faultree",
)

#: What each benchmark measures, printed above its tables.
ABOUT = {
    "bench_robot": "The robot model's calls (forward kinematics, Jacobian, closed-form IK, "
    "dynamics), each timed in short interleaved blocks, median of the repeats [µs], and the "
    "ratio against the Robotics Toolbox's equivalent call in the same run.",
    "bench_schemes": "Each scheme's `compute`, replaying the inputs of a nominal run (the "
    "compiled step, the scheme's one implementation; median per replay and median per call "
    "[µs]), the closed loop's real-time factor (simulated s / wall s, and per CPU s) on the "
    "nominal circle task, and the per-call costs of the model, plant and task for attribution.",
    "bench_guard": "A guarded step against the bare controller on recorded nominal inputs "
    "(median [µs] per step): the guard with its own model (the default, independent channel) "
    "and with `share_model=True` (`shared_model_*`, the controller's model terms) beside it; "
    "the split of the guard's step and each monitor's own fast test (`quick`).",
    "bench_cli": "`forceguard simulate --json` as a whole process (separate processes, "
    "interleaved): the real-time factor of the simulated seconds past a 1 s run's start-up, "
    "with and without `--out` (figures and trace written), beside the closed loop alone timed "
    "in its own process; `cli_over_loop` is their ratio in the same run (1: the command adds "
    "nothing per simulated second).",
    "bench_tasks": "A task's reference per control cycle (median per reference of a block of "
    "the loop's size [µs]) for every built-in task, beside the paper's circle task object, and "
    "the closed loop's real-time factor (modified hybrid, Puma 560) on each built-in task.",
    "bench_fta": "Fault-tree analysis of the Open-PSA benchmark trees (exact probability, "
    "minimal cut sets, importance) [s], against the `faultree` package in the same run.",
}


def without_paths(text: str) -> str:
    """``text`` with every absolute path cut to its last part (the page names no machine's
    folders)."""
    return re.sub(r"(?:/[^\s/]+)+/?", lambda m: Path(m.group()).name, text)


def machine() -> dict[str, Any]:
    """The machine and moment of a run: platform, CPU, cores, load average, UTC date."""
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    versions: dict[str, str] = {}
    for name in PACKAGES:
        try:
            versions[name] = version(name)
        except PackageNotFoundError:
            versions[name] = "not installed"
    return {
        "platform": platform.platform(),
        "python": platform.python_version(),
        "cpu": cpu,
        "cores": os.cpu_count(),
        "load_average": [round(x, 2) for x in os.getloadavg()],
        "date": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "versions": versions,
    }


def _fmt(v: Any) -> str:
    if isinstance(v, bool) or v is None:
        return str(v).lower() if isinstance(v, bool) else "—"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return f"{v:.3g}"
    if isinstance(v, list) and all(isinstance(x, int | float) for x in v):
        return ", ".join(_fmt(x) for x in v)
    return str(v).replace("|", "\\|")


def _is_scalar(v: Any) -> bool:
    return not isinstance(v, Mapping) and not (
        isinstance(v, list) and not all(isinstance(x, int | float) for x in v)
    )


def _matrix(rows: Mapping[str, Mapping[str, Any]], corner: str = "") -> list[str]:
    """A table with one row per key of the inner mappings and one column per outer key."""
    keys: list[str] = []
    for inner in rows.values():
        keys += [k for k in inner if k not in keys]
    columns = list(rows)
    lines = ["| " + " | ".join([corner, *columns]) + " |", "|---" * (len(columns) + 1) + "|"]
    for k in keys:
        lines.append("| " + " | ".join([k, *(_fmt(rows[c].get(k)) for c in columns)]) + " |")
    return [*lines, ""]


def _tables(obj: Mapping[str, Any], title: str, level: int) -> list[str]:
    lines: list[str] = []
    scalars = {k: v for k, v in obj.items() if _is_scalar(v)}
    nested = {k: v for k, v in obj.items() if isinstance(v, Mapping) and v}
    items = {
        k: v
        for k, v in obj.items()
        if isinstance(v, list) and v and all(isinstance(x, Mapping) for x in v)
    }
    if scalars:
        lines += ["| quantity | value |", "|---|---|"]
        lines += [f"| {k} | {_fmt(v)} |" for k, v in scalars.items()]
        lines.append("")
    flat = {k: v for k, v in nested.items() if all(_is_scalar(x) for x in v.values())}
    groups: dict[tuple[str, ...], dict[str, Mapping[str, Any]]] = {}
    for k, v in flat.items():
        groups.setdefault(tuple(v), {})[k] = v
    for group in groups.values():
        if len(group) > 1:  # the same quantities for several cases: one table, a column each
            lines += _matrix(group)
        else:
            ((k, v),) = group.items()
            lines += [f"{'#' * level} {title} › {k}", "", "| quantity | value |", "|---|---|"]
            lines += [f"| {n} | {_fmt(x)} |" for n, x in v.items()]
            lines.append("")
    for k, v in nested.items():
        if k not in flat:
            lines += [f"{'#' * level} {title} › {k}", ""]
            lines += _tables(v, f"{title} › {k}", min(level + 1, 6))
    for k, entries in items.items():
        labels = [
            next((str(x) for x in e.values() if isinstance(x, str)), str(i))
            for i, e in enumerate(entries)
        ]
        table = {
            label: {n: x for n, x in e.items() if _is_scalar(x) and not isinstance(x, str)}
            for label, e in zip(labels, entries, strict=True)
        }
        lines += [f"{'#' * level} {title} › {k}", ""]
        lines += _matrix(table)
        for label, e in zip(labels, entries, strict=True):
            sub = {n: x for n, x in e.items() if isinstance(x, Mapping) and x}
            if sub:
                lines += _tables(sub, f"{title} › {label}", min(level + 1, 6))
    return lines


def render(run: Mapping[str, Any]) -> str:
    """The Markdown of the performance page for one run (see :func:`write`)."""
    m = run["machine"]
    lines = [
        "# Performance",
        "",
        "Written by `make bench` (`python benchmarks/run_all.py`) from the run it just made; "
        "the same figures are in `performance.json` beside this page. Speed figures depend on "
        "the machine and its load: compare the ratios measured side by side in one run.",
        "",
        "Reproduce: `make bench` (installs the optional `bench` extra: roboticstoolbox-python and "
        "faultree, the peers measured side by side), or one benchmark alone, e.g. "
        "`.venv/bin/python benchmarks/bench_schemes.py --json`.",
        "",
        "## Machine",
        "",
        "| | |",
        "|---|---|",
        f"| date | {m['date']} |",
        f"| platform | {_fmt(m['platform'])} |",
        f"| CPU | {_fmt(m['cpu'])} × {m['cores']} |",
        f"| Python | {m['python']} |",
        f"| load average (1, 5, 15 min) at the start | {_fmt(m['load_average'])} |",
        "",
        "| package | version |",
        "|---|---|",
        *(f"| {k} | {v} |" for k, v in m["versions"].items()),
        "",
    ]
    for name, result in run["benchmarks"].items():
        lines += [f"## {name}", "", ABOUT.get(name, ""), ""]
        if isinstance(result, Mapping) and "skipped" in result:
            lines += [f"Not run: {without_paths(result['skipped'])}", ""]
        elif isinstance(result, Mapping):
            lines += _tables(result, name, 3)
    return "\n".join(lines).rstrip() + "\n"


def write(run: Mapping[str, Any], page: Path = PAGE, data: Path = DATA) -> Path:
    """Write the page and its JSON; returns the page's path.

    The page is rendered from the JSON as written (keys sorted), so it can be regenerated from
    ``performance.json`` alone.
    """
    text = json.dumps(run, indent=2, sort_keys=True) + "\n"
    data.write_text(text, encoding="utf-8")
    page.write_text(render(json.loads(text)), encoding="utf-8")
    return page


__all__ = ["machine", "render", "without_paths", "write"]
