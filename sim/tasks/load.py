"""Reading task files: the built-in names, a name or a path → a validated :class:`TaskSpec`.

Every error names the file, the field and the value (:class:`TaskFileError`); YAML is read
with ``yaml.safe_load`` (no object construction); a waypoint CSV is checked row by row.
"""

from __future__ import annotations

import copy
import csv
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import ValidationError

from sim.errors import SimError
from sim.tasks.spec import TaskSpec

#: Folder of the built-in task files (package data).
BUILTIN_PACKAGE = "sim.tasks.builtin"


class TaskFileError(SimError, ValueError):
    """A task file (or its waypoint CSV) is invalid.

    Attributes:
        file: The file. field: the field (dotted path; ``row N`` in a CSV).
        value: The rejected value. reason: why.
    """

    def __init__(self, file: str, field: str, value: object, reason: str) -> None:
        self.file = file
        self.field = field
        self.value = value
        self.reason = reason
        super().__init__(f"{file}: {field}: {reason} (value: {value!r})")


def task_names() -> tuple[str, ...]:
    """The built-in tasks' names, sorted."""
    folder = resources.files(BUILTIN_PACKAGE)
    return tuple(sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml")))


def task_path(name_or_path: str | Path) -> Path:
    """The file of a built-in task name, or the given path.

    Raises:
        TaskFileError: If it is neither a built-in name nor an existing file.
    """
    text = str(name_or_path)
    if text in task_names():
        return Path(str(resources.files(BUILTIN_PACKAGE) / f"{text}.yaml"))
    path = Path(text)
    if not path.is_file():
        raise TaskFileError(
            text,
            "task",
            text,
            f"no such file nor built-in task; built-in: {', '.join(task_names())}",
        )
    return path


def _field(loc: tuple[Any, ...]) -> str:
    """The dotted field of an error's location, without the union member's tag."""
    parts = list(loc)
    if len(parts) > 1 and parts[0] in _UNIONS and parts[1] in _UNIONS[parts[0]]:
        del parts[1]
    return ".".join(str(p) for p in parts) or "(file)"


#: The tagged unions of the task file and their members' tags.
_UNIONS = {
    "surface": ("plane", "cylinder", "sphere"),
    "path": ("circle", "line", "raster", "spiral", "waypoints"),
    "orientation": ("normal", "fixed"),
    "force": ("constant", "ramp", "segments"),
}


def validate(raw: object, file: str) -> TaskSpec:
    """A validated spec from parsed YAML, or a :class:`TaskFileError` naming the first issue.

    The message lists every issue, one per line; the attributes are the first's.
    """
    if not isinstance(raw, dict):
        raise TaskFileError(file, "(file)", type(raw).__name__, "must be a mapping of fields")
    try:
        spec = TaskSpec.model_validate(raw)
    except ValidationError as exc:
        errors = exc.errors()
        first = errors[0]
        more = [f"{_field(tuple(e['loc']))}: {e['msg']}" for e in errors[1:]]
        reason = str(first["msg"]) + ("".join(f"\n  also {m}" for m in more))
        raise TaskFileError(file, _field(tuple(first["loc"])), first.get("input"), reason) from None
    for family, fields in spec.families.items():
        validate_variant(raw, family, fields, file)
    return spec


def _merge(base: dict[str, Any], top: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for k, v in top.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def validate_variant(
    raw: dict[str, Any], family: str, fields: dict[str, Any], file: str
) -> TaskSpec:
    """The spec with a family's replacements applied (``families.<family>``), validated."""
    merged = _merge({k: v for k, v in raw.items() if k != "families"}, fields)
    try:
        return TaskSpec.model_validate(merged)
    except ValidationError as exc:
        e = exc.errors()[0]
        raise TaskFileError(
            file, f"families.{family}.{_field(tuple(e['loc']))}", e.get("input"), str(e["msg"])
        ) from None


@dataclass(frozen=True)
class LoadedTask:
    """A task file read and validated.

    Attributes:
        spec: The validated task. path: its file. raw: the parsed YAML (for variants).
    """

    spec: TaskSpec
    path: Path
    raw: dict[str, Any]

    @property
    def name(self) -> str:
        """The task's name."""
        return self.spec.name

    def for_family(self, family: str) -> TaskSpec:
        """The spec of one scheme family (its ``families`` replacements applied)."""
        fields = self.spec.families.get(family)  # type: ignore[call-overload]
        if not fields:
            return self.spec
        return validate_variant(self.raw, family, fields, str(self.path))


def load_task(name_or_path: str | Path) -> LoadedTask:
    """Read a task: a built-in name (:func:`task_names`) or a YAML file's path.

    Raises:
        TaskFileError: Naming the file, field and value of the first problem.
    """
    path = task_path(name_or_path)
    try:
        raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "(file)"
        raise TaskFileError(str(path), where, None, f"not valid YAML: {exc}") from None
    spec = validate(raw, str(path))
    return LoadedTask(spec, path, raw)


def read_waypoints(csv_path: Path, task_file: str) -> tuple[np.ndarray, np.ndarray]:
    """The (times (K,), positions (K, 3)) of a waypoint CSV of ``time,x,y,z`` rows.

    A first row that is not numbers is a header. At least two rows; times strictly increase
    from ≥ 0.

    Raises:
        TaskFileError: Naming the CSV, the row and the value.
    """
    name = str(csv_path)
    if not csv_path.is_file():
        raise TaskFileError(task_file, "path.file", name, "no such file")
    rows: list[list[float]] = []
    with csv_path.open(newline="", encoding="utf-8") as fh:
        for i, row in enumerate(csv.reader(fh), start=1):
            if not row or all(not c.strip() for c in row):
                continue
            try:
                values = [float(c) for c in row]
            except ValueError:
                if i == 1 and not rows:
                    continue  # header
                raise TaskFileError(name, f"row {i}", row, "must be numbers: time,x,y,z") from None
            if len(values) != 4 or not np.all(np.isfinite(values)):
                raise TaskFileError(name, f"row {i}", row, "must be 4 finite numbers: time,x,y,z")
            if rows and values[0] <= rows[-1][0]:
                raise TaskFileError(
                    name, f"row {i}.time", values[0],
                    f"times must increase; the previous row's is {rows[-1][0]!r}",
                )  # fmt: skip
            if not rows and values[0] < 0.0:
                raise TaskFileError(name, f"row {i}.time", values[0], "must be ≥ 0 [s]")
            rows.append(values)
    if len(rows) < 2:
        raise TaskFileError(name, "rows", len(rows), "needs at least two waypoints")
    a = np.array(rows)
    return a[:, 0], a[:, 1:]


__all__ = [
    "BUILTIN_PACKAGE",
    "LoadedTask",
    "TaskFileError",
    "load_task",
    "read_waypoints",
    "task_names",
    "task_path",
    "validate",
    "validate_variant",
]
