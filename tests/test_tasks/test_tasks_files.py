"""Task files: the built-ins load; each bad input is refused naming file, field and value."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from controllers import Puma560
from sim.errors import ConfigError
from sim.tasks import TaskFileError, build_task, load_task, task_names
from sim.workspace import PUMA_SITE

BUILTIN = ("cylinder-line", "paper-circle", "polish-raster")


def _write(tmp_path: Path, **changes: object) -> Path:
    """A copy of the built-in polish-raster with top-level fields replaced."""
    raw = yaml.safe_load(load_task("polish-raster").path.read_text())
    for key, value in changes.items():
        section, _, field = key.partition("__")
        if field:
            raw[section][field] = value
        else:
            raw[section] = value
    path = tmp_path / "task.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def test_builtin_names_and_every_family_variant_validate() -> None:
    assert task_names() == BUILTIN
    for name in BUILTIN:
        loaded = load_task(name)
        assert loaded.name == name
        for family in ("impedance", "admittance", "hybrid"):
            assert loaded.for_family(family).name == name


def test_paper_circle_is_sized_per_family() -> None:
    loaded = load_task("paper-circle")
    assert loaded.for_family("hybrid").path.diameter == 0.3  # type: ignore[union-attr]
    assert loaded.for_family("admittance").path.diameter == 0.2  # type: ignore[union-attr]
    impedance = loaded.for_family("impedance")
    assert impedance.force.force == 0.0  # type: ignore[union-attr]
    assert impedance.depth == 0.005


def test_unknown_field_names_file_field_and_value(tmp_path: Path) -> None:
    path = _write(tmp_path, surface__colour="red")
    with pytest.raises(TaskFileError) as exc:
        load_task(path)
    assert exc.value.file == str(path)
    assert exc.value.field == "surface.colour"
    assert exc.value.value == "red"
    assert str(path) in str(exc.value) and "surface.colour" in str(exc.value)


def test_non_unit_normal_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path, surface__normal=[-1.0, 0.0, 0.5])
    with pytest.raises(TaskFileError) as exc:
        load_task(path)
    assert exc.value.field == "surface.normal"
    assert list(exc.value.value) == [-1.0, 0.0, 0.5]  # type: ignore[call-overload]
    assert "unit vector" in str(exc.value)


def test_negative_stiffness_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path, surface__stiffness=-5.0)
    with pytest.raises(TaskFileError) as exc:
        load_task(path)
    assert (exc.value.field, exc.value.value) == ("surface.stiffness", -5.0)


def test_path_leaving_the_surface_is_refused(tmp_path: Path) -> None:
    # the raster's passes span |u| ≤ 0.075 and its turns reach |u| = 0.09; the plane |u| ≤ 0.08
    path = _write(tmp_path, surface__size=[0.08, 0.2])
    loaded = load_task(path)
    with pytest.raises(TaskFileError) as exc:
        build_task(loaded, "hybrid", Puma560(), PUMA_SITE)
    assert exc.value.file == str(path) and exc.value.field == "path"
    value: Any = exc.value.value
    u, v = value
    assert 0.08 < abs(u) <= 0.09 and abs(v) <= 0.2
    assert "leaves the surface" in str(exc.value)


def _waypoint_task(tmp_path: Path, rows: str) -> Path:
    (tmp_path / "points.csv").write_text(rows)
    return _write(tmp_path, path={"kind": "waypoints", "file": "points.csv"}, retract=None)


def test_csv_with_non_increasing_times_names_the_row(tmp_path: Path) -> None:
    path = _waypoint_task(tmp_path, "time,x,y,z\n0,0,0,0\n1.0,0,0.01,0\n1.0,0,0.02,0\n")
    with pytest.raises(TaskFileError) as exc:
        build_task(load_task(path), "hybrid", Puma560(), PUMA_SITE)
    assert exc.value.file == str(tmp_path / "points.csv")
    assert (exc.value.field, exc.value.value) == ("row 4.time", 1.0)


def test_waypoint_off_the_surface_names_the_row(tmp_path: Path) -> None:
    # the tilted plane through the site point: (0.05, 0, 0) lies 43 mm off it
    path = _waypoint_task(tmp_path, "0,0,0,0\n1.0,0.05,0.0,0\n")
    with pytest.raises(TaskFileError) as exc:
        build_task(load_task(path), "hybrid", Puma560(), PUMA_SITE)
    assert exc.value.field == "row 2.position" and "off the surface" in str(exc.value)


def test_waypoints_on_the_surface_are_followed_in_time(tmp_path: Path) -> None:
    n = np.array((-0.8660254037844386, 0.0, 0.5))
    e_v = np.array((0.0, 0.0, 1.0)) - 0.5 * n  # base Z made normal to the plane
    e_v /= np.linalg.norm(e_v)
    rows = "".join(
        f"{t},{float(p[0])!r},{float(p[1])!r},{float(p[2])!r}\n"
        for t, p in ((0.0, 0 * e_v), (2.0, 0.05 * e_v))
    )
    task = build_task(load_task(_waypoint_task(tmp_path, rows)), "hybrid", Puma560(), PUMA_SITE)
    start, end = task.reference(task.path_start), task.reference(task.path_start + 2.0)
    moved = end.position - start.position
    np.testing.assert_allclose(moved, 0.05 * e_v, atol=1e-12)  # [m]: exact arithmetic path


def test_path_outside_the_workspace_is_refused_before_the_run(tmp_path: Path) -> None:
    # a 1.6 m line on a large plane: the Puma's reach ends well before its end
    path = _write(
        tmp_path,
        surface__size=[1.0, 1.0],
        path={"kind": "line", "start": [0.0, 0.0], "end": [0.0, 0.8]},
    )
    with pytest.raises(ConfigError) as exc:
        build_task(load_task(path), "hybrid", Puma560(), PUMA_SITE)
    message = str(exc.value)
    assert "leaves puma560's workspace at t = " in message and "position [" in message
    assert "refused before the run" in message


def test_simulate_with_a_bad_task_file_is_a_one_line_error(tmp_path: Path) -> None:
    path = _write(tmp_path, surface__stiffness=-5.0)
    exe = Path(sys.executable).with_name("forceguard")
    done = subprocess.run(
        [str(exe), "simulate", "--task", str(path), "--scheme", "modified-hybrid"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert "surface.stiffness" in done.stderr and str(path) in done.stderr
